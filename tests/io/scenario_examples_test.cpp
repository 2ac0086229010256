// Every examples/*.toml parses and validates; the Fig. 3 / Table 1 files are copies of the
// paper module's scenario (Sec. II, text before Table 1; Sec. V.B for the sensor and prior).
// scenario_to_toml (the explorer's "Download scenario") writes a file that the reader turns
// back into the same scenario: compared exactly with the resolved tree of the original, for
// every example and for the values a text format can lose (inf, ulps, integers).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "standoff/io/scenario_file.hpp"
#include "standoff/simulation.hpp"
#include "standoff/paper/artifacts.hpp"

namespace standoff {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::filesystem::path examples = std::filesystem::path(STANDOFF_SOURCE_DIR) / "examples";

std::vector<std::filesystem::path> example_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(examples)) {
    // sweep_*.toml are sweep specs (tests/studies/sweep_spec_test.cpp checks them).
    const bool sweep_spec = entry.path().filename().string().rfind("sweep_", 0) == 0;
    if (entry.path().extension() == ".toml" && !sweep_spec) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ScenarioExamples, EveryExampleParses) {
  const std::vector<std::filesystem::path> files = example_files();
  EXPECT_GE(files.size(), 6u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    EXPECT_NO_THROW(load_scenario(file));
  }
}

// examples/fig3_<policy>.toml are user-facing copies of the one definition of the Fig. 3 /
// Table 1 scenario, paper::fig3_scenario(): every resolved value (defaults filled in) agrees.
TEST(ScenarioExamples, Fig3FilesAreThePaperModulesScenario) {
  for (const char* policy : {"gvf", "rad", "gvf_rad", "ideal"}) {
    SCOPED_TRACE(policy);
    const Scenario scenario = load_scenario(examples / (std::string("fig3_") + policy + ".toml"));
    EXPECT_EQ(scenario_to_json(scenario), scenario_to_json(paper::fig3_scenario(policy)));
  }
  // The comparison sees a change of one value.
  Scenario moved = paper::fig3_scenario("gvf");
  moved.aircraft[1].heading_rad = 3.1416;
  EXPECT_NE(scenario_to_json(load_scenario(examples / "fig3_gvf.toml")), scenario_to_json(moved));
}

TEST(ScenarioExamples, WindAndBearingsOnlyExamplesSayWhatTheyAreNamedFor) {
  const Scenario wind = load_scenario(examples / "wind_gvf.toml");
  EXPECT_EQ(wind.target.velocity_mps, Eigen::Vector2d::Zero());
  EXPECT_EQ(wind.wind_velocity_mps.norm(), 5.0);
  EXPECT_EQ(wind.estimation.target_model, TargetModel::static_position);
  const Scenario bearings = load_scenario(examples / "bearings_only_gvf.toml");
  EXPECT_EQ(bearings.sensor.range_sigma_m, std::numeric_limits<double>::infinity());
}

// ---- scenario_to_toml ------------------------------------------------------------------------

TEST(ScenarioToToml, EveryExampleReadsBackToTheSameResolvedScenario) {
  const std::vector<std::filesystem::path> files = example_files();
  ASSERT_GE(files.size(), 6u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const Scenario original = load_scenario(file);
    const std::string text = scenario_to_toml(original);
    const Scenario back = parse_scenario_toml(text, "written.toml");
    // Exact: every number is written shortest round-trip and read back to the same double.
    EXPECT_EQ(scenario_to_json(back), scenario_to_json(original)) << text;
  }
}

TEST(ScenarioToToml, KeepsInfinityUlpsAndIntegers) {
  Scenario scenario = load_scenario(examples / "fig3_gvf.toml");
  scenario.sensor.range_sigma_m = std::numeric_limits<double>::infinity();
  scenario.policy.standoff_m = std::nextafter(300.0, 400.0);  // one ulp above 300
  scenario.aircraft[0].heading_rad = 0.1 + 0.2;               // 0.30000000000000004
  scenario.time.steps = 1234;
  const std::string text = scenario_to_toml(scenario);
  EXPECT_THAT(text, HasSubstr("range_sigma_m = inf"));
  EXPECT_THAT(text, HasSubstr("steps = 1234\n"));  // an integer, not 1234.0
  const Scenario back = parse_scenario_toml(text);
  EXPECT_EQ(back.sensor.range_sigma_m, std::numeric_limits<double>::infinity());
  EXPECT_EQ(back.policy.standoff_m, std::nextafter(300.0, 400.0));
  EXPECT_EQ(back.aircraft[0].heading_rad, 0.1 + 0.2);
  EXPECT_EQ(back.time.steps, 1234);
}

TEST(ScenarioToToml, WritesTheHeaderAsCommentsAndOneTablePerAircraft) {
  const Scenario scenario = load_scenario(examples / "fig3_gvf.toml");
  const std::string text = scenario_to_toml(scenario, "first line\n\nthird line");
  EXPECT_THAT(text, StartsWith("# first line\n#\n# third line\n\n"));
  std::size_t tables = 0;
  for (std::size_t at = text.find("[[aircraft]]"); at != std::string::npos;
       at = text.find("[[aircraft]]", at + 1)) {
    ++tables;
  }
  EXPECT_EQ(tables, 2u);
  EXPECT_THAT(scenario_to_toml(scenario), StartsWith("["));  // no header: no comment lines
}

TEST(ScenarioToToml, TheWrittenFileReproducesTheRun) {
  // The run of the written file against the run of the original: the same doubles in, so the
  // same trajectory and bound out, bit for bit.
  const Scenario original = load_scenario(examples / "orbit_start_wind_gvf.toml");
  const Scenario back = parse_scenario_toml(scenario_to_toml(original));
  const RunSummary a = simulate_summary(original);
  const RunSummary b = simulate_summary(back);
  EXPECT_EQ(a.final_eta_hat, b.final_eta_hat);
  EXPECT_EQ(a.final_criteria.rho_max_m, b.final_criteria.rho_max_m);
}

}  // namespace
}  // namespace standoff
