// The circular error probable (information/circular_error.hpp) against closed forms at both ends
// (circular: √(2 ln 2) σ; one-dimensional: Φ⁻¹(3/4) σ and erf), a second derivation in between
// (a 1-D integral along the major axis, P = ∫ φ(x/σ₁)/σ₁ · erf(√(R² − x²)/(√2 σ₂)) dx), and
// rotation invariance.
#include "standoff/information/circular_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "standoff/error.hpp"

namespace standoff {
namespace {

Eigen::Matrix2d rotated(double sigma_major, double sigma_minor, double angle_rad) {
  Eigen::Matrix2d rotation;
  rotation << std::cos(angle_rad), -std::sin(angle_rad), std::sin(angle_rad), std::cos(angle_rad);
  return rotation * Eigen::Vector2d(sigma_major * sigma_major, sigma_minor * sigma_minor).asDiagonal() *
         rotation.transpose();
}

// The second derivation: Simpson's rule in x = R sin t (which removes the √(R² − x²) cusp) with
// 20 000 intervals; its own error is below 1e-12 for these smooth integrands.
double probability_by_strips(double sigma_major, double sigma_minor, double radius) {
  const int n = 20000;
  const double h = std::numbers::pi / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double t = -0.5 * std::numbers::pi + i * h;
    const double x = radius * std::sin(t);
    const double half_chord = radius * std::cos(t);
    const double density = std::exp(-0.5 * x * x / (sigma_major * sigma_major)) /
                           (sigma_major * std::sqrt(2.0 * std::numbers::pi));
    const double f = density * std::erf(half_chord / (std::sqrt(2.0) * sigma_minor)) * half_chord;
    sum += f * ((i == 0 || i == n) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0));
  }
  return sum * h / 3.0;
}

TEST(CircularErrorProbable, CircularCaseIsSigmaRootTwoLnTwo) {
  // Closed form: P(R) = 1 − exp(−R²/(2σ²)) = 1/2 ⇔ R = σ √(2 ln 2). Bisection to 1e-12, and
  // the quadrature is exact for this constant integrand: 1e-11 relative.
  for (const double sigma : {1e-3, 0.37, 5.0, 2e4}) {
    const double expected = sigma * std::sqrt(2.0 * std::log(2.0));
    EXPECT_NEAR(circular_error_probable_m(rotated(sigma, sigma, 0.3)), expected, 1e-11 * expected);
  }
}

TEST(CircularErrorProbable, OneDimensionalLimitIsTheMedianOfTheAbsoluteError) {
  // σ₂ = 0: P(R) = erf(R/(√2 σ)) (closed form), so the CEP is Φ⁻¹(3/4) σ = 0.6744897501960817 σ.
  // The trapezoid rule's integrand is then only C^∞ at ψ = π/2, its slowest case: 2e-14 in P
  // measured with 2048 points (circular_error.cpp), so 1e-12 in P; dP/dR = 0.64 at the CEP, so
  // 1e-11 in R (with the rotation's round-off in σ₂² of order 1e-16).
  for (const double radius : {0.1, 0.3, 0.6744897501960817, 1.0, 2.5}) {
    EXPECT_NEAR(probability_within_radius(rotated(1.0, 0.0, 0.0), radius),
                std::erf(radius / std::sqrt(2.0)), 1e-12);
  }
  EXPECT_NEAR(circular_error_probable_m(rotated(2.0, 0.0, 1.1)), 2.0 * 0.6744897501960817, 1e-11);
}

TEST(CircularErrorProbable, AgreesWithAStripIntegralInBetweenAndIgnoresRotation) {
  for (const double ratio : {0.9, 0.5, 0.1, 0.01}) {
    for (const double radius : {0.5, 0.8, 1.2}) {
      // Both quadratures converge far below 1e-9 here (smooth, positive minor axis).
      EXPECT_NEAR(probability_within_radius(rotated(1.0, ratio, 0.0), radius),
                  probability_by_strips(1.0, ratio, radius), 1e-9)
          << "ratio " << ratio << " radius " << radius;
    }
    const double cep = circular_error_probable_m(rotated(3.0, 3.0 * ratio, 0.0));
    EXPECT_NEAR(probability_by_strips(3.0, 3.0 * ratio, cep), 0.5, 1e-9);
    // The CEP is a property of the distribution, not of the axes it is written in.
    for (const double angle : {0.4, 1.3, 2.9}) {
      EXPECT_NEAR(circular_error_probable_m(rotated(3.0, 3.0 * ratio, angle)), cep, 1e-10 * cep);
    }
  }
}

TEST(CircularErrorProbable, DegenerateCovariances) {
  EXPECT_EQ(circular_error_probable_m(Eigen::Matrix2d::Zero()), 0.0);
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Matrix2d singular;
  singular << inf, 0.0, 0.0, inf;
  EXPECT_EQ(circular_error_probable_m(singular), inf);
  Eigen::Matrix2d unknown = Eigen::Matrix2d::Identity();
  unknown(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(circular_error_probable_m(unknown)));
}

TEST(CircularErrorRadius, MatchesTheClosedFormsAtAnyProbability) {
  // Circular σ₁ = σ₂ = σ: P(R) = 1 − exp(−R²/2σ²), R = σ √(−2 ln(1 − p)) (exact; bisection to
  // 1e-12 relative, the trapezoid rule exact to round-off for a constant integrand). One-
  // dimensional σ₂ = 0: P(R) = erf(R/(√2 σ)), R₀.₉₅ = 1.959963984540054 σ (the normal
  // quantile z₀.₉₇₅); the trapezoid error there is ~2e-14 in P (2048 points, circular_error.cpp):
  // 1e-9 relative in R. p = 1/2 is the CEP exactly (the same bisection on a wider bracket: 1e-11).
  const double sigma = 3.0;
  for (const double p : {0.1, 0.5, 0.9, 0.95, 0.99}) {
    const double circular = sigma * std::sqrt(-2.0 * std::log1p(-p));
    EXPECT_NEAR(circular_error_radius_m(sigma * sigma * Eigen::Matrix2d::Identity(), p), circular,
                1e-11 * circular);
  }
  Eigen::Matrix2d line = Eigen::Matrix2d::Zero();
  line(0, 0) = sigma * sigma;
  EXPECT_NEAR(circular_error_radius_m(line, 0.95), 1.959963984540054 * sigma, 1e-9 * sigma);
  Eigen::Matrix2d ellipse;
  ellipse << 4.0, 1.0, 1.0, 2.0;
  EXPECT_NEAR(circular_error_radius_m(ellipse, 0.5), circular_error_probable_m(ellipse),
              1e-11 * circular_error_probable_m(ellipse));
  EXPECT_NEAR(probability_within_radius(ellipse, circular_error_radius_m(ellipse, 0.95)), 0.95,
              1e-10);
  EXPECT_THROW(circular_error_radius_m(ellipse, 1.0), InputError);
  EXPECT_THROW(circular_error_radius_m(ellipse, std::numeric_limits<double>::quiet_NaN()),
               InputError);
}

}  // namespace
}  // namespace standoff
