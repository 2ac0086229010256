// Closed forms of Sec. III–IV (Eqs. 21–32) and the paper's statements about them.
#include "standoff/analysis/sensitivity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "../information/reference.hpp"
#include "standoff/error.hpp"

namespace standoff {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
constexpr double kStandoff = 300.0;

SensorModel sensor_from(double sigma_hat, double bearing_sigma_rad = 0.02) {
  return SensorModel::from_sigma_hat(sigma_hat, kStandoff, bearing_sigma_rad);
}

// det of Σ_i H_iᵀR⁻¹H_i for two aircraft, built in long double from the Jacobians
// (reference.hpp), at polar angles θ₁ and θ₁ + γ.
long double long_two_aircraft_det(double r1, double r2, double theta1, double gamma,
                                  const SensorModel& sensor) {
  const long double a = sensor.range_weight(), b = sensor.bearing_weight();
  const testing::LongMatrix m =
      testing::long_measurement_information(r1, theta1, a, b) +
      testing::long_measurement_information(r2, static_cast<long double>(theta1) + gamma, a, b);
  return m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
}

TEST(Eq21, EqualsTheDeterminantOfTheSummedInformation) {
  // Reference: det(M₁ + M₂) in long double from Hᵀ R⁻¹ H (a second derivation; Eq. 21 is a sum
  // of nonnegative terms, accurate to a few ε). The long-double 2×2 determinant loses
  // ε_L · κ with κ = (m₀₀m₁₁ + m₀₁²)/det (ε_L = 1.1e-19): tolerance 1e-12 + 16 ε_L κ relative,
  // i.e. 1e-12 unless the geometry is nearly degenerate (γ ≈ 0 with σ̂ ≫ 1; κ < 1e6 in most
  // samples). Random geometries: ranges in [0.2, 20] r_min, γ and θ₁ uniform, σ̂ log-uniform in
  // [1e-3, 1e3], σ_θ in [1e-3, 0.1] rad.
  std::mt19937_64 random(21);
  std::uniform_real_distribution<double> log_range(std::log(0.2), std::log(20.0)), angle(-kPi, kPi),
      log_sigma_hat(-3.0, 3.0), log_bearing(-3.0, -1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    const SensorModel sensor =
        sensor_from(std::pow(10.0, log_sigma_hat(random)), std::pow(10.0, log_bearing(random)));
    const double r1 = kStandoff * std::exp(log_range(random));
    const double r2 = kStandoff * std::exp(log_range(random));
    const double theta1 = angle(random), gamma = angle(random);
    const long double a = sensor.range_weight(), b = sensor.bearing_weight();
    const testing::LongMatrix ml =
        testing::long_measurement_information(r1, theta1, a, b) +
        testing::long_measurement_information(r2, static_cast<long double>(theta1) + gamma, a, b);
    const long double expected = ml(0, 0) * ml(1, 1) - ml(0, 1) * ml(1, 0);
    const double kappa_long =
        static_cast<double>((ml(0, 0) * ml(1, 1) + ml(0, 1) * ml(0, 1)) / expected);
    const double long_epsilon = std::numeric_limits<long double>::epsilon();
    const double actual = eta_d(r1, r2, gamma, sensor);
    EXPECT_NEAR(actual, static_cast<double>(expected),
                (1e-12 + 16.0 * long_epsilon * kappa_long) * static_cast<double>(expected))
        << "r1 " << r1 << " r2 " << r2 << " gamma " << gamma;
    // The same against the library's (double) measurement_information, whose entries carry a
    // few ε relative error; the determinant then loses ε κ: tolerance 8 ε (1 + κ).
    const Eigen::Matrix2d m = measurement_information(sensor, r1, theta1) +
                              measurement_information(sensor, r2, theta1 + gamma);
    const long double m00 = m(0, 0), m11 = m(1, 1), m01 = m(0, 1);
    const long double det = m00 * m11 - m01 * m01;
    const double condition = static_cast<double>((m00 * m11 + m01 * m01) / det);
    EXPECT_NEAR(actual, static_cast<double>(det), 8.0 * kEpsilon * (1.0 + condition) * actual);
  }
}

TEST(Eq21, InfiniteSigmaChannels) {
  // σ_R = inf (bearings only): η_D = sin²γ b₁b₂; σ_θ = inf (pure ranging): Eq. 24, sin²γ/σ_R⁴.
  // Reference: the long-double determinant with the absent channel's weight exactly 0.
  const SensorModel bearings{kInf, 0.01}, ranging{7.0, kInf};
  for (double gamma : {0.0, 0.3, kPi / 2, 2.5, kPi}) {
    const double b1 = 1e4 / (250.0 * 250.0), b2 = 1e4 / (400.0 * 400.0);
    const double expected = std::sin(gamma) * std::sin(gamma) * b1 * b2;
    EXPECT_NEAR(eta_d(250.0, 400.0, gamma, bearings), expected, 1e-14 * b1 * b2);
    EXPECT_NEAR(eta_d(250.0, 400.0, gamma, bearings),
                static_cast<double>(long_two_aircraft_det(250.0, 400.0, 0.1, gamma, bearings)),
                1e-13 * b1 * b2);
    EXPECT_NEAR(eta_d(250.0, 400.0, gamma, ranging), eta_d_pure_ranging(gamma, 7.0),
                1e-15 / (7.0 * 7.0 * 7.0 * 7.0));
    EXPECT_NEAR(eta_d_pure_ranging(gamma, 7.0),
                std::sin(gamma) * std::sin(gamma) / std::pow(7.0, 4), 1e-18);
    EXPECT_FALSE(std::isnan(eta_d(kInf, 400.0, gamma, bearings)));
  }
  EXPECT_EQ(eta_d(kInf, 400.0, 1.0, bearings), 0.0);  // an infinitely far bearing sensor
  EXPECT_EQ(eta_d_pure_ranging(1.0, kInf), 0.0);
}

TEST(Eq22And23, OptimumAgreesWithBruteForceSearch) {
  // Reference: the maximum of Eq. 21 over a grid r₁, r₂ ∈ [r_min, 5 r_min] (41 points each) and
  // γ ∈ [0, π] (361 points, containing π/2). The grid maximum must equal Eq. 23 (attained at
  // [r_min, r_min, π/2]) and, where the maximiser is unique, be that grid point. It is not unique
  // for pure ranging (no dependence on r, Eq. 24) nor for σ̂ = 1 (at r_min every γ is optimal:
  // ∂η/∂γ = sin 2γ (a − b)² = 0).
  const TwoAircraftConfiguration optimum = optimal_configuration(kStandoff);
  EXPECT_EQ(optimum.r1_m, kStandoff);
  EXPECT_EQ(optimum.r2_m, kStandoff);
  EXPECT_EQ(optimum.gamma_rad, kPi / 2);
  for (const SensorModel& sensor : {sensor_from(1e-2), sensor_from(1.0), sensor_from(100.0),
                                    SensorModel{kInf, 0.01}, SensorModel{5.0, kInf}}) {
    const bool circular =
        sensor.range_weight() == sensor.bearing_weight() / (kStandoff * kStandoff);
    const double star = eta_d_star(kStandoff, sensor);
    double best = -1.0, best_r1 = 0.0, best_r2 = 0.0, best_gamma = 0.0;
    for (int i = 0; i <= 40; ++i) {
      for (int j = 0; j <= 40; ++j) {
        for (int g = 0; g <= 360; ++g) {
          const double r1 = kStandoff * (1.0 + 4.0 * i / 40.0);
          const double r2 = kStandoff * (1.0 + 4.0 * j / 40.0);
          const double gamma = kPi * g / 360.0;
          const double value = eta_d(r1, r2, gamma, sensor);
          if (value > best * (1.0 + 4.0 * kEpsilon)) {
            best = value;
            best_r1 = r1;
            best_r2 = r2;
            best_gamma = gamma;
          }
        }
      }
    }
    // Eq. 23 is the maximum: the grid never exceeds it (4 ε for the evaluation) and hits it.
    EXPECT_LE(best, star * (1.0 + 4.0 * kEpsilon));
    EXPECT_NEAR(best, star, 4.0 * kEpsilon * star);
    EXPECT_NEAR(eta_d(kStandoff, kStandoff, kPi / 2, sensor), star, 4.0 * kEpsilon * star);
    if (!circular) {
      EXPECT_NEAR(best_gamma, kPi / 2, 1e-15);
    }
    if (sensor.bearing_weight() > 0.0) {  // with bearings, the minimum range is optimal
      EXPECT_EQ(best_r1, kStandoff);
      EXPECT_EQ(best_r2, kStandoff);
    }
    // Eq. 23 itself: (1/σ_R² + 1/(r_min²σ_θ²))² — the determinant of w·I.
    const double w = sensor.range_weight() + sensor.bearing_weight() / (kStandoff * kStandoff);
    EXPECT_NEAR(star, w * w, 2.0 * kEpsilon * w * w);
  }
}

TEST(Eq26, DerivativeInGammaMatchesFiniteDifferences) {
  // Reference: central differences of Eq. 21 in γ with step h = 1e-5. η_D is a trigonometric
  // polynomial of degree 2 in γ, |∂³η/∂γ³| ≤ 8 S with S = (a + b₁)(a + b₂) ≥ η scale, so the
  // truncation error is ≤ h²/6 · 8 S ≈ 1.3e-10 S and the round-off ≈ ε S / h ≈ 2e-11 S:
  // tolerance 1e-9 S. Also the paper's statement: ∂η/∂γ = 0 at the optimum (γ = π/2, r = r_min).
  std::mt19937_64 random(26);
  std::uniform_real_distribution<double> ratio(0.5, 5.0), angle(-kPi, kPi), log_sigma_hat(-3, 3);
  const double h = 1e-5;
  for (int trial = 0; trial < 500; ++trial) {
    const SensorModel sensor = sensor_from(std::pow(10.0, log_sigma_hat(random)));
    const double r1 = kStandoff * ratio(random), r2 = kStandoff * ratio(random);
    const double gamma = angle(random);
    const double numeric =
        (eta_d(r1, r2, gamma + h, sensor) - eta_d(r1, r2, gamma - h, sensor)) / (2.0 * h);
    const double a = sensor.range_weight(), b = sensor.bearing_weight();
    const double scale = (a + b / (r1 * r1)) * (a + b / (r2 * r2));
    EXPECT_NEAR(d_eta_d_d_gamma(r1, r2, gamma, sensor), numeric, 1e-9 * scale)
        << "r1 " << r1 << " r2 " << r2 << " gamma " << gamma;
  }
  const SensorModel sensor = sensor_from(0.1);
  EXPECT_NEAR(d_eta_d_d_gamma(kStandoff, kStandoff, kPi / 2, sensor), 0.0,
              1e-15 * eta_d_star(kStandoff, sensor));
  // The garbled printed Eq. 26 (a sum of positive terms times sin 2γ) would have the sign of
  // sin 2γ always; the correct form changes sign with (a − b₁)(a − b₂): check one such point.
  const SensorModel circular = sensor_from(1.0);  // a = b at r_min
  EXPECT_LT(d_eta_d_d_gamma(0.5 * kStandoff, 2.0 * kStandoff, 0.5, circular), 0.0);
}

TEST(Eq27, DerivativeInRangeMatchesFiniteDifferences) {
  // Reference: central differences of Eq. 21 in r₂ with step h = 1e-5 r₂. η_D = P + Q b₂ with
  // b₂ ∝ r₂⁻² and Q b₂ ≤ η ≤ 2S (S = (a + b₁)(a + b₂)), so |∂³η/∂r₂³| ≤ 48 S/r₂³: truncation
  // ≤ h²/6 · 48 S/r₂³ = 8e-10 S/r₂, round-off ≈ ε · 2S/h ≈ 4e-11 S/r₂: tolerance 1e-8 S/r₂.
  std::mt19937_64 random(27);
  std::uniform_real_distribution<double> ratio(0.5, 5.0), angle(-kPi, kPi), log_sigma_hat(-3, 3);
  for (int trial = 0; trial < 500; ++trial) {
    const SensorModel sensor = sensor_from(std::pow(10.0, log_sigma_hat(random)));
    const double r1 = kStandoff * ratio(random), r2 = kStandoff * ratio(random);
    const double gamma = angle(random), h = 1e-5 * r2;
    const double numeric =
        (eta_d(r1, r2 + h, gamma, sensor) - eta_d(r1, r2 - h, gamma, sensor)) / (2.0 * h);
    const double a = sensor.range_weight(), b = sensor.bearing_weight();
    const double scale = (a + b / (r1 * r1)) * (a + b / (r2 * r2)) / r2;
    EXPECT_NEAR(d_eta_d_d_r2(r1, r2, gamma, sensor), numeric, 1e-8 * scale)
        << "r1 " << r1 << " r2 " << r2 << " gamma " << gamma;
    // Symmetry (Eq. 21 is symmetric in r₁, r₂): ∂/∂r₁ at (r₁, r₂) = ∂/∂r₂ at (r₂, r₁).
    const double h1 = 1e-5 * r1;
    const double numeric_r1 =
        (eta_d(r1 + h1, r2, gamma, sensor) - eta_d(r1 - h1, r2, gamma, sensor)) / (2.0 * h1);
    EXPECT_NEAR(d_eta_d_d_r2(r2, r1, gamma, sensor), numeric_r1, 1e-8 * scale * r2 / r1);
  }
  // At the optimum, Eq. 27's printed right-hand side, and the general form evaluated there.
  for (double sigma_hat : {1e-2, 1.0, 1e2}) {
    const SensorModel sensor = sensor_from(sigma_hat);
    const double st2 = sensor.bearing_sigma_rad * sensor.bearing_sigma_rad;
    const double printed = -2.0 / (st2 * std::pow(kStandoff, 3)) *
                           (sensor.range_weight() + 1.0 / (st2 * kStandoff * kStandoff));
    EXPECT_NEAR(d_eta_d_d_r_at_optimum(kStandoff, sensor), printed, 1e-14 * std::abs(printed));
    EXPECT_NEAR(d_eta_d_d_r2(kStandoff, kStandoff, kPi / 2, sensor), printed,
                1e-14 * std::abs(printed));
  }
  // Pure ranging: no sensitivity to range (Sec. IV).
  EXPECT_EQ(d_eta_d_d_r_at_optimum(kStandoff, SensorModel{3.0, kInf}), 0.0);
}

TEST(Eq28, IsEq21NormalisedByEq23) {
  // Reference: η_D(r_min, r_min (1 + r̂), π/2 + γ̂) / η_D* from Eqs. 21 and 23 with the sensor of
  // σ̂ (docs/design.md: σ̂ = r_min σ_θ / σ_R). Both sides are sums of positive terms: 1e-13 relative.
  std::mt19937_64 random(28);
  std::uniform_real_distribution<double> r_hat(-0.5, 5.0), angle(-kPi, kPi), log_sigma_hat(-3, 3);
  for (int trial = 0; trial < 2000; ++trial) {
    const double s = std::pow(10.0, log_sigma_hat(random));
    const SensorModel sensor = sensor_from(s);
    const double x = r_hat(random), g = angle(random);
    const double expected = eta_d(kStandoff, kStandoff * (1.0 + x), kPi / 2 + g, sensor) /
                            eta_d_star(kStandoff, sensor);
    EXPECT_NEAR(eta_hat_d(x, g, s), expected, 1e-13 * expected)
        << "r_hat " << x << " gamma_hat " << g << " sigma_hat " << s;
  }
  EXPECT_NEAR(eta_hat_d(0.0, 0.0, 0.37), 1.0, 2.0 * kEpsilon);  // value one at the optimum
}

TEST(Eq28, LimitsAreFiniteAndContinuous) {
  // σ̂ = 0: ρ cos²γ̂ (bearings only); σ̂ = inf: cos²γ̂ (pure ranging); r̂ = inf: ρ = 0. Reference:
  // the closed-form limits, and continuity (σ̂ = 1e-9 and 1e9 within 1e-17 resp. 1e-17 of them).
  for (double x : {0.0, 0.7, 4.0}) {
    for (double g : {0.0, 0.5, kPi / 2, 3.0}) {
      const double rho = 1.0 / ((1.0 + x) * (1.0 + x));
      const double c2 = std::cos(g) * std::cos(g);
      EXPECT_NEAR(eta_hat_d(x, g, 0.0), rho * c2, 1e-16);
      EXPECT_NEAR(eta_hat_d(x, g, 1e-9), rho * c2, 1e-16);
      EXPECT_NEAR(eta_hat_d(x, g, kInf), c2, 1e-16);
      EXPECT_NEAR(eta_hat_d(x, g, 1e9), c2, 1e-16);
      EXPECT_NEAR(eta_hat_d(x, g, 1e300), c2, 1e-16);
      EXPECT_FALSE(std::isnan(eta_hat_d(kInf, g, 0.3)));
      EXPECT_NEAR(eta_hat_d(kInf, g, 0.3), eta_hat_d(1e12, g, 0.3), 1e-15);
    }
  }
  EXPECT_EQ(eta_hat_d(kInf, kPi / 2, 0.0), 0.0);
}

TEST(Eq29And30, MatchThePrintedFormsAndTheAlternativeForm) {
  // Reference: Eq. 29 as printed, [s(1 + ρ) + s² + ρ]/(s + 1)² (the implementation uses the
  // factored (s + ρ)/(s + 1)); Eq. 30 against 1 − sin²γ̂ ((1 − s)/(1 + s))² where that form does
  // not cancel (values ≥ 0.1: error ≤ 10 ε). Tolerance 1e-14 (a few ε on O(1) values).
  std::mt19937_64 random(29);
  std::uniform_real_distribution<double> r_hat(0.0, 10.0), angle(0.0, kPi), log_sigma_hat(-3, 3);
  for (int trial = 0; trial < 1000; ++trial) {
    const double s_hat = std::pow(10.0, log_sigma_hat(random)), s = s_hat * s_hat;
    const double x = r_hat(random), g = angle(random);
    const double rho = 1.0 / ((1.0 + x) * (1.0 + x));
    EXPECT_NEAR(j_r(x, s_hat), (s * (1.0 + rho) + s * s + rho) / ((s + 1.0) * (s + 1.0)), 1e-14);
    EXPECT_NEAR(j_r(x, s_hat), eta_hat_d(x, 0.0, s_hat), 1e-14);
    const double q = (1.0 - s) / (1.0 + s);
    const double alternative = 1.0 - std::sin(g) * std::sin(g) * q * q;
    if (alternative >= 0.1) {
      EXPECT_NEAR(j_gamma(g, s_hat), alternative, 1e-14);
    }
    const double printed =
        (2.0 * s * (1.0 + std::sin(g) * std::sin(g)) + std::cos(g) * std::cos(g) * (s * s + 1.0)) /
        ((s + 1.0) * (s + 1.0));
    EXPECT_NEAR(j_gamma(g, s_hat), printed, 1e-14);
  }
  // Paper (Sec. IV): at σ̂ = 1 phase has no effect, Ĵ_γ ≡ 1.
  for (double g : {0.1, 1.0, kPi / 2, 3.0}) EXPECT_NEAR(j_gamma(g, 1.0), 1.0, 1e-15);
  // Vectorised forms element-wise equal the scalar ones.
  const Eigen::ArrayXd x = Eigen::ArrayXd::LinSpaced(7, 0.0, 3.0);
  const Eigen::ArrayXd jr = j_r(x, 0.1), jg = j_gamma(x, 0.1), eta = eta_hat_d(x, x, 0.1);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    EXPECT_EQ(jr(i), j_r(x(i), 0.1));
    EXPECT_EQ(jg(i), j_gamma(x(i), 0.1));
    EXPECT_EQ(eta(i), eta_hat_d(x(i), x(i), 0.1));
  }
  EXPECT_THROW(eta_hat_d(x, Eigen::ArrayXd::Zero(3), 0.1), InputError);
}

