// The designer's question of examples/camera_pair.toml answered in three commands, as the README
// shows it: scenario → `standoff recommend` → `standoff simulate recommended.toml --plot`, the
// simulated number equal to the recommended one; and the broken or silent steps of that path
// (a --vary key that cannot be varied, a run just inside the minimum standoff, montecarlo
// --force).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_cli.hpp"

namespace standoff::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kCamera = std::string(STANDOFF_SOURCE_DIR) + "/examples/camera_pair.toml";

// The smallest value of a numeric column of a CSV without quoted fields.
double column_minimum(const std::string& csv, const std::string& name) {
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  std::istringstream header(line);
  int index = -1, i = 0;
  for (std::string field; std::getline(header, field, ','); ++i) {
    if (field == name) index = i;
  }
  EXPECT_GE(index, 0) << name;
  double smallest = INFINITY;
  while (std::getline(lines, line)) {
    std::istringstream row(line);
    std::string field;
    for (int j = 0; j <= index; ++j) std::getline(row, field, ',');
    smallest = std::min(smallest, std::stod(field));
  }
  return smallest;
}

TEST(DesignerPath, RecommendThenSimulateTheRecommendedFileGivesTheRecommendedNumber) {
  const auto dir = scratch_directory("designer");
  const bool with_python = std::filesystem::is_directory(
      std::filesystem::path(STANDOFF_BINARY_DIR) / "python" / "standoff");
  // The default grid (every policy, info included), as a user runs it.
  const CliResult recommend = run_cli("recommend " + kCamera + " --out " + (dir / "rec").string() +
                                      " --threads 2" + (with_python ? "" : " --no-plot"));
  ASSERT_EQ(recommend.status, 0) << recommend.output;
  EXPECT_THAT(recommend.output, HasSubstr("within 2 % of the best"));
  const auto record = nlohmann::json::parse(read_text_file(dir / "rec" / "recommendation.json"));
  const auto& best = record.at("recommended");
  ASSERT_FALSE(best.is_null()) << recommend.output;
  ASSERT_TRUE(std::filesystem::exists(dir / "rec" / "recommended.toml"));
  const std::string chosen = read_text_file(dir / "rec" / "recommended.toml");
  EXPECT_THAT(chosen, HasSubstr("name = \"" + best.at("policy").get<std::string>() + "\""));
  EXPECT_THAT(chosen, HasSubstr("course_deg = 45"));  // the user's own keys are kept
  EXPECT_THAT(chosen, HasSubstr("on_orbit = true"));

  const CliResult simulate =
      run_cli("simulate " + (dir / "rec" / "recommended.toml").string() + " --out " +
              (dir / "run").string() + (with_python ? " --plot" : ""));
  ASSERT_EQ(simulate.status, 0) << simulate.output;
  const auto run = nlohmann::json::parse(read_text_file(dir / "run" / "run.json"));
  // The same case, flown again: the same double.
  EXPECT_EQ(run.at("summary").at("final_rho_max_m").get<double>(), best.at("value").get<double>());
  // The headline, and no warning: the recommendation respects the user's 400 m.
  EXPECT_THAT(simulate.output, HasSubstr("rho_max"));
  EXPECT_THAT(simulate.output, HasSubstr("CEP"));
  EXPECT_THAT(simulate.output, HasSubstr("eta_hat"));
  EXPECT_THAT(simulate.output, HasSubstr("in view"));
  EXPECT_THAT(simulate.output, Not(HasSubstr("warning")));
  EXPECT_EQ(run.at("summary").at("minimum_standoff_m").get<double>(), 400.0);
  EXPECT_EQ(std::filesystem::exists(dir / "run" / "run.png"), with_python);
  std::filesystem::remove_all(dir);
}

TEST(DesignerPath, AVectorKeyIsRefusedBeforeAnyCaseRuns) {
  const auto dir = scratch_directory("designer-vary");
  const CliResult run = run_cli("recommend " + kCamera + " --out " + dir.string() +
                                " --vary target.velocity_mps=0:5 --no-plot");
  EXPECT_EQ(run.status, 2) << run.output;
  EXPECT_EQ(count_lines(run.output), 1) << run.output;
  EXPECT_THAT(run.output, HasSubstr("target.speed_mps"));
  EXPECT_THAT(run.output, Not(HasSubstr("Traceback")));
  EXPECT_FALSE(std::filesystem::exists(dir / "sweep"));
  std::filesystem::remove_all(dir);
}

// The camera pair under gvf at exactly 400 m: the turn-limited loop dips a fraction of a metre
// inside. Reference: the ranges of its own trajectory.csv.
TEST(DesignerPath, ARunJustInsideTheMinimumStandoffWarns) {
  const auto dir = scratch_directory("designer-inside");
  const CliResult run = run_cli("simulate " + kCamera + " --out " + dir.string());
  ASSERT_EQ(run.status, 0) << run.output;
  const std::string trajectory = read_text_file(dir / "trajectory.csv");
  const double closest =
      std::min(column_minimum(trajectory, "r1_m"), column_minimum(trajectory, "r2_m"));
  ASSERT_LT(closest, 400.0);
  ASSERT_GT(closest, 399.0);  // less than the 1 m the warning used to allow
  EXPECT_THAT(run.output, HasSubstr("inside the minimum standoff 400 m"));
  const auto record = nlohmann::json::parse(read_text_file(dir / "run.json"));
  EXPECT_FALSE(record.at("warnings").empty());
  std::filesystem::remove_all(dir);
}

TEST(DesignerPath, MontecarloRefusesAForeignFolderUnlessForced) {
  const auto dir = scratch_directory("designer-mc");
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "notes.txt") << "mine\n"; }
  const std::string command =
      "montecarlo " + kCamera + " --runs 2 --seed 1 --out " + dir.string();
  const CliResult refused = run_cli(command);
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_THAT(refused.output, HasSubstr("holds a file that standoff montecarlo did not write"));
  EXPECT_THAT(refused.output, HasSubstr("--force"));
  const CliResult forced = run_cli(command + " --force");
  EXPECT_EQ(forced.status, 0) << forced.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "notes.txt"));
  EXPECT_TRUE(std::filesystem::exists(dir / "run.json"));
  // Only its own files left: no --force needed to run again there.
  std::filesystem::remove(dir / "notes.txt");
  EXPECT_EQ(run_cli(command).status, 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace standoff::testing
