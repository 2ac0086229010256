#pragma once
// Optimality criteria of a Fisher information matrix J (Sec. III): D (det, log det),
// A (trace J⁻¹), E (λ_min(J)), and ρ_max = √λ_max(J⁻¹) restricted to the position block
// (Sec. V.A) — for the 4-state model, the position block of J⁻¹ (the CRLB of the position).
// A singular J gives det 0, log det −inf, trace J⁻¹ = inf, λ_min = 0, ρ_max = inf and
// singular = true; never a crash and never a NaN.
//
// Singularity threshold: J is scaled to unit diagonal, S = D^{-1/2} J D^{-1/2} (D = diag J; this
// makes the rule independent of units and of the position/velocity grading), and factored by
// LDLᵀ with diagonal pivoting. J is singular when a diagonal entry is 0 or a pivot of S is
// <= 1e-12, i.e. J is within a relative perturbation of ~1e-12 of a rank-deficient matrix (its
// inverse would carry relative errors >= ε/1e-12 ≈ 1e-4). The same rule is used by
// log_determinant, position_covariance_bound and InformationBasis::eta_hat.
// Accuracy: log det from the pivots; A, E (= 1/λ_max(J⁻¹)) and ρ_max from the Cholesky factor of
// S with the velocity ordered first, whose trailing 2×2 block is the Schur complement of the
// position — accurate relative to each quantity even when J's diagonal spans many decades.
// Throws InputError when J is not 2×2 or 4×4, has a non-finite entry, is asymmetric (beyond
// 1e-9 of its largest entry) or is clearly indefinite (a scaled pivot < −1e-8).
#include <Eigen/Core>

namespace standoff {

struct Criteria {
  double det = 0.0;  // exp(log_det); inf if det J exceeds the range of double
  double log_det = 0.0;
  double a_criterion = 0.0;  // trace of J⁻¹ (whole state), m² (+ (m/s)² for velocity states)
  double e_criterion = 0.0;  // smallest eigenvalue of J (0 when singular)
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
