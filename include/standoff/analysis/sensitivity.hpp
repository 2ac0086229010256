#pragma once
// Closed forms of Sec. III–IV for two aircraft and one target (Eqs. 21–32).
// Conventions: γ = θ₂ − θ₁ (rad); r_i > 0 (m); σ_R (m) and σ_θ (rad) may be inf (channel absent);
// σ̂ = r_min σ_θ / σ_R (docs/design.md; forced by Eq. 31); r̂ = (r − r_min)/r_min; γ̂ = γ − π/2.
#include <Eigen/Core>
#include <vector>

#include "standoff/sensing/sensor_model.hpp"

namespace standoff {

// Eq. 21: η_D = det Σ_i H_iᵀR⁻¹H_i for aircraft at ranges r1, r2 with phase separation γ,
//   η_D = (1 + cos²γ) a (b₁ + b₂) + sin²γ (a² + b₁ b₂),  a = 1/σ_R², b_i = 1/(r_i² σ_θ²).
// Every function here throws InputError for r_i <= 0 or NaN (inf allowed), a non-finite angle or
// an invalid sensor.
double eta_d(double r1_m, double r2_m, double gamma_rad, const SensorModel& sensor);

// Eq. 22: the maximising configuration [r_min, r_min, π/2].
struct TwoAircraftConfiguration {
  double r1_m, r2_m, gamma_rad;
};
TwoAircraftConfiguration optimal_configuration(double r_min_m);
// Eq. 23: η_D* = (1/σ_R² + 1/(r_min² σ_θ²))².
double eta_d_star(double r_min_m, const SensorModel& sensor);
// Eq. 24 (σ_θ = inf, σ_p read as σ_R): η_D = sin²γ / σ_R⁴.
double eta_d_pure_ranging(double gamma_rad, double range_sigma_m);

// Corrected Eq. 26: ∂η_D/∂γ = sin 2γ (a − b₁)(a − b₂), a = 1/σ_R², b_i = 1/(r_i² σ_θ²).
double d_eta_d_d_gamma(double r1_m, double r2_m, double gamma_rad, const SensorModel& sensor);
// Eq. 27 (general point): ∂η_D/∂r₂ = −2[(1 + cos²γ)/(σ_R²σ_θ² r₂³) + sin²γ/(σ_θ⁴ r₁² r₂³)].
double d_eta_d_d_r2(double r1_m, double r2_m, double gamma_rad, const SensorModel& sensor);
// Eq. 27 at the optimum: −2/(σ_θ² r_min³) (1/σ_R² + 1/(σ_θ² r_min²)).
double d_eta_d_d_r_at_optimum(double r_min_m, const SensorModel& sensor);

// Eq. 28: η̂_D(r̂, γ̂; σ̂). Domain r̂ > −1 (inf allowed); γ̂ finite; σ̂ ≥ 0 (inf allowed: pure
// ranging limit). Evaluated as a sum of nonnegative terms (relative accuracy of a few ε).
double eta_hat_d(double r_hat, double gamma_hat_rad, double sigma_hat);
// Eq. 29: Ĵ_r(r̂) = η̂_D(r̂, 0).  Eq. 30: Ĵ_γ(γ̂) = η̂_D(0, γ̂).
double j_r(double r_hat, double sigma_hat);
double j_gamma(double gamma_hat_rad, double sigma_hat);
// Eq. 31: min Ĵ_r = σ̂²/(σ̂² + 1) (the limit r̂ → ∞).  Eq. 32: min Ĵ_γ = 4σ̂²/(σ̂² + 1)².
double j_r_min(double sigma_hat);
double j_gamma_min(double sigma_hat);

// Vectorised forms (element-wise), for sweeps and the Python module.
Eigen::ArrayXd eta_hat_d(const Eigen::ArrayXd& r_hat, const Eigen::ArrayXd& gamma_hat_rad,
                         double sigma_hat);
Eigen::ArrayXd j_r(const Eigen::ArrayXd& r_hat, double sigma_hat);
Eigen::ArrayXd j_gamma(const Eigen::ArrayXd& gamma_hat_rad, double sigma_hat);

// Where Ĵ_γ(x) = Ĵ_r(x) for x in (0, π] (Sec. IV: "approximately 1.1 < x < 1.8" for σ̂ ≪ 1),
// found by bracketing on a fine grid and refined to machine precision. Sorted ascending.
// Domain: σ̂ finite and >= 0. σ̂ = 0.01: {1.0657494506132172, 1.9199330146767342};
// σ̂ = 0.1: {1.1044200148223522, 1.8817017487663652}; σ̂ = 1: none (docs/sensitivity.md).
std::vector<double> j_crossings(double sigma_hat);
// The σ̂ below which a phase error costs less than a range error, min Ĵ_γ > min Ĵ_r:
// 4σ̂²/(σ̂²+1)² > σ̂²/(σ̂²+1)  ⇔  σ̂ < √3 (paper: "σ̂ ≤ 2").
double phase_versus_range_threshold();

}  // namespace standoff
