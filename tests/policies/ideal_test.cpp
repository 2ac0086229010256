// μ_ideal (Eq. 13): rigid configuration rotating at u_nom / r_des, any team size.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "../simulation/fig3_scenario.hpp"
#include "policy_checks.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

constexpr double pi = std::numbers::pi;

TEST(IdealPolicy, HoldsTheDesiredConfiguration) {
  const Scenario scenario = testing::fig3_scenario("ideal");
  const Trajectory trajectory = simulate(scenario);
  EXPECT_TRUE(trajectory.placed.all());
  testing::expect_all_finite(trajectory);
  // Eq. 13: [r_1, r_2, γ] = [r_des, r_des, γ_des] ∀k; placement is exact up to round-off.
  EXPECT_LT((trajectory.range_m.array() - 300.0).abs().maxCoeff(), 1e-9);
  EXPECT_LT((trajectory.gamma_rad.array() - pi / 2.0).abs().maxCoeff(), 1e-12);
  // θ_1(k) = θ_1(0) + k T_s u_nom / r_des with θ_1(0) = 0 (aircraft 1 starts at [300, 0]).
  for (int k = 0; k < trajectory.rows(); ++k) {
    EXPECT_NEAR(wrap_angle_rad(trajectory.theta_rad(k, 0) - k * 20.0 / 300.0), 0.0, 1e-12);
  }
}

TEST(IdealPolicy, RecordsTheRequiredAirVelocity) {
  // Second derivation: the air velocity of the rigid motion is the ground velocity (central
  // difference of positions) minus the wind. The chord of an arc of ωT = 1/15 rad differs
  // from the tangent by (ωT)²/6 ≈ 7e-4 relative, so 2e-3 relative.
  Scenario scenario = testing::fig3_scenario("ideal");
  scenario.wind_velocity_mps = {-2.0, 3.0};
  const Trajectory trajectory = simulate(scenario);
  for (int k = 1; k + 1 < trajectory.rows(); k += 37) {
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector2d ground((trajectory.x_m(k + 1, i) - trajectory.x_m(k - 1, i)) / 2.0,
                                   (trajectory.y_m(k + 1, i) - trajectory.y_m(k - 1, i)) / 2.0);
      const Eigen::Vector2d air = ground - scenario.wind_velocity_mps;
      EXPECT_NEAR(trajectory.speed_mps(k, i), air.norm(), 2e-3 * air.norm());
      EXPECT_NEAR(wrap_angle_rad(trajectory.heading_rad(k, i) - std::atan2(air.y(), air.x())), 0.0,
                  2e-3);
    }
  }
}

TEST(IdealPolicy, WorksForThreeAircraft) {
  // Aircraft i at θ_1 + (i−1) γ_des (Eq. 13 extended); exact up to round-off.
  Scenario scenario = testing::fig3_scenario("ideal");
  scenario.aircraft.push_back(scenario.aircraft[0]);
  scenario.policy.separation_rad = 2.0 * pi / 3.0;
  const Trajectory trajectory = simulate(scenario);
  for (int k = 0; k < trajectory.rows(); k += 50) {
    for (int i = 1; i < 3; ++i) {
      EXPECT_NEAR(wrap_angle_rad(trajectory.theta_rad(k, i) - trajectory.theta_rad(k, 0) -
                                 i * 2.0 * pi / 3.0),
                  0.0, 1e-12);
    }
  }
}

}  // namespace
}  // namespace standoff
