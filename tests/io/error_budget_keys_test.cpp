// The error-budget keys of scenario files (docs/error-budget.md): the values land in
// Scenario::nuisance in the model's units, every bad value gets the one-line located message
// naming the key, the value and what is allowed, unit slips warn, and the resolved scenario
// writes them back.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "standoff/error.hpp"
#include "standoff/io/scenario_file.hpp"

namespace standoff {
namespace {

using ::testing::HasSubstr;

constexpr const char* kBase = R"(
[time]
step_s = 1.0
steps = 20
[target]
position_m = [0, 0]
velocity_mps = [5, 0]
[[aircraft]]
position_m = [300, 0]
heading_rad = 1.05
altitude_m = 400
FIRST
[[aircraft]]
position_m = [0, 300]
heading_rad = 3.14
altitude_m = 400
SECOND
[policy]
name = "gvf"
standoff_m = 300
separation_deg = 90
[sensor]
range_sigma_m = 20
bearing_sigma_deg = 1.0
elevation_sigma_deg = 1.0
SENSOR
)";

std::string scenario(const std::string& sensor, const std::string& first = "",
                     const std::string& second = "") {
  std::string text = kBase;
  text.replace(text.find("FIRST"), 5, first);
  text.replace(text.find("SECOND"), 6, second);
  text.replace(text.find("SENSOR"), 6, sensor);
  return text;
}

std::string message_of(const std::string& text) {
  try {
    parse_scenario_toml(text, "s.toml");
  } catch (const Error& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(ErrorBudgetKeys, ReadIntoTheNuisanceModelInItsUnits) {
  const Scenario s = parse_scenario_toml(
      scenario("range_bias_sigma_m = 2\nbearing_bias_sigma_deg = 0.5\nelevation_bias_sigma_rad "
               "= 0.01",
               "navigation_sigma_m = [3, 5]",
               "navigation_sigma_m = [1, 2]\nnavigation_correlation_time_s = 60"),
      "s.toml");
  EXPECT_EQ(s.nuisance.bias_sigma[0], 2.0);
  EXPECT_DOUBLE_EQ(s.nuisance.bias_sigma[1], 0.5 * std::numbers::pi / 180.0);
  EXPECT_EQ(s.nuisance.bias_sigma[2], 0.01);
  EXPECT_EQ(s.nuisance.bias_sigma[3], 0.0);
  ASSERT_EQ(s.nuisance.navigation.size(), 2u);
  EXPECT_EQ(s.nuisance.navigation[0].horizontal_sigma_m, 3.0);
  EXPECT_EQ(s.nuisance.navigation[0].vertical_sigma_m, 5.0);
  EXPECT_TRUE(std::isinf(s.nuisance.navigation[0].correlation_time_s));
  EXPECT_EQ(s.nuisance.navigation[1].correlation_time_s, 60.0);
  EXPECT_FALSE(s.nuisance.empty());
}

TEST(ErrorBudgetKeys, OneAircraftWithANavigationErrorGivesTheOthersNone) {
  const Scenario s = parse_scenario_toml(scenario("", "", "navigation_sigma_m = [2, 0]"), "s.toml");
  ASSERT_EQ(s.nuisance.navigation.size(), 2u);
  EXPECT_FALSE(s.nuisance.navigation[0].active());
  EXPECT_EQ(s.nuisance.navigation[1].horizontal_sigma_m, 2.0);
}

TEST(ErrorBudgetKeys, AbsentKeysAreTheIdealTeam) {
  EXPECT_TRUE(parse_scenario_toml(scenario(""), "s.toml").nuisance.empty());
  // Zero is allowed and means none.
  EXPECT_TRUE(
      parse_scenario_toml(scenario("bearing_bias_sigma_deg = 0", "navigation_sigma_m = [0, 0]"),
                          "s.toml")
          .nuisance.empty());
}

struct BadKey {
  const char* name;
  std::string sensor, first;
  std::vector<std::string> expected;
};

class ErrorBudgetBadKeys : public ::testing::TestWithParam<BadKey> {};

TEST_P(ErrorBudgetBadKeys, BadValueIsOneLocatedLineNamingKeyValueAndRule) {
  const BadKey& bad = GetParam();
  const std::string message = message_of(scenario(bad.sensor, bad.first));
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_THAT(message, ::testing::StartsWith("s.toml:")) << message;
  for (const std::string& part : bad.expected) EXPECT_THAT(message, HasSubstr(part));
}

INSTANTIATE_TEST_SUITE_P(
    Scenario, ErrorBudgetBadKeys,
    ::testing::Values(
        BadKey{"negative_bias", "bearing_bias_sigma_deg = -0.5", "",
               {"sensor.bearing_bias_sigma_deg = -0.5", ">= 0"}},
        BadKey{"nan_bias", "range_bias_sigma_m = nan", "", {"sensor.range_bias_sigma_m = nan"}},
        BadKey{"inf_bias", "range_bias_sigma_m = inf", "", {"sensor.range_bias_sigma_m = inf"}},
        BadKey{"text_bias", "elevation_bias_sigma_deg = \"big\"", "",
               {"sensor.elevation_bias_sigma_deg = \"big\"", "must be a number"}},
        BadKey{"both_units", "bearing_bias_sigma_deg = 1\nbearing_bias_sigma_rad = 0.01", "",
               {"not both"}},
        BadKey{"navigation_one_number", "", "navigation_sigma_m = [3]",
               {"aircraft[1].navigation_sigma_m", "2 numbers"}},
        BadKey{"navigation_scalar", "", "navigation_sigma_m = 3",
               {"aircraft[1].navigation_sigma_m = 3", "2 numbers"}},
        BadKey{"navigation_negative", "", "navigation_sigma_m = [3, -1]",
               {"aircraft[1].navigation_sigma_m", ">= 0"}},
        BadKey{"navigation_nan", "", "navigation_sigma_m = [nan, 1]",
               {"aircraft[1].navigation_sigma_m"}},
        BadKey{"correlation_zero", "", "navigation_sigma_m = [3, 5]\nnavigation_correlation_time_s = 0",
               {"aircraft[1].navigation_correlation_time_s = 0", "> 0"}},
        BadKey{"correlation_negative", "",
               "navigation_sigma_m = [3, 5]\nnavigation_correlation_time_s = -4",
               {"aircraft[1].navigation_correlation_time_s = -4"}},
        BadKey{"correlation_without_sigma", "", "navigation_correlation_time_s = 10",
               {"aircraft[1].navigation_sigma_m", "required"}},
        BadKey{"misspelt", "bearing_bais_sigma_deg = 1", "", {"bearing_bais_sigma_deg"}}),
    [](const ::testing::TestParamInfo<BadKey>& param) { return param.param.name; });

TEST(ErrorBudgetKeys, ValuesThatLookLikeTheWrongUnitWarn) {
  std::vector<std::string> warnings;
  parse_scenario_toml(scenario("bearing_bias_sigma_deg = 30", "navigation_sigma_m = [5000, 5]"),
                      "s.toml", warnings);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_THAT(warnings[0] + warnings[1], HasSubstr("sensor.bearing_bias_sigma_deg = 30"));
  EXPECT_THAT(warnings[0] + warnings[1], HasSubstr("aircraft[1].navigation_sigma_m = [5000, 5]"));
  warnings.clear();
  parse_scenario_toml(scenario("bearing_bias_sigma_rad = 0.5"), "s.toml", warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("degrees typed under the _rad key"));
  warnings.clear();
  parse_scenario_toml(scenario("bearing_bias_sigma_deg = 0.5", "navigation_sigma_m = [3, 5]"),
                      "s.toml", warnings);
  EXPECT_TRUE(warnings.empty());
}

TEST(ErrorBudgetKeys, APolicyThatPlansOnTheInformationSaysItPlansWithoutThem) {
  std::string text = scenario("bearing_bias_sigma_deg = 0.5");
  text.replace(text.find("name = \"gvf\""), 12, "name = \"info\"");
  std::vector<std::string> warnings;
  parse_scenario_toml(text, "s.toml", warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("plans on the noise-only information"));
  warnings.clear();
  parse_scenario_toml(scenario("bearing_bias_sigma_deg = 0.5"), "s.toml", warnings);
  EXPECT_TRUE(warnings.empty());  // gvf does not plan on the information
}

TEST(ErrorBudgetKeys, TheResolvedScenarioWritesThemBack) {
  const Scenario s = parse_scenario_toml(
      scenario("bearing_bias_sigma_deg = 0.5\nrange_bias_sigma_m = 2",
               "navigation_sigma_m = [3, 5]\nnavigation_correlation_time_s = 30"),
      "s.toml");
  const Scenario again = parse_scenario_toml(scenario_to_toml(s, ""), "again.toml");
  EXPECT_EQ(again.nuisance.bias_sigma, s.nuisance.bias_sigma);
  ASSERT_EQ(again.nuisance.navigation.size(), 2u);
  EXPECT_EQ(again.nuisance.navigation[0].horizontal_sigma_m, 3.0);
  EXPECT_EQ(again.nuisance.navigation[0].correlation_time_s, 30.0);
  EXPECT_FALSE(again.nuisance.navigation[1].active());
  const nlohmann::json tree = scenario_to_json(s);
  EXPECT_EQ(tree["sensor"]["range_bias_sigma_m"], 2.0);
  EXPECT_FALSE(tree["aircraft"][1].contains("navigation_sigma_m"));
}

}  // namespace
}  // namespace standoff
