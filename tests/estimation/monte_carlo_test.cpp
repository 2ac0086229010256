// Do the estimators attain the bound? Efficiency in a nearly linear case, on the Table 1
// scenario, ANEES consistency, thread-count determinism and bad input.
//
// Monte Carlo tolerances: an RMSE over N runs has a standard error se computed from the runs
// (delta method, monte_carlo.hpp); a check |RMSE − √CRLB| <= 3 se fails with probability 0.27 %
// for an efficient estimator. Every study uses a fixed seed, so each check is deterministic.
#include "standoff/estimation/monte_carlo.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstring>
#include <iostream>

#include "compare.hpp"
#include "standoff/error.hpp"
#include "standoff/estimation/estimators.hpp"
#include "standoff/information/fisher.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

Scenario fig3() { return load_scenario(STANDOFF_SOURCE_DIR "/examples/fig3_gvf.toml"); }

// The Fig. 3 geometry with a nearly linear measurement problem: σ_R = 5 cm, σ_θ = 1e-4 rad
// (3 cm at 300 m) and a prior of 5 cm / 5 cm/s. The curvature of h over the estimate's spread
// is ~σ/ρ ≈ 2e-4 of the noise, so the EKF is the Kalman filter of the linearised model, whose
// error covariance is exactly J_k⁻¹ (linear-Gaussian: the CRLB is attained).
Scenario nearly_linear(int steps) {
  Scenario scenario = fig3();
  scenario.time.steps = steps;
  scenario.sensor.range_sigma_m = 0.05;
  scenario.sensor.bearing_sigma_rad = 1e-4;
  scenario.estimation.prior_position_sigma_m = 0.05;
  scenario.estimation.prior_velocity_sigma_mps = 0.05;
  return scenario;
}

MonteCarloResult study(const Scenario& scenario, const char* kind, Initialisation init,
                       long long runs, int threads = 2, double covariance_scale = 1.0) {
  MonteCarloOptions options;
  options.runs = runs;
  options.seed = 20261215;
  options.threads = threads;
  options.estimator.name = kind;
  options.estimator.init = init;
  options.estimator.covariance_scale = covariance_scale;
  return run_monte_carlo(scenario, options);
}

void expect_efficient(const MonteCarloResult& r, Eigen::Index j, const char* what) {
  EXPECT_NEAR(r.rmse_position_m(j), r.crlb_position_m(j), 3.0 * r.rmse_position_se_m(j))
      << what << " position, k = " << r.epoch(j);
  if (r.has_velocity) {
    EXPECT_NEAR(r.rmse_velocity_mps(j), r.crlb_velocity_mps(j), 3.0 * r.rmse_velocity_se_mps(j))
        << what << " velocity, k = " << r.epoch(j);
  }
}

TEST(Efficiency, EkfCovarianceIsTheInverseInformationInTheLinearCase) {
  // One run, no Monte Carlo: the EKF's own P_k equals J_k⁻¹ of the information filter to the
  // linearisation difference (Jacobians at the estimate instead of the truth, relative ~1e-4).
  const Scenario scenario = nearly_linear(60);
  const Trajectory trajectory = simulate(scenario);
  const EstimationProblem problem = EstimationProblem::from_scenario(scenario, trajectory);
  const std::vector<Eigen::MatrixXd> information = fisher_information(
      trajectory.sensing_geometry(), scenario.sensor, scenario.information_options());
  for (const char* kind : {"ekf", "ukf", "mle"}) {
    EstimatorSettings settings;
    settings.name = kind;
    auto estimator = make_estimator(problem, settings);
    MeasurementSimulator simulator(problem);
    simulator.reset(1, 0);
    estimator->reset(simulator.draw_initial_estimate());
    std::vector<Observation> observations;
    for (int k = 1; k <= problem.epochs; ++k) {
      simulator.advance(k, observations);
      estimator->process(k, observations);
      const Eigen::Matrix4d bound = information[static_cast<std::size_t>(k - 1)].inverse();
      const Estimate e = estimator->estimate();
      ASSERT_TRUE(e.covariance_valid);
      for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(e.covariance(i, i), bound(i, i), 1e-3 * bound(i, i))
            << kind << " k = " << k << " i = " << i;
      }
    }
  }
}

