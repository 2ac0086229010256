// The altitude, elevation and sensor-limit keys of scenario files: every bad value gets the
// one-line message naming the key, the value and what is allowed; the two examples run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "standoff/error.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

using ::testing::HasSubstr;

constexpr const char* kBase = R"(
[time]
step_s = 1.0
steps = 20
[target]
position_m = [0, 0]
velocity_mps = [10, 0]
TARGET
[[aircraft]]
position_m = [300, 0]
heading_rad = 1.05
AIRCRAFT
[[aircraft]]
position_m = [0, 300]
heading_rad = 3.14
[policy]
name = "gvf"
standoff_m = 300
separation_deg = 90
[sensor]
range_sigma_m = 52.35
bearing_sigma_deg = 1.0
SENSOR
)";

std::string scenario(const std::string& target, const std::string& aircraft,
                     const std::string& sensor) {
  std::string text = kBase;
  text.replace(text.find("TARGET"), 6, target);
  text.replace(text.find("AIRCRAFT"), 8, aircraft);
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

struct BadKey {
  const char* name;
  std::string target, aircraft, sensor;
  std::vector<std::string> expected;  // substrings of the message
};

class NewKeys : public ::testing::TestWithParam<BadKey> {};

TEST_P(NewKeys, BadValueIsOneLineNamingKeyValueAndRule) {
  const BadKey& bad = GetParam();
  const std::string message = message_of(scenario(bad.target, bad.aircraft, bad.sensor));
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_THAT(message, ::testing::StartsWith("s.toml:")) << message;
  for (const std::string& part : bad.expected) EXPECT_THAT(message, HasSubstr(part));
}

INSTANTIATE_TEST_SUITE_P(
    Scenario, NewKeys,
    ::testing::Values(
        BadKey{"negative_aircraft_altitude",
               "",
               "altitude_m = -5",
               "",
               {"aircraft[1].altitude_m = -5", ">= 0"}},
        BadKey{"negative_target_altitude",
               "altitude_m = -1",
               "",
               "",
               {"target.altitude_m = -1", ">= 0"}},
        BadKey{"altitude_wrong_type",
               "",
               "altitude_m = \"high\"",
               "",
               {"aircraft[1].altitude_m = \"high\"", "must be a number"}},
        BadKey{"altitude_nan", "", "altitude_m = nan", "", {"aircraft[1].altitude_m = nan"}},
        BadKey{"elevation_negative",
               "",
               "",
               "elevation_sigma_deg = -1",
               {"sensor.elevation_sigma_deg = -1", "> 0"}},
        BadKey{"elevation_both_units",
               "",
               "",
               "elevation_sigma_deg = 1\nelevation_sigma_rad = 0.1",
               {"not both"}},
        BadKey{"detection_probability_zero",
               "",
               "",
               "detection_probability = 0",
               {"sensor.detection_probability = 0", "(0, 1]"}},
        BadKey{"detection_probability_above_one",
               "",
               "",
               "detection_probability = 1.2",
               {"sensor.detection_probability = 1.2", "(0, 1]"}},
        BadKey{"detection_probability_nan",
               "",
               "",
               "detection_probability = nan",
               {"sensor.detection_probability = nan"}},
        BadKey{"field_of_regard_empty",
               "",
               "",
               "field_of_regard_deg = [90, 90]",
               {"sensor.field_of_regard_deg = [90, 90]", "empty sector"}},
        BadKey{"field_of_regard_reversed",
               "",
               "",
               "field_of_regard_deg = [135, 45]",
               {"sensor.field_of_regard_deg", "from < to"}},
        BadKey{"field_of_regard_one_number",
               "",
               "",
               "field_of_regard_deg = 90",
               {"sensor.field_of_regard_deg = 90", "array of 2 numbers"}},
        BadKey{"max_range_zero", "", "", "max_range_m = 0", {"sensor.max_range_m = 0", "> 0"}},
        BadKey{"max_range_text", "", "", "max_range_m = \"far\"", {"sensor.max_range_m = \"far\""}},
        BadKey{"exponent_without_reference",
               "",
               "",
               "range_sigma_exponent = 2",
               {"sensor.range_sigma_reference_m", "required"}},
        BadKey{"reference_negative",
               "",
               "",
               "range_sigma_exponent = 2\nrange_sigma_reference_m = -3",
               {"sensor.range_sigma_reference_m = -3"}},
        BadKey{"sensor_key_typo", "", "", "max_rang_m = 100", {"did you mean \"max_range_m\""}},
        BadKey{"range_rate_negative",
               "",
               "",
               "range_rate_sigma_mps = -0.5",
               {"sensor.range_rate_sigma_mps = -0.5", "> 0"}},
        BadKey{"range_rate_zero",
               "",
               "",
               "range_rate_sigma_mps = 0",
               {"sensor.range_rate_sigma_mps = 0"}},
        BadKey{"range_rate_nan",
               "",
               "",
               "range_rate_sigma_mps = nan",
               {"sensor.range_rate_sigma_mps = nan"}},
        BadKey{"range_rate_text",
               "",
               "",
               "range_rate_sigma_mps = \"fast\"",
               {"sensor.range_rate_sigma_mps = \"fast\""}},
        BadKey{"range_rate_typo",
               "",
               "",
               "range_rate_sigma_ms = 1",
               {"did you mean \"range_rate_sigma_mps\""}}),
    [](const ::testing::TestParamInfo<BadKey>& param_info) { return param_info.param.name; });

TEST(NewKeys, ValidKeysRoundTripThroughJson) {
  const Scenario read = parse_scenario_toml(
      scenario("altitude_m = 5", "altitude_m = 1000",
               "elevation_sigma_deg = 0.5\nmax_range_m = 2000\nfield_of_regard_deg = [45, 135]\n"
               "detection_probability = 0.9\nrange_sigma_exponent = 1\n"
               "range_sigma_reference_m = 500"),
      "s.toml");
  EXPECT_EQ(read.aircraft[0].altitude_m, 1000.0);
  EXPECT_EQ(read.target.altitude_m, 5.0);
  EXPECT_EQ(read.sensor.limits.max_range_m, 2000.0);
  ASSERT_TRUE(read.sensor.limits.field_of_regard_rad.has_value());
  const Scenario again = parse_scenario_json(scenario_to_json(read), "");
  EXPECT_EQ(scenario_to_json(again), scenario_to_json(read));
  EXPECT_EQ(again.sensor.elevation_sigma_rad, read.sensor.elevation_sigma_rad);
  EXPECT_EQ(*again.sensor.limits.field_of_regard_rad, *read.sensor.limits.field_of_regard_rad);
}

TEST(NewKeys, RangeRateReadsRoundTripsAndSaysWhatToChange) {
  const Scenario read =
      parse_scenario_toml(scenario("", "", "range_rate_sigma_mps = 0.25"), "s.toml");
  EXPECT_EQ(read.sensor.range_rate_sigma_mps, 0.25);
  const Scenario again = parse_scenario_json(scenario_to_json(read), "");
  EXPECT_EQ(again.sensor.range_rate_sigma_mps, 0.25);
  EXPECT_EQ(scenario_to_json(again), scenario_to_json(read));
  // Absent: not measured, and not written.
  const Scenario plain = parse_scenario_toml(scenario("", "", ""), "s.toml");
  EXPECT_TRUE(std::isinf(plain.sensor.range_rate_sigma_mps));
  EXPECT_FALSE(scenario_to_json(plain)["sensor"].contains("range_rate_sigma_mps"));
  // A static target model has no velocity for the range rate to inform: what to change.
  std::string fixed = scenario("", "", "range_rate_sigma_mps = 0.25");
  fixed.replace(fixed.find("velocity_mps = [10, 0]"), 22, "velocity_mps = [0, 0]");
  fixed += "[estimation]\ntarget_model = \"static\"\n";
  const std::string message = message_of(fixed);
  EXPECT_THAT(message, HasSubstr("sensor.range_rate_sigma_mps = 0.25"));
  EXPECT_THAT(message, HasSubstr("target_model = \"constant_velocity\""));
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  // The info policy plans on the position channels only: not yet, said so.
  std::string info = scenario("", "", "range_rate_sigma_mps = 0.25");
  info.replace(info.find("name = \"gvf\""), 12, "name = \"info\"");
  try {
    parse_scenario_toml(info, "s.toml");
    FAIL() << "info with the range rate was accepted";
  } catch (const NotYetError& error) {
    EXPECT_THAT(error.what(), HasSubstr("range_rate_sigma_mps"));
    EXPECT_THAT(error.what(), HasSubstr("info"));
  }
}

TEST(NewKeys, ExamplesRunAndUseTheirFeatures) {
  const std::string examples = std::string(STANDOFF_SOURCE_DIR) + "/examples/";
  const Scenario elevated = load_scenario(examples + "elevated_pair_gvf.toml");
  EXPECT_EQ(elevated.aircraft[0].altitude_m, 1000.0);
  EXPECT_FALSE(std::isinf(elevated.sensor.elevation_sigma_rad));
  const Trajectory flown = simulate(elevated);
  // The standoff stays horizontal: the ground range holds 300 m while the slant range is ~1044 m.
  EXPECT_NEAR(flown.range_m(450, 0), 300.0, 2.0);
  EXPECT_NEAR(flown.slant_range_m()(450, 0), std::hypot(flown.range_m(450, 0), 1000.0), 1e-9);
  const Scenario side = load_scenario(examples + "side_looking_gvf.toml");
  EXPECT_EQ(side.sensor.limits.max_range_m, 2000.0);
  EXPECT_TRUE(side.sensor.limits.field_of_regard_rad.has_value());
  const Trajectory trajectory = simulate(side);
  EXPECT_GT(trajectory.measured(side.sensor.limits).count(), 800);
  // Turned to the right, the sensor never sees the target (the orbit is counter-clockwise):
  // the bound stays at the prior, which the history reports honestly (no measured epoch).
  Scenario right = side;
  right.sensor.limits.field_of_regard_rad =
      std::array<double, 2>{-135 * M_PI / 180, -45 * M_PI / 180};
  EXPECT_EQ(simulate(right).measured(right.sensor.limits).count(), 0);
}

}  // namespace
}  // namespace standoff
