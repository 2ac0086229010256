// μ_gvf_rad (Eq. 12): the Eq. 11 radius commanded through the field; limits respected.
#include <gtest/gtest.h>

#include "../simulation/fig3_scenario.hpp"
#include "policy_checks.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

TEST(GvfRadPolicy, Fig3RespectsLimitsAndPlacesNothing) {
  const Scenario scenario = testing::fig3_scenario("gvf_rad");
  const Trajectory trajectory = simulate(scenario);
  EXPECT_FALSE(trajectory.placed.any());
  testing::expect_all_finite(trajectory);
  testing::expect_rows_follow_commands(scenario, trajectory);
  testing::expect_commands_within_limits(scenario, trajectory);
  // Table 1: the minimum range is r_des = 300 m; the radius commanded is ≥ r_des and the
  // field undershoots it by at most a few centimetres.
  EXPECT_GT(trajectory.range_m.minCoeff(), 299.9);
  // Between μ_gvf and μ_rad (Sec. II): both aircraft leave the circle (Table 1: > 400 m).
  EXPECT_GT(trajectory.range_m.col(0).maxCoeff(), 400.0);
  EXPECT_GT(trajectory.range_m.col(1).maxCoeff(), 400.0);
}

}  // namespace
}  // namespace standoff