// Golden-section minimisation of f on [lo, hi] to the width `tolerance`.
template <typename Function>
double golden_section_minimum(Function&& f, double lo, double hi, double tolerance) {
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = hi - ratio * (hi - lo), d = lo + ratio * (hi - lo);
  while (hi - lo > tolerance) {
    if (f(c) < f(d)) {
      hi = d;
    } else {
      lo = c;
    }
    c = hi - ratio * (hi - lo);
    d = lo + ratio * (hi - lo);
  }
  return 0.5 * (lo + hi);
}

TEST(Eq31And32, MinimaAgreeWithNumericalMinimisation) {
  // Eq. 31: Ĵ_r decreases monotonically to σ̂²/(σ̂² + 1). Reference: a log grid r̂ ∈ [1e-3, 1e9]
  // (every value above the limit, decreasing) and Ĵ_r(1e9) − limit = (1 − s)ρ/(1 + s)
  // ≤ 1e-18 (ρ = 1e-18): tolerance 1e-15 absolute.
  // Eq. 32: golden section over γ̂ ∈ [0, π] to width 1e-9: the location is π/2 to the accuracy a
  // quadratic minimum allows (√ε ≈ 1.5e-8 relative), and the value error is quadratic in the
  // location error (q² · 1e-16): tolerance 1e-14 absolute on the value, 1e-7 on the location.
  for (double s : {1e-3, 1e-2, 0.1, 0.5, 1.7, 10.0, 1e3}) {
    const double limit = j_r_min(s);
    EXPECT_NEAR(limit, s * s / (s * s + 1.0), 4.0 * kEpsilon);  // two forms, ≤ 2 ulp apart
    double previous = j_r(0.0, s);
    EXPECT_NEAR(previous, 1.0, 1e-15);
    for (int i = 0; i <= 240; ++i) {
      const double x = std::pow(10.0, -3.0 + 12.0 * i / 240.0);
      const double value = j_r(x, s);
      EXPECT_GE(value, limit);
      EXPECT_LE(value, previous);
      previous = value;
    }
    EXPECT_NEAR(j_r(1e9, s), limit, 1e-15);
    EXPECT_NEAR(j_r(kInf, s), limit, 1e-16);

    const double location =
        golden_section_minimum([s](double g) { return j_gamma(g, s); }, 0.0, kPi, 1e-9);
    if (std::abs(s - 1.0) > 1e-3) {
      EXPECT_NEAR(location, kPi / 2, 1e-7) << "sigma_hat " << s;
    }
    EXPECT_NEAR(j_gamma(location, s), j_gamma_min(s), 1e-14);
    EXPECT_NEAR(j_gamma_min(s), 4.0 * s * s / ((s * s + 1.0) * (s * s + 1.0)), 4.0 * kEpsilon);
  }
  EXPECT_EQ(j_r_min(0.0), 0.0);
  EXPECT_EQ(j_r_min(kInf), 1.0);
  EXPECT_EQ(j_gamma_min(0.0), 0.0);
  EXPECT_EQ(j_gamma_min(kInf), 0.0);
}

