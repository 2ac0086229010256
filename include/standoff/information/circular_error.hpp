#pragma once
// The circular error probable of a 2-D Gaussian position error: the radius R of the circle about
// the true position that holds the error with probability 1/2. `standoff simulate` prints it
// beside ρ_max (the 1σ semi-major axis) and √trace (the RMS radius) of the final position CRLB.
#include <Eigen/Core>

namespace standoff {

// The probability that a zero-mean Gaussian error of covariance `covariance_m2` (2×2, symmetric
// positive semidefinite, m²) lies within `radius_m` of zero. In whitened polar coordinates
// (x = σ₁ρ cos ψ, y = σ₂ρ sin ψ along the principal axes) the circle is ρ ≤ R/√s(ψ) with
// s(ψ) = σ₁²cos²ψ + σ₂²sin²ψ, and the radial integral is closed:
//   P(R) = 1 − (1/2π) ∫₀^{2π} exp(−R² / (2 s(ψ))) dψ,
// evaluated by the trapezoid rule, which converges geometrically for this smooth periodic
// integrand (also when σ₂ = 0, the one-dimensional limit erf(R/(√2 σ₁))).
double probability_within_radius(const Eigen::Matrix2d& covariance_m2, double radius_m);

// The CEP in metres: the R with probability_within_radius = 1/2, by bisection between the
// one-dimensional 0.6745 σ₁ and the circular 1.1774 σ₁ (σ₁² the largest eigenvalue), to a
// relative 1e-12. 0 for a zero covariance; inf when a diagonal entry is infinite (a singular
// information matrix); nan for a covariance with nan entries.
double circular_error_probable_m(const Eigen::Matrix2d& covariance_m2);

// The radius R with probability_within_radius = p, p in (0, 1) (CEP95: p = 0.95), by bisection on
// [0, σ₁ √(−2 ln(1 − p))] (the circular case bounds it from above) to a relative 1e-12. The same
// conventions as circular_error_probable_m for zero, infinite and nan covariances; InputError for
// p outside (0, 1).
double circular_error_radius_m(const Eigen::Matrix2d& covariance_m2, double probability);

}  // namespace standoff
