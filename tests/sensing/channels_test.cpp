// The measurement channel registry (sensing/channels.hpp): the registered channels in the order
// of h, each channel's h against an independent closed form in long double, its Jacobian against
// central differences of its own h. (The bound's unit information U_c against these Jacobians:
// altitude_limits_test.cpp, ChannelInformation.EqualsJacobianAssembledInLongDouble, through
// measurement_jacobian(), which evaluates the channels.)
#include "standoff/sensing/channels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace standoff {
namespace {

constexpr double kPi = std::numbers::pi;

struct GeometryCase {
  Eigen::Vector2d aircraft_m, target_m;
  double height_m;
  Eigen::Vector2d relative_velocity_mps{0.0, 0.0};  // w = v_a − v_t

  ChannelGeometry at(const Eigen::Vector2d& target, const Eigen::Vector2d& w) const {
    return ChannelGeometry::between(aircraft_m, target, height_m, w);
  }
  ChannelGeometry geometry() const { return at(target_m, relative_velocity_mps); }
};

// Ordinary, near-degenerate (almost overhead: ρ ≪ Δh; almost planar; near the bearing's ±π cut)
// and random geometries.
std::vector<GeometryCase> geometry_cases() {
  std::vector<GeometryCase> cases = {
      {{300.0, 40.0}, {17.0, -4.0}, 0.0},    {{-250.0, 80.0}, {10.0, 5.0}, 1000.0},
      {{120.0, -300.0}, {0.0, 0.0}, -400.0}, {{3.0, 4.0}, {0.0, 0.0}, 1000.0},
      {{3000.0, 10.0}, {0.0, 0.0}, 1e-3},    {{-500.0, 1e-3}, {0.0, 0.0}, 200.0},
  };
  std::mt19937_64 random(19);
  std::uniform_real_distribution<double> coordinate(-3000.0, 3000.0), height(-500.0, 2000.0),
      speed(-40.0, 40.0);
  cases[1].relative_velocity_mps = {20.0, -3.0};
  cases[3].relative_velocity_mps = {-7.0, 25.0};
  for (int i = 0; i < 60; ++i) {
    cases.push_back({{coordinate(random), coordinate(random)},
                     {coordinate(random), coordinate(random)},
                     height(random),
                     {speed(random), speed(random)}});
  }
  return cases;
}

TEST(MeasurementChannels, RegistryListsTheChannelsInTheOrderOfH) {
  const auto channels = measurement_channels();
  ASSERT_EQ(static_cast<int>(channels.size()), channel_count);
  const char* const names[] = {"range", "bearing", "elevation", "range_rate"};
  const char* const keys[] = {"range_sigma_m", "bearing_sigma_deg", "elevation_sigma_deg",
                              "range_rate_sigma_mps"};
  SensorModel sensor(11.0, 0.02, 0.03);
  sensor.range_rate_sigma_mps = 0.4;
  const double sigmas[] = {11.0, 0.02, 0.03, 0.4};
  for (int i = 0; i < channel_count; ++i) {
    const MeasurementChannel& channel = *channels[static_cast<std::size_t>(i)];
    EXPECT_EQ(static_cast<int>(channel.channel()), i);
    EXPECT_EQ(&measurement_channel(static_cast<Channel>(i)), &channel);
    EXPECT_EQ(channel.name(), names[i]);
    EXPECT_EQ(channel_name(static_cast<Channel>(i)), names[i]);
    EXPECT_EQ(channel.sigma_key(), keys[i]);
    EXPECT_EQ(find_measurement_channel(names[i]), &channel);
    EXPECT_EQ(channel.sigma(sensor), sigmas[i]);
    EXPECT_EQ(sensor.weight(static_cast<Channel>(i)), 1.0 / (sigmas[i] * sigmas[i]));
    EXPECT_FALSE(channel.description().empty());
  }
  EXPECT_EQ(find_measurement_channel("doppler"), nullptr);
  EXPECT_TRUE(measurement_channel(Channel::bearing).angular());
  EXPECT_FALSE(measurement_channel(Channel::range).angular());
  EXPECT_FALSE(measurement_channel(Channel::elevation).angular());
  EXPECT_FALSE(measurement_channel(Channel::range_rate).angular());
  // Only the range rate depends on the target velocity.
  for (const MeasurementChannel* channel : channels) {
    EXPECT_EQ(channel->uses_velocity(), channel->channel() == Channel::range_rate);
  }
  EXPECT_EQ(measurement_channel(Channel::range_rate).unit(), "m/s");
  EXPECT_TRUE(sensor.measures_velocity());
  EXPECT_FALSE(SensorModel{}.measures_velocity());
}

TEST(MeasurementChannels, ValuesMatchAnIndependentClosedFormInLongDouble) {
  // Reference: s = √(d_x² + d_y² + Δh²), θ = atan2(d_y, d_x), ε = atan2(Δh, ρ) in long double.
  // The double evaluation is a handful of correctly rounded operations: 1e-14 relative (angles
  // absolute, in radians).
  for (const GeometryCase& c : geometry_cases()) {
    const ChannelGeometry geometry = c.geometry();
    const long double dx = static_cast<long double>(c.aircraft_m.x()) - c.target_m.x();
    const long double dy = static_cast<long double>(c.aircraft_m.y()) - c.target_m.y();
    const long double dh = c.height_m;
    const long double rho = std::sqrt(dx * dx + dy * dy);
    const long double slant = std::sqrt(rho * rho + dh * dh);
    const double range = measurement_channel(Channel::range).predict(geometry).value;
    const double bearing = measurement_channel(Channel::bearing).predict(geometry).value;
    const double elevation = measurement_channel(Channel::elevation).predict(geometry).value;
    EXPECT_NEAR(range, static_cast<double>(slant), 1e-14 * static_cast<double>(slant));
    EXPECT_NEAR(bearing, static_cast<double>(std::atan2(dy, dx)), 1e-14);
    EXPECT_NEAR(elevation, static_cast<double>(std::atan2(dh, rho)), 1e-14);
  }
}

TEST(MeasurementChannels, JacobiansMatchCentralDifferencesOfTheirOwnH) {
  // Central differences have error O(δ²)·|h'''| ≈ (δ/ρ)² relative for these smooth functions;
  // δ = 1e-4·min(ρ, s) gives ~1e-8, plus round-off ~ε|h|/δ ≈ 1e-12 relative: tolerance 1e-6
  // relative to the row's scale. The velocity columns are zero for channels that do not use it.
  for (const GeometryCase& c : geometry_cases()) {
    const ChannelGeometry geometry = c.geometry();
    const double delta = 1e-4 * geometry.horizontal_m;
    // A velocity step scaled to the relative speed (at least 1e-3 m/s).
    const double velocity_delta = 1e-4 * std::max(c.relative_velocity_mps.norm(), 10.0);
    for (const MeasurementChannel* channel : measurement_channels()) {
      SCOPED_TRACE(std::string(channel->name()) + " at aircraft (" +
                   std::to_string(c.aircraft_m.x()) + ", " + std::to_string(c.aircraft_m.y()) +
                   "), dh " + std::to_string(c.height_m));
      const ChannelPrediction analytic = channel->predict(geometry);
      Eigen::RowVector4d numeric;
      for (int axis = 0; axis < 4; ++axis) {
        // Columns 0, 1: the target position; 2, 3: the target velocity (w = v_a − v_t moves by
        // −step).
        Eigen::Vector2d step = Eigen::Vector2d::Zero();
        step(axis % 2) = axis < 2 ? delta : velocity_delta;
        const auto at = [&](double sign) {
          if (axis < 2) return c.at(c.target_m + sign * step, c.relative_velocity_mps);
          return c.at(c.target_m, c.relative_velocity_mps - sign * step);
        };
        double difference = channel->value(at(1.0)) - channel->value(at(-1.0));
        if (channel->angular()) difference = std::remainder(difference, 2 * kPi);  // ±π cut
        numeric(axis) = difference / (2 * (axis < 2 ? delta : velocity_delta));
      }
      const double scale = std::max(analytic.jacobian.norm(), 1e-12);
      EXPECT_LT((analytic.jacobian - numeric).norm(), 1e-6 * scale);
      // value() is predict()'s number exactly.
      EXPECT_EQ(channel->value(geometry), analytic.value);
      if (!channel->uses_velocity()) {
        EXPECT_EQ(analytic.jacobian.tail<2>(), Eigen::RowVector2d::Zero());
      }
    }
  }
}

TEST(MeasurementChannels, HeightDerivativesMatchCentralDifferencesOfTheirOwnH) {
  // ∂h_c/∂Δh (what a vertical navigation error moves) against a central difference in Δh with
  // δ = 1e-4·s: truncation (δ/s)² ≈ 1e-8 relative, round-off ε|h|/δ ≈ 1e-12: tolerance 1e-6 of
  // the larger of the derivative and |h_c|/s (a derivative that is zero, the bearing's, must come
  // out below 1e-6 of that scale too, so a wrong non-zero value fails).
  for (const GeometryCase& c : geometry_cases()) {
    const ChannelGeometry geometry = c.geometry();
    const double delta = 1e-4 * geometry.slant_m;
    const auto at = [&](double sign) {
      return ChannelGeometry::between(c.aircraft_m, c.target_m, c.height_m + sign * delta,
                                      c.relative_velocity_mps);
    };
    for (const MeasurementChannel* channel : measurement_channels()) {
      SCOPED_TRACE(std::string(channel->name()) + " at dh " + std::to_string(c.height_m));
      double difference = channel->value(at(1.0)) - channel->value(at(-1.0));
      if (channel->angular()) difference = std::remainder(difference, 2 * kPi);
      const double numeric = difference / (2 * delta);
      const double analytic = channel->height_derivative(geometry);
      const double scale = std::max(
          {std::abs(analytic), std::abs(channel->value(geometry)) / geometry.slant_m, 1e-12});
      EXPECT_NEAR(analytic, numeric, 1e-6 * scale);
    }
  }
  // Closed forms at one geometry (ρ = 400 m, Δh = 300 m, s = 500 m): ∂s/∂Δh = 0.6,
  // ∂ε/∂Δh = ρ/s² = 1.6e-3 /m, the bearing 0.
  const ChannelGeometry g = ChannelGeometry::between({400.0, 0.0}, {0.0, 0.0}, 300.0);
  EXPECT_DOUBLE_EQ(measurement_channel(Channel::range).height_derivative(g), 0.6);
  EXPECT_DOUBLE_EQ(measurement_channel(Channel::elevation).height_derivative(g), 1.6e-3);
  EXPECT_EQ(measurement_channel(Channel::bearing).height_derivative(g), 0.0);
}

TEST(MeasurementChannels, RangeRateIsTheTimeDerivativeOfTheSlantRange) {
  // An independent calculation: ṙ = ds/dt of s(t) = ‖(p_a − p_t) + t w, Δh‖ (3-D, constant
  // altitudes) by a central difference in time, in long double: truncation (δt)²|s‴|/6 with
  // δt = 1e-4 s and |s‴| ≲ 3|w|³/s² < 60 m/s³ for these cases (|w| < 57 m/s, s > 100 m), so
  // < 1e-7; round-off ~1e-19·s/δt < 1e-11: tolerance 1e-6 m/s, far below any radar's σ_ṙ.
  const MeasurementChannel& range_rate = measurement_channel(Channel::range_rate);
  for (const GeometryCase& c : geometry_cases()) {
    const long double dx = static_cast<long double>(c.aircraft_m.x()) - c.target_m.x();
    const long double dy = static_cast<long double>(c.aircraft_m.y()) - c.target_m.y();
    const long double dh = c.height_m;
    const long double wx = c.relative_velocity_mps.x(), wy = c.relative_velocity_mps.y();
    const auto slant = [&](long double t) {
      const long double x = dx + t * wx, y = dy + t * wy;
      return std::sqrt(x * x + y * y + dh * dh);
    };
    const long double dt = 1e-4L;
    const double reference = static_cast<double>((slant(dt) - slant(-dt)) / (2 * dt));
    EXPECT_NEAR(range_rate.value(c.geometry()), reference, 1e-6);
  }
}

TEST(MeasurementChannels, RangeRateTendsToItsPlanarFormAsTheAltitudeGoesToZero) {
  // Δh → 0: ṙ → uᵀw, ∂ṙ/∂v_t → −uᵀ, ∂ṙ/∂p_t → −(vᵀw) vᵀ/ρ (v = [u_y, −u_x]); the difference is
  // O((Δh/ρ)²) ≈ 1e-11 relative at Δh = 1e-3 m, ρ ≈ 300 m, and exact at Δh = 0 up to round-off:
  // tolerance 1e-10 relative.
  const MeasurementChannel& range_rate = measurement_channel(Channel::range_rate);
  const Eigen::Vector2d aircraft(280.0, -110.0), target(5.0, 7.0), w(13.0, -21.0);
  const Eigen::Vector2d d = aircraft - target;
  const Eigen::Vector2d u = d / d.norm(), v(u.y(), -u.x());
  for (const double height : {1e-3, 0.0}) {
    const ChannelPrediction h =
        range_rate.predict(ChannelGeometry::between(aircraft, target, height, w));
    const double scale = w.norm();
    EXPECT_NEAR(h.value, u.dot(w), 1e-10 * scale);
    EXPECT_NEAR((h.jacobian.tail<2>() + u.transpose()).norm(), 0.0, 1e-10);
    const Eigen::RowVector2d position = -(v.dot(w) / d.norm()) * v.transpose();
    EXPECT_NEAR((h.jacobian.head<2>() - position).norm(), 0.0, 1e-10 * scale / d.norm());
  }
  // A purely radial relative velocity does not turn the line of sight: no position information.
  const ChannelPrediction radial =
      range_rate.predict(ChannelGeometry::between(aircraft, target, 0.0, 9.0 * u));
  EXPECT_NEAR(radial.value, 9.0, 1e-12);
  EXPECT_LT(radial.jacobian.head<2>().norm(), 1e-15);
}

TEST(MeasurementChannels, RangeNoiseGrowsWithSlantRangeOnlyForTheRange) {
  // σ_R(s) = σ_R (s/r_ref)^p (closed form); the angles' noise does not depend on s.
  SensorLimits limits;
  limits.range_sigma_exponent = 1.5;
  limits.range_sigma_reference_m = 500.0;
  const MeasurementChannel& range = measurement_channel(Channel::range);
  EXPECT_DOUBLE_EQ(range.sigma_at(10.0, limits, 2000.0), 10.0 * std::pow(4.0, 1.5));
  EXPECT_EQ(range.sigma_at(10.0, SensorLimits{}, 2000.0), 10.0);
  EXPECT_EQ(measurement_channel(Channel::bearing).sigma_at(0.01, limits, 2000.0), 0.01);
  EXPECT_EQ(measurement_channel(Channel::elevation).sigma_at(0.01, limits, 2000.0), 0.01);
}

}  // namespace
}  // namespace standoff