TEST(SectionIV, CrossingsOfJGammaAndJr) {
  // Paper (Sec. IV): for σ̂ ≪ 1, "for 1.1 < {γ̂, r̂} < 1.8, Ĵ_γ < Ĵ_r". Computed here exactly.
  // Each root must satisfy Ĵ_γ = Ĵ_r to round-off (both are O(0.3) with a few ε of error:
  // |difference| ≤ 8 ε), Ĵ_γ − Ĵ_r must change sign across it (checked at ±1e-9, where the slope
  // ~0.3 gives a difference ~3e-10 ≫ round-off), and a secant iteration on the public functions
  // (a second, independent root finder) must land within 1e-13 of it. Between the two roots
  // Ĵ_γ < Ĵ_r (phase error worse than range error).
  for (double s : {0.0, 0.01, 0.1}) {
    const std::vector<double> roots = j_crossings(s);
    ASSERT_EQ(roots.size(), 2u) << "sigma_hat " << s;
    std::printf("sigma_hat = %.17g: crossings x = %.17g, %.17g\n", s, roots[0], roots[1]);
    ::testing::Test::RecordProperty("crossings_sigma_hat_" + std::to_string(s),
                                    std::to_string(roots[0]) + " " + std::to_string(roots[1]));
    auto f = [s](double x) { return j_gamma(x, s) - j_r(x, s); };
    for (double root : roots) {
      EXPECT_LE(std::abs(f(root)), 8.0 * kEpsilon) << "root " << root;
      EXPECT_LT(f(root - 1e-9) * f(root + 1e-9), 0.0) << "root " << root;
      double x0 = root - 1e-3, x1 = root + 1e-3;
      for (int i = 0; i < 60 && x1 != x0 && f(x1) != f(x0); ++i) {
        const double x2 = x1 - f(x1) * (x1 - x0) / (f(x1) - f(x0));
        x0 = x1;
        x1 = x2;
      }
      EXPECT_NEAR(x1, root, 1e-13);
    }
    EXPECT_GT(roots[0], 1.0);
    EXPECT_LT(roots[0], 1.2);  // the paper's "approximately 1.1"
    EXPECT_GT(roots[1], 1.8);  // the paper's "1.8" is low: the second crossing is near 1.9
    EXPECT_LT(roots[1], 2.1);
    EXPECT_LT(f(0.5 * (roots[0] + roots[1])), 0.0);
    EXPECT_GT(f(0.5 * roots[0]), 0.0);
  }
  // σ̂ → 0: Ĵ_r = 1/(1 + x)², Ĵ_γ = cos²x: the roots solve cos x = ±1/(1 + x) (closed form check
  // of the limiting equation; 1e-15 absolute, the roots are simple).
  const std::vector<double> limit = j_crossings(0.0);
  EXPECT_NEAR(std::cos(limit[0]), 1.0 / (1.0 + limit[0]), 1e-15);
  EXPECT_NEAR(std::cos(limit[1]), -1.0 / (1.0 + limit[1]), 1e-15);
  // σ̂ = 1: Ĵ_γ ≡ 1 > Ĵ_r for every x > 0, so no crossing.
  EXPECT_TRUE(j_crossings(1.0).empty());
  // σ̂ ≫ 1: a crossing near x ≈ 2/σ̂² (found although it is below the grid spacing) and one
  // just below π; equality to round-off again.
  const std::vector<double> large = j_crossings(100.0);
  ASSERT_EQ(large.size(), 2u);
  EXPECT_NEAR(large[0], 2e-4, 2e-6);
  for (double root : large) {
    EXPECT_LE(std::abs(j_gamma(root, 100.0) - j_r(root, 100.0)), 8.0 * kEpsilon);
  }
  EXPECT_THROW(j_crossings(-1.0), InputError);
  EXPECT_THROW(j_crossings(kInf), InputError);
}

