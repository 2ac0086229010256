// The circular error probable of a 2-D Gaussian (circular_error.hpp).
#include "standoff/information/circular_error.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "standoff/error.hpp"

namespace standoff {
namespace {

// Trapezoid points over [0, 2π). Convergence is geometric while σ₂ > 0 and slowest in the
// one-dimensional limit σ₂ = 0, where the integrand is only C^∞ at ψ = π/2: there the error in P
// (against erf, the worst of R = 0.1 … 2.5 σ₁) is 3e-5 with 256 points, 2e-10 with 1024 and
// 2e-14 with 2048 (tests/information/circular_error_test). 2048 exponentials per evaluation.
constexpr int kPoints = 2048;

// The principal variances σ₁² ≥ σ₂² ≥ 0 (a negative round-off eigenvalue taken as 0).
Eigen::Vector2d principal_variances(const Eigen::Matrix2d& covariance_m2) {
  const Eigen::Matrix2d symmetric = 0.5 * (covariance_m2 + covariance_m2.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(symmetric,
                                                               Eigen::EigenvaluesOnly);
  const Eigen::Vector2d values = solver.eigenvalues();  // ascending
  return {std::max(values(1), 0.0), std::max(values(0), 0.0)};
}

double probability_for(const Eigen::Vector2d& variances, double radius_m) {
  if (radius_m <= 0.0) return 0.0;
  double outside = 0.0;
  for (int j = 0; j < kPoints; ++j) {
    const double psi = 2.0 * std::numbers::pi * (j + 0.5) / kPoints;
    const double c = std::cos(psi), s = std::sin(psi);
    const double spread = variances(0) * c * c + variances(1) * s * s;
    if (spread > 0.0) outside += std::exp(-radius_m * radius_m / (2.0 * spread));
  }
  return 1.0 - outside / kPoints;
}

}  // namespace

double probability_within_radius(const Eigen::Matrix2d& covariance_m2, double radius_m) {
  return probability_for(principal_variances(covariance_m2), radius_m);
}

namespace {

// The R in [low, high] with probability_for(R) = p, by bisection to a relative 1e-12, after the
// conventions for nan, infinite and zero covariances. `bracket(σ₁)` gives [low, high].
template <typename Bracket>
double solve_radius(const Eigen::Matrix2d& covariance_m2, double probability, Bracket bracket) {
  if (covariance_m2.hasNaN()) return std::numeric_limits<double>::quiet_NaN();
  if (std::isinf(covariance_m2(0, 0)) || std::isinf(covariance_m2(1, 1))) {
    return std::numeric_limits<double>::infinity();
  }
  const Eigen::Vector2d variances = principal_variances(covariance_m2);
  const double sigma = std::sqrt(variances(0));
  if (sigma == 0.0) return 0.0;
  auto [low, high] = bracket(sigma);
  while (high - low > 1e-12 * high) {
    const double middle = 0.5 * (low + high);
    (probability_for(variances, middle) < probability ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

}  // namespace

double circular_error_probable_m(const Eigen::Matrix2d& covariance_m2) {
  // P(0.6744 σ₁) ≤ 1/2 (the 1-D median of |x| is 0.67449 σ₁) and P(1.1775 σ₁) ≥ 1/2 (the
  // circular CEP is √(2 ln 2) σ₁ = 1.17741 σ₁); a smaller σ₂ only raises P at a given R.
  return solve_radius(covariance_m2, 0.5, [](double sigma) {
    return std::pair<double, double>{0.6744 * sigma, 1.1775 * sigma};
  });
}

double circular_error_radius_m(const Eigen::Matrix2d& covariance_m2, double probability) {
  if (!(probability > 0.0 && probability < 1.0)) {
    throw InputError("probability", format_value(probability), "must be in (0, 1)");
  }
  // The circular case σ₂ = σ₁ has P(R) = 1 − exp(−R²/2σ₁²), the smallest P at any R.
  return solve_radius(covariance_m2, probability, [probability](double sigma) {
    return std::pair<double, double>{
        0.0, sigma * std::sqrt(-2.0 * std::log1p(-probability)) * (1.0 + 1e-9)};
  });
}

}  // namespace standoff
