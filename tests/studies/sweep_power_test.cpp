// The cost-of-flying metrics of a sweep (docs/sweeps.md, docs/flight-cost.md): one column per
// aircraft, named as documented, equal to the streamed run's flight cost (simulate_summary's
// accumulator: its own loop over the commands), nan for an aircraft without a power model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "standoff/io/scenario_file.hpp"
#include "standoff/simulation.hpp"
#include "standoff/studies/sweep.hpp"

namespace standoff::studies {
namespace {

double metric(const SweepPlan& plan, const CaseResult& result, const std::string& column) {
  const auto found = std::find(plan.metric_columns.begin(), plan.metric_columns.end(), column);
  EXPECT_NE(found, plan.metric_columns.end()) << column;
  return result.metrics[static_cast<std::size_t>(found - plan.metric_columns.begin())];
}

TEST(SweepPowerMetrics, OneColumnPerAircraftEqualToTheStreamedRun) {
  const std::string spec =
      std::string("base = \"") + STANDOFF_SOURCE_DIR +
      "/examples/fig3_gvf_power.toml\"\n"
      "metrics = [\"energy_j\", \"mean_power_w\", \"turn_effort\", \"speed_effort\"]\n"
      "[[axis]]\nkey = \"policy.name\"\nvalues = [\"gvf\", \"gvf_rad\"]\n";
  const SweepPlan plan =
      plan_sweep(parse_sweep_spec(spec, "sweep.toml", std::filesystem::path(".")));
  EXPECT_EQ(plan.metric_columns,
            (std::vector<std::string>{"energy1_j", "energy2_j", "mean_power1_w", "mean_power2_w",
                                      "turn_effort1", "turn_effort2", "speed_effort1",
                                      "speed_effort2"}));
  for (std::size_t c = 0; c < plan.cases.size(); ++c) {
    const CaseResult result = run_case(plan, c);
    const RunSummary summary = simulate_summary(*plan.cases[c].scenario);
    for (int i = 0; i < 2; ++i) {
      const FlightCost& cost = summary.flight_cost[static_cast<std::size_t>(i)];
      const std::string n = std::to_string(i + 1);
      // The same commands summed in the same order: equal to the bit.
      EXPECT_EQ(metric(plan, result, "energy" + n + "_j"), cost.energy_j);
      EXPECT_EQ(metric(plan, result, "mean_power" + n + "_w"), cost.mean_power_w);
      EXPECT_EQ(metric(plan, result, "turn_effort" + n), cost.turn_effort_rad2ps);
      EXPECT_EQ(metric(plan, result, "speed_effort" + n), cost.speed_effort_mps);
      EXPECT_GT(cost.energy_j, 0.0);
    }
  }
}

TEST(SweepPowerMetrics, WithoutAPowerModelTheEnergyIsNanAndTheEffortIsNot) {
  const std::string spec = std::string("base = \"") + STANDOFF_SOURCE_DIR +
                           "/examples/fig3_gvf.toml\"\n"
                           "metrics = [\"energy_j\", \"turn_effort\"]\n";
  const SweepPlan plan =
      plan_sweep(parse_sweep_spec(spec, "sweep.toml", std::filesystem::path(".")));
  const CaseResult result = run_case(plan, 0);
  EXPECT_TRUE(std::isnan(metric(plan, result, "energy1_j")));
  EXPECT_TRUE(std::isnan(metric(plan, result, "energy2_j")));
  EXPECT_GT(metric(plan, result, "turn_effort1"), 0.0);
}

}  // namespace
}  // namespace standoff::studies
