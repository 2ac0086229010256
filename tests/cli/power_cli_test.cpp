// The cost of flying on the command line (docs/flight-cost.md): simulate's run.json reports it
// per aircraft (the streamed run the same numbers as the stored one), recommend prints the
// information-energy trade-off and applies --max-mean-power-w, and the bad inputs exit 2 naming
// what is wrong.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_cli.hpp"

namespace standoff::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kPowered = std::string(STANDOFF_SOURCE_DIR) + "/examples/fig3_gvf_power.toml";
const std::string kPlain = std::string(STANDOFF_SOURCE_DIR) + "/examples/fig3_gvf.toml";
const std::string kSurvey =
    std::string(STANDOFF_SOURCE_DIR) + "/examples/recommend_survey_pair_power.toml";
const std::string kSmallGrid =
    " --horizon-s 120 --separations-deg 60 90 120 --standoff-factors 1 1.05 --threads 2 "
    "--no-plot --policies gvf gvf_rad info";

TEST(PowerCli, SimulateReportsTheFlightCostPerAircraft) {
  const auto dir = scratch_directory("power-simulate");
  const CliResult run = run_cli("simulate " + kPowered + " --out " + dir.string());
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("mean electrical power over 450 s (energy): aircraft 1 399 W "
                                    "(179.6 kJ), 2 390.8 W (175.8 kJ)"));
  const auto json = nlohmann::json::parse(read_text_file(dir / "run.json"));
  const auto& cost = json["summary"]["flight_cost"];
  ASSERT_EQ(cost.size(), 2u);
  for (const auto& aircraft : cost) {
    EXPECT_EQ(aircraft["duration_s"].get<double>(), 450.0);
    const double mean = aircraft["mean_power_w"].get<double>();
    EXPECT_NEAR(aircraft["energy_j"].get<double>() / 450.0, mean, 1e-12 * mean);
    // At least level flight at the slowest speed (15 m/s: 129.2 W thrust / 0.5 = 258.4 W), and
    // μ_gvf changes speed, so it pays for accelerating.
    EXPECT_GT(mean, 258.4);
    EXPECT_GT(aircraft["speed_effort_mps"].get<double>(), 0.0);
    EXPECT_GT(aircraft["acceleration_energy_j"].get<double>(), 0.0);
  }
  // The streamed run accumulates the same commands in the same order: the same numbers.
  const auto streamed_dir = scratch_directory("power-simulate-streamed");
  ASSERT_EQ(run_cli("simulate " + kPowered + " --out " + streamed_dir.string() + " --summary-only")
                .status,
            0);
  const auto streamed = nlohmann::json::parse(read_text_file(streamed_dir / "run.json"));
  EXPECT_EQ(streamed["summary"]["flight_cost"], cost);
}

TEST(PowerCli, WithoutAPowerModelOnlyTheEffortIsReportedAndSaysWhy) {
  const auto dir = scratch_directory("power-plain");
  const CliResult run = run_cli("simulate " + kPlain + " --out " + dir.string());
  ASSERT_EQ(run.status, 0);
  EXPECT_THAT(run.output, Not(HasSubstr("electrical power")));  // stdout as before
  const auto json = nlohmann::json::parse(read_text_file(dir / "run.json"));
  const auto& cost = json["summary"]["flight_cost"][0];
  EXPECT_FALSE(cost.contains("energy_j"));
  EXPECT_THAT(cost["power"].get<std::string>(), HasSubstr("no power model"));
  EXPECT_TRUE(cost.contains("turn_effort_rad2ps"));
  EXPECT_TRUE(cost.contains("max_speed_fraction"));
  EXPECT_FALSE(json["scenario"]["aircraft"][0].contains("power"));
}