TEST(Efficiency, EveryEstimatorAttainsTheBoundInTheLinearCase) {
  const Scenario scenario = nearly_linear(60);
  for (const char* kind : {"ekf", "ukf", "mle"}) {
    const MonteCarloResult r = study(scenario, kind, Initialisation::prior, 2000);
    for (Eigen::Index j : {Eigen::Index{0}, Eigen::Index{9}, r.epoch.size() - 1}) {
      expect_efficient(r, j, kind);
    }
    // Power: 3 se is a few percent of the bound, so the check would see a 10 % shortfall.
    const Eigen::Index last = r.epoch.size() - 1;
    EXPECT_LT(3.0 * r.rmse_position_se_m(last), 0.05 * r.crlb_position_m(last));
    EXPECT_EQ(r.runs_diverged(last), 0.0);
  }
}

TEST(Efficiency, FiltersAttainThePosteriorBoundWithProcessNoiseInTheLinearCase) {
  // DWNA truth (σ_a = 0.01 m/s²) in the nearly linear set-up: the drift from the nominal path
  // over 60 s (≈ σ_a t^{3/2}/√3 ≈ 3 cm) leaves the geometry unchanged, so the Kalman filter with
  // the same Q attains the posterior CRLB.
  Scenario scenario = nearly_linear(60);
  scenario.estimation.process_noise_acceleration_sigma_mps2 = 0.01;
  for (const char* kind : {"ekf", "ukf"}) {
    const MonteCarloResult r = study(scenario, kind, Initialisation::prior, 2000);
    const Eigen::Index last = r.epoch.size() - 1;
    expect_efficient(r, last, kind);
    expect_efficient(r, 9, kind);
    EXPECT_GE(r.anees(last), r.anees_lower_95(last));
    EXPECT_LE(r.anees(last), r.anees_upper_95(last));
  }
}

TEST(Efficiency, StaticTargetWithoutPriorStartsFromTheFirstFix) {
  // Static target, no prior: every estimator starts from the epoch-1 fix (the bound has
  // J₀ = 0), and all are efficient at k = 60 (two aircraft at 90°, σ̂ = 0.1).
  Scenario scenario = fig3();
  scenario.time.steps = 60;
  scenario.target.velocity_mps.setZero();
  scenario.estimation = EstimationOptions{};
  scenario.estimation.target_model = TargetModel::static_position;
  for (const char* kind : {"ekf", "ukf", "mle"}) {
    const MonteCarloResult r = study(scenario, kind, Initialisation::prior, 2000);
    EXPECT_EQ(r.runs_estimated(0), 2000.0);
    EXPECT_TRUE(std::isnan(r.rmse_velocity_mps(0)));
    expect_efficient(r, r.epoch.size() - 1, kind);
    expect_efficient(r, 0, kind);
  }
}

TEST(Consistency, AneesInsideTheBandAndAMistunedFilterOutside) {
  const Scenario scenario = nearly_linear(60);
  const MonteCarloResult good = study(scenario, "ekf", Initialisation::prior, 2000);
  const Eigen::Index last = good.epoch.size() - 1;
  // N d = 8000 degrees of freedom: band ≈ 1 ± 0.031.
  EXPECT_NEAR(good.anees_lower_95(last), 7753.98169654498 / 8000.0, 1e-9);
  EXPECT_GE(good.anees(last), good.anees_lower_95(last));
  EXPECT_LE(good.anees(last), good.anees_upper_95(last));
  // Most epochs inside (95 % each, correlated over time): at least 80 % of them.
  int inside = 0;
  for (Eigen::Index j = 0; j <= last; ++j) {
    inside += good.anees(j) >= good.anees_lower_95(j) && good.anees(j) <= good.anees_upper_95(j);
  }
  EXPECT_GE(inside, 0.8 * good.epoch.size());
  // Covariance scaled by 0.1: the NEES is 10 times larger, far above the band at every epoch.
  const MonteCarloResult bad =
      study(scenario, "ekf", Initialisation::prior, 2000, 2, 0.1);
  for (Eigen::Index j = 0; j <= last; ++j) {
    EXPECT_GT(bad.anees(j), bad.anees_upper_95(j)) << "k = " << bad.epoch(j);
  }
  EXPECT_NEAR(bad.anees(last), 10.0 * good.anees(last), 1e-9 * good.anees(last));
}

