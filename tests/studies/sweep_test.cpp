// Running sweeps: the metrics of a case against independent references, results identical for
// every thread count, the SQLite store (studies/sweep.hpp).
#include "standoff/studies/sweep.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "run_cli.hpp"
#include "standoff/error.hpp"
#include "standoff/estimation/monte_carlo.hpp"
#include "standoff/information/basis.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/simulation.hpp"

namespace standoff::studies {
namespace {

using ::testing::HasSubstr;

const std::string kBase =
    std::string("base = \"") + STANDOFF_SOURCE_DIR + "/examples/fig3_gvf.toml\"\n";

SweepPlan plan_of(const std::string& text) {
  return plan_sweep(parse_sweep_spec(text, "sweep.toml", std::filesystem::path(".")));
}

double metric(const SweepPlan& plan, const CaseResult& result, const std::string& column) {
  const auto found = std::find(plan.metric_columns.begin(), plan.metric_columns.end(), column);
  EXPECT_NE(found, plan.metric_columns.end()) << column;
  return result.metrics[static_cast<std::size_t>(found - plan.metric_columns.begin())];
}

// Reference: simulate_summary(), the streaming run (its own loop and filters, no stored
// trajectory), for the final criteria, ranges, γ and placed steps.
TEST(SweepMetrics, AgreeWithTheStreamedRunSummary) {
  const SweepPlan plan = plan_of(kBase + R"(
metrics = ["final_eta_hat", "final_rho_max_m", "final_a_position_m2", "min_range_m",
           "max_range_m", "max_standoff_violation_m", "min_gamma_deg", "max_gamma_deg",
           "placed_steps"]
[[axis]]
key = "policy.name"
values = ["gvf", "rad", "gvf_rad"]
)");
  EXPECT_EQ(plan.metric_columns.size(), 11u);  // two aircraft: min/max range per aircraft
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const CaseResult result = run_case(plan, i);
    ASSERT_EQ(result.status, CaseStatus::ok) << result.error;
    const RunSummary summary = simulate_summary(*plan.cases[i].scenario);
    // Same recursion, evaluated in another order of operations: 1e-9 relative.
    EXPECT_NEAR(metric(plan, result, "final_eta_hat"), summary.final_eta_hat,
                1e-9 * summary.final_eta_hat);
    EXPECT_NEAR(metric(plan, result, "final_rho_max_m"), summary.final_criteria.rho_max_m,
                1e-9 * summary.final_criteria.rho_max_m);
    EXPECT_NEAR(metric(plan, result, "final_a_position_m2"), summary.final_criteria.a_position_m2,
                1e-9 * summary.final_criteria.a_position_m2);
    for (int a = 0; a < 2; ++a) {
      EXPECT_EQ(metric(plan, result, fmt::format("min_range{}_m", a + 1)), summary.min_range_m(a));
      EXPECT_EQ(metric(plan, result, fmt::format("max_range{}_m", a + 1)), summary.max_range_m(a));
    }
    const double violation = std::max(0.0, 300.0 - summary.min_range_m.minCoeff());
    EXPECT_EQ(metric(plan, result, "max_standoff_violation_m"), violation);
    EXPECT_NEAR(metric(plan, result, "min_gamma_deg"), summary.min_gamma_rad * 180.0 / M_PI, 1e-12);
    EXPECT_NEAR(metric(plan, result, "max_gamma_deg"), summary.max_gamma_rad * 180.0 / M_PI, 1e-12);
    EXPECT_EQ(metric(plan, result, "placed_steps"), summary.placed_steps);
  }
  // rad places an aircraft in every row after the first (Eqs. 10–11), gvf never.
  EXPECT_EQ(metric(plan, run_case(plan, 0), "placed_steps"), 0.0);
  EXPECT_GT(metric(plan, run_case(plan, 1), "placed_steps"), 400.0);
}

// Reference: the epoch-by-epoch ρ_max of scenario_information(), scanned by hand.
TEST(SweepMetrics, TimeToRhoMaxAndSettlingTime) {
  // A static target needs the velocity prior gone: null is "absent" (as Python's None).
  const nlohmann::json base =
      parse_toml_tree(read_text_file(std::string(STANDOFF_SOURCE_DIR) + "/examples/fig3_gvf.toml",
                                     "scenario file"),
                      "fig3_gvf.toml")
          .tree;
  const nlohmann::json spec = {
      {"base", base},
      {"metrics",
       {"time_to_rho_max_s:3", "settling_time_s", "settling_time_s:3", "time_to_rho_max_s:1e-6"}},
      {"axis", {{{"key", "target.velocity_mps"}, {"values", {{0, 0}}}}}},
      {"zip",
       {{{"axis",
          {{{"key", "estimation.target_model"}, {"values", {"static", "constant_velocity"}}},
           {{"key", "estimation.prior_velocity_sigma_mps"}, {"values", {nullptr, 100}}}}}}}}};
  const SweepPlan plan = plan_sweep(parse_sweep_spec_json(spec, "spec", std::nullopt));
  for (const SweepCase& c : plan.cases) ASSERT_TRUE(c.scenario) << c.error;
  ASSERT_EQ(plan.metric_columns,
            (std::vector<std::string>{"time_to_rho_max_3m_s", "settling_time_s",
                                      "settling_time_3m_s", "time_to_rho_max_1e-06m_s"}));
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const Scenario& scenario = *plan.cases[i].scenario;
    const InformationHistory history = scenario_information(scenario, simulate(scenario));
    int first3 = -1;
    int stays3 = -1, stays2 = -1;
    for (int j = 0; j < history.epochs(); ++j) {
      if (first3 < 0 && history.rho_max_m(j) <= 3.0) first3 = j;
    }
    for (int j = history.epochs() - 1; j >= 0 && history.rho_max_m(j) <= 3.0; --j) stays3 = j;
    for (int j = history.epochs() - 1; j >= 0 && history.rho_max_m(j) <= 2.0; --j) stays2 = j;
    ASSERT_GE(first3, 1);  // the test needs a crossing inside the run
    const CaseResult result = run_case(plan, i);
    EXPECT_EQ(result.metrics[0], history.epoch(first3) * 1.0);
    EXPECT_EQ(result.metrics[1], history.epoch(stays2) * 1.0);
    EXPECT_EQ(result.metrics[2], history.epoch(stays3) * 1.0);
    EXPECT_TRUE(std::isinf(result.metrics[3]));  // never that good: inf, not nan
    if (i == 0) {
      // Static target: J only grows, so ρ_max never rises again and settling = first crossing.
      EXPECT_EQ(result.metrics[0], result.metrics[2]);
    }
  }
}

