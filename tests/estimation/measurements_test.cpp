// Truth and measurement simulation, the per-run streams.
#include "standoff/estimation/measurements.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>
#include <set>

#include "compare.hpp"
#include "standoff/estimation/estimators.hpp"
#include "standoff/estimation/random.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/sensing/channels.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

using testing::Compare;
using testing::MatricesNear;

Scenario fig3() { return load_scenario(STANDOFF_SOURCE_DIR "/examples/fig3_gvf.toml"); }

TEST(Measurements, RunStreamsDependOnSeedAndRunOnly) {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    for (std::uint64_t run = 0; run < 50; ++run) seeds.insert(run_stream_seed(seed, run));
  }
  EXPECT_EQ(seeds.size(), 1000u);  // no collisions among neighbouring (seed, run)
  EXPECT_EQ(run_stream(3, 9)(), run_stream(3, 9)());
  // splitmix64 reference value: the first output of the generator seeded with 0 (Vigna's
  // splitmix64.c) is 0xE220A8397B1DCDAF.
  EXPECT_EQ(splitmix64_mix(0), 0xE220A8397B1DCDAFULL);
}

TEST(Measurements, DeterministicTruthIsTheScenarioTarget) {
  const Scenario scenario = fig3();
  const Trajectory trajectory = simulate(scenario);
  const EstimationProblem problem = EstimationProblem::from_scenario(scenario, trajectory);
  MeasurementSimulator simulator(problem);
  simulator.reset(1, 0);
  simulator.draw_initial_estimate();
  std::vector<Observation> observations;
  for (int k = 1; k <= problem.epochs; ++k) {
    simulator.advance(k, observations);
    ASSERT_EQ(observations.size(), 2u);
    // Positions accumulate k additions of T v: agreement to 1e-9 m over 450 steps.
    EXPECT_NEAR(simulator.truth().x(), trajectory.target_x_m(k), 1e-9);
    EXPECT_NEAR(simulator.truth().y(), trajectory.target_y_m(k), 1e-9);
    EXPECT_DOUBLE_EQ(observations[0].aircraft_position_m.x(), trajectory.x_m(k, 0));
  }
}

TEST(Measurements, NoiseHasTheModelsStatistics) {
  // 4000 epochs × 2 aircraft of the Fig. 3 geometry: the standardised range and bearing
  // residuals have mean 0 and variance 1 within 4 standard errors (SE of a mean 1/√n, of a
  // variance √(2/n) for Gaussian data).
  Scenario scenario = fig3();
  scenario.time.steps = 4000;
  scenario.sensor.range_sigma_m = 7.0;
  const Trajectory trajectory = simulate(scenario);
  const EstimationProblem problem = EstimationProblem::from_scenario(scenario, trajectory);
  MeasurementSimulator simulator(problem);
  simulator.reset(11, 3);
  simulator.draw_initial_estimate();
  std::vector<Observation> observations;
  double sum[2] = {0, 0}, sum2[2] = {0, 0};
  int n = 0;
  for (int k = 1; k <= problem.epochs; ++k) {
    simulator.advance(k, observations);
    for (const Observation& o : observations) {
      // The noise-free value from the channels' h (sensing/channels.hpp) at the truth.
      const ChannelGeometry geometry =
          ChannelGeometry::between(o.aircraft_position_m, simulator.truth().head<2>(), o.height_m);
      const Eigen::Vector2d truth(measurement_channel(Channel::range).predict(geometry).value,
                                  measurement_channel(Channel::bearing).predict(geometry).value);
      const double r = (o.value(0) - truth(0)) / 7.0;
      const double b =
          std::remainder(o.value(1) - truth(1), 2 * M_PI) / scenario.sensor.bearing_sigma_rad;
      EXPECT_TRUE(std::isnan(o.value(2)));  // elevation not measured
      sum[0] += r, sum2[0] += r * r, sum[1] += b, sum2[1] += b * b;
      ++n;
    }
  }
  for (int c = 0; c < 2; ++c) {
    EXPECT_NEAR(sum[c] / n, 0.0, 4.0 / std::sqrt(n));
    EXPECT_NEAR(sum2[c] / n, 1.0, 4.0 * std::sqrt(2.0 / n));
  }
}

TEST(Measurements, DropOutsAndLimits) {
  Scenario scenario = fig3();
  scenario.time.steps = 2000;
  scenario.sensor.limits.detection_probability = 0.7;
  const Trajectory trajectory = simulate(scenario);
  const EstimationProblem problem = EstimationProblem::from_scenario(scenario, trajectory);
  MeasurementSimulator simulator(problem);
  simulator.reset(5, 0);
  simulator.draw_initial_estimate();
  std::vector<Observation> observations;
  long arrived = 0;
  for (int k = 1; k <= problem.epochs; ++k) {
    simulator.advance(k, observations);
    arrived += static_cast<long>(observations.size());
  }
  // Binomial(4000, 0.7): within 4 standard deviations √(n p (1 − p)).
  const double n = 2.0 * problem.epochs;
  EXPECT_NEAR(arrived, 0.7 * n, 4.0 * std::sqrt(n * 0.7 * 0.3));

  // Nothing beyond max_range_m: with a limit below every aircraft's range, nothing arrives.
  scenario.sensor.limits.detection_probability = 1.0;
  scenario.sensor.limits.max_range_m = 250.0;
  const Trajectory near = simulate(scenario);
  const EstimationProblem limited = EstimationProblem::from_scenario(scenario, near);
  MeasurementSimulator blind(limited);
  blind.reset(5, 0);
  blind.draw_initial_estimate();
  for (int k = 1; k <= limited.epochs; ++k) {
    blind.advance(k, observations);
    EXPECT_TRUE(observations.empty()) << "k = " << k;
  }
}

