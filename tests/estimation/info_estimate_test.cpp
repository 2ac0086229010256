// μ_info planning on an estimate (policy.knowledge = "estimate", docs/info-policy.md): with the
// noise → 0 it flies the truth mode's trajectory, a realisation is fixed by its seed, the
// constraints hold against the TRUE target, and a Monte Carlo study of the closed loop attains
// the posterior CRLB of its own trajectories where the problem is nearly linear.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "../policies/random_info_scenario.hpp"
#include "standoff/error.hpp"
#include "standoff/estimation/monte_carlo.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

Scenario example(const char* name) {
  return load_scenario(std::string(STANDOFF_SOURCE_DIR) + "/examples/" + name);
}

// The EKF initialised from the first fixes, as standoff simulate flies the estimate mode (the
// prior-initialised EKF loses the track on the Table 1 scenario, docs/estimation.md).
EstimatorSettings fixes() {
  EstimatorSettings settings;
  settings.init = Initialisation::measurements;
  return settings;
}

// The estimate example, shortened and at H = 10 (seconds, not minutes).
Scenario short_estimate_scenario(int steps) {
  Scenario scenario = example("fig3_info_estimate.toml");
  scenario.time.steps = steps;
  scenario.policy.options["horizon_steps"] = 10;
  return scenario;
}

// Every σ (range, bearing, prior position and velocity) times `scale`: the information scales by
// 1/scale², which leaves the D criterion's choice unchanged (log det shifts by a constant).
void scale_noise(Scenario& scenario, double scale) {
  scenario.sensor.range_sigma_m *= scale;
  scenario.sensor.bearing_sigma_rad *= scale;
  scenario.estimation.prior_position_sigma_m = *scenario.estimation.prior_position_sigma_m * scale;
  scenario.estimation.prior_velocity_sigma_mps =
      *scenario.estimation.prior_velocity_sigma_mps * scale;
}

