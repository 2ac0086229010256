// The Monte Carlo study of a scenario with sensor biases and navigation errors
// (docs/error-budget.md, docs/estimation.md "Estimators with nuisance parameters"): the truth the
// simulator draws, the EKF that ignores it, the augmented-state and the Schmidt EKF against the
// hybrid bound.
//
// Monte Carlo tolerances: the augmented EKF's final RMSE over N = 400 runs of
// examples/camera_pair_budget.toml has a Monte Carlo standard error of ≈ 2.5 % of the bound
// (delta method, monte_carlo.hpp; 0.035 at 200 runs), so the "within 10 %" is a
// 4-standard-error check: an efficient estimator fails it with probability ≈ 6e-5. Every study
// uses a fixed seed, so each check is deterministic.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "standoff/error.hpp"
#include "standoff/estimation/estimators.hpp"
#include "standoff/estimation/measurements.hpp"
#include "standoff/estimation/monte_carlo.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/kinematics.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

Scenario budget() { return load_scenario(STANDOFF_SOURCE_DIR "/examples/camera_pair_budget.toml"); }

MonteCarloResult study(const Scenario& scenario, const char* estimator, long long runs) {
  MonteCarloOptions options;
  options.runs = runs;
  options.seed = 20261221;
  options.threads = 2;
  options.estimator.name = estimator;
  options.estimator.init = Initialisation::measurements;
  return run_monte_carlo(scenario, options);
}

// The drawn biases and navigation errors have the prior's σ, and the measurement is taken from
// the true position p̂ − e with the bias added (a near-noiseless camera shows it to 1e-7 rad).
TEST(NuisanceTruth, DrawsThePriorAndMeasuresFromTheTruePosition) {
  Scenario scenario = budget();
  scenario.time.steps = 3;
  scenario.sensor.bearing_sigma_rad = 1e-9;
  scenario.sensor.elevation_sigma_rad = 1e-9;
  const Trajectory trajectory = simulate(scenario);
  const EstimationProblem problem = EstimationProblem::from_scenario(scenario, trajectory);
  ASSERT_TRUE(problem.has_nuisance());
  MeasurementSimulator simulator(problem);
  const double bias_sigma = scenario.nuisance.bias_sigma[1];
  const int runs = 4000;
  double sum_bias2 = 0.0, sum_east2 = 0.0, sum_up2 = 0.0;
  std::vector<Observation> observations;
  for (int run = 0; run < runs; ++run) {
    simulator.reset(7, static_cast<std::uint64_t>(run));
    simulator.draw_initial_estimate();
    sum_bias2 += simulator.bias(1, 1) * simulator.bias(1, 1);
    EXPECT_EQ(simulator.bias(0, 0), 0.0);  // no range channel: no range bias
    sum_east2 += simulator.navigation_error(0).x() * simulator.navigation_error(0).x();
    sum_up2 += simulator.navigation_error(1).z() * simulator.navigation_error(1).z();
    simulator.advance(1, observations);
    if (run >= 20) continue;
    for (const Observation& o : observations) {
      const Eigen::Vector3d e = simulator.navigation_error(o.aircraft);
      const Eigen::Vector2d offset =
          o.aircraft_position_m - e.head<2>() - simulator.truth().head<2>();
      EXPECT_NEAR(wrap_angle_rad(o.value(1) - std::atan2(offset.y(), offset.x()) -
                                 simulator.bias(o.aircraft, 1)),
                  0.0, 1e-7);
      EXPECT_NEAR(o.value(2) - std::atan2(o.height_m - e.z(), offset.norm()) -
                      simulator.bias(o.aircraft, 2),
                  0.0, 1e-7);
    }
  }
  // The sample variance of N draws has relative se √(2/N) = 2.2 %: 4 se = 9 %.
  EXPECT_NEAR(std::sqrt(sum_bias2 / runs) / bias_sigma, 1.0, 0.045);
  EXPECT_NEAR(std::sqrt(sum_east2 / runs) / 3.0, 1.0, 0.045);
  EXPECT_NEAR(std::sqrt(sum_up2 / runs) / 5.0, 1.0, 0.045);
}

