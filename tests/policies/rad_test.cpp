// μ_rad (Eqs. 10–11, docs/design.md reading): γ held, the faster aircraft placed on the Eq. 11
// radius one step later with the field's heading, the slower one flying the field.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../simulation/fig3_scenario.hpp"
#include "policy_checks.hpp"
#include "standoff/guidance/vector_field.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

TEST(RadPolicy, Fig3HoldsPhaseAndPlacesTheFasterAircraft) {
  const Scenario scenario = testing::fig3_scenario("rad");
  const Trajectory trajectory = simulate(scenario);
  testing::expect_all_finite(trajectory);
  testing::expect_rows_follow_commands(scenario, trajectory);
  // Table 1: γ = 90.0° throughout. The offset is carried over exactly up to round-off of the
  // polar angle (1e-12 rad on a 300–700 m radius).
  EXPECT_LT((trajectory.gamma_rad.array() - std::numbers::pi / 2.0).abs().maxCoeff(), 1e-12);
  EXPECT_FALSE(trajectory.placed.row(0).any());  // the initial state is never placed

  const Eigen::Vector2d drift = scenario.target.velocity_mps - scenario.wind_velocity_mps;
  const double standoff_m = scenario.policy.standoff_m;
  for (int k = 0; k + 1 < trajectory.rows(); ++k) {
    // Second derivation of Eqs. 10–11 from row k: v_θ of the field (r_des, u_nom) at each
    // aircraft's position; the faster one is placed at row k+1 at r_des v_θ,max/v_θ,min.
    double transverse_mps[2];
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector2d relative(trajectory.x_m(k, i) - trajectory.target_x_m(k),
                                     trajectory.y_m(k, i) - trajectory.target_y_m(k));
      transverse_mps[i] = evaluate_field(relative, drift, 20.0, standoff_m)->transverse_speed_mps;
    }
    const int faster = transverse_mps[1] > transverse_mps[0] ? 1 : 0;
    ASSERT_TRUE(trajectory.placed(k + 1, faster)) << "k " << k;
    ASSERT_FALSE(trajectory.placed(k + 1, 1 - faster)) << "k " << k;
    // Same formula, same doubles up to the order of operations: 1e-9 m.
    EXPECT_NEAR(trajectory.range_m(k + 1, faster),
                standoff_m * transverse_mps[faster] / transverse_mps[1 - faster], 1e-9);
    // The placed aircraft takes the field's heading (r_des, u_nom) at its new position.
    const Eigen::Vector2d placed_relative(
        trajectory.x_m(k + 1, faster) - trajectory.target_x_m(k + 1),
        trajectory.y_m(k + 1, faster) - trajectory.target_y_m(k + 1));
    EXPECT_NEAR(
        wrap_angle_rad(trajectory.heading_rad(k + 1, faster) -
                       evaluate_field(placed_relative, drift, 20.0, standoff_m)->heading_rad),
        0.0, 1e-12);
    // The slower aircraft flew the field at u_nom within its turn-rate limit.
    EXPECT_EQ(trajectory.speed_mps(k, 1 - faster), 20.0);
    // Its turn rate is the Eq. 8 command of the field at its state (clamped by construction, so
    // compare with the law itself rather than with the bound).
    const AircraftState slower{{trajectory.x_m(k, 1 - faster), trajectory.y_m(k, 1 - faster)},
                               trajectory.heading_rad(k, 1 - faster)};
    const auto command = field_command(slower, {trajectory.target_x_m(k), trajectory.target_y_m(k)},
                                       drift, 20.0, standoff_m, 1.0, AircraftLimits{});
    ASSERT_TRUE(command.has_value());
    EXPECT_NEAR(trajectory.turn_rate_radps(k, 1 - faster), command->command.turn_rate_radps, 1e-12);
  }
  // Table 1: "in all cases, the minimum range is the desired range 300 m"; Eq. 11's ratio is
  // ≥ 1 and the field holds the slower aircraft to within a few centimetres.
  EXPECT_GT(trajectory.range_m.minCoeff(), 299.9);
}

TEST(RadPolicy, StaticTargetKeepsBothOnTheCircle) {
  // Static target, both on the circle: equal transverse speeds, Eq. 11 ratio 1 — nothing moves
  // off the circle (reference r_des; 1e-6 m for the loop's round-off).
  Scenario scenario = testing::fig3_scenario("rad");
  scenario.target.velocity_mps = {0.0, 0.0};
  scenario.aircraft[0].heading_rad = std::numbers::pi / 2.0;
  scenario.aircraft[1].heading_rad = std::numbers::pi;
  const Trajectory trajectory = simulate(scenario);
  EXPECT_LT((trajectory.range_m.array() - 300.0).abs().maxCoeff(), 1e-6);
}

}  // namespace
}  // namespace standoff
