// `standoff simulate` as a user meets it: warnings on stderr and in run.json, the per-aircraft
// range summary, refusing an --out folder with someone else's files, the orbit-start example.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_cli.hpp"

namespace standoff::testing {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::filesystem::path kExamples = std::filesystem::path(STANDOFF_SOURCE_DIR) / "examples";

std::filesystem::path write_variant(const std::filesystem::path& dir, const std::string& from,
                                    const std::string& to) {
  std::string text = read_text_file(kExamples / "fig3_gvf.toml");
  const auto at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  std::filesystem::create_directories(dir);
  const auto path = dir / "scenario.toml";
  std::ofstream(path) << text;
  return path;
}

TEST(SimulateUser, WarningGoesToStderrAndRunJson) {
  const auto dir = scratch_directory("warn");
  const auto scenario = write_variant(dir, "separation_deg = 90", "separation_deg = 1.5708");
  const auto result = run_cli("simulate " + scenario.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output,
              AllOf(HasSubstr("standoff: warning: "), HasSubstr("policy.separation_deg = 1.5708"),
                    HasSubstr("if you meant radians")));
  const auto run = nlohmann::json::parse(read_text_file(dir / "out" / "run.json"));
  ASSERT_TRUE(run["warnings"].is_array());
  ASSERT_GE(run["warnings"].size(), 1U);
  EXPECT_THAT(run["warnings"][0].get<std::string>(), HasSubstr("separation_deg = 1.5708"));
  std::filesystem::remove_all(dir);
}

TEST(SimulateUser, TwoAircraftAtOnePointWarn) {
  const auto dir = scratch_directory("one-point");
  const auto scenario = write_variant(dir, "position_m = [0, 300]", "position_m = [300, 0]");
  const auto result = run_cli("simulate " + scenario.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output, AllOf(HasSubstr("warning: "), HasSubstr("scenario.toml:"),
                                   HasSubstr("aircraft[2].position_m = [300, 0]")));
  std::filesystem::remove_all(dir);
}

TEST(SimulateUser, RunJsonHasMinAndMaxRangePerAircraftAndOnlyTheStandoffWarningForFig3) {
  const auto dir = scratch_directory("ranges");
  const auto result =
      run_cli("simulate " + (kExamples / "fig3_gvf.toml").string() + " --out " + dir.string());
  ASSERT_EQ(result.status, 0) << result.output;
  // Table 1's turn-limited loop dips 0.9 m inside r_des (299.1 m): inside by any amount is
  // inside (the definition recommend ranks by), so that is the one kind of warning.
  const auto run = nlohmann::json::parse(read_text_file(dir / "run.json"));
  const auto& summary = run["summary"];
  ASSERT_EQ(summary["min_range_m"].size(), 2U);
  ASSERT_EQ(summary["max_range_m"].size(), 2U);
  for (int i = 0; i < 2; ++i) {
    // Table 1's μ_gvf: both ranges within a metre of 300 m (299.1 m and 300.4 m).
    EXPECT_NEAR(summary["min_range_m"][i].get<double>(), 300.0, 1.0);
    EXPECT_NEAR(summary["max_range_m"][i].get<double>(), 300.0, 1.0);
  }
  for (const auto& warning : run["warnings"]) {
    EXPECT_THAT(warning.get<std::string>(), HasSubstr("m inside the minimum standoff 300 m"));
  }
  EXPECT_FALSE(run["warnings"].empty());
  std::filesystem::remove_all(dir);
}

TEST(SimulateUser, ComingInsideTheStandoffWarnsWithHowMuchAndWhen) {
  // Started 100 m inside the circle, the aircraft spiral out: a run that measured closer than
  // r_min.
  const auto dir = scratch_directory("inside");
  const auto scenario = write_variant(dir, "position_m = [300, 0]", "position_m = [200, 0]");
  const auto result = run_cli("simulate " + scenario.string() + " --out " + (dir / "out").string());
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output,
              AllOf(HasSubstr("warning: aircraft[1] came"),
                    HasSubstr("m inside the minimum standoff 300 m"), HasSubstr("at t = 0 s")));
  const auto run = nlohmann::json::parse(read_text_file(dir / "out" / "run.json"));
  EXPECT_THAT(run["warnings"].dump(), HasSubstr("aircraft[1] came"));
  EXPECT_NEAR(run["summary"]["min_range_m"][0].get<double>(), 200.0, 1e-9);
  std::filesystem::remove_all(dir);
}

