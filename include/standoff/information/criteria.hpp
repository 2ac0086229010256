#pragma once
// Optimality criteria of a Fisher information matrix J (Sec. III): D (det, log det), and per
// block of the bound J⁻¹ — position (m) and, for the 4-state model, velocity (m/s) — the
// A criterion (trace of the block, m² or (m/s)²) and the E criterion (√λ_max of the block, the
// largest standard deviation, m or m/s). The position E criterion is the paper's ρ_max
// (Sec. V.A). A singular J gives det 0, log det −inf, A = E = ρ_max = inf and singular = true;
// never a crash and never a NaN.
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
  double a_position_m2 = 0.0;     // trace (J⁻¹)_pos
  double e_position_m = 0.0;      // √λ_max (J⁻¹)_pos (= rho_max_m)
  double a_velocity_m2ps2 = 0.0;  // trace (J⁻¹)_vel (0 without velocity states)
  double e_velocity_mps = 0.0;    // √λ_max (J⁻¹)_vel (0 without velocity states)
  double rho_max_m = 0.0;         // √λ_max of the position block of J⁻¹ (Sec. V.A)
  bool has_velocity = false;      // the 4-state model
  bool singular = false;
};

// J must be symmetric positive semidefinite, dimension 2 or 4 (position first).
Criteria evaluate_criteria(const Eigen::MatrixXd& information);

// log det J, −inf when J is singular (numerically not positive definite).
double log_determinant(const Eigen::MatrixXd& information);

// The position covariance bound (J⁻¹)_pos. Throws InfeasibleError when J is singular.
Eigen::Matrix2d position_covariance_bound(const Eigen::MatrixXd& information);

}  // namespace standoff