// Reference: the streamed run's own count (simulate_summary(), no stored trajectory) of the
// epochs in view, over a max range that hides the target at part of the side-looking orbit.
TEST(SweepMetrics, MeasuredFractionIsTheStreamedRunsEpochsInViewPerAircraft) {
  const SweepPlan plan = plan_of(std::string("base = \"") + STANDOFF_SOURCE_DIR +
                                 "/examples/side_looking_gvf.toml\"\n" + R"(
metrics = ["measured_fraction", "final_rho_max_m"]
[[axis]]
key = "sensor.max_range_m"
values = [700, 780, 2000]
)");
  ASSERT_EQ(plan.metric_columns, (std::vector<std::string>{"measured_fraction1",
                                                           "measured_fraction2",
                                                           "final_rho_max_m"}));
  bool partial = false;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const CaseResult result = run_case(plan, i);
    ASSERT_EQ(result.status, CaseStatus::ok) << result.error;
    const RunSummary summary = simulate_summary(*plan.cases[i].scenario);
    for (int a = 0; a < 2; ++a) {
      const double expected = summary.measured_epochs(a) / summary.steps;
      EXPECT_EQ(metric(plan, result, fmt::format("measured_fraction{}", a + 1)), expected);
      partial = partial || (expected > 0.0 && expected < 1.0);
    }
  }
  EXPECT_TRUE(partial);  // some case loses the target at some epochs, so the metric is tested
}

