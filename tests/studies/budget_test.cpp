// The error budget (studies/budget.hpp): one row per source, each row the hybrid bound of that
// source alone on the scenario's one trajectory; the "all" row is simulate's bound; no error
// source gives the noise-only row alone.
#include "standoff/studies/budget.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "standoff/io/scenario_file.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

const std::filesystem::path kExample =
    std::filesystem::path(STANDOFF_SOURCE_DIR) / "examples" / "camera_pair_budget.toml";

TEST(ErrorBudget, RowsAreEachSourceAloneThenAll) {
  const Scenario scenario = load_scenario(kExample);
  const Trajectory trajectory = simulate(scenario);
  const ErrorBudget budget = error_budget(scenario, trajectory);
  ASSERT_EQ(budget.entries.size(), 5u);
  const char* const sources[] = {"noise_only", "bearing_bias", "elevation_bias", "navigation",
                                 "all"};
  for (std::size_t r = 0; r < 5; ++r) EXPECT_EQ(budget.entries[r].source, sources[r]);
  EXPECT_EQ(budget.horizon_s, 300.0);
  // Noise only is the noise-only history's last ρ_max exactly (the same code path); "all" is
  // simulate's hybrid bound exactly.
  const InformationHistory history = scenario_information(scenario, trajectory);
  ASSERT_TRUE(history.hybrid);
  const int last = history.epochs() - 1;
  EXPECT_EQ(budget.entries.front().criteria.rho_max_m, history.rho_max_noise_only_m(last));
  EXPECT_EQ(budget.entries.back().criteria.rho_max_m, history.rho_max_m(last));
  // Each source alone widens the bound, all together at least as much as any one of them.
  for (std::size_t r = 1; r < budget.entries.size(); ++r) {
    EXPECT_GE(budget.entries[r].criteria.rho_max_m, budget.entries[0].criteria.rho_max_m);
    EXPECT_GE(budget.entries.back().criteria.rho_max_m,
              budget.entries[r].criteria.rho_max_m * (1 - 1e-12));
  }
  // The designer's insight on this example: the navigation error dominates (more than 4x the
  // noise-only bound), the 0.5° boresight biases do not (under 1 %: the orbit averages them).
  EXPECT_GT(budget.entries[3].criteria.rho_max_m, 4.0 * budget.entries[0].criteria.rho_max_m);
  EXPECT_LT(budget.entries[1].criteria.rho_max_m, 1.01 * budget.entries[0].criteria.rho_max_m);
  // CEP50 < CEP95, and between the one-dimensional and circular limits of ρ_max.
  for (const BudgetEntry& entry : budget.entries) {
    EXPECT_LT(entry.cep50_m, entry.cep95_m);
    EXPECT_GE(entry.cep50_m, 0.6744 * entry.criteria.rho_max_m);
    EXPECT_LE(entry.cep50_m, 1.1775 * entry.criteria.rho_max_m);
    EXPECT_GE(entry.cep95_m, 1.9599 * entry.criteria.rho_max_m);
    EXPECT_LE(entry.cep95_m, 2.4478 * entry.criteria.rho_max_m);
  }
  const Table table = budget_table(budget);
  EXPECT_EQ(table.to_csv().substr(0, table.to_csv().find('\n')),
            "source,description,rho_max_m,sqrt_trace_m,cep50_m,cep95_m,rho_max_ratio,"
            "e_velocity_mps");
}

TEST(ErrorBudget, WithoutErrorSourcesIsTheNoiseOnlyRowAlone) {
  Scenario scenario = load_scenario(kExample);
  scenario.nuisance = NuisanceModel{};
  const Trajectory trajectory = simulate(scenario);
  const ErrorBudget budget = error_budget(scenario, trajectory);
  ASSERT_EQ(budget.entries.size(), 1u);
  const InformationHistory history = scenario_information(scenario, trajectory);
  EXPECT_FALSE(history.hybrid);
  EXPECT_EQ(budget.entries[0].criteria.rho_max_m, history.rho_max_m(history.epochs() - 1));
}

TEST(ErrorBudget, ABiasOnAChannelTheSensorDoesNotMeasureIsNoSource) {
  Scenario scenario = load_scenario(kExample);
  scenario.nuisance = NuisanceModel{};
  scenario.nuisance.bias_sigma[0] = 5.0;  // range: the camera has none
  const ErrorBudget budget = error_budget(scenario);
  ASSERT_EQ(budget.entries.size(), 1u);
}

}  // namespace
}  // namespace standoff