TEST(SimulateUser, RefusesAFolderWithOtherFilesUnlessForced) {
  const auto dir = scratch_directory("foreign");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "notes.txt") << "mine\n";
  const std::string command =
      "simulate " + (kExamples / "fig3_gvf.toml").string() + " --out " + dir.string();
  const auto refused = run_cli(command);
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_EQ(count_lines(refused.output), 1) << refused.output;
  EXPECT_THAT(refused.output, AllOf(HasSubstr("--out = " + dir.string()), HasSubstr("'notes.txt'"),
                                    HasSubstr("--force")));
  EXPECT_FALSE(std::filesystem::exists(dir / "run.json"));
  const auto forced = run_cli(command + " --force");
  EXPECT_EQ(forced.status, 0) << forced.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "run.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "notes.txt"));
  // A folder holding only an earlier run's files is ours: rerun without --force.
  const auto again = run_cli("simulate " + (kExamples / "fig3_rad.toml").string() + " --out " +
                             (dir / "again").string());
  ASSERT_EQ(again.status, 0) << again.output;
  const auto rerun = run_cli("simulate " + (kExamples / "fig3_gvf.toml").string() + " --out " +
                             (dir / "again").string());
  EXPECT_EQ(rerun.status, 0) << rerun.output;
  std::filesystem::remove_all(dir);
}

TEST(SimulateUser, ImpossibleInputsExit2WithOneLine) {
  struct Case {
    const char* from;
    const char* to;
    const char* message;
  };
  for (const Case& bad : {
           Case{"turn_rate_limit_radps = 0.2", "turn_rate_limit_radps = 11.5", "looks like deg/s"},
           Case{"heading_rad = 1.05", "heading_rad = 60", "looks like degrees"},
           Case{"velocity_mps = [10, 0]", "velocity_mps = [22, 0]",
                "aircraft[1].nominal_speed_mps = 20"},
           Case{"standoff_m = 300", "standoff_m = 100", "policy.standoff_m = 100"},
       }) {
    const auto dir = scratch_directory("impossible");
    const auto scenario = write_variant(dir, bad.from, bad.to);
    const auto result =
        run_cli("simulate " + scenario.string() + " --out " + (dir / "out").string());
    EXPECT_EQ(result.status, 2) << bad.to << ": " << result.output;
    EXPECT_EQ(count_lines(result.output), 1) << result.output;
    EXPECT_THAT(result.output, AllOf(HasSubstr("scenario.toml:"), HasSubstr(bad.message)))
        << bad.to;
    std::filesystem::remove_all(dir);
  }
}

TEST(SimulateUser, OrbitStartExampleRuns) {
  const auto dir = scratch_directory("orbit-start");
  const auto result = run_cli("simulate " + (kExamples / "orbit_start_wind_gvf.toml").string() +
                              " --out " + dir.string());
  ASSERT_EQ(result.status, 0) << result.output;
  const auto run = nlohmann::json::parse(read_text_file(dir / "run.json"));
  // The resolved start and wind are what run.json holds (so it reproduces the run).
  EXPECT_TRUE(run["scenario"]["aircraft"][0].contains("position_m"));
  EXPECT_TRUE(run["scenario"]["aircraft"][0].contains("heading_rad"));
  EXPECT_TRUE(run["scenario"]["wind"].contains("velocity_mps"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace standoff::testing