// Reference: paper::fig11's route, the information basis over one trajectory (a different
// computation from the case's filter): η̂_450 agrees to 1e-9 relative.
TEST(SweepMetrics, SigmaHatAxisMatchesTheInformationBasis) {
  const SweepPlan plan = plan_of(kBase + R"(
metrics = ["final_eta_hat"]
[[axis]]
key = "sensor.sigma_hat"
values = [0.01, 1, 100]
)");
  const Scenario& scenario = *plan.cases[0].scenario;
  const InformationBasis basis(simulate(scenario).sensing_geometry(),
                               scenario.information_options());
  Eigen::VectorXd sigma_hat(3);
  sigma_hat << 0.01, 1.0, 100.0;
  const Eigen::VectorXd eta =
      basis.eta_hat(basis.epochs(), sigma_hat, 300.0, scenario.sensor.bearing_sigma_rad);
  for (int i = 0; i < 3; ++i) {
    const double value = run_case(plan, static_cast<std::size_t>(i)).metrics[0];
    EXPECT_NEAR(value, eta(i), 1e-9 * eta(i)) << sigma_hat(i);
  }
}

TEST(SweepMetrics, MonteCarloMetricsMatchRunMonteCarlo) {
  const SweepPlan plan = plan_of(kBase + R"(
metrics = ["montecarlo_rmse_position_m", "montecarlo_crlb_position_m", "montecarlo_anees",
           "montecarlo_efficiency"]
[montecarlo]
runs = 20
seed = 7
[[axis]]
key = "time.steps"
values = [30]
)");
  const CaseResult result = run_case(plan, 0);
  ASSERT_EQ(result.status, CaseStatus::ok) << result.error;
  MonteCarloOptions options;
  options.runs = 20;
  options.seed = 7;
  const MonteCarloResult reference = run_monte_carlo(*plan.cases[0].scenario, options);
  const Eigen::Index last = reference.rmse_position_m.size() - 1;
  // Same seed, same streams: bit-identical.
  EXPECT_EQ(result.metrics[0], reference.rmse_position_m(last));
  EXPECT_EQ(result.metrics[1], reference.crlb_position_m(last));
  EXPECT_EQ(result.metrics[2], reference.anees(last));
  EXPECT_EQ(result.metrics[3], reference.rmse_position_m(last) / reference.crlb_position_m(last));
}

// A scenario with biases and navigation errors: the estimators that model them run; one that
// ignores them is refused (montecarlo's warning has no place in a sweep's table yet).
TEST(SweepMetrics, MonteCarloWithNuisanceNeedsAnEstimatorThatModelsIt) {
  const std::string base =
      std::string("base = \"") + STANDOFF_SOURCE_DIR + "/examples/camera_pair_budget.toml\"\n";
  const std::string metrics = "metrics = [\"montecarlo_rmse_position_m\", \"montecarlo_anees\"]\n";
  const std::string rest = R"(
[[axis]]
key = "time.steps"
values = [20]
)";
  const SweepPlan naive = plan_of(base + metrics + "[montecarlo]\nruns = 4\nseed = 7\n" + rest);
  try {
    run_case(naive, 0);
    ADD_FAILURE() << "no throw";
  } catch (const NotYetError& error) {
    EXPECT_THAT(error.what(), HasSubstr("ignores the scenario's sensor biases"));
  }
  const SweepPlan augmented = plan_of(
      base + metrics + "[montecarlo]\nruns = 4\nseed = 7\nestimator = \"ekf_augmented\"\n" + rest);
  const CaseResult result = run_case(augmented, 0);
  ASSERT_EQ(result.status, CaseStatus::ok) << result.error;
  EXPECT_TRUE(std::isfinite(result.metrics[0]));
}