TEST(SectionIV, PhaseVersusRangeThresholdIsSqrt3) {
  // Closed form: min Ĵ_γ > min Ĵ_r ⇔ σ̂ < √3 (Eqs. 31–32). Reference: bisection of
  // j_gamma_min − j_r_min on [1, 3] to adjacent doubles (a numerical root, 2 ulp).
  const double threshold = phase_versus_range_threshold();
  EXPECT_EQ(threshold, std::sqrt(3.0));
  double lo = 1.0, hi = 3.0;
  auto g = [](double s) { return j_gamma_min(s) - j_r_min(s); };
  while (true) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (g(mid) > 0.0 ? lo : hi) = mid;
  }
  EXPECT_NEAR(lo, threshold, 4.0 * kEpsilon * threshold);
  std::printf("phase_versus_range_threshold = %.17g (numerical root %.17g)\n", threshold, lo);
  EXPECT_GT(g(0.99 * threshold), 0.0);
  EXPECT_LT(g(1.01 * threshold), 0.0);
  // The paper's "σ̂ ≤ 2" is not exact: at σ̂ = 2 the phase minimum (16/25) is already below the
  // range minimum (4/5).
  EXPECT_NEAR(j_gamma_min(2.0), 0.64, 1e-15);
  EXPECT_NEAR(j_r_min(2.0), 0.8, 1e-15);
}