TEST(Efficiency, Table1ScenarioMleAndMeasurementInitialisedEkf) {
  // examples/fig3_gvf.toml (Table 1, μ_gvf, σ̂ = 0.1), horizon shortened to 150 epochs to keep
  // the batch MLE (O(k) work per epoch) inside the test budget; the full 450-epoch figures are
  // in docs/estimation.md and pinned at full size by the report's "Is the bound attained?"
  // rows (python/tests/test_verdicts.py). The standard error of RMSE/sqrt(CRLB) is about
  // 1/sqrt(2 runs): 2000 EKF runs make 3 se < 5 %, 500 MLE runs (the costly estimator under
  // the sanitizers) 3 se < 10 % (both asserted), and the ratio must be within that of 1.
  Scenario scenario = fig3();
  scenario.time.steps = 150;
  struct Case {
    const char* kind;
    int runs;
    double tolerance;
  };
  for (const Case& c :
       {Case{"mle", 500, 0.10}, Case{"ekf", 2000, 0.05}}) {
    const MonteCarloResult r = study(scenario, c.kind, Initialisation::measurements, c.runs);
    const Eigen::Index last = r.epoch.size() - 1;
    const double ratio = r.rmse_position_m(last) / r.crlb_position_m(last);
    const double se = r.rmse_position_se_m(last) / r.crlb_position_m(last);
    std::cout << c.kind << " (measurements, " << c.runs
              << " runs): RMSE/sqrt(CRLB) = " << ratio << " +- " << se
              << " at k = " << r.epoch(last) << '\n';
    EXPECT_LE(3.0 * se, c.tolerance);
    EXPECT_NEAR(ratio, 1.0, c.tolerance) << c.kind;
  }
  // The prior-initialised EKF: measured and reported, not asserted (docs/estimation.md).
  const MonteCarloResult naive = study(scenario, "ekf", Initialisation::prior, 500);
  const Eigen::Index last = naive.epoch.size() - 1;
  std::cout << "ekf (prior): RMSE/sqrt(CRLB) = "
            << naive.rmse_position_m(last) / naive.crlb_position_m(last) << ", diverged "
            << naive.runs_diverged(last) << " of 500\n";
}

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

TEST(Determinism, BitIdenticalForAnyThreadCount) {
  // 4200 runs: more than one round of 4096, and a last chunk of 40.
  Scenario scenario = fig3();
  scenario.time.steps = 20;
  std::vector<std::vector<RunRecord>> records(3);
  std::vector<MonteCarloResult> results;
  for (int threads : {1, 2, 3}) {
    MonteCarloOptions options;
    options.runs = 4200;
    options.seed = 99;
    options.threads = threads;
    options.estimator.init = Initialisation::measurements;
    auto& mine = records[static_cast<std::size_t>(threads - 1)];
    options.on_run = [&mine](const RunRecord& r) { mine.push_back(r); };
    results.push_back(run_monte_carlo(scenario, options));
  }
  for (std::size_t t = 1; t < results.size(); ++t) {
    const MonteCarloResult &a = results[0], &b = results[t];
    EXPECT_TRUE(same_bits(a.rmse_position_m, b.rmse_position_m));
    EXPECT_TRUE(same_bits(a.rmse_velocity_mps, b.rmse_velocity_mps));
    EXPECT_TRUE(same_bits(a.anees, b.anees));
    EXPECT_TRUE(same_bits(a.rmse_position_se_m, b.rmse_position_se_m));
    EXPECT_TRUE(same_bits(a.runs_diverged, b.runs_diverged));
    ASSERT_EQ(records[t].size(), 4200u);
    for (std::size_t i = 0; i < records[t].size(); ++i) {
      ASSERT_EQ(records[t][i].run, static_cast<long long>(i));
      ASSERT_EQ(std::memcmp(&records[t][i].final_position_error_m,
                            &records[0][i].final_position_error_m, sizeof(double)),
                0);
    }
  }
  // A different seed changes the result (the check above is not comparing constants).
  MonteCarloOptions other;
  other.runs = 4200;
  other.seed = 100;
  other.estimator.init = Initialisation::measurements;
  EXPECT_FALSE(
      same_bits(run_monte_carlo(scenario, other).rmse_position_m, results[0].rmse_position_m));
}

