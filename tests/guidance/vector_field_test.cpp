// Lyapunov guidance vector field (Eq. 7), its scale α, the closed-form desired turn rate, the
// heading law (Eq. 8) and the phase-keeping speed law (Eq. 9).
#include "standoff/guidance/vector_field.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "compare.hpp"
#include "standoff/kinematics.hpp"

namespace standoff {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double standoff_m = 300.0;

Eigen::Vector2d polar(double range_m, double theta_rad) {
  return range_m * Eigen::Vector2d(std::cos(theta_rad), std::sin(theta_rad));
}

TEST(FieldDirection, IsUnitEverywhere) {
  // Closed form: |d|² = ((r² − r_d²)² + 4 r² r_d²)/(r² + r_d²)² = 1; round-off ~1e-16.
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> coordinate(-3000.0, 3000.0);
  for (int sample = 0; sample < 1000; ++sample) {
    const Eigen::Vector2d position(coordinate(generator), coordinate(generator));
    EXPECT_NEAR(field_direction(position, standoff_m).norm(), 1.0, 1e-15);
  }
  for (double range_m : {1e-9, 1e-3, 299.999, 300.0, 1e6}) {
    EXPECT_NEAR(field_direction(polar(range_m, 0.4), standoff_m).norm(), 1.0, 1e-15);
  }
  EXPECT_NEAR(field_direction(Eigen::Vector2d::Zero(), standoff_m).norm(), 1.0, 1e-15);
}

TEST(FieldDirection, ClosedFormAtSpecialRadii) {
  // On the circle d = e_θ; far away d → −e_r; at the target d → +e_r. Exact up to round-off
  // (1e-15), except far away where d = −e_r + O(r_d/r) = 3e-4 at r = 1e6 m.
  const double theta_rad = 0.8;
  const Eigen::Vector2d radial(std::cos(theta_rad), std::sin(theta_rad));
  const Eigen::Vector2d transverse(-radial.y(), radial.x());
  EXPECT_TRUE(MatricesNear(field_direction(polar(standoff_m, theta_rad), standoff_m), transverse,
                           1e-15, testing::Compare::absolute));
  EXPECT_TRUE(MatricesNear(field_direction(polar(1e6, theta_rad), standoff_m), -radial, 1e-3,
                           testing::Compare::absolute));
  EXPECT_TRUE(MatricesNear(field_direction(polar(1e-6, theta_rad), standoff_m), radial, 1e-8,
                           testing::Compare::absolute));
}

TEST(FieldScale, SolvesSpeedConstraintToRoundOff) {
  // Reference: the defining equation ‖α d + v_m‖ = u; the root is computed without
  // cancellation, so the residual is a few ulps of u (1e-14 relative).
  std::mt19937 generator(11);
  std::uniform_real_distribution<double> angle(-pi, pi);
  std::uniform_real_distribution<double> fraction(0.0, 0.999);
  for (int sample = 0; sample < 2000; ++sample) {
    const double speed_mps = 15.0 + 10.0 * fraction(generator);
    const Eigen::Vector2d drift = polar(fraction(generator) * speed_mps, angle(generator));
    const Eigen::Vector2d direction = polar(1.0, angle(generator));
    const std::optional<double> scale = field_scale(direction, drift, speed_mps);
    ASSERT_TRUE(scale.has_value());
    EXPECT_GT(*scale, 0.0);
    EXPECT_NEAR((*scale * direction + drift).norm(), speed_mps, 1e-14 * speed_mps);
  }
}

TEST(FieldScale, NoRootWhenTargetOutrunsAircraft) {
  const Eigen::Vector2d direction(0.0, 1.0);
  EXPECT_FALSE(field_scale(direction, {20.0, 0.0}, 20.0).has_value());  // |v_m| = u
  EXPECT_FALSE(field_scale(direction, {0.0, 30.0}, 20.0).has_value());  // |v_m| > u
  EXPECT_FALSE(field_scale(direction, {std::nan(""), 0.0}, 20.0).has_value());
  // Just inside: the root exists and is small but positive (along the drift: α = u − |v_m|).
  const std::optional<double> scale = field_scale(direction, {0.0, 19.999}, 20.0);
  ASSERT_TRUE(scale.has_value());
  EXPECT_NEAR(*scale, 1e-3, 1e-12);
}

TEST(EvaluateField, StaticTargetOnCircle) {
  // Closed form without drift: α = u, ψ_des = θ + π/2 (counter-clockwise), v_θ = u, v_r = 0.
  const double theta_rad = 2.0;
  const std::optional<FieldGuidance> field =
      evaluate_field(polar(standoff_m, theta_rad), Eigen::Vector2d::Zero(), 20.0, standoff_m);
  ASSERT_TRUE(field.has_value());
  EXPECT_NEAR(field->scale_mps, 20.0, 1e-14);
  EXPECT_NEAR(wrap_angle_rad(field->heading_rad - theta_rad - pi / 2.0), 0.0, 1e-14);
  EXPECT_NEAR(field->transverse_speed_mps, 20.0, 1e-13);
  EXPECT_NEAR(field->radial_speed_mps, 0.0, 1e-13);
}

TEST(EvaluateField, PaperInitialHeadings) {
  // Sec. II / Fig. 3: the initial headings 1.05 and 3.14 rad are the field's headings at
  // [300, 0] and [0, 300] for v_m = [10, 0], u = 20 (closed forms atan2(√300, 10) = π/3 and π);
  // the paper prints them to 2 decimals, hence 0.005.
  const Eigen::Vector2d drift(10.0, 0.0);
  EXPECT_NEAR(evaluate_field({300.0, 0.0}, drift, 20.0, standoff_m)->heading_rad, 1.05, 0.005);
  EXPECT_NEAR(evaluate_field({0.0, 300.0}, drift, 20.0, standoff_m)->heading_rad, 3.14, 0.005);
  EXPECT_NEAR(evaluate_field({300.0, 0.0}, drift, 20.0, standoff_m)->heading_rad, pi / 3.0, 1e-14);
}

// ψ_des along the actual relative motion ṗ = u e_ψ − v_m, by central differences.
double heading_rate_by_differences(const Eigen::Vector2d& position, double heading_rad,
                                   double speed_mps, const Eigen::Vector2d& drift, double step_s) {
  const Eigen::Vector2d velocity = speed_mps * polar(1.0, heading_rad) - drift;
  const double ahead =
      evaluate_field(position + step_s * velocity, drift, speed_mps, standoff_m)->heading_rad;
  const double behind =
      evaluate_field(position - step_s * velocity, drift, speed_mps, standoff_m)->heading_rad;
  return wrap_angle_rad(ahead - behind) / (2.0 * step_s);
}

struct RatePoint {
  const char* label;
  Eigen::Vector2d position_m;
  double heading_rad;
  double speed_mps;
  Eigen::Vector2d drift_mps;
};

void expect_rate_matches_differences(const RatePoint& point) {
  const std::optional<FieldGuidance> field =
      evaluate_field(point.position_m, point.drift_mps, point.speed_mps, standoff_m);
  ASSERT_TRUE(field.has_value()) << point.label;
  const double closed_form = field_heading_rate(*field, point.position_m, point.heading_rad,
                                                point.speed_mps, point.drift_mps, standoff_m);
  // Reference: central difference with a time step scaled to the local length scale
  // min(r, r_des)/u, h = 1e-5 of it: truncation O(h²) ~ 1e-10 relative, round-off
  // ε/h ~ 1e-11 relative; 1e-7 relative (plus 1e-12 rad/s) bounds both with margin.
  const double range_m = point.position_m.norm();
  const double step_s = 1e-5 * std::min(range_m, standoff_m) / point.speed_mps;
  const double reference = heading_rate_by_differences(point.position_m, point.heading_rad,
                                                       point.speed_mps, point.drift_mps, step_s);
  EXPECT_NEAR(closed_form, reference, 1e-7 * std::abs(reference) + 1e-12) << point.label;
}

TEST(FieldHeadingRate, MatchesFiniteDifferencesAtOrdinaryPoints) {
  for (const RatePoint& point : {
           RatePoint{"on circle, static", polar(300.0, 0.3), 0.3 + pi / 2.0, 20.0, {0.0, 0.0}},
           RatePoint{"on circle, moving", polar(300.0, 2.0), 1.0, 20.0, {10.0, 0.0}},
           RatePoint{"outside, wind", polar(800.0, -1.0), 2.5, 22.0, {4.0, -7.0}},
           RatePoint{"inside, off heading", polar(120.0, 3.0), -0.4, 17.0, {-6.0, 3.0}},
           RatePoint{"fast drift", polar(450.0, 1.2), 0.0, 25.0, {0.0, 24.0}},
       }) {
    expect_rate_matches_differences(point);
  }
}

TEST(FieldHeadingRate, MatchesFiniteDifferencesNearTarget) {
  // r → 0: ψ̇_des grows like u/r; the closed form must track it without cancellation.
  for (double range_m : {10.0, 1.0, 1e-2}) {
    expect_rate_matches_differences(
        RatePoint{"near target", polar(range_m, 0.7), 2.0, 20.0, {5.0, 1.0}});
  }
}

TEST(FieldHeadingRate, MatchesFiniteDifferencesAtRandomPoints) {
  std::mt19937 generator(2024);
  std::uniform_real_distribution<double> angle(-pi, pi);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int sample = 0; sample < 200; ++sample) {
    const double speed_mps = 15.0 + 10.0 * unit(generator);
    expect_rate_matches_differences(RatePoint{
        "random", polar(5.0 + 2000.0 * unit(generator), angle(generator)), angle(generator),
        speed_mps, polar(0.9 * speed_mps * unit(generator), angle(generator))});
  }
}

