// Exact zero-order-hold step of Eqs. 1–4 (propagate) against a high-accuracy RK4 integration.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <string>

#include "compare.hpp"
#include "standoff/kinematics.hpp"

namespace standoff {
namespace {

using testing::Compare;
using testing::MatricesNear;

// Reference: classical RK4 on ẋ = u cos ψ + w_x, ẏ = u sin ψ + w_y, ψ̇ = ω with `substeps`
// steps; its truncation error is O(h⁴) ≈ (ωh)⁴ u T ≲ 1e-12 m for h = T/20000 here, and the
// sum of 20000 increments adds round-off of ≲ 20000 ε |x| ≈ 1e-11 at worst.
Eigen::Vector3d rk4(const Eigen::Vector3d& start, double speed_mps, double turn_rate_radps,
                    const Eigen::Vector2d& wind_mps, double duration_s, int substeps) {
  auto rate = [&](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(speed_mps * std::cos(x(2)) + wind_mps.x(),
                           speed_mps * std::sin(x(2)) + wind_mps.y(), turn_rate_radps);
  };
  const double h = duration_s / substeps;
  Eigen::Vector3d x = start;
  for (int step = 0; step < substeps; ++step) {
    const Eigen::Vector3d k1 = rate(x);
    const Eigen::Vector3d k2 = rate(x + 0.5 * h * k1);
    const Eigen::Vector3d k3 = rate(x + 0.5 * h * k2);
    const Eigen::Vector3d k4 = rate(x + h * k3);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return x;
}

struct StepCase {
  const char* label;
  double turn_rate_radps;
  double step_s;
};

class PropagateTest : public ::testing::TestWithParam<StepCase> {};

TEST_P(PropagateTest, MatchesRk4) {
  const StepCase& step = GetParam();
  const AircraftState start{{123.0, -45.0}, 2.5};
  const AircraftCommand command{18.5, step.turn_rate_radps};
  const Eigen::Vector2d wind_mps(-3.0, 4.5);
  const AircraftState next = propagate(start, command, wind_mps, step.step_s);
  const Eigen::Vector3d reference =
      rk4({start.position_m.x(), start.position_m.y(), start.heading_rad}, command.speed_mps,
          command.turn_rate_radps, wind_mps, step.step_s, 20000);
  // Positions of O(100 m): the closed form is exact to round-off, RK4 to ≈ 1e-11 m (above), so
  // 1e-9 m leaves margin while catching any formula slip (a wrong sinc argument errs by
  // ≥ 1e-6 m even at ω = 1e-3).
  EXPECT_TRUE(MatricesNear(next.position_m, reference.head<2>(), 1e-9, Compare::absolute));
  // The heading is returned wrapped; compare the wrapped difference. RK4 accumulates ψ over
  // 20000 additions (≈ 1e-12 rad of round-off observed), hence 1e-10.
  EXPECT_NEAR(wrap_angle_rad(next.heading_rad - reference(2)), 0.0, 1e-10);
}

INSTANTIATE_TEST_SUITE_P(
    TurnRates, PropagateTest,
    ::testing::Values(StepCase{"straight", 0.0, 1.0},  // ω = 0: the sinc limit itself
                      StepCase{"tiny", 1e-12, 1.0},    // series branch
                      StepCase{"tiny_negative", -3e-7, 1.0},
                      StepCase{"below_threshold", 1.999e-3, 1.0},  // ωT/2 just below 1e-3
                      StepCase{"above_threshold", 2.001e-3, 1.0},  // just above: sin(x)/x
                      StepCase{"turn_limit", 0.2, 1.0},            // the paper's ω_max
                      StepCase{"clockwise", -0.2, 1.0}, StepCase{"short_step", 0.2, 0.1},
                      StepCase{"long_step", 0.15, 10.0},     // more than a radian in one step
                      StepCase{"several_turns", 3.0, 2.5}),  // ψ wraps
    [](const ::testing::TestParamInfo<StepCase>& param_info) {
      return std::string(param_info.param.label);
    });

TEST(Sinc, ContinuousAcrossSeriesThreshold) {
  // Reference: sin(x)/x evaluated directly, which is accurate to ~1e-16 relative for x ≥ 1e-8;
  // the series 1 − x²/6 + x⁴/120 truncates at x⁶/5040 < 2e-22, so both agree to round-off.
  for (double x : {1e-8, 1e-5, 9.999e-4, 1e-3, 1.0001e-3, -5e-4}) {
    EXPECT_NEAR(sinc(x), std::sin(x) / x, 2e-16) << "x = " << x;
  }
  EXPECT_EQ(sinc(0.0), 1.0);
  EXPECT_NEAR(sinc(std::numbers::pi), 0.0, 1e-16);  // closed form: sin π = 0
}

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  constexpr double pi = std::numbers::pi;
  // Closed forms; 1e-15 covers the round-off of subtracting 2π multiples.
  EXPECT_EQ(wrap_angle_rad(pi), pi);
  EXPECT_EQ(wrap_angle_rad(-pi), pi);  // −π belongs to the interval's open end
  EXPECT_NEAR(wrap_angle_rad(3.0 * pi / 2.0), -pi / 2.0, 1e-15);
  EXPECT_NEAR(wrap_angle_rad(-5.0 * pi / 2.0), -pi / 2.0, 1e-15);
  EXPECT_NEAR(wrap_angle_rad(20.0 * pi + 0.25), 0.25, 1e-13);
  EXPECT_EQ(wrap_angle_rad(0.3), 0.3);
}

TEST(Saturate, ClampsToLimits) {
  const AircraftLimits limits{15.0, 25.0, 0.2};
  // Exact: clamping copies a bound.
  const AircraftCommand high = saturate({40.0, 1.0}, limits);
  EXPECT_EQ(high.speed_mps, 25.0);
  EXPECT_EQ(high.turn_rate_radps, 0.2);
  const AircraftCommand low = saturate({3.0, -1.0}, limits);
  EXPECT_EQ(low.speed_mps, 15.0);
  EXPECT_EQ(low.turn_rate_radps, -0.2);
  const AircraftCommand inside = saturate({20.0, 0.05}, limits);
  EXPECT_EQ(inside.speed_mps, 20.0);
  EXPECT_EQ(inside.turn_rate_radps, 0.05);
}

TEST(Propagate, StraightFlightIsExactlyLinear) {
  // Closed form for ω = 0: p + (u e_ψ + w) T; 1e-12 m for round-off on 100 m.
  const AircraftState start{{1.0, 2.0}, 0.7};
  const Eigen::Vector2d wind_mps(2.0, -1.0);
  const AircraftState next = propagate(start, {20.0, 0.0}, wind_mps, 5.0);
  const Eigen::Vector2d expected =
      start.position_m + 5.0 * ground_velocity(start.heading_rad, 20.0, wind_mps);
  EXPECT_TRUE(MatricesNear(next.position_m, expected, 1e-12, Compare::absolute));
  EXPECT_EQ(next.heading_rad, start.heading_rad);
}

}  // namespace
}  // namespace standoff
