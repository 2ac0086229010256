// Every examples/*.toml parses and validates; the Fig. 3 / Table 1 files are copies of the
// paper module's scenario (Sec. II, text before Table 1; Sec. V.B for the sensor and prior).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "standoff/io/scenario_file.hpp"
#include "standoff/paper/artifacts.hpp"

namespace standoff {
namespace {

const std::filesystem::path examples = std::filesystem::path(STANDOFF_SOURCE_DIR) / "examples";

std::vector<std::filesystem::path> example_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(examples)) {
    if (entry.path().extension() == ".toml") files.push_back(entry.path());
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

}  // namespace
}  // namespace standoff