TEST(FieldHeadingRate, StaticCircleClosedForm) {
  // On the circle, flying the field without drift: ψ̇_des = u / r_des exactly.
  const double theta_rad = -2.2;
  const Eigen::Vector2d position = polar(standoff_m, theta_rad);
  const FieldGuidance field = *evaluate_field(position, Eigen::Vector2d::Zero(), 20.0, standoff_m);
  EXPECT_NEAR(field_heading_rate(field, position, field.heading_rad, 20.0, Eigen::Vector2d::Zero(),
                                 standoff_m),
              20.0 / standoff_m, 1e-15);
}

TEST(HeadingCommand, WrapsErrorAndSaturates) {
  // Eq. 8 by hand: u₂ = ψ̇_des − k_a wrap(ψ − ψ_des), clamped to ±ω_max.
  EXPECT_NEAR(heading_command(0.1, 0.0, 0.05, 1.0, 0.2), -0.05, 1e-15);
  // ψ − ψ_des = 2π − 0.1 wraps to −0.1, so the aircraft turns left, not right.
  EXPECT_NEAR(heading_command(pi - 0.05, -pi + 0.05, 0.0, 1.0, 0.2), 0.1, 1e-12);
  EXPECT_EQ(heading_command(2.0, 0.0, 0.0, 1.0, 0.2), -0.2);
  EXPECT_EQ(heading_command(-2.0, 0.0, 0.0, 1.0, 0.2), 0.2);
}