TEST(InfoEstimate, TinyNoiseFliesTheTruthTrajectory) {
  // Reference: the truth mode (knowledge = "truth") of the same scenario. With every σ scaled by
  // 1e-9 the EKF's error is ~5e-8 m (σ_R = 5e-8 m), its information equals the loop's J_k to
  // ~1e-8 relative, and the 3σ margin is ~1.5e-7 m, far inside the 3e-5 m by which the truth
  // mode's closest approach (299.00003 m) clears the constraint. So the same candidates win at
  // every step and the paths agree to the estimate's error amplified by the closed loop over 150
  // steps (measured 7.2e-7 m); 1e-4 m is far above that and far below the metres a different
  // choice would make.
  Scenario estimate = short_estimate_scenario(150);
  scale_noise(estimate, 1e-9);
  Scenario truth = estimate;
  truth.policy.options["knowledge"] = "truth";
  const Trajectory expected = simulate(truth);
  const Trajectory flown = simulate_estimated(estimate, 5);
  ASSERT_EQ(flown.rows(), expected.rows());
  EXPECT_LT((flown.x_m - expected.x_m).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((flown.y_m - expected.y_m).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((flown.speed_mps - expected.speed_mps).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(InfoEstimate, ARealisationIsFixedByItsSeed) {
  // Reference: a second run with the same seed (bit for bit), and a run with another seed, whose
  // measurement noise — hence estimate, hence path — differs (by metres at σ̂ = 0.1).
  const Scenario scenario = short_estimate_scenario(80);
  const Trajectory first = simulate_estimated(scenario, 3, fixes());
  const Trajectory again = simulate_estimated(scenario, 3, fixes());
  EXPECT_EQ(first.x_m, again.x_m);
  EXPECT_EQ(first.y_m, again.y_m);
  EXPECT_EQ(first.speed_mps, again.speed_mps);
  const Trajectory other = simulate_estimated(scenario, 4, fixes());
  EXPECT_GT((first.x_m - other.x_m).cwiseAbs().maxCoeff(), 1.0);
  // The true target is recorded, whatever the estimate.
  EXPECT_EQ(first.target_x_m, other.target_x_m);
}

TEST(InfoEstimate, SimulateRefusesWithoutAnEstimator) {
  // simulate() and simulate_summary() have no estimator: one message naming the key and the
  // commands that fly it.
  const Scenario scenario = short_estimate_scenario(10);
  for (int streamed = 0; streamed < 2; ++streamed) {
    try {
      if (streamed) {
        simulate_summary(scenario);
      } else {
        simulate(scenario);
      }
      ADD_FAILURE() << "accepted";
    } catch (const InputError& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("policy.knowledge"), std::string::npos) << message;
      EXPECT_NE(message.find("montecarlo"), std::string::npos) << message;
    }
  }
  Scenario truth = scenario;
  truth.policy.options["knowledge"] = "truth";
  EXPECT_FALSE(plans_on_estimate(truth));
  EXPECT_TRUE(plans_on_estimate(scenario));
}

// A random pair or trio (testing::random_info_scenario, constant velocity), every other one with
// the limited sensor, planning on the estimate over 100 steps. The aircraft start on the standoff
// circle of the true target, so whoever placed them knew the target to tens of metres: a prior
// that says so (with the example's 1000 m the first rows, before the first fixes, cannot keep a
// standoff from a target 1000 m uncertain; docs/info-policy.md measures that transient).
Scenario random_scenario(std::mt19937& generator, int index) {
  Scenario scenario =
      testing::random_info_scenario(generator, 2 + index % 2, false, index % 2 == 1);
  scenario.time.steps = 100;
  scenario.policy.options["knowledge"] = "estimate";
  scenario.estimation.prior_position_sigma_m = 20.0;
  scenario.estimation.prior_velocity_sigma_mps = 2.0;
  return scenario;
}

TEST(InfoEstimate, RandomScenariosKeepTheConstraintsAgainstTheTrueTarget) {
  // Reference: the constraints measured from the TRUE target (the trajectory's target is the
  // truth): horizontal range ≥ standoff_m − 1 m at every row, and with a limited sensor the
  // target in view at every sensed row. The policy sees only its estimate; the 3σ margin along
  // the line of sight is what keeps the truth outside (a violation has probability ~1e-3 per
  // step and aircraft for a consistent estimate; the seeds are fixed, so the check is
  // deterministic). With estimate_margin_sigmas = 0 (the mean alone) three of these four
  // scenarios come 0.2–1.0 m further inside than allowed.
  std::mt19937 generator(20261216);
  for (int index = 0; index < 4; ++index) {
    SCOPED_TRACE(::testing::Message() << "random scenario " << index);
    const Scenario scenario = random_scenario(generator, index);
    const Trajectory trajectory = simulate_estimated(scenario, 11 + index, fixes());
    EXPECT_FALSE(trajectory.placed.any());
    EXPECT_GE(trajectory.range_m.minCoeff(), scenario.policy.standoff_m - 1.0);
    for (int i = 0; i < trajectory.aircraft(); ++i) {
      EXPECT_GE(trajectory.speed_mps.col(i).minCoeff(), scenario.aircraft[i].limits.min_speed_mps);
      EXPECT_LE(trajectory.speed_mps.col(i).maxCoeff(), scenario.aircraft[i].limits.max_speed_mps);
      EXPECT_LE(trajectory.turn_rate_radps.col(i).cwiseAbs().maxCoeff(),
                scenario.aircraft[i].limits.turn_rate_limit_radps);
    }
    if (!scenario.sensor.limits.unlimited()) {
      const auto seen = trajectory.measured(scenario.sensor.limits);
      EXPECT_EQ(seen.bottomRows(trajectory.rows() - 1).count(),
                (trajectory.rows() - 1) * trajectory.aircraft());
    }
  }
}

TEST(InfoEstimate, MonteCarloAttainsTheBoundOfItsOwnTrajectories) {
  // Each run flies the closed loop on its own EKF, so the bound is the posterior CRLB averaged
  // over the runs' own geometries (monte_carlo.hpp). Reference: that bound, in a nearly linear
  // case (σ_R = 5 cm, σ_θ = 1e-4 rad, prior 5 cm and 5 cm/s: the EKF is the Kalman filter of
  // the linearised model), where an efficient estimator's RMSE is within 3 standard errors of
  // it (fails with probability 0.27 % for an efficient one; the seed is fixed).
  Scenario scenario = short_estimate_scenario(40);
  scenario.sensor.range_sigma_m = 0.05;
  scenario.sensor.bearing_sigma_rad = 1e-4;
  scenario.estimation.prior_position_sigma_m = 0.05;
  scenario.estimation.prior_velocity_sigma_mps = 0.05;
  MonteCarloOptions options;
  options.runs = 32;
  options.seed = 20261215;
  options.threads = 2;
  const MonteCarloResult result = run_monte_carlo(scenario, options);
  const Eigen::Index last = result.epoch.size() - 1;
  for (const Eigen::Index j : {Eigen::Index{9}, last}) {
    EXPECT_NEAR(result.rmse_position_m(j), result.crlb_position_m(j),
                3.0 * result.rmse_position_se_m(j))
        << "k = " << result.epoch(j);
    EXPECT_NEAR(result.rmse_velocity_mps(j), result.crlb_velocity_mps(j),
                3.0 * result.rmse_velocity_se_mps(j))
        << "k = " << result.epoch(j);
  }
  EXPECT_EQ(result.runs_ever_diverged, 0);
  ::testing::Test::RecordProperty(
      "rmse_over_crlb_final",
      std::to_string(result.rmse_position_m(last) / result.crlb_position_m(last)));
  // The threads do not change the study (the chunked summation order, monte_carlo.hpp).
  options.threads = 1;
  const MonteCarloResult serial = run_monte_carlo(scenario, options);
  EXPECT_EQ(serial.rmse_position_m, result.rmse_position_m);
  EXPECT_EQ(serial.crlb_position_m, result.crlb_position_m);
}

}  // namespace
}  // namespace standoff
