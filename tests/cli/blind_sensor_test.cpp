// A sensor that does not see the target, as a user meets it in every command (issue 22): the
// camera pair of examples/camera_pair.toml with its max range below the slant range (600 m
// altitude, 400 m standoff: the slant range is above 700 m) measures nothing. simulate (stored
// and streamed) and montecarlo warn on stderr and in run.json, recommend refuses with one line
// and exit 2; and montecarlo's default start and its divergence warning.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_cli.hpp"

namespace standoff::testing {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

const std::filesystem::path kExamples = std::filesystem::path(STANDOFF_SOURCE_DIR) / "examples";

std::filesystem::path camera_pair(const std::filesystem::path& dir, const std::string& max_range) {
  std::string text = read_text_file(kExamples / "camera_pair.toml");
  const std::string from = "max_range_m = 1500";
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos);
  if (at != std::string::npos) text.replace(at, from.size(), "max_range_m = " + max_range);
  std::filesystem::create_directories(dir);
  const auto path = dir / "scenario.toml";
  std::ofstream(path) << text;
  return path;
}

nlohmann::json read_json(const std::filesystem::path& path) {
  return nlohmann::json::parse(read_text_file(path));
}

TEST(BlindSensor, SimulateWarnsOnStderrAndInRunJsonStoredAndStreamed) {
  const auto dir = scratch_directory("blind-simulate");
  const auto scenario = camera_pair(dir, "400");
  const auto stored = run_cli("simulate " + scenario.string() + " --out " + (dir / "a").string());
  ASSERT_EQ(stored.status, 0) << stored.output;
  EXPECT_THAT(stored.output,
              AllOf(HasSubstr("warning: aircraft[1] measured the target at 0 % of the 300 epochs "
                              "(0 of 300): lost 300 to the max range (slant range > "
                              "sensor.max_range_m = 400 m)"),
                    HasSubstr("warning: aircraft[2] measured the target at 0 %"),
                    HasSubstr("warning: no aircraft had the target in view at any of the 300 "
                              "epochs: the team measured nothing and the bound is the prior "
                              "alone")));
  const auto run = read_json(dir / "a" / "run.json");
  EXPECT_THAT(run["warnings"].dump(), HasSubstr("the bound is the prior alone"));
  EXPECT_EQ(run["summary"]["measured_fraction"], nlohmann::json({0.0, 0.0}));
  const auto& visibility = run["summary"]["visibility"];
  EXPECT_EQ(visibility["epochs"], 300);
  EXPECT_EQ(visibility["team_measured_fraction"], 0.0);
  EXPECT_EQ(visibility["aircraft"][0]["beyond_max_range_epochs"], 300);
  EXPECT_EQ(visibility["aircraft"][1]["in_view_epochs"], 0);

  const auto streamed = run_cli("simulate " + scenario.string() + " --summary-only --out " +
                                (dir / "b").string());
  ASSERT_EQ(streamed.status, 0) << streamed.output;
  const auto summary = read_json(dir / "b" / "run.json");
  // The same visibility warnings and numbers, streamed or stored (the standoff warnings of the
  // two differ in their words: the streamed one has no row number).
  const auto visibility_warnings = [](const nlohmann::json& warnings) {
    std::vector<std::string> kept;
    for (const auto& warning : warnings) {
      const std::string text = warning.get<std::string>();
      if (text.find("target") != std::string::npos) kept.push_back(text);
    }
    return kept;
  };
  EXPECT_EQ(visibility_warnings(summary["warnings"]).size(), 3U);
  EXPECT_EQ(visibility_warnings(summary["warnings"]), visibility_warnings(run["warnings"]));
  EXPECT_EQ(summary["summary"]["visibility"], visibility);
  EXPECT_EQ(summary["summary"]["measured_fraction"], run["summary"]["measured_fraction"]);
  std::filesystem::remove_all(dir);
}

TEST(BlindSensor, ASensorThatSeesEveryEpochGivesNoVisibilityWarning) {
  const auto dir = scratch_directory("seeing-simulate");
  const auto result = run_cli("simulate " + (kExamples / "camera_pair.toml").string() +
                              " --out " + dir.string());
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output, Not(HasSubstr("the target at")));
  const auto run = read_json(dir / "run.json");
  EXPECT_EQ(run["summary"]["visibility"]["team_measured_fraction"], 1.0);
  std::filesystem::remove_all(dir);
}