// A Gauss–Markov navigation error: stationary σ, lag-one correlation a = exp(−T/τ).
TEST(NuisanceTruth, GaussMarkovNavigationErrorIsStationaryWithTheRightCorrelation) {
  Scenario scenario = budget();
  scenario.time.steps = 2;
  for (NavigationError& error : scenario.nuisance.navigation) error.correlation_time_s = 5.0;
  const EstimationProblem problem = EstimationProblem::from_scenario(scenario, simulate(scenario));
  MeasurementSimulator simulator(problem);
  const int runs = 4000;
  double s00 = 0.0, s01 = 0.0, s11 = 0.0;
  std::vector<Observation> observations;
  for (int run = 0; run < runs; ++run) {
    simulator.reset(3, static_cast<std::uint64_t>(run));
    simulator.draw_initial_estimate();
    const double e0 = simulator.navigation_error(0).y();
    simulator.advance(1, observations);
    const double e1 = simulator.navigation_error(0).y();
    s00 += e0 * e0;
    s01 += e0 * e1;
    s11 += e1 * e1;
  }
  EXPECT_NEAR(std::sqrt(s00 / runs) / 3.0, 1.0, 0.045);
  EXPECT_NEAR(std::sqrt(s11 / runs) / 3.0, 1.0, 0.045);
  // a = exp(−0.2) = 0.819; se of a sample correlation ≈ (1 − a²)/√N = 0.005.
  EXPECT_NEAR(s01 / std::sqrt(s00 * s11), std::exp(-0.2), 0.02);
}

// The "done when": the augmented EKF within 10 % of the hybrid bound with its ANEES in
// the χ² band; the EKF that ignores the errors out of band (and warned); the Schmidt EKF
// consistent but above the bound.
TEST(NuisanceEstimators, AugmentedAttainsTheHybridBoundTheNaiveEkfIsInconsistent) {
  const Scenario scenario = budget();
  const MonteCarloResult augmented = study(scenario, "ekf_augmented", 400);
  const Eigen::Index last = augmented.epoch.size() - 1;
  EXPECT_TRUE(augmented.warnings.empty());
  EXPECT_NEAR(augmented.rmse_position_m(last) / augmented.crlb_position_m(last), 1.0, 0.10);
  EXPECT_LT(augmented.rmse_position_se_m(last) / augmented.crlb_position_m(last), 0.03);
  EXPECT_GE(augmented.anees(last), augmented.anees_lower_95(last));
  EXPECT_LE(augmented.anees(last), augmented.anees_upper_95(last));
  EXPECT_EQ(augmented.runs_ever_diverged, 0);

  const MonteCarloResult naive = study(scenario, "ekf", 400);
  ASSERT_EQ(naive.warnings.size(), 1u);
  EXPECT_NE(naive.warnings[0].find("ignores the scenario's sensor biases and navigation errors"),
            std::string::npos);
  EXPECT_EQ(naive.crlb_position_m(last), augmented.crlb_position_m(last));  // the hybrid bound
  EXPECT_GT(naive.anees(last), 10.0 * naive.anees_upper_95(last));

  const MonteCarloResult schmidt = study(scenario, "ekf_schmidt", 400);
  EXPECT_TRUE(schmidt.warnings.empty());
  EXPECT_GE(schmidt.anees(last), schmidt.anees_lower_95(last));
  EXPECT_LE(schmidt.anees(last), schmidt.anees_upper_95(last));
  EXPECT_GT(schmidt.rmse_position_m(last),
            augmented.rmse_position_m(last) + 3.0 * schmidt.rmse_position_se_m(last));
}

// Gauss–Markov navigation errors (τ = 60 s): the augmented EKF still attains the bound.
TEST(NuisanceEstimators, AugmentedAttainsTheBoundWithGaussMarkovNavigationErrors) {
  Scenario scenario = budget();
  for (NavigationError& error : scenario.nuisance.navigation) error.correlation_time_s = 60.0;
  const MonteCarloResult augmented = study(scenario, "ekf_augmented", 400);
  const Eigen::Index last = augmented.epoch.size() - 1;
  EXPECT_NEAR(augmented.rmse_position_m(last) / augmented.crlb_position_m(last), 1.0, 0.10);
  EXPECT_GE(augmented.anees(last), augmented.anees_lower_95(last));
  EXPECT_LE(augmented.anees(last), augmented.anees_upper_95(last));
}

// Without nuisance parameters the augmented EKF is an EKF of the target alone.
TEST(NuisanceEstimators, AugmentedWithoutNuisanceTracksTheTarget) {
  Scenario scenario = budget();
  scenario.nuisance = NuisanceModel{};
  const MonteCarloResult result = study(scenario, "ekf_augmented", 200);
  const Eigen::Index last = result.epoch.size() - 1;
  EXPECT_TRUE(result.warnings.empty());
  EXPECT_NEAR(result.rmse_position_m(last) / result.crlb_position_m(last), 1.0, 0.12);
  EXPECT_GE(result.anees(last), result.anees_lower_95(last));
  EXPECT_LE(result.anees(last), result.anees_upper_95(last));
}

// Not built yet: nuisance with a random target (process noise): a NotYetError, not a wrong bound.
TEST(NuisanceEstimators, ProcessNoiseWithNuisanceIsNotYet) {
  Scenario scenario = budget();
  scenario.time.steps = 5;
  scenario.estimation.process_noise_acceleration_sigma_mps2 = 0.01;
  EXPECT_THROW(study(scenario, "ekf_augmented", 2), NotYetError);
}

}  // namespace
}  // namespace standoff