TEST(PowerCli, APowerCapBelowLevelFlightOrWithoutAPowerModelIsAnInputError) {
  const auto dir = scratch_directory("power-cap-bad");
  // Level flight at 16 m/s (the survey pair's slowest speed, above the airframe's 12.6 m/s of
  // least power) needs (62.4 + 72.9) W / 0.5 = 270.6 W electrical.
  const CliResult low =
      run_cli("recommend " + kSurvey + " --out " + dir.string() + " --max-mean-power-w 200");
  EXPECT_EQ(low.status, 2) << low.output;
  EXPECT_THAT(low.output, HasSubstr("--max-mean-power-w = 200: below what level flight needs: "
                                    "aircraft[1] draws at least 270.6 W (straight and level at "
                                    "16 m/s"));
  const CliResult plain =
      run_cli("recommend " + kPlain + " --out " + dir.string() + " --max-mean-power-w 500");
  EXPECT_EQ(plain.status, 2) << plain.output;
  EXPECT_THAT(plain.output, HasSubstr("--max-mean-power-w = 500: needs a power model on every "
                                      "aircraft, and aircraft[1] has none"));
  const CliResult negative =
      run_cli("recommend " + kSurvey + " --out " + dir.string() + " --max-mean-power-w -5");
  EXPECT_EQ(negative.status, 2) << negative.output;
  EXPECT_THAT(negative.output, HasSubstr("--max-mean-power-w = -5: must be a power in watts > 0"));
}

TEST(PowerCli, RecommendPrintsTheTradeOffAndAppliesTheCap) {
  const auto dir = scratch_directory("power-recommend");
  const CliResult run = run_cli("recommend " + kSurvey + " --out " + dir.string() + kSmallGrid);
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("Trade-off, final_rho_max_m against the team's energy"));
  EXPECT_THAT(run.output, HasSubstr("energy_kJ"));
  auto table = read_csv(read_text_file(dir / "recommendation.csv"));
  ASSERT_EQ(table.count("pareto"), 1u);
  // The front by the definition: no admissible candidate is as good in both and better in one.
  const std::size_t rows = table["rank"].size();
  const auto number = [&](const char* column, std::size_t r) {
    return std::stod(table[column][r]);
  };
  std::vector<std::size_t> admissible;
  for (std::size_t r = 0; r < rows; ++r) {
    if (table["flyable"][r] == "yes" && table["status"][r] == "ok" &&
        number("respects_minimum", r) == 1.0 && number("sees_target", r) == 1.0)
      admissible.push_back(r);
  }
  ASSERT_GT(admissible.size(), 2u);
  double most = 0.0, least = INFINITY;
  for (const std::size_t r : admissible) {
    bool dominated = false;
    for (const std::size_t o : admissible) {
      const double v = number("worst_final_rho_max_m", r), e = number("worst_energy_j", r);
      const double vo = number("worst_final_rho_max_m", o), eo = number("worst_energy_j", o);
      dominated |= vo <= v && eo <= e && (vo < v || eo < e);
    }
    EXPECT_EQ(number("pareto", r) == 1.0, !dominated) << "row " << r;
    most = std::max(most, number("max_mean_power_w", r));
    least = std::min(least, number("max_mean_power_w", r));
  }
  // A cap between the least and the most hungry candidate excludes some, with the reason.
  const double cap = std::stod(std::to_string(0.5 * (least + most)));  // as passed
  const auto capped_dir = scratch_directory("power-recommend-capped");
  const CliResult capped = run_cli("recommend " + kSurvey + " --out " + capped_dir.string() +
                                   kSmallGrid + " --max-mean-power-w " + std::to_string(cap));
  ASSERT_EQ(capped.status, 0) << capped.output;
  table = read_csv(read_text_file(capped_dir / "recommendation.csv"));
  bool excluded = false;
  for (std::size_t r = 0; r < table["rank"].size(); ++r) {
    if (table["status"][r] != "ok") continue;
    EXPECT_EQ(number("within_power", r) == 1.0, number("max_mean_power_w", r) <= cap) << r;
    excluded |= number("within_power", r) == 0.0;
  }
  EXPECT_TRUE(excluded);
  // The recommendation (rank 1) is within the cap.
  EXPECT_LE(number("max_mean_power_w", 0), cap);
  const auto record = nlohmann::json::parse(read_text_file(capped_dir / "recommendation.json"));
  EXPECT_EQ(record["max_mean_power_w"].get<double>(), cap);
  EXPECT_LE(record["recommended"]["max_mean_power_w"].get<double>(), cap);
}

}  // namespace
}  // namespace standoff::testing
