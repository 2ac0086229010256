// simulate(): the Trajectory layout, errors, and invariance of the closed loop under rotation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "compare.hpp"
#include "fig3_scenario.hpp"
#include "standoff/error.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

using testing::Compare;
using testing::MatricesNear;

TEST(Simulate, TrajectoryLayout) {
  Scenario scenario = testing::fig3_scenario("gvf");
  scenario.time.steps = 40;
  scenario.time.step_s = 0.5;
  const Trajectory trajectory = simulate(scenario);
  ASSERT_EQ(trajectory.rows(), 41);
  ASSERT_EQ(trajectory.aircraft(), 2);
  EXPECT_EQ(trajectory.step_s, 0.5);
  EXPECT_EQ(trajectory.gamma_rad.size(), 41);
  for (const Eigen::MatrixXd* matrix :
       {&trajectory.x_m, &trajectory.y_m, &trajectory.heading_rad, &trajectory.speed_mps,
        &trajectory.turn_rate_radps, &trajectory.range_m, &trajectory.theta_rad}) {
    EXPECT_EQ(matrix->rows(), 41);
    EXPECT_EQ(matrix->cols(), 2);
  }
  // Row 0 is the initial state as given (headings wrapped to (−π, π]).
  EXPECT_EQ(trajectory.x_m(0, 0), 300.0);
  EXPECT_EQ(trajectory.y_m(0, 1), 300.0);
  EXPECT_EQ(trajectory.heading_rad(0, 1), 3.14);
  // Time and target: k T_s and p_t(0) + k T_s v_t (closed form; 1e-12 for round-off).
  for (int k = 0; k <= 40; ++k) {
    EXPECT_NEAR(trajectory.time_s(k), 0.5 * k, 1e-12);
    EXPECT_NEAR(trajectory.target_x_m(k), 10.0 * 0.5 * k, 1e-12);
    EXPECT_EQ(trajectory.target_y_m(k), 0.0);
  }
  // Polar geometry seen from the target, and γ = wrap(θ₂ − θ₁) (definitions; round-off only).
  for (int k = 0; k <= 40; ++k) {
    for (int i = 0; i < 2; ++i) {
      const double offset_x_m = trajectory.x_m(k, i) - trajectory.target_x_m(k);
      const double offset_y_m = trajectory.y_m(k, i) - trajectory.target_y_m(k);
      EXPECT_NEAR(trajectory.range_m(k, i), std::hypot(offset_x_m, offset_y_m), 1e-9);
      EXPECT_NEAR(trajectory.theta_rad(k, i), std::atan2(offset_y_m, offset_x_m), 1e-12);
    }
    EXPECT_NEAR(trajectory.gamma_rad(k),
                wrap_angle_rad(trajectory.theta_rad(k, 1) - trajectory.theta_rad(k, 0)), 1e-15);
  }
  // Row 0 at γ = 90° exactly (aircraft at [300, 0] and [0, 300]).
  EXPECT_NEAR(trajectory.gamma_rad(0), std::numbers::pi / 2.0, 1e-15);
  // The last row holds what the policy would command next: finite and within the limits.
  EXPECT_GE(trajectory.speed_mps(40, 0), 15.0);
  EXPECT_LE(std::abs(trajectory.turn_rate_radps(40, 1)), 0.2);
}

TEST(Simulate, SensingGeometryIsRowsOneToSteps) {
  Scenario scenario = testing::fig3_scenario("gvf_rad");
  scenario.time.steps = 25;
  const Trajectory trajectory = simulate(scenario);
  const SensingGeometry geometry = trajectory.sensing_geometry();
  ASSERT_EQ(geometry.epochs(), 25);
  ASSERT_EQ(geometry.aircraft(), 2);
  // Copies: exact.
  EXPECT_TRUE(
      MatricesNear(geometry.range_m, trajectory.range_m.bottomRows(25), 0.0, Compare::absolute));
  EXPECT_TRUE(MatricesNear(geometry.bearing_rad, trajectory.theta_rad.bottomRows(25), 0.0,
                           Compare::absolute));
}

TEST(Simulate, GammaOnlyForTwoAircraft) {
  Scenario scenario = testing::fig3_scenario("gvf");
  scenario.aircraft.resize(1);
  scenario.time.steps = 10;
  EXPECT_EQ(simulate(scenario).gamma_rad.size(), 0);
}

TEST(Simulate, TwoAircraftPoliciesRejectOtherTeams) {
  for (const char* name : {"rad", "gvf_rad"}) {
    Scenario scenario = testing::fig3_scenario(name);
    scenario.aircraft.push_back(scenario.aircraft[0]);
    EXPECT_THROW(simulate(scenario), InputError) << name;
  }
}

TEST(Simulate, UnknownPolicyIsAnInputError) {
  Scenario scenario = testing::fig3_scenario("fastest");
  EXPECT_THROW(simulate(scenario), InputError);
}

