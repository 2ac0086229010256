// μ_gvf (Eqs. 7–9): limits respected, nothing placed, range held, phase regulated, N ≠ 2 teams.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../simulation/fig3_scenario.hpp"
#include "policy_checks.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

constexpr double pi = std::numbers::pi;

TEST(GvfPolicy, Fig3FliesWithinLimitsAndHoldsRange) {
  const Scenario scenario = testing::fig3_scenario("gvf");
  const Trajectory trajectory = simulate(scenario);
  EXPECT_FALSE(trajectory.placed.any());
  testing::expect_rows_follow_commands(scenario, trajectory);
  testing::expect_commands_within_limits(scenario, trajectory);
  testing::expect_all_finite(trajectory);
  // Table 1: μ_gvf keeps both aircraft at 300.0 m (min and max); 1 m covers the sub-metre
  // ripple of the sampled, turn-limited loop (Table 1 rounds to 0.1 m; we see ≈ 0.45 m).
  EXPECT_LT((trajectory.range_m.array() - 300.0).abs().maxCoeff(), 1.0);
}

Scenario static_team(int count, double separation_rad, double start_spread_rad) {
  Scenario scenario;
  scenario.time.steps = 2000;
  scenario.target.velocity_mps = {0.0, 0.0};
  scenario.policy.name = "gvf";
  scenario.policy.separation_rad = separation_rad;
  for (int i = 0; i < count; ++i) {
    AircraftSpec spec;
    const double theta_rad = i * start_spread_rad;
    spec.position_m = 300.0 * Eigen::Vector2d(std::cos(theta_rad), std::sin(theta_rad));
    spec.heading_rad = theta_rad + pi / 2.0;  // the field's heading on the circle
    scenario.aircraft.push_back(spec);
  }
  return scenario;
}

TEST(GvfPolicy, StaticTargetRegulatesPhase) {
  // Static target: Eq. 9 drives γ to γ_des (the speed range 15–25 m/s is never a limit for a
  // static target). Reference: γ_des. From 20° the error decays with time constant
  // ≈ 1/(2 k_p) ≈ 40 s, so after 2000 s it is far below the 0.01° checked (round-off is 1e-12).
  const Scenario scenario = static_team(2, pi / 2.0, 20.0 * pi / 180.0);
  const Trajectory trajectory = simulate(scenario);
  EXPECT_NEAR(trajectory.gamma_rad.tail(100).maxCoeff(), pi / 2.0, 0.01 * pi / 180.0);
  EXPECT_NEAR(trajectory.gamma_rad.tail(100).minCoeff(), pi / 2.0, 0.01 * pi / 180.0);
  testing::expect_commands_within_limits(scenario, trajectory);
}

TEST(GvfPolicy, ChainOfThreeAircraftSpacesOut) {
  // N = 3: Eq. 9 generalised to a chain (each aircraft keeps phase to its neighbours); the
  // spacing errors obey ė = −K L e with L the positive-definite path Laplacian, so both
  // spacings reach γ_des = 100°. Reference: γ_des; tolerance 0.01° as above.
  const double separation_rad = 100.0 * pi / 180.0;
  const Scenario scenario = static_team(3, separation_rad, 40.0 * pi / 180.0);
  const Trajectory trajectory = simulate(scenario);
  EXPECT_EQ(trajectory.gamma_rad.size(), 0);  // γ is defined for two aircraft only
  const int last = trajectory.rows() - 1;
  for (int i = 0; i < 2; ++i) {
    const double spacing_rad =
        wrap_angle_rad(trajectory.theta_rad(last, i + 1) - trajectory.theta_rad(last, i));
    EXPECT_NEAR(spacing_rad, separation_rad, 0.01 * pi / 180.0) << "pair " << i;
  }
  testing::expect_rows_follow_commands(scenario, trajectory);
  testing::expect_commands_within_limits(scenario, trajectory);
}

TEST(GvfPolicy, SwappingAircraftMirrorsGamma) {
  // Invariance: relabelling the aircraft and negating γ_des maps Eq. 9 onto itself
  // (e → −e, u_1 ↔ u_2), so each aircraft flies the same path and γ → −γ. Same arithmetic up
  // to operand order: 1e-9 m / 1e-12 rad.
  Scenario scenario = testing::fig3_scenario("gvf");
  const Trajectory original = simulate(scenario);
  std::swap(scenario.aircraft[0], scenario.aircraft[1]);
  scenario.policy.separation_rad = -scenario.policy.separation_rad;
  const Trajectory swapped = simulate(scenario);
  EXPECT_LT((swapped.x_m.col(0) - original.x_m.col(1)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((swapped.y_m.col(1) - original.y_m.col(0)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((swapped.gamma_rad + original.gamma_rad).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace standoff
