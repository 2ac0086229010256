#pragma once
// Optimality criteria of a Fisher information matrix J (Sec. III): D (det, log det),
// A (trace J⁻¹), E (λ_min(J)), and ρ_max = √λ_max(J⁻¹) restricted to the position block
// (Sec. V.A) — for the 4-state model, the position block of J⁻¹ (the CRLB of the position).
// A singular J gives det 0, log det −inf, trace J⁻¹ = inf, ρ_max = inf and singular = true;
// never a crash and never a NaN.
#include <Eigen/Core>

namespace standoff {

struct Criteria {
  double det = 0.0;
  double log_det = 0.0;
  double a_criterion = 0.0;  // trace of J⁻¹ (whole state), m² (+ (m/s)² for velocity states)
  double e_criterion = 0.0;  // smallest eigenvalue of J
  double rho_max_m = 0.0;    // √λ_max of the position block of J⁻¹
  bool singular = false;
};

// J must be symmetric positive semidefinite, dimension 2 or 4 (position first).
Criteria evaluate_criteria(const Eigen::MatrixXd& information);

// log det J, −inf when J is singular (numerically not positive definite).
double log_determinant(const Eigen::MatrixXd& information);

// The position covariance bound (J⁻¹)_pos. Throws InfeasibleError when J is singular.
Eigen::Matrix2d position_covariance_bound(const Eigen::MatrixXd& information);

}  // namespace standoff
