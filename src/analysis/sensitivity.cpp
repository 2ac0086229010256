#include "standoff/analysis/sensitivity.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "standoff/error.hpp"

namespace standoff {
namespace {

constexpr double kPi = std::numbers::pi;

void check_range(std::string_view field, double range_m) {
  if (!(range_m > 0.0)) {  // +inf allowed: that aircraft's bearing channel carries nothing
    throw InputError(field, format_value(range_m), "must be > 0 (inf allowed)");
  }
}

void check_finite(std::string_view field, double value) {
  if (!std::isfinite(value)) throw InputError(field, format_value(value), "must be finite");
}

void check_sigma_hat(double sigma_hat) {
  if (!(sigma_hat >= 0.0)) {
    throw InputError("sigma_hat", format_value(sigma_hat), "must be >= 0 (inf allowed)");
  }
}

void check_r_hat(double r_hat) {
  if (!(r_hat > -1.0)) {  // r = r_min (1 + r̂) > 0; +inf allowed (the r̂ → ∞ limit)
    throw InputError("r_hat", format_value(r_hat), "must be > -1 (inf allowed)");
  }
}

// x·y, but 0 when either factor is 0 (a channel with σ = inf times an unbounded factor).
double product(double x, double y) { return (x == 0.0 || y == 0.0) ? 0.0 : x * y; }

struct Weights {
  double a, b1, b2;  // a = 1/σ_R², b_i = 1/(r_i² σ_θ²)
};

Weights weights(double r1_m, double r2_m, const SensorModel& sensor) {
  sensor.validate();
  check_range("r1_m", r1_m);
  check_range("r2_m", r2_m);
  const double b = sensor.bearing_weight();
  return {sensor.range_weight(), product(b, 1.0 / (r1_m * r1_m)), product(b, 1.0 / (r2_m * r2_m))};
}

// Ĵ_γ − Ĵ_r divided by x (its trivial root x = 0 removed), for the crossing search:
//   Ĵ_r = (σ̂² + ρ)/(σ̂² + 1), ρ = 1/(1 + x)²;  Ĵ_γ = 1 − q² sin²x, q = (1 − σ̂²)/(1 + σ̂²), so
//   (Ĵ_γ − Ĵ_r)/x = (2 + x)/((1 + x)² (1 + σ̂²)) − q² sin x · (sin x / x),
// using 1 − ρ = x(2 + x)/(1 + x)² (no cancellation). g(0) = 2/(1 + σ̂²) > 0.
double crossing_function(double x, double sigma_hat) {
  const double s2 = sigma_hat * sigma_hat;
  double inverse_one_plus_s2, q;
  if (sigma_hat <= 1.0) {
    inverse_one_plus_s2 = 1.0 / (1.0 + s2);
    q = (1.0 - s2) * inverse_one_plus_s2;
  } else {
    const double t2 = (1.0 / sigma_hat) * (1.0 / sigma_hat);
    inverse_one_plus_s2 = t2 / (1.0 + t2);
    q = (t2 - 1.0) / (t2 + 1.0);
  }
  const double sinc = x == 0.0 ? 1.0 : std::sin(x) / x;
  return (2.0 + x) / ((1.0 + x) * (1.0 + x)) * inverse_one_plus_s2 - q * q * std::sin(x) * sinc;
}

}  // namespace

// Eq. 21, in the cancellation-free form of nonnegative terms (a sum over pairs of rank-one
// channels, det Σ c_k w_k w_kᵀ = Σ_{k<l} c_k c_l (w_k × w_l)²):
//   η_D = (1 + cos²γ) a (b₁ + b₂) + sin²γ (a² + b₁ b₂).
// Domain: r_i > 0 (inf allowed), γ finite, a valid sensor (a channel with σ = inf has weight 0).
double eta_d(double r1_m, double r2_m, double gamma_rad, const SensorModel& sensor) {
  check_finite("gamma_rad", gamma_rad);
  const Weights w = weights(r1_m, r2_m, sensor);
  const double c = std::cos(gamma_rad), s = std::sin(gamma_rad);
  return product((1.0 + c * c) * w.a, w.b1 + w.b2) +
         product(s * s, product(w.a, w.a) + product(w.b1, w.b2));
}

// Eq. 22.
TwoAircraftConfiguration optimal_configuration(double r_min_m) {
  if (!(r_min_m > 0.0) || !std::isfinite(r_min_m)) {
    throw InputError("r_min_m", format_value(r_min_m), "must be finite and > 0");
  }
  return {r_min_m, r_min_m, kPi / 2.0};
}

// Eq. 23: η_D* = (a + b_min)², b_min = 1/(r_min² σ_θ²). Domain: r_min finite > 0.
double eta_d_star(double r_min_m, const SensorModel& sensor) {
  optimal_configuration(r_min_m);  // validates r_min
  sensor.validate();
  const double w =
      sensor.range_weight() + product(sensor.bearing_weight(), 1.0 / (r_min_m * r_min_m));
  return w * w;
}

// Eq. 24 (σ_θ = inf; the paper's σ_p is σ_R): sin²γ / σ_R⁴. Domain: σ_R > 0 (inf → 0).
double eta_d_pure_ranging(double gamma_rad, double range_sigma_m) {
  check_finite("gamma_rad", gamma_rad);
  if (!(range_sigma_m > 0.0) || !std::isfinite(1.0 / (range_sigma_m * range_sigma_m))) {
    throw InputError("range_sigma_m", format_value(range_sigma_m),
                     "must be > 0 with 1/sigma^2 finite (inf allowed)");
  }
  const double a = 1.0 / (range_sigma_m * range_sigma_m);
  const double s = std::sin(gamma_rad);
  return product(s * s, a * a);
}

// Corrected Eq. 26: ∂η_D/∂γ = sin 2γ (a − b₁)(a − b₂).
double d_eta_d_d_gamma(double r1_m, double r2_m, double gamma_rad, const SensorModel& sensor) {
  check_finite("gamma_rad", gamma_rad);
  const Weights w = weights(r1_m, r2_m, sensor);
  return std::sin(2.0 * gamma_rad) * ((w.a - w.b1) * (w.a - w.b2));
}

// Eq. 27 at a general point: ∂η_D/∂r₂ = −(2 b₂ / r₂)((1 + cos²γ) a + sin²γ b₁),
// which is −2[(1 + cos²γ)/(σ_R²σ_θ² r₂³) + sin²γ/(σ_θ⁴ r₁² r₂³)].
double d_eta_d_d_r2(double r1_m, double r2_m, double gamma_rad, const SensorModel& sensor) {
  check_finite("gamma_rad", gamma_rad);
  const Weights w = weights(r1_m, r2_m, sensor);
  const double c = std::cos(gamma_rad), s = std::sin(gamma_rad);
  const double factor = (1.0 + c * c) * w.a + product(s * s, w.b1);
  return -2.0 * product(w.b2 / r2_m, factor);
}

// Eq. 27 at the optimum: −2/(σ_θ² r_min³) (1/σ_R² + 1/(σ_θ² r_min²)) = −(2 b/r_min)(a + b).
double d_eta_d_d_r_at_optimum(double r_min_m, const SensorModel& sensor) {
  optimal_configuration(r_min_m);
  const Weights w = weights(r_min_m, r_min_m, sensor);
  return -2.0 * product(w.b1 / r_min_m, w.a + w.b1);
}

// Eq. 28 with s = σ̂², ρ = 1/(1 + r̂)²:
//   η̂_D = [s (1 + sin²γ̂)(1 + ρ) + cos²γ̂ (s² + ρ)] / (1 + s)².
// Every term is nonnegative (relative accuracy of a few ε). For σ̂ > 1 numerator and denominator
// are divided by s² (t = 1/s): [t (1 + sin²γ̂)(1 + ρ) + cos²γ̂ (1 + ρ t²)] / (1 + t)², so σ̂ = inf
// gives cos²γ̂ (pure ranging, Eq. 24 / η_D*) and σ̂ = 0 gives ρ cos²γ̂ (bearings only).
// Domain: r̂ > −1 (inf allowed: ρ = 0), γ̂ finite, σ̂ ≥ 0 (inf allowed).
double eta_hat_d(double r_hat, double gamma_hat_rad, double sigma_hat) {
  check_r_hat(r_hat);
  check_finite("gamma_hat_rad", gamma_hat_rad);
  check_sigma_hat(sigma_hat);
  const double one_plus_r = 1.0 + r_hat;
  const double rho = 1.0 / (one_plus_r * one_plus_r);
  const double sine = std::sin(gamma_hat_rad), cosine = std::cos(gamma_hat_rad);
  const double sin2 = sine * sine, cos2 = cosine * cosine;
  if (sigma_hat <= 1.0) {
    const double s = sigma_hat * sigma_hat;
    const double one_plus_s = 1.0 + s;
    return (s * (1.0 + sin2) * (1.0 + rho) + cos2 * (s * s + rho)) / (one_plus_s * one_plus_s);
  }
  const double inverse = 1.0 / sigma_hat;
  const double t = inverse * inverse;
  const double one_plus_t = 1.0 + t;
  return (t * (1.0 + sin2) * (1.0 + rho) + cos2 * (1.0 + rho * t * t)) / (one_plus_t * one_plus_t);
}

// Eq. 29: Ĵ_r(r̂) = η̂_D(r̂, 0) = (σ̂² + ρ)/(σ̂² + 1) (the numerator of Eq. 28 factors as
// (s + ρ)(1 + s) at γ̂ = 0). Domain: r̂ > −1 (inf allowed), σ̂ ≥ 0 (inf allowed).
double j_r(double r_hat, double sigma_hat) {
  check_r_hat(r_hat);
  check_sigma_hat(sigma_hat);
  const double one_plus_r = 1.0 + r_hat;
  const double rho = 1.0 / (one_plus_r * one_plus_r);
  if (sigma_hat <= 1.0) {
    const double s = sigma_hat * sigma_hat;
    return (s + rho) / (s + 1.0);
  }
  const double inverse = 1.0 / sigma_hat;
  const double t = inverse * inverse;
  return (1.0 + rho * t) / (1.0 + t);
}

// Eq. 30: Ĵ_γ(γ̂) = η̂_D(0, γ̂) = [2s(1 + sin²γ̂) + cos²γ̂ (s² + 1)]/(1 + s)²
//                               = 1 − sin²γ̂ ((1 − s)/(1 + s))²  (the first form is used: no
// cancellation near the minimum). Domain: γ̂ finite, σ̂ ≥ 0 (inf allowed).
double j_gamma(double gamma_hat_rad, double sigma_hat) {
  return eta_hat_d(0.0, gamma_hat_rad, sigma_hat);
}

// Eq. 31: min over r̂ ∈ [0, ∞) of Ĵ_r = lim_{r̂→∞} = σ̂²/(σ̂² + 1). Domain σ̂ ≥ 0 (inf → 1).
double j_r_min(double sigma_hat) {
  check_sigma_hat(sigma_hat);
  if (sigma_hat <= 1.0) {
    const double s = sigma_hat * sigma_hat;
    return s / (s + 1.0);
  }
  const double inverse = 1.0 / sigma_hat;
  return 1.0 / (1.0 + inverse * inverse);
}

// Eq. 32: min over γ̂ ∈ [0, π] of Ĵ_γ = Ĵ_γ(π/2) = 4σ̂²/(σ̂² + 1)². Domain σ̂ ≥ 0 (inf → 0).
double j_gamma_min(double sigma_hat) {
  check_sigma_hat(sigma_hat);
  if (sigma_hat <= 1.0) {
    const double s = sigma_hat * sigma_hat;
    return 4.0 * s / ((s + 1.0) * (s + 1.0));
  }
  const double inverse = 1.0 / sigma_hat;
  const double t = inverse * inverse;
  return 4.0 * t / ((1.0 + t) * (1.0 + t));
}

Eigen::ArrayXd eta_hat_d(const Eigen::ArrayXd& r_hat, const Eigen::ArrayXd& gamma_hat_rad,
                         double sigma_hat) {
  if (r_hat.size() != gamma_hat_rad.size()) {
    throw InputError("gamma_hat_rad", fmt::format("{} elements", gamma_hat_rad.size()),
                     fmt::format("must have as many elements as r_hat ({})", r_hat.size()));
  }
  Eigen::ArrayXd values(r_hat.size());
  for (Eigen::Index i = 0; i < r_hat.size(); ++i) {
    values(i) = eta_hat_d(r_hat(i), gamma_hat_rad(i), sigma_hat);
  }
  return values;
}

Eigen::ArrayXd j_r(const Eigen::ArrayXd& r_hat, double sigma_hat) {
  Eigen::ArrayXd values(r_hat.size());
  for (Eigen::Index i = 0; i < r_hat.size(); ++i) values(i) = j_r(r_hat(i), sigma_hat);
  return values;
}

Eigen::ArrayXd j_gamma(const Eigen::ArrayXd& gamma_hat_rad, double sigma_hat) {
  Eigen::ArrayXd values(gamma_hat_rad.size());
  for (Eigen::Index i = 0; i < gamma_hat_rad.size(); ++i) {
    values(i) = j_gamma(gamma_hat_rad(i), sigma_hat);
  }
  return values;
}

// Sec. IV: the x ∈ (0, π] where Ĵ_γ(x) = Ĵ_r(x). The trivial root x = 0 is divided out
// (crossing_function), sign changes are bracketed on a uniform grid of 20000 intervals
// (spacing 1.6e-4, far below the distance between roots for any σ̂ where both roots are
// interior), and each bracket is bisected to adjacent doubles. A tangency (double root without
// a sign change) is not reported. Domain: σ̂ finite and ≥ 0.
std::vector<double> j_crossings(double sigma_hat) {
  if (!(sigma_hat >= 0.0) || !std::isfinite(sigma_hat)) {
    throw InputError("sigma_hat", format_value(sigma_hat), "must be finite and >= 0");
  }
  constexpr int kIntervals = 20000;
  std::vector<double> roots;
  auto g = [sigma_hat](double x) { return crossing_function(x, sigma_hat); };
  double lo = 0.0, g_lo = g(0.0);
  for (int i = 1; i <= kIntervals; ++i) {
    const double hi = i == kIntervals ? kPi : kPi * i / kIntervals;
    const double g_hi = g(hi);
    if (g_hi == 0.0) {
      roots.push_back(hi);
    } else if (g_lo != 0.0 && (g_lo < 0.0) != (g_hi < 0.0)) {
      double a = lo, b = hi, g_a = g_lo;
      for (int iteration = 0; iteration < 200; ++iteration) {
        const double mid = 0.5 * (a + b);
        if (mid <= a || mid >= b) break;  // a and b are adjacent doubles
        const double g_mid = g(mid);
        if (g_mid == 0.0) {
          a = b = mid;
          break;
        }
        if ((g_mid < 0.0) == (g_a < 0.0)) {
          a = mid;
          g_a = g_mid;
        } else {
          b = mid;
        }
      }
      roots.push_back(std::abs(g(a)) <= std::abs(g(b)) ? a : b);
    }
    lo = hi;
    g_lo = g_hi;
  }
  return roots;
}

// min Ĵ_γ > min Ĵ_r  ⇔  4s/(1 + s)² > s/(1 + s)  ⇔  4 > 1 + s  ⇔  σ̂ < √3 (Eqs. 31–32).
double phase_versus_range_threshold() { return std::sqrt(3.0); }

}  // namespace standoff
