// [[aircraft]] power = { ... } (docs/scenario-files.md, docs/flight-cost.md): read into
// AircraftSpec::power, written back by scenario_to_json / scenario_to_toml, and every bad table
// gets a located one-line message naming the key, the value and what is allowed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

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
FIRST
[[aircraft]]
position_m = [0, 300]
heading_rad = 3.14
[policy]
name = "gvf"
standoff_m = 300
separation_deg = 90
)";

constexpr const char* kAerosonde =
    "power = { mass_kg = 13.5, wing_area_m2 = 0.55, cd0 = 0.0437, oswald_efficiency = 0.9, "
    "aspect_ratio = 15.24, air_density_kgpm3 = 1.2682, propulsive_efficiency = 0.5 }";

std::string scenario(const std::string& first) {
  std::string text = kBase;
  text.replace(text.find("FIRST"), 5, first);
  return text;
}

// kAerosonde with `key = value` replaced (or the key removed when value is empty).
std::string with(const std::string& key, const std::string& value) {
  std::string text = kAerosonde;
  const auto at = text.find(key + " = ");
  const auto end = text.find_first_of(",}", at);
  if (value.empty()) {
    const auto next = text.find_first_not_of(", ", end);
    text.erase(at, (text[end] == ',' ? next : end) - at);
  } else {
    text.replace(at, end - at, key + " = " + value + " ");
  }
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

TEST(PowerKeys, ReadIntoTheAircraftAndWrittenBack) {
  const Scenario s = parse_scenario_toml(scenario(kAerosonde), "s.toml");
  ASSERT_TRUE(s.aircraft[0].power.has_value());
  EXPECT_FALSE(s.aircraft[1].power.has_value());
  const PowerModel& p = *s.aircraft[0].power;
  EXPECT_EQ(p.mass_kg, 13.5);
  EXPECT_EQ(p.wing_area_m2, 0.55);
  EXPECT_EQ(p.cd0, 0.0437);
  EXPECT_EQ(p.oswald_efficiency, 0.9);
  EXPECT_EQ(p.aspect_ratio, 15.24);
  EXPECT_EQ(p.air_density_kgpm3, 1.2682);
  EXPECT_EQ(p.propulsive_efficiency, 0.5);
  // JSON and TOML round trips give the same resolved scenario; the aircraft without a power
  // model writes none.
  const nlohmann::json tree = scenario_to_json(s);
  EXPECT_TRUE(tree["aircraft"][0].contains("power"));
  EXPECT_FALSE(tree["aircraft"][1].contains("power"));
  EXPECT_EQ(scenario_to_json(parse_scenario_json(tree, "")), tree);
  EXPECT_EQ(scenario_to_json(parse_scenario_toml(scenario_to_toml(s), "again.toml")), tree);
}

TEST(PowerKeys, AMissingOrNonPositiveFieldIsNamedAndLocated) {
  EXPECT_THAT(message_of(scenario(with("cd0", ""))),
              HasSubstr("s.toml:11:9: aircraft[1].power.cd0: required key is missing"));
  EXPECT_THAT(message_of(scenario(with("mass_kg", "0"))),
              HasSubstr("aircraft[1].power.mass_kg = 0: must be finite and > 0 (aircraft mass"));
  EXPECT_THAT(message_of(scenario(with("wing_area_m2", "-0.5"))),
              HasSubstr("aircraft[1].power.wing_area_m2 = -0.5: must be finite and > 0"));
  EXPECT_THAT(message_of(scenario(with("air_density_kgpm3", "inf"))),
              HasSubstr("aircraft[1].power.air_density_kgpm3 = inf: must be finite and > 0"));
  EXPECT_THAT(message_of(scenario(with("aspect_ratio", "\"high\""))),
              HasSubstr("aircraft[1].power.aspect_ratio = \"high\": must be a number"));
  // A message of a value is located at that value (line 11, column 21: mass_kg = 0).
  EXPECT_THAT(message_of(scenario(with("mass_kg", "0"))), HasSubstr("s.toml:11:21: "));
}

TEST(PowerKeys, AnEfficiencyOutsideZeroToOneIsRefused) {
  EXPECT_THAT(message_of(scenario(with("propulsive_efficiency", "1.5"))),
              HasSubstr("aircraft[1].power.propulsive_efficiency = 1.5: must be an efficiency "
                        "in (0, 1]"));
  EXPECT_THAT(message_of(scenario(with("oswald_efficiency", "0"))),
              HasSubstr("aircraft[1].power.oswald_efficiency = 0: must be an efficiency in (0, "
                        "1]"));
  EXPECT_EQ(message_of(scenario(with("propulsive_efficiency", "1"))), "(no error)");
}

TEST(PowerKeys, AnUnknownKeyOrAWrongTypeSaysWhatIsAllowed) {
  EXPECT_THAT(message_of(scenario(with("cd0", "0.04, massa_kg = 2"))),
              HasSubstr("aircraft[1].power.massa_kg = 2: unknown key in aircraft[1].power; did "
                        "you mean \"mass_kg\"?"));
  EXPECT_THAT(message_of(scenario("power = 300")),
              HasSubstr("aircraft[1].power = 300: must be a table, power = { mass_kg = 13.5"));
}

}  // namespace
}  // namespace standoff
