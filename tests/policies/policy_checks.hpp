#pragma once
// Checks shared by the policy tests, on a simulated Trajectory.
#include <gtest/gtest.h>

#include <cmath>

#include "standoff/kinematics.hpp"
#include "standoff/simulation.hpp"

namespace standoff::testing {

// Every row k+1 that the policy did not place is the exact zero-order-hold step (propagate) of
// row k with row k's commands. Reference: a second evaluation of Eqs. 1–4; the trajectory stores
// the same doubles, so the match is exact up to the 1e-9 m / 1e-12 rad slack for nothing.
inline void expect_rows_follow_commands(const Scenario& scenario, const Trajectory& trajectory) {
  for (int k = 0; k + 1 < trajectory.rows(); ++k) {
    for (int i = 0; i < trajectory.aircraft(); ++i) {
      if (trajectory.placed(k + 1, i)) continue;
      const AircraftState state{{trajectory.x_m(k, i), trajectory.y_m(k, i)},
                                trajectory.heading_rad(k, i)};
      const AircraftCommand command{trajectory.speed_mps(k, i), trajectory.turn_rate_radps(k, i)};
      const AircraftState next =
          propagate(state, command, scenario.wind_velocity_mps, trajectory.step_s);
      ASSERT_NEAR(next.position_m.x(), trajectory.x_m(k + 1, i), 1e-9) << "k " << k << " i " << i;
      ASSERT_NEAR(next.position_m.y(), trajectory.y_m(k + 1, i), 1e-9) << "k " << k << " i " << i;
      ASSERT_NEAR(wrap_angle_rad(next.heading_rad - trajectory.heading_rad(k + 1, i)), 0.0, 1e-12);
    }
  }
}

// Every command lies within the aircraft's limits (exactly: saturation copies a bound).
inline void expect_commands_within_limits(const Scenario& scenario, const Trajectory& trajectory) {
  for (int i = 0; i < trajectory.aircraft(); ++i) {
    const AircraftLimits& limits = scenario.aircraft[i].limits;
    EXPECT_GE(trajectory.speed_mps.col(i).minCoeff(), limits.min_speed_mps);
    EXPECT_LE(trajectory.speed_mps.col(i).maxCoeff(), limits.max_speed_mps);
    EXPECT_LE(trajectory.turn_rate_radps.col(i).cwiseAbs().maxCoeff(),
              limits.turn_rate_limit_radps);
  }
}

inline void expect_all_finite(const Trajectory& trajectory) {
  EXPECT_TRUE(trajectory.x_m.allFinite() && trajectory.y_m.allFinite());
  EXPECT_TRUE(trajectory.heading_rad.allFinite() && trajectory.speed_mps.allFinite() &&
              trajectory.turn_rate_radps.allFinite());
  EXPECT_TRUE(trajectory.range_m.allFinite() && trajectory.theta_rad.allFinite());
  EXPECT_TRUE(trajectory.gamma_rad.allFinite());
}

}  // namespace standoff::testing
