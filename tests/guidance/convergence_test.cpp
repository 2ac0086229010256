// Closed-loop convergence of the guidance vector field (Eqs. 7–8) to the standoff circle, for a
// single aircraft flying μ_gvf (N = 1: constant nominal speed), from inside and outside the
// circle, around a static and a moving target, with and without wind.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "standoff/simulation.hpp"

namespace standoff {
namespace {

struct ConvergenceCase {
  const char* label;
  Eigen::Vector2d start_m;
  double heading_rad;
  Eigen::Vector2d target_velocity_mps;
  Eigen::Vector2d wind_mps;
  double tolerance_m;  // band around r_des after the transient
};

class ConvergenceTest : public ::testing::TestWithParam<ConvergenceCase> {};

TEST_P(ConvergenceTest, SettlesOnStandoffCircle) {
  const ConvergenceCase& test_case = GetParam();
  Scenario scenario;
  scenario.time.step_s = 1.0;
  scenario.time.steps = 900;
  scenario.target.velocity_mps = test_case.target_velocity_mps;
  scenario.wind_velocity_mps = test_case.wind_mps;
  AircraftSpec aircraft;
  aircraft.position_m = test_case.start_m;
  aircraft.heading_rad = test_case.heading_rad;
  scenario.aircraft = {aircraft};
  scenario.policy.name = "gvf";
  scenario.policy.standoff_m = 300.0;
  const Trajectory trajectory = simulate(scenario);
  // After 600 s (≥ 4 orbits and long after the ≤ 170 s transient) the range stays in a band
  // around r_des. Reference: the Lyapunov property of Eq. 7 (r → r_des). Band: static target,
  // the sampled loop settles on the circle itself (≈ 1e-13 m observed), so 1e-6 m; moving
  // target or wind, the sampled, turn-limited loop keeps a periodic ripple of ≈ 0.4 m (Table 1
  // rounds it away: max range 300.0 m), so 1 m.
  const Eigen::VectorXd settled = trajectory.range_m.col(0).tail(300);
  EXPECT_LT((settled.array() - 300.0).abs().maxCoeff(), test_case.tolerance_m) << test_case.label;
}

INSTANTIATE_TEST_SUITE_P(
    StartsAndTargets, ConvergenceTest,
    ::testing::Values(
        ConvergenceCase{"inside, static", {30.0, 0.0}, 0.0, {0.0, 0.0}, {0.0, 0.0}, 1e-6},
        ConvergenceCase{"outside, static", {-1500.0, 400.0}, 1.0, {0.0, 0.0}, {0.0, 0.0}, 1e-6},
        ConvergenceCase{"inside, moving", {0.0, -60.0}, 2.0, {10.0, 0.0}, {0.0, 0.0}, 1.0},
        ConvergenceCase{"outside, moving", {1200.0, 900.0}, -2.0, {10.0, 0.0}, {0.0, 0.0}, 1.0},
        ConvergenceCase{
            "outside, moving, wind", {-900.0, -900.0}, 0.5, {6.0, 4.0}, {-3.0, 5.0}, 1.0},
        ConvergenceCase{"inside, wind only", {100.0, 100.0}, 3.0, {0.0, 0.0}, {0.0, 8.0}, 1.0}));

}  // namespace
}  // namespace standoff