TEST(BlindSensor, MonteCarloWarnsAndRecordsTheVisibilityAndStartsFromTheMeasurements) {
  const auto dir = scratch_directory("blind-montecarlo");
  const auto scenario = camera_pair(dir, "400");
  const auto result = run_cli("montecarlo " + scenario.string() + " --runs 4 --seed 1 --out " +
                              (dir / "mc").string());
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("warning: no aircraft had the target in view"));
  const auto run = read_json(dir / "mc" / "run.json");
  EXPECT_THAT(run["warnings"].dump(), HasSubstr("the bound is the prior alone"));
  EXPECT_EQ(run["measured_fraction"], nlohmann::json({0.0, 0.0}));
  EXPECT_EQ(run["visibility"]["aircraft"][0]["beyond_max_range_epochs"], 300);
  EXPECT_EQ(run["estimator"]["init"], "measurements");  // the default start
  std::filesystem::remove_all(dir);
}

// The trial: the prior-drawn start on the camera pair diverges in most runs; the
// warning says how many and what to try. The default start (the first fixes) does not warn.
TEST(MonteCarloStart, ManyDivergedRunsPrintOneLineWithTheCountAndWhatToTry) {
  const auto dir = scratch_directory("diverged");
  const std::string scenario = (kExamples / "camera_pair.toml").string();
  const auto prior = run_cli("montecarlo " + scenario + " --runs 40 --seed 1 --init prior --out " +
                             (dir / "prior").string());
  ASSERT_EQ(prior.status, 0) << prior.output;
  EXPECT_THAT(prior.output,
              AllOf(HasSubstr("warning: "), HasSubstr(" of 40 runs ("),
                    HasSubstr("diverged (position error > 5 sqrt(trace CRLB) at the last epoch"),
                    HasSubstr("try --init measurements")));
  const auto run = read_json(dir / "prior" / "run.json");
  const long long diverged = run["totals"]["runs_diverged_final"].get<long long>();
  EXPECT_GT(diverged, 4);  // more than 10 %: the condition of the warning
  EXPECT_THAT(run["warnings"].dump(),
              HasSubstr(std::to_string(diverged) + " of 40 runs"));

  const auto fixes = run_cli("montecarlo " + scenario + " --runs 40 --seed 1 --out " +
                             (dir / "fixes").string());
  ASSERT_EQ(fixes.status, 0) << fixes.output;
  EXPECT_THAT(fixes.output, Not(HasSubstr("warning:")));
  EXPECT_EQ(read_json(dir / "fixes" / "run.json")["warnings"], nlohmann::json::array());
  std::filesystem::remove_all(dir);
}

const std::string kOneCandidate =
    " --policies gvf --separations-deg 90 --standoff-factors 1 1.1 --no-plot --threads 2";

TEST(BlindSensor, RecommendSaysInOneLineThatNoCandidateSeesTheTargetAndExits2) {
  const auto dir = scratch_directory("blind-recommend");
  const auto scenario = camera_pair(dir, "400");
  const auto result =
      run_cli("recommend " + scenario.string() + " --out " + (dir / "rec").string() +
              kOneCandidate);
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_THAT(result.output, HasSubstr("No candidate sees the target: in the best of them an "
                                       "aircraft has it in view at only 0 % of the epochs"));
  // One line says it (before it, only the sweep's progress; no ranked table).
  int lines = 0;
  std::istringstream output(result.output);
  for (std::string line; std::getline(output, line);) {
    if (line.rfind("standoff: sweep: ", 0) != 0) ++lines;
  }
  EXPECT_EQ(lines, 1) << result.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "rec" / "recommended.toml"));
  std::filesystem::remove_all(dir);
}

TEST(RecommendCliVisibility, AMinMeasuredFractionOutsideZeroToOneIsRefused) {
  const auto dir = scratch_directory("bad-fraction");
  for (const std::string bad : {"1.5", "-0.1", "nan"}) {
    const auto result =
        run_cli("recommend " + (kExamples / "camera_pair.toml").string() + " --out " +
                (dir / "rec").string() + kOneCandidate + " --min-measured-fraction " + bad);
    EXPECT_EQ(result.status, 2) << bad << ": " << result.output;
    EXPECT_THAT(result.output, AllOf(HasSubstr("--min-measured-fraction"),
                                     HasSubstr("must be a fraction in [0, 1]")))
        << bad;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace standoff::testing