TEST(SectionIII, InvariancesOfTheClosedForms) {
  // Invariance: rotating the scene (θ₁ → θ₁ + φ) changes no determinant (reference: the
  // long-double determinant at rotated angles, 1e-13 relative); swapping the aircraft
  // (r₁ ↔ r₂, γ → −γ) and γ → γ + π change nothing in Eqs. 21, 26 (exactly symmetric forms:
  // 4 ε relative, the cos/sin of the shifted angle).
  std::mt19937_64 random(33);
  std::uniform_real_distribution<double> ratio(0.5, 5.0), angle(-kPi, kPi);
  const SensorModel sensor = sensor_from(0.3);
  for (int trial = 0; trial < 200; ++trial) {
    const double r1 = kStandoff * ratio(random), r2 = kStandoff * ratio(random);
    const double gamma = angle(random), phi = angle(random);
    const double eta = eta_d(r1, r2, gamma, sensor);
    const double rotated = static_cast<double>(long_two_aircraft_det(r1, r2, phi, gamma, sensor));
    EXPECT_NEAR(eta, rotated, 1e-13 * eta);
    EXPECT_NEAR(eta_d(r2, r1, -gamma, sensor), eta, 4.0 * kEpsilon * eta);
    EXPECT_NEAR(eta_d(r1, r2, gamma + kPi, sensor), eta, 8.0 * kEpsilon * eta);
    const double slope = d_eta_d_d_gamma(r1, r2, gamma, sensor);
    const double scale = eta_d_star(0.5 * kStandoff, sensor);
    EXPECT_NEAR(d_eta_d_d_gamma(r2, r1, gamma, sensor), slope, 4.0 * kEpsilon * scale);
  }
}

TEST(SectionIII, RejectsBadInput) {
  const SensorModel sensor = sensor_from(0.1);
  EXPECT_THROW(eta_d(0.0, 300.0, 1.0, sensor), InputError);
  EXPECT_THROW(eta_d(300.0, -1.0, 1.0, sensor), InputError);
  EXPECT_THROW(eta_d(300.0, 300.0, kInf, sensor), InputError);
  EXPECT_THROW(eta_d(300.0, 300.0, 1.0, SensorModel{kInf, kInf}), InputError);
  EXPECT_THROW(optimal_configuration(0.0), InputError);
  EXPECT_THROW(eta_d_star(-3.0, sensor), InputError);
  EXPECT_THROW(eta_d_pure_ranging(1.0, 0.0), InputError);
  EXPECT_THROW(eta_hat_d(-1.0, 0.0, 0.1), InputError);
  EXPECT_THROW(eta_hat_d(0.0, std::nan(""), 0.1), InputError);
  EXPECT_THROW(j_r(0.0, -0.1), InputError);
  EXPECT_THROW(j_gamma_min(std::nan("")), InputError);
  try {
    eta_hat_d(-2.0, 0.0, 0.1);
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("r_hat = -2: must be > -1"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace standoff