TEST(Determinism, ClosedLoopWithProcessNoiseIsBitIdenticalForAnyThreadCount) {
  // With process noise every run flies its own closed loop and the bound averages over the runs
  // (pass 1): both must be independent of the thread count. 150 runs: three chunks, the last
  // one partial.
  Scenario scenario = load_scenario(STANDOFF_SOURCE_DIR "/examples/process_noise_gvf.toml");
  scenario.time.steps = 40;
  std::vector<MonteCarloResult> results;
  for (int threads : {1, 2}) {
    MonteCarloOptions options;
    options.runs = 150;
    options.seed = 7;
    options.threads = threads;
    options.estimator.name = "ukf";
    options.estimator.init = Initialisation::measurements;
    results.push_back(run_monte_carlo(scenario, options));
  }
  EXPECT_TRUE(same_bits(results[0].rmse_position_m, results[1].rmse_position_m));
  EXPECT_TRUE(same_bits(results[0].crlb_position_m, results[1].crlb_position_m));
  EXPECT_TRUE(same_bits(results[0].anees, results[1].anees));
}

TEST(BadInput, ADrawnTargetThatOutrunsTheAircraftNamesTheRun) {
  // σ_a = 1 m/s²: within 150 s the target's speed wanders by ~12 m/s (1σ), beyond the 15 m/s
  // minimum airspeed in many runs; no orbit can follow, and the study says which run and why.
  Scenario scenario = load_scenario(STANDOFF_SOURCE_DIR "/examples/process_noise_gvf.toml");
  scenario.estimation.process_noise_acceleration_sigma_mps2 = 1.0;
  scenario.time.steps = 150;
  MonteCarloOptions options;
  options.runs = 64;
  try {
    run_monte_carlo(scenario, options);
    FAIL() << "expected InfeasibleError";
  } catch (const InfeasibleError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("Monte Carlo run "), std::string::npos) << message;
    EXPECT_NE(message.find("outran the aircraft"), std::string::npos) << message;
    EXPECT_NE(message.find("process_noise_acceleration_sigma_mps2"), std::string::npos) << message;
  }
}

TEST(BadInput, OptionsAndMisfits) {
  Scenario scenario = fig3();
  scenario.time.steps = 5;
  MonteCarloOptions options;
  options.runs = 0;
  EXPECT_THROW(run_monte_carlo(scenario, options), InputError);
  options.runs = 10;
  options.threads = 0;
  EXPECT_THROW(run_monte_carlo(scenario, options), InputError);
  options.threads = 1;
  try {
    parse_estimator("kalman", "--estimator");
    ADD_FAILURE() << "no throw";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "--estimator = kalman: must be ekf, ukf, mle, pf, ekf_augmented or ekf_schmidt");
  }
  EXPECT_THROW(parse_initialisation("guess"), InputError);
  // The batch MLE with process noise: refused, naming the estimator.
  Scenario noisy = load_scenario(STANDOFF_SOURCE_DIR "/examples/process_noise_gvf.toml");
  noisy.time.steps = 5;
  options.estimator.name = "mle";
  try {
    run_monte_carlo(noisy, options);
    ADD_FAILURE() << "no throw";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("estimator = mle: needs a deterministic target"),
              std::string::npos)
        << error.what();
  }
  // EKF and UKF with process noise run, and compare against the posterior CRLB.
  for (const char* kind : {"ekf", "ukf"}) {
    options.estimator.name = kind;
    EXPECT_NO_THROW(run_monte_carlo(noisy, options));
  }
}

}  // namespace
}  // namespace standoff
