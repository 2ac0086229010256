// `standoff budget` and the hybrid bound in `standoff simulate` through the built executable.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace standoff::testing {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kExamples = std::filesystem::path(STANDOFF_SOURCE_DIR) / "examples";

std::string header(const std::string& csv) { return csv.substr(0, csv.find('\n')); }

TEST(BudgetCli, WritesTheBudgetTableAndRunRecord) {
  const auto dir = scratch_directory("budget");
  const auto result = run_cli("budget " + (kExamples / "camera_pair_budget.toml").string() +
                              " --out " + dir.string());
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("+ navigation 3 m horizontal / 5 m vertical"));
  const std::string csv = read_text_file(dir / "budget.csv");
  EXPECT_EQ(header(csv),
            "source,description,rho_max_m,sqrt_trace_m,cep50_m,cep95_m,rho_max_ratio,"
            "e_velocity_mps");
  EXPECT_EQ(count_lines(csv), 1 + 5);
  const auto run = nlohmann::json::parse(read_text_file(dir / "run.json"));
  EXPECT_EQ(run["budget"]["rows"].size(), 5u);
  EXPECT_EQ(run["scenario"]["aircraft"][0]["navigation_sigma_m"][1], 5.0);
  EXPECT_DOUBLE_EQ(run["scenario"]["sensor"]["bearing_bias_sigma_deg"].get<double>(), 0.5);
  std::filesystem::remove_all(dir);
}

TEST(BudgetCli, AScenarioWithoutErrorSourcesWarns) {
  const auto dir = scratch_directory("budget-none");
  const auto result =
      run_cli("budget " + (kExamples / "camera_pair.toml").string() + " --out " + dir.string());
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("warning: the scenario gives no error source"));
  EXPECT_EQ(count_lines(read_text_file(dir / "budget.csv")), 1 + 1);
  std::filesystem::remove_all(dir);
}

TEST(BudgetCli, ABlindSensorIsWarned) {
  // The camera pair with a 400 m maximum slant range: 600 m up, it never sees the target.
  const auto dir = scratch_directory("budget-blind");
  std::filesystem::create_directories(dir);
  std::string text = read_text_file(kExamples / "camera_pair_budget.toml");
  text.replace(text.find("max_range_m = 1500"), 18, "max_range_m = 400");
  {
    std::ofstream file(dir / "blind.toml");
    file << text;
  }
  const auto result = run_cli("budget " + (dir / "blind.toml").string() + " --out " +
                              (dir / "out").string());
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("prior alone"));
  const auto run = nlohmann::json::parse(read_text_file(dir / "out" / "run.json"));
  EXPECT_FALSE(run["warnings"].empty());
  std::filesystem::remove_all(dir);
}

TEST(BudgetCli, SimulateReportsTheHybridBoundBesideTheNoiseOnlyOne) {
  const auto dir = scratch_directory("budget-simulate");
  const auto result = run_cli("simulate " + (kExamples / "camera_pair_budget.toml").string() +
                              " --out " + dir.string());
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("with the measurement noise only: rho_max"));
  const std::string information = read_text_file(dir / "information.csv");
  EXPECT_THAT(header(information), HasSubstr("a_position_m2,rho_max_noise_only_m,"));
  const auto run = nlohmann::json::parse(read_text_file(dir / "run.json"));
  EXPECT_GT(run["summary"]["final_rho_max_m"].get<double>(),
            4.0 * run["summary"]["final_rho_max_noise_only_m"].get<double>());
  // The streamed run gives the same hybrid bound.
  const auto streamed = scratch_directory("budget-streamed");
  ASSERT_EQ(run_cli("simulate " + (kExamples / "camera_pair_budget.toml").string() +
                    " --summary-only --out " + streamed.string())
                .status,
            0);
  const auto summary = nlohmann::json::parse(read_text_file(streamed / "run.json"));
  EXPECT_NEAR(summary["summary"]["final_rho_max_m"].get<double>(),
              run["summary"]["final_rho_max_m"].get<double>(),
              1e-12 * run["summary"]["final_rho_max_m"].get<double>());
  std::filesystem::remove_all(dir);
  std::filesystem::remove_all(streamed);
}

TEST(BudgetCli, MontecarloWarnsThatTheEkfIgnoresTheErrors) {
  const auto dir = scratch_directory("budget-mc");
  const auto result = run_cli("montecarlo " + (kExamples / "camera_pair_budget.toml").string() +
                              " --runs 4 --seed 1 --init measurements --out " + dir.string());
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output,
              HasSubstr("warning: estimator ekf ignores the scenario's sensor biases and "
                        "navigation errors"));
  const auto run = nlohmann::json::parse(read_text_file(dir / "run.json"));
  ASSERT_TRUE(run.contains("warnings"));
  EXPECT_THAT(run["warnings"][0].get<std::string>(), HasSubstr("ekf_augmented estimates them"));
  EXPECT_THAT(run["bound"].get<std::string>(), HasSubstr("hybrid CRLB"));
  const auto augmented =
      run_cli("montecarlo " + (kExamples / "camera_pair_budget.toml").string() +
              " --runs 4 --seed 1 --init measurements --estimator ekf_augmented --force --out " +
              dir.string());
  EXPECT_EQ(augmented.status, 0) << augmented.output;
  EXPECT_THAT(augmented.output, ::testing::Not(HasSubstr("warning")));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace standoff::testing