TEST(Simulate, TargetAsFastAsCommandedSpeedIsInfeasible) {
  // |v_m| = 22 m/s: within v_max = 25 m/s, but above u_nom = 20 m/s, which Eq. 9 commands
  // whenever the phase is right, so Eq. 7 has no α at the first step. This used to fail mid-run;
  // validation now refuses it up front, naming the key to change and the speeds.
  for (const char* name : {"gvf", "gvf_rad", "rad"}) {
    Scenario scenario = testing::fig3_scenario(name);
    scenario.target.velocity_mps = {16.0, 0.0};
    scenario.wind_velocity_mps = {-6.0, 0.0};
    try {
      simulate(scenario);
      FAIL() << name << ": expected InfeasibleError";
    } catch (const InfeasibleError& error) {
      const std::string message = error.what();
      for (const char* part :
           {"aircraft[1].nominal_speed_mps = 20", "|v_target - v_wind| = 22 m/s",
            "target.velocity_mps = [16, 0]", "wind.velocity_mps = [-6, 0]",
            "raise nominal_speed_mps above 22 m/s", "speed_limits_mps = [15, 25]"}) {
        EXPECT_NE(message.find(part), std::string::npos) << name << ": " << message;
      }
    }
  }
  // The ideal policy places its aircraft and has no such limit.
  Scenario scenario = testing::fig3_scenario("ideal");
  scenario.target.velocity_mps = {16.0, 0.0};
  scenario.wind_velocity_mps = {-6.0, 0.0};
  EXPECT_NO_THROW(simulate(scenario));
}

TEST(Simulate, AircraftOverTheTargetStaysFinite) {
  // p = 0 exactly: the field's direction is undefined there; the policy must not emit NaN.
  for (const char* name : {"gvf", "gvf_rad", "rad", "ideal"}) {
    Scenario scenario = testing::fig3_scenario(name);
    scenario.aircraft[0].position_m = {0.0, 0.0};
    scenario.time.steps = 200;
    const Trajectory trajectory = simulate(scenario);
    EXPECT_TRUE(trajectory.x_m.allFinite() && trajectory.heading_rad.allFinite() &&
                trajectory.speed_mps.allFinite() && trajectory.turn_rate_radps.allFinite() &&
                trajectory.gamma_rad.allFinite())
        << name;
  }
}

Eigen::Vector2d rotate(const Eigen::Vector2d& vector, double angle_rad) {
  const double cosine = std::cos(angle_rad), sine = std::sin(angle_rad);
  return {cosine * vector.x() - sine * vector.y(), sine * vector.x() + cosine * vector.y()};
}

class RotationInvarianceTest : public ::testing::TestWithParam<const char*> {};

TEST_P(RotationInvarianceTest, RotatesTrajectoryAndKeepsRangeAndGamma) {
  // Invariance: Eqs. 1–13 are written in polar coordinates about the target; rotating every
  // position, heading and velocity (target, wind) by φ about the origin rotates the trajectory
  // and leaves r and γ unchanged. Only round-off differs (sin/cos of rotated arguments): the
  // closed loop is contracting, so differences stay near 1e-10 m; 1e-6 m / 1e-8 rad leave margin.
  const double angle_rad = 0.9;
  Scenario scenario = testing::fig3_scenario(GetParam());
  scenario.wind_velocity_mps = {2.0, -3.0};
  scenario.target.position_m = {50.0, -20.0};
  const Trajectory original = simulate(scenario);
  Scenario rotated = scenario;
  rotated.target.position_m = rotate(scenario.target.position_m, angle_rad);
  rotated.target.velocity_mps = rotate(scenario.target.velocity_mps, angle_rad);
  rotated.wind_velocity_mps = rotate(scenario.wind_velocity_mps, angle_rad);
  for (AircraftSpec& spec : rotated.aircraft) {
    spec.position_m = rotate(spec.position_m, angle_rad);
    spec.heading_rad += angle_rad;
  }
  const Trajectory turned = simulate(rotated);
  EXPECT_TRUE(MatricesNear(turned.range_m, original.range_m, 1e-6, Compare::absolute));
  EXPECT_TRUE(MatricesNear(turned.gamma_rad, original.gamma_rad, 1e-8, Compare::absolute));
  for (int k = 0; k < original.rows(); ++k) {
    for (int i = 0; i < original.aircraft(); ++i) {
      const Eigen::Vector2d expected =
          rotate(Eigen::Vector2d(original.x_m(k, i), original.y_m(k, i)), angle_rad);
      ASSERT_NEAR(turned.x_m(k, i), expected.x(), 1e-6) << "k " << k;
      ASSERT_NEAR(turned.y_m(k, i), expected.y(), 1e-6) << "k " << k;
      ASSERT_NEAR(wrap_angle_rad(turned.heading_rad(k, i) - original.heading_rad(k, i) - angle_rad),
                  0.0, 1e-8);
    }
  }
  EXPECT_TRUE(turned.placed == original.placed);
}

INSTANTIATE_TEST_SUITE_P(Policies, RotationInvarianceTest,
                         ::testing::Values("gvf", "rad", "gvf_rad", "ideal"));

}  // namespace
}  // namespace standoff