TEST(Measurements, ProcessNoiseDrawsTheModelsAcceleration) {
  // DWNA: over one step the velocity changes by T a, a ~ N(0, σ_a² I); over many runs the
  // velocity change after K steps has variance K σ_a² T² per axis (within 4 SE, √(2/n)).
  Scenario scenario = load_scenario(STANDOFF_SOURCE_DIR "/examples/process_noise_gvf.toml");
  scenario.time.steps = 50;
  const Trajectory trajectory = simulate(scenario);
  const EstimationProblem problem = EstimationProblem::from_scenario(scenario, trajectory);
  const double sigma_a = *scenario.estimation.process_noise_acceleration_sigma_mps2;
  MeasurementSimulator simulator(problem);
  std::vector<Observation> observations;
  double sum2 = 0.0;
  const int runs = 2000;
  for (int run = 0; run < runs; ++run) {
    simulator.reset(2, static_cast<std::uint64_t>(run));
    simulator.draw_initial_estimate();
    for (int k = 1; k <= problem.epochs; ++k) simulator.advance(k, observations);
    sum2 += (simulator.truth().z() - scenario.target.velocity_mps.x()) *
            (simulator.truth().z() - scenario.target.velocity_mps.x());
  }
  const double expected = problem.epochs * sigma_a * sigma_a;
  EXPECT_NEAR(sum2 / runs / expected, 1.0, 4.0 * std::sqrt(2.0 / runs));
}

TEST(Measurements, WithProcessNoiseEachRunFliesItsClosedLoopAroundItsTarget) {
  // μ_gvf holds r_des about the target it steers on. Reference: the drawn target drifts far from
  // the nominal path (σ_a = 0.05 m/s² over 300 s: ~σ_a t^{3/2}/√3 ≈ 150 m per axis, so the largest
  // of 20 runs is typically ~350 m), so aircraft flying the nominal path would end a hundred or
  // more metres from it, while the run's own closed loop keeps both within the loop's tracking
  // ripple (tens of metres: the target's random acceleration is a disturbance the turn-limited
  // field absorbs only after a lag).
  Scenario scenario = load_scenario(STANDOFF_SOURCE_DIR "/examples/process_noise_gvf.toml");
  scenario.time.steps = 300;
  const Trajectory trajectory = simulate(scenario);
  const EstimationProblem problem = EstimationProblem::from_scenario(scenario, trajectory);
  ASSERT_TRUE(problem.closed_loop());
  MeasurementSimulator simulator(problem);
  std::vector<Observation> observations;
  double largest_drift_m = 0.0, largest_range_error_m = 0.0;
  for (int run = 0; run < 20; ++run) {
    simulator.reset(4, static_cast<std::uint64_t>(run));
    simulator.draw_initial_estimate();
    for (int k = 1; k <= problem.epochs; ++k) {
      simulator.advance(k, observations);
      if (k < 150) continue;  // after the first orbits
      for (const Observation& o : observations) {
        const double range_m = (o.aircraft_position_m - simulator.truth().head<2>()).norm();
        largest_range_error_m = std::max(largest_range_error_m, std::abs(range_m - 300.0));
      }
    }
    const Eigen::Vector2d nominal(trajectory.target_x_m(problem.epochs),
                                  trajectory.target_y_m(problem.epochs));
    largest_drift_m = std::max(largest_drift_m, (simulator.truth().head<2>() - nominal).norm());
  }
  EXPECT_GT(largest_drift_m, 150.0);       // the nominal path would be useless ...
  EXPECT_LT(largest_range_error_m, 60.0);  // ... the run's loop follows its target
}

TEST(Measurements, PositionFixInvertsRangeAndBearing) {
  // One aircraft with range and bearing, noise-free: the fix is the target, and its
  // covariance is the inverse of the measurement information of sensing/.
  Scenario scenario = fig3();
  const Trajectory trajectory = simulate(scenario);
  const EstimationProblem problem = EstimationProblem::from_scenario(scenario, trajectory);
  Observation o;
  o.aircraft_position_m << 250.0, 120.0;
  const Eigen::Vector2d target(10.0, -30.0);
  const Eigen::Vector2d offset = o.aircraft_position_m - target;
  // Range and bearing measured; elevation and range rate not.
  o.value << offset.norm(), std::atan2(offset.y(), offset.x()),
      std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN();
  const std::optional<PositionFix> fix = position_fix(problem, std::span(&o, 1));
  ASSERT_TRUE(fix);
  EXPECT_TRUE(MatricesNear(fix->position_m, target, 1e-9, Compare::absolute));
  const Eigen::Vector2d d = o.aircraft_position_m - target;
  const Eigen::Matrix2d information =
      measurement_information(scenario.sensor, d.norm(), std::atan2(d.y(), d.x()));
  EXPECT_TRUE(MatricesNear(fix->covariance, Eigen::Matrix2d(information.inverse()), 1e-9));
  // A single bearing fixes nothing.
  o.value(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(position_fix(problem, std::span(&o, 1)));
}

}  // namespace
}  // namespace standoff
