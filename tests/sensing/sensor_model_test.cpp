// Range–bearing sensor (Sec. III, Eqs. 17–19, 35).
#include "standoff/sensing/sensor_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "compare.hpp"
#include "standoff/error.hpp"

namespace standoff {
namespace {

using testing::Compare;
using testing::MatricesNear;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

// h(p_t) = [r, θ] of Eq. 17 for an aircraft at p_a, as a function of the target position.
Eigen::Vector2d measurement(const Eigen::Vector2d& aircraft, const Eigen::Vector2d& target) {
  const Eigen::Vector2d d = aircraft - target;
  return {d.norm(), std::atan2(d.y(), d.x())};
}

double wrap(double angle) { return std::remainder(angle, 2.0 * kPi); }

// Central differences of h with respect to the target position; the bearing difference is
// wrapped so a step across the ±π cut of atan2 is differentiated correctly.
Eigen::Matrix2d finite_difference_jacobian(const Eigen::Vector2d& aircraft,
                                           const Eigen::Vector2d& target, double step) {
  Eigen::Matrix2d jacobian;
  for (int c = 0; c < 2; ++c) {
    Eigen::Vector2d plus = target, minus = target;
    plus(c) += step;
    minus(c) -= step;
    const Eigen::Vector2d hp = measurement(aircraft, plus), hm = measurement(aircraft, minus);
    jacobian(0, c) = (hp(0) - hm(0)) / ((plus - minus)(c));
    jacobian(1, c) = wrap(hp(1) - hm(1)) / ((plus - minus)(c));
  }
  return jacobian;
}

struct JacobianPoint {
  std::string name;
  double range_m, theta_rad;
  Eigen::Vector2d target_m;
};

// Checks Eq. 18 against finite differences at (r, θ). Step δ = 1e-5 r: the truncation error of
// a central difference is δ²/6 |h'''| ≈ 1e-10/6 · (2/r for the bearing row, 2/r² · r for range)
// and the round-off error ≈ ε |h| / δ ≈ 1e-11 (relative to the row scale, 1 for the range row
// and 1/r for the bearing row), so 1e-8 × row scale leaves a 100× margin and would still catch
// a sign or a missing 1/r. The target is placed within 10 r of the origin so its coordinates do
// not swamp the step.
void expect_jacobian_matches(const JacobianPoint& point) {
  const Eigen::Vector2d aircraft =
      point.target_m +
      point.range_m * Eigen::Vector2d(std::cos(point.theta_rad), std::sin(point.theta_rad));
  // Use the exactly represented polar position of the aircraft as the function's arguments.
  const Eigen::Vector2d h = measurement(aircraft, point.target_m);
  const Eigen::Matrix2d analytic = measurement_jacobian_position(h(0), h(1));
  const Eigen::Matrix2d numeric =
      finite_difference_jacobian(aircraft, point.target_m, 1e-5 * point.range_m);
  Eigen::Vector2d row_scale(1.0, 1.0 / h(0));
  for (int row = 0; row < 2; ++row) {
    EXPECT_TRUE(MatricesNear(analytic.row(row) / row_scale(row), numeric.row(row) / row_scale(row),
                             1e-8, Compare::absolute))
        << point.name << " row " << row;
  }
}

TEST(RangeBearingJacobian, MatchesFiniteDifferencesAtOrdinaryAndDegeneratePoints) {
  const std::vector<JacobianPoint> points = {
      {"ordinary", 300.0, 0.7, {12.5, -40.0}},
      {"theta = 0", 250.0, 0.0, {1.0, 2.0}},
      {"theta = pi/2", 250.0, kPi / 2, {-3.0, 2.0}},
      {"theta just below pi (atan2 cut)", 400.0, kPi - 1e-9, {10.0, 20.0}},
      {"theta just above -pi (atan2 cut)", 400.0, -kPi + 1e-9, {10.0, 20.0}},
      {"theta exactly pi", 400.0, kPi, {0.0, 0.0}},
      {"tiny range", 1e-6, 2.1, {0.0, 0.0}},
      {"tiny range near the cut", 1e-4, -kPi + 1e-7, {1e-4, -2e-4}},
      {"huge range", 1e7, -1.2, {1e6, 1e6}},
  };
  for (const JacobianPoint& point : points) expect_jacobian_matches(point);
}

TEST(RangeBearingJacobian, MatchesFiniteDifferencesAtRandomPoints) {
  std::mt19937_64 random(18);
  std::uniform_real_distribution<double> log_range(-3.0, 5.0), angle(-kPi, kPi), unit(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const double r = std::pow(10.0, log_range(random));
    expect_jacobian_matches({"random " + std::to_string(trial),
                             r,
                             angle(random),
                             {10.0 * r * unit(random), 10.0 * r * unit(random)}});
  }
}

TEST(RangeBearingJacobian, ConstantVelocityJacobianIsEq35) {
  // Reference: finite differences of h over the 4-state [x, y, ẋ, ẏ]. h does not depend on the
  // velocity, so those columns must be exactly zero and the position columns those of Eq. 18.
  const double r = 320.0, theta = -2.4;
  const Eigen::Matrix<double, 2, 4> cv = measurement_jacobian_constant_velocity(r, theta);
  EXPECT_TRUE(MatricesNear(cv.leftCols<2>(), measurement_jacobian_position(r, theta), 0.0,
                           Compare::absolute));
  EXPECT_TRUE(MatricesNear(cv.rightCols<2>(), Eigen::Matrix2d::Zero(), 0.0, Compare::absolute));
}

TEST(RangeBearingInformation, IsHtRinvHAndTheCorrectedEq19) {
  // Reference 1: Hᵀ R⁻¹ H from the Jacobian (a second derivation of the closed form).
  // Reference 2: the corrected entries of Eq. 19 (docs/design.md). Both are a handful of flops on
  // O(1)-conditioned terms: 1e-14 relative.
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> range(1.0, 2000.0), angle(-kPi, kPi), log_sigma(-2.0, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    SensorModel sensor;
    sensor.range_sigma_m = std::pow(10.0, log_sigma(random));
    sensor.bearing_sigma_rad = 1e-2 * std::pow(10.0, log_sigma(random));
    const double r = range(random), theta = angle(random);
    const Eigen::Matrix2d h = measurement_jacobian_position(r, theta);
    const Eigen::Matrix2d weight =
        Eigen::Vector2d(sensor.range_weight(), sensor.bearing_weight()).asDiagonal();
    const Eigen::Matrix2d expected = h.transpose() * weight * h;
    const Eigen::Matrix2d actual = measurement_information(sensor, r, theta);
    const double scale = expected.norm();
    EXPECT_TRUE(MatricesNear(actual / scale, expected / scale, 1e-14, Compare::absolute));
    const double a = sensor.range_weight(), b = sensor.bearing_weight() / (r * r);
    const double c = std::cos(theta), s = std::sin(theta);
    Eigen::Matrix2d eq19;
    eq19 << c * c * a + s * s * b, c * s * (a - b), c * s * (a - b), s * s * a + c * c * b;
    EXPECT_TRUE(MatricesNear(actual / scale, eq19 / scale, 1e-14, Compare::absolute));
  }
}

TEST(RangeBearingInformation, ChannelsAreRankOneUnitProjectors) {
  // Reference: u uᵀ and v vᵀ/r² with u = [cos θ, sin θ], v = [sin θ, −cos θ] (orthonormal).
  const double r = 150.0, theta = 2.2;
  const ChannelInformation channels = channel_information(r, theta);
  const Eigen::Vector2d u(std::cos(theta), std::sin(theta)), v(std::sin(theta), -std::cos(theta));
  EXPECT_TRUE(MatricesNear(channels.range(), u * u.transpose(), 1e-15));
  EXPECT_TRUE(MatricesNear(channels.bearing() * r * r, v * v.transpose(), 1e-15));
  EXPECT_NEAR((channels.range() + channels.bearing() * r * r).trace(), 2.0, 1e-15);
  EXPECT_NEAR(channels.range().determinant(), 0.0, 1e-16);
}

TEST(RangeBearingInformation, InfiniteSigmaChannelCarriesNothing) {
  // Reference: σ = inf gives weight 0 exactly (Sec. III: σ_R⁻² = 0 is bearings only,
  // σ_θ⁻² = 0 pure trilateration), so the information is exactly the other channel.
  const double r = 300.0, theta = 0.4;
  const ChannelInformation channels = channel_information(r, theta);
  SensorModel bearings_only{kInf, 0.01};
  EXPECT_EQ(bearings_only.range_weight(), 0.0);
  EXPECT_TRUE(MatricesNear(measurement_information(bearings_only, r, theta),
                           1e4 * channels.bearing(), 0.0, Compare::absolute));
  SensorModel range_only{5.0, kInf};
  EXPECT_EQ(range_only.bearing_weight(), 0.0);
  EXPECT_TRUE(MatricesNear(measurement_information(range_only, r, theta),
                           (1.0 / 25.0) * channels.range(), 0.0, Compare::absolute));
  EXPECT_FALSE(measurement_information(range_only, r, theta).hasNaN());
}

TEST(SensorModel, SigmaHatOfFigure9AndRoundTrip) {
  // Paper, Fig. 9: σ_R = 52.35 m and σ_θ = 1° at r_min = 300 m give σ̂ = 0.1 (to the 4 digits
  // printed: 300 · 0.0174533 / 52.35 = 0.100019).
  const SensorModel fig9{52.35, std::numbers::pi / 180.0};
  EXPECT_NEAR(fig9.sigma_hat(300.0), 0.1, 5e-5);
  // Round trip: from_sigma_hat inverts sigma_hat (a division and a multiplication: 4 ε).
  for (double s : {1e-3, 0.1, 1.0, 17.0, 1e3}) {
    const SensorModel sensor = SensorModel::from_sigma_hat(s, 300.0, 0.02);
    EXPECT_EQ(sensor.bearing_sigma_rad, 0.02);
    EXPECT_NEAR(sensor.sigma_hat(300.0), s, 4e-16 * s);
  }
  // Limits: σ̂ = 0 is bearings only; σ_θ = inf gives σ̂ = inf.
  EXPECT_EQ(SensorModel::from_sigma_hat(0.0, 300.0, 0.02).range_sigma_m, kInf);
  EXPECT_EQ((SensorModel{kInf, 0.02}).sigma_hat(300.0), 0.0);
  EXPECT_EQ((SensorModel{3.0, kInf}).sigma_hat(300.0), kInf);
}

// The message of an InputError names the field, the value and what is allowed.
template <typename Function>
void expect_input_error(Function&& function, const std::string& field, const std::string& value) {
  try {
    function();
    ADD_FAILURE() << "expected InputError for " << field;
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(field), std::string::npos) << message;
    EXPECT_NE(message.find(value), std::string::npos) << message;
    EXPECT_NE(message.find("must"), std::string::npos) << message;
  }
}

TEST(SensorModel, RejectsBadInputWithClearMessages) {
  expect_input_error([] { SensorModel{-1.0, 0.01}.validate(); }, "sensor.range_sigma_m", "-1");
  expect_input_error([] { SensorModel{0.0, 0.01}.validate(); }, "sensor.range_sigma_m", "0");
  expect_input_error(
      [] {
        SensorModel{1.0, std::nan("")}.validate();
      },
      "sensor.bearing_sigma_rad", "nan");
  expect_input_error([] { SensorModel{kInf, kInf}.validate(); }, "sensor", "inf");
  expect_input_error([] { measurement_jacobian_position(0.0, 1.0); }, "range_m", "0");
  expect_input_error([] { measurement_jacobian_position(-5.0, 1.0); }, "range_m", "-5");
  expect_input_error([] { channel_information(10.0, kInf); }, "theta_rad", "inf");
  expect_input_error([] { SensorModel::from_sigma_hat(-0.5, 300.0, 0.01); }, "sigma_hat", "-0.5");
  expect_input_error([] { SensorModel::from_sigma_hat(kInf, 300.0, 0.01); }, "sigma_hat", "inf");
  expect_input_error([] { SensorModel::from_sigma_hat(1.0, 0.0, 0.01); }, "standoff_m", "0");
  expect_input_error([] { (void)SensorModel{}.sigma_hat(-300.0); }, "standoff_m", "-300");
}

}  // namespace
}  // namespace standoff
