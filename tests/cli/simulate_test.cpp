// End-to-end tests of `standoff simulate` through the built executable: outputs, and one clear
// line with exit status 2 for every bad scenario file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_cli.hpp"
#include "standoff/paper/artifacts.hpp"

namespace standoff::testing {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kExamples = std::filesystem::path(STANDOFF_SOURCE_DIR) / "examples";

std::string header(const std::string& csv) { return csv.substr(0, csv.find('\n')); }

TEST(SimulateCli, WritesTrajectoryInformationAndRunRecord) {
  const auto dir = scratch_directory("simulate");
  const auto result =
      run_cli("simulate " + (kExamples / "fig3_gvf.toml").string() + " --out " + dir.string());
  ASSERT_EQ(result.status, 0) << result.output;
  const std::string trajectory = read_text_file(dir / "trajectory.csv");
  EXPECT_EQ(header(trajectory),
            "k,t_s,x1_m,y1_m,psi1_rad,speed1_mps,turn_rate1_radps,placed1,x2_m,y2_m,psi2_rad,"
            "speed2_mps,turn_rate2_radps,placed2,target_x_m,target_y_m,r1_m,theta1_rad,r2_m,"
            "theta2_rad,gamma_rad,slant_range1_m,measured1,slant_range2_m,measured2");
  EXPECT_EQ(count_lines(trajectory), 1 + 451);  // rows k = 0..450
  const std::string information = read_text_file(dir / "information.csv");
  EXPECT_EQ(header(information),
            "k,t_s,t_hat,log_det_J,eta_hat,rho_max_m,a_position_m2,a_velocity_m2ps2,e_velocity_mps,"
            "p_xx_m2,p_xy_m2,p_yy_m2");
  EXPECT_EQ(count_lines(information), 1 + 450);  // epochs k = 1..450
  const auto run = nlohmann::json::parse(read_text_file(dir / "run.json"));
  EXPECT_NEAR(run["sigma_hat"].get<double>(), 0.1, 1e-3);  // 300 m · 1° / 52.35 m
  EXPECT_EQ(run["summary"]["placed_steps"], 0);            // μ_gvf respects the limits
  EXPECT_NEAR(run["summary"]["min_gamma_deg"].get<double>(),  // Table 1, as printed
              paper::paper_facts().at("table1").at("rows").at("gvf").at("min_gamma_deg").get<double>(),
              1.0);
  EXPECT_TRUE(run["scenario"].contains("policy"));
  EXPECT_TRUE(run.contains("standoff_version"));
  std::filesystem::remove_all(dir);
}

TEST(SimulateCli, RadMarksPlacedSteps) {
  const auto dir = scratch_directory("simulate-rad");
  const auto result =
      run_cli("simulate " + (kExamples / "fig3_rad.toml").string() + " --out " + dir.string());
  ASSERT_EQ(result.status, 0) << result.output;
  const auto run = nlohmann::json::parse(read_text_file(dir / "run.json"));
  EXPECT_GT(run["summary"]["placed_steps"].get<int>(), 0);
  std::filesystem::remove_all(dir);
}

struct BadScenario {
  const char* name;
  const char* from;  // text in fig3_gvf.toml to replace ("" = append `to`)
  const char* to;
  const char* message;  // expected in the one line
};

class SimulateCliBadScenario : public ::testing::TestWithParam<BadScenario> {};

TEST_P(SimulateCliBadScenario, OneLineExit2AndNoOutput) {
  const BadScenario& bad = GetParam();
  std::string text = read_text_file(kExamples / "fig3_gvf.toml");
  if (std::string(bad.from).empty()) {
    text += bad.to;
  } else {
    const auto at = text.find(bad.from);
    ASSERT_NE(at, std::string::npos) << bad.from;
    text.replace(at, std::string(bad.from).size(), bad.to);
  }
  const auto dir = scratch_directory(std::string("bad-") + bad.name);
  std::filesystem::create_directories(dir);
  const auto scenario = dir / "scenario.toml";
  std::ofstream(scenario) << text;
  const auto out = dir / "out";
  const auto result = run_cli("simulate " + scenario.string() + " --out " + out.string());
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_EQ(count_lines(result.output), 1) << result.output;
  EXPECT_THAT(result.output, HasSubstr(bad.message));
  EXPECT_FALSE(std::filesystem::exists(out / "run.json"));
  EXPECT_FALSE(std::filesystem::exists(out / "trajectory.csv"));
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    EveryKind, SimulateCliBadScenario,
    ::testing::Values(
        BadScenario{"wrong_type", "steps = 450", "steps = \"many\"", "time.steps"},
        BadScenario{"missing_key", "standoff_m = 300", "", "policy.standoff_m"},
        BadScenario{"nan", "range_sigma_m = 52.35", "range_sigma_m = nan", "sensor.range_sigma_m"},
        BadScenario{"zero_step", "step_s = 1.0", "step_s = 0.0", "time.step_s"},
        BadScenario{"negative_standoff", "standoff_m = 300", "standoff_m = -300",
                    "policy.standoff_m"},
        BadScenario{"unknown_key", "phase_gain = 0.01275", "phase_gian = 0.01275", "phase_gain"},
        BadScenario{"unknown_policy", "name = \"gvf\"", "name = \"fast\"", "policy.name"},
        BadScenario{"broken_toml", "[policy]", "[policy", "scenario.toml:"},
        BadScenario{"outrun", "velocity_mps = [10, 0]", "velocity_mps = [30, 0]",
                    "target.velocity_mps"}),
    [](const ::testing::TestParamInfo<BadScenario>& param_info) {
      return std::string(param_info.param.name);
    });

TEST(SimulateCli, NoAircraftIsRejected) {
  const auto dir = scratch_directory("no-aircraft");
  std::filesystem::create_directories(dir);
  std::string text = read_text_file(kExamples / "fig3_gvf.toml");
  // Drop everything from the first [[aircraft]] to [policy].
  const auto first = text.find("[[aircraft]]");
  const auto policy = text.find("[policy]");
  ASSERT_NE(first, std::string::npos);
  text.erase(first, policy - first);
  std::ofstream(dir / "scenario.toml") << text;
  const auto result =
      run_cli("simulate " + (dir / "scenario.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(result.status, 2);
  EXPECT_EQ(count_lines(result.output), 1) << result.output;
  EXPECT_THAT(result.output, HasSubstr("aircraft"));
  std::filesystem::remove_all(dir);
}

TEST(SimulateCli, MissingFileIsRejected) {
  const auto result = run_cli("simulate /nonexistent/scenario.toml --out /tmp/standoff-never");
  EXPECT_EQ(result.status, 2);
  EXPECT_EQ(count_lines(result.output), 1) << result.output;
  EXPECT_THAT(result.output, HasSubstr("/nonexistent/scenario.toml"));
}

}  // namespace
}  // namespace standoff::testing