TEST(SweepMetrics, InfeasibleCasesAreRecorded) {
  // A wind as fast as the aircraft can fly makes the run infeasible (or the case invalid).
  const SweepPlan plan = plan_of(kBase + R"(
[[axis]]
key = "wind.velocity_mps"
values = [[0, 0], [-30, 0]]
)");
  const CaseResult ok = run_case(plan, 0);
  EXPECT_EQ(ok.status, CaseStatus::ok);
  const CaseResult bad = run_case(plan, 1);
  EXPECT_NE(bad.status, CaseStatus::ok);
  EXPECT_THAT(bad.error, HasSubstr("case 1"));
  for (double value : bad.metrics) EXPECT_TRUE(std::isnan(value));
}

// Comparing tables without the wall-time column.
void expect_same_results(const Table& a, const Table& b) {
  ASSERT_EQ(a.names(), b.names());
  ASSERT_EQ(a.rows(), b.rows());
  for (const std::string& name : a.names()) {
    if (name == "seconds") continue;
    if (name == "status" || name == "error" || name == "policy.name") {
      EXPECT_EQ(a.text(name), b.text(name)) << name;
      continue;
    }
    const auto& x = a.numbers(name);
    const auto& y = b.numbers(name);
    for (std::size_t r = 0; r < x.size(); ++r) {
      // Bit-identical (nan where not applicable on both sides).
      EXPECT_TRUE((std::isnan(x[r]) && std::isnan(y[r])) || x[r] == y[r])
          << name << " row " << r << ": " << x[r] << " vs " << y[r];
    }
  }
}

const std::string kSmallSweep = kBase + R"(
metrics = ["final_eta_hat", "final_rho_max_m", "min_range_m", "time_to_rho_max_s:20"]
[[axis]]
key = "policy.name"
values = ["gvf", "rad", "ideal"]
[[axis]]
key = "policy.separation_deg"
linspace = [0, 180, 5]
[[axis]]
key = "time.steps"
values = [120]
)";

TEST(SweepExecution, ResultsAreIdenticalForEveryThreadCount) {
  const SweepPlan plan = plan_of(kSmallSweep);
  const Table one = run_sweep(plan, 1);
  ASSERT_EQ(one.rows(), 15u);
  for (int threads : {2, 3, 7}) {
    SCOPED_TRACE(threads);
    expect_same_results(one, run_sweep(plan, threads));
  }
}

TEST(SweepExecution, StoreRoundTripsAndRefusesAnotherSpec) {
  const auto dir = standoff::testing::scratch_directory("sweep-store");
  std::filesystem::create_directories(dir);
  const SweepPlan plan = plan_of(kSmallSweep);
  std::vector<CaseResult> results;
  for (std::size_t i = 0; i < plan.cases.size(); i += 2) results.push_back(run_case(plan, i));
  {
    ResultStore store(dir / "results.sqlite", plan, false);
    store.write(results);
  }
  {
    ResultStore store(dir / "results.sqlite", plan, true);
    const std::vector<bool> stored = store.stored();
    for (std::size_t i = 0; i < stored.size(); ++i) EXPECT_EQ(stored[i], i % 2 == 0) << i;
    expect_same_results(results_table(plan, store.read()), results_table(plan, results));
  }
  EXPECT_THROW(ResultStore(dir / "results.sqlite", plan, false), InputError);  // needs --resume
  const SweepPlan other =
      plan_of(kSmallSweep + "[[axis]]\nkey = \"time.step_s\"\nvalues = [0.5]\n");
  try {
    ResultStore store(dir / "results.sqlite", other, true);
    ADD_FAILURE() << "a different spec was resumed";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("holds a different sweep"));
  }
  EXPECT_EQ(stored_spec(dir / "results.sqlite"), plan.spec.canonical());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace standoff::studies