TEST(PhaseKeeping, TwoAircraftIsEquation9) {
  // Eq. 9 evaluated by hand; 1e-12 m/s covers round-off.
  const std::vector<double> theta{0.1, 1.2}, range{310.0, 290.0}, commanded{300.0, 300.0},
      nominal{20.0, 21.0};
  std::vector<double> speed(2);
  const double gain = 0.01275, separation = pi / 2.0;
  phase_keeping_speeds(theta, range, commanded, 300.0, nominal, separation, gain, speed);
  const double error = 1.2 - 0.1 - separation;
  EXPECT_NEAR(speed[0], 20.0 + gain * 300.0 * 300.0 / (310.0 * 310.0) * error * 300.0, 1e-12);
  EXPECT_NEAR(speed[1], 21.0 - gain * 300.0 * 300.0 / (290.0 * 290.0) * error * 300.0, 1e-12);
}

TEST(PhaseKeeping, CommandedRadiusEntersOnlyTheRatio) {
  // Eq. 9 as printed: r_{k,i,des}²/r_i² with the commanded radius, times the fixed r_{i,des}.
  const std::vector<double> theta{0.0, 1.0}, range{450.0, 300.0}, commanded{450.0, 300.0},
      nominal{20.0, 20.0};
  std::vector<double> speed(2);
  phase_keeping_speeds(theta, range, commanded, 300.0, nominal, pi / 2.0, 0.01, speed);
  EXPECT_NEAR(speed[0], 20.0 + 0.01 * 1.0 * (1.0 - pi / 2.0) * 300.0, 1e-12);
}

TEST(PhaseKeeping, SingleAndChainTeams) {
  // N = 1: nominal speed (no neighbour). N = 3 chain: the middle aircraft reacts to both
  // neighbours; at the desired spacing every error is 0 and all fly u_nom (exact).
  std::vector<double> one(1);
  phase_keeping_speeds(std::vector<double>{0.4}, std::vector<double>{300.0},
                       std::vector<double>{300.0}, 300.0, std::vector<double>{19.0}, 1.0, 0.01,
                       one);
  EXPECT_EQ(one[0], 19.0);
  std::vector<double> three(3);
  const std::vector<double> range{300.0, 300.0, 300.0}, nominal{20.0, 20.0, 20.0};
  phase_keeping_speeds(std::vector<double>{0.0, 1.0, 2.0}, range, range, 300.0, nominal, 1.0, 0.01,
                       three);
  for (double speed : three) EXPECT_NEAR(speed, 20.0, 1e-12);
  // Middle aircraft too close behind the third (e_2 < 0) and far ahead of the first (e_1 > 0):
  // u_2 = u_nom + k_p r_des (e_2 − e_1) slows it, by hand.
  phase_keeping_speeds(std::vector<double>{0.0, 1.5, 2.0}, range, range, 300.0, nominal, 1.0, 0.01,
                       three);
  EXPECT_NEAR(three[1], 20.0 + 0.01 * 300.0 * ((0.5 - 1.0) - (1.5 - 1.0)), 1e-12);
  EXPECT_NEAR(three[0], 20.0 + 0.01 * 300.0 * 0.5, 1e-12);
  EXPECT_NEAR(three[2], 20.0 - 0.01 * 300.0 * (-0.5), 1e-12);
}

TEST(FieldCommand, NeverNanOverTheTarget) {
  // At p = 0 exactly the field picks e_r = +x and asks for no extra turn: finite output.
  const std::optional<FieldCommand> result = field_command(
      AircraftState{{5.0, 5.0}, 0.3}, {5.0, 5.0}, {3.0, 0.0}, 20.0, standoff_m, 1.0, {});
  ASSERT_TRUE(result.has_value());
  EXPECT_TRUE(std::isfinite(result->command.turn_rate_radps));
  EXPECT_TRUE(std::isfinite(result->field.heading_rad));
}

}  // namespace
}  // namespace standoff
