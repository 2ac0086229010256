// Scenario files: parsing, defaults, every rejected input, the JSON round trip.
// References: the format in docs/scenario-files.md and the struct defaults of simulation.hpp;
// expected values are exact (parsing copies numbers; degree conversions are stated where used).
#include "standoff/io/scenario_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "compare.hpp"
#include "standoff/error.hpp"
#include "standoff/policies/registry.hpp"

namespace standoff {
namespace {

using json = nlohmann::json;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
constexpr double radians_per_degree = M_PI / 180.0;

constexpr const char* full_toml = R"(# every key given
[time]
step_s = 0.5
steps = 900

[target]
position_m = [10, -20]
velocity_mps = [8, 2.5]

[wind]
velocity_mps = [1, -2]

[[aircraft]]
position_m = [300, 0]
heading_rad = 1.05
speed_limits_mps = [14, 26]
nominal_speed_mps = 21
turn_rate_limit_radps = 0.25

[[aircraft]]
position_m = [0, 300]
heading_rad = 3.14
speed_limits_mps = [15, 25]
nominal_speed_mps = 20
turn_rate_limit_radps = 0.2

[policy]
name = "gvf_rad"
standoff_m = 250
separation_deg = 60
heading_gain_per_s = 0.8
phase_gain = 0.02

[sensor]
range_sigma_m = 40
bearing_sigma_deg = 2

[estimation]
target_model = "constant_velocity"
prior_position_sigma_m = 500
prior_velocity_sigma_mps = 50
)";

constexpr const char* minimal_toml = R"([time]
step_s = 1
steps = 450

[target]
position_m = [0, 0]
velocity_mps = [10, 0]

[[aircraft]]
position_m = [300, 0]
heading_rad = 1.05

[[aircraft]]
position_m = [0, 300]
heading_rad = 3.14

[policy]
name = "gvf"
standoff_m = 300
separation_deg = 90
)";

json minimal_json() {
  return json::parse(R"({
    "time": {"step_s": 1.0, "steps": 450},
    "target": {"position_m": [0, 0], "velocity_mps": [10, 0]},
    "aircraft": [{"position_m": [300, 0], "heading_rad": 1.05},
                 {"position_m": [0, 300], "heading_rad": 3.14}],
    "policy": {"name": "gvf", "standoff_m": 300, "separation_deg": 90}
  })");
}

std::string message_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& error) {
    return error.what();
  } catch (const std::exception& error) {
    return std::string("unexpected exception type: ") + error.what();
  }
  return "no exception";
}

// Field-by-field equality of two scenarios, exact (a parse copies numbers).
void expect_same(const Scenario& actual, const Scenario& expected) {
  EXPECT_EQ(actual.time.step_s, expected.time.step_s);
  EXPECT_EQ(actual.time.steps, expected.time.steps);
  EXPECT_EQ(actual.target.position_m, expected.target.position_m);
  EXPECT_EQ(actual.target.velocity_mps, expected.target.velocity_mps);
  EXPECT_EQ(actual.wind_velocity_mps, expected.wind_velocity_mps);
  ASSERT_EQ(actual.aircraft.size(), expected.aircraft.size());
  for (std::size_t i = 0; i < actual.aircraft.size(); ++i) {
    SCOPED_TRACE("aircraft " + std::to_string(i + 1));
    const AircraftSpec& a = actual.aircraft[i];
    const AircraftSpec& b = expected.aircraft[i];
    EXPECT_EQ(a.position_m, b.position_m);
    EXPECT_EQ(a.heading_rad, b.heading_rad);
    EXPECT_EQ(a.limits.min_speed_mps, b.limits.min_speed_mps);
    EXPECT_EQ(a.limits.max_speed_mps, b.limits.max_speed_mps);
    EXPECT_EQ(a.limits.turn_rate_limit_radps, b.limits.turn_rate_limit_radps);
    EXPECT_EQ(a.nominal_speed_mps, b.nominal_speed_mps);
  }
  EXPECT_EQ(actual.policy.name, expected.policy.name);
  EXPECT_EQ(actual.policy.standoff_m, expected.policy.standoff_m);
  EXPECT_EQ(actual.policy.separation_rad, expected.policy.separation_rad);
  EXPECT_EQ(resolve_policy_options(actual.policy), resolve_policy_options(expected.policy));
  EXPECT_EQ(actual.sensor.range_sigma_m, expected.sensor.range_sigma_m);
  EXPECT_EQ(actual.sensor.bearing_sigma_rad, expected.sensor.bearing_sigma_rad);
  EXPECT_EQ(actual.estimation.target_model, expected.estimation.target_model);
  // The priors as resolved (an unset constant-velocity prior is Eq. 36's, written out by
  // scenario_to_json), compared through what the information engine receives.
  const auto actual_prior = actual.estimation.information_options(1.0).prior_covariance;
  const auto expected_prior = expected.estimation.information_options(1.0).prior_covariance;
  ASSERT_EQ(actual_prior.has_value(), expected_prior.has_value());
  if (actual_prior) {
    EXPECT_TRUE(testing::MatricesNear(*actual_prior, *expected_prior, 0.0));
  }
}

// ---- valid input
// ---------------------------------------------------------------------------------

TEST(ParseScenarioToml, FullFileGivesEveryValue) {
  const Scenario scenario = parse_scenario_toml(full_toml, "full.toml");
  Scenario expected;
  expected.time = {0.5, 900};
  expected.target.position_m = {10, -20};
  expected.target.velocity_mps = {8, 2.5};
  expected.wind_velocity_mps = {1, -2};
  AircraftSpec first;
  first.position_m = {300, 0};
  first.heading_rad = 1.05;
  first.limits = {14, 26, 0.25};
  first.nominal_speed_mps = 21;
  AircraftSpec second;
  second.position_m = {0, 300};
  second.heading_rad = 3.14;
  expected.aircraft = {first, second};
  expected.policy.name = "gvf_rad";
  expected.policy.standoff_m = 250;
  expected.policy.separation_rad = 60 * radians_per_degree;  // the parser's conversion
  expected.policy.options = {{"heading_gain_per_s", 0.8}, {"phase_gain", 0.02}};
  expected.sensor.range_sigma_m = 40;
  expected.sensor.bearing_sigma_rad = 2 * radians_per_degree;
  expected.estimation.target_model = TargetModel::constant_velocity;
  expected.estimation.prior_position_sigma_m = 500;
  expected.estimation.prior_velocity_sigma_mps = 50;
  expect_same(scenario, expected);
}

TEST(ParseScenarioToml, OmittedKeysTakeTheDocumentedDefaults) {
  const Scenario scenario = parse_scenario_toml(minimal_toml);
  EXPECT_EQ(scenario.wind_velocity_mps, Eigen::Vector2d::Zero());
  for (const AircraftSpec& spec : scenario.aircraft) {
    EXPECT_EQ(spec.limits.min_speed_mps, 15.0);
    EXPECT_EQ(spec.limits.max_speed_mps, 25.0);
    EXPECT_EQ(spec.limits.turn_rate_limit_radps, 0.2);
    EXPECT_EQ(spec.nominal_speed_mps, 20.0);
  }
  EXPECT_EQ(resolve_policy_options(scenario.policy).at("heading_gain_per_s"), 1.0);
  EXPECT_EQ(resolve_policy_options(scenario.policy).at("phase_gain"), 0.01275);
  EXPECT_EQ(scenario.policy.separation_rad, M_PI / 2);  // 90 · (π/180) is exactly π/2 in doubles
  EXPECT_EQ(scenario.sensor.range_sigma_m, 52.35);
  EXPECT_EQ(scenario.sensor.bearing_sigma_rad, M_PI / 180.0);
  EXPECT_EQ(scenario.estimation.target_model, TargetModel::constant_velocity);
  EXPECT_FALSE(scenario.estimation.prior_position_sigma_m.has_value());
  EXPECT_FALSE(scenario.estimation.prior_velocity_sigma_mps.has_value());
}

TEST(ParseScenarioToml, InfiniteSigmasAreAccepted) {
  const std::string bearings_only =
      std::string(minimal_toml) + "[sensor]\nrange_sigma_m = inf\nbearing_sigma_deg = 1\n";
  EXPECT_EQ(parse_scenario_toml(bearings_only).sensor.range_sigma_m, inf);
  const std::string range_only =
      std::string(minimal_toml) + "[sensor]\nrange_sigma_m = 5\nbearing_sigma_deg = +inf\n";
  EXPECT_EQ(parse_scenario_toml(range_only).sensor.bearing_sigma_rad, inf);
}

TEST(ParseScenarioToml, RadianAlternativesAreAccepted) {
  std::string text = minimal_toml;
  text.replace(text.find("separation_deg = 90"), 19, "separation_rad = 1.25");
  text += "[sensor]\nbearing_sigma_rad = 0.01\n";
  const Scenario scenario = parse_scenario_toml(text);
  EXPECT_EQ(scenario.policy.separation_rad, 1.25);
  EXPECT_EQ(scenario.sensor.bearing_sigma_rad, 0.01);
}

TEST(ParseScenarioToml, StaticModelWithAndWithoutPrior) {
  std::string text = minimal_toml;
  text.replace(text.find("velocity_mps = [10, 0]"), 22, "velocity_mps = [0, 0]");
  const Scenario without = parse_scenario_toml(text + "[estimation]\ntarget_model = \"static\"\n");
  EXPECT_EQ(without.estimation.target_model, TargetModel::static_position);
  EXPECT_FALSE(without.estimation.information_options(1.0).prior_covariance.has_value());
  const Scenario with = parse_scenario_toml(
      text + "[estimation]\ntarget_model = \"static\"\nprior_position_sigma_m = 50\n");
  const InformationOptions options = with.estimation.information_options(1.0);
  ASSERT_TRUE(options.prior_covariance.has_value());
  // Closed form: P_0 = σ² I₂.
  EXPECT_TRUE(
      testing::MatricesNear(*options.prior_covariance, Eigen::Matrix2d::Identity() * 2500.0, 0.0));
}

TEST(EstimationOptions, ConstantVelocityPriorIsEq36WithOverrides) {
  EstimationOptions estimation;
  InformationOptions options = estimation.information_options(0.5);
  EXPECT_EQ(options.model, TargetModel::constant_velocity);
  EXPECT_EQ(options.step_s, 0.5);
  ASSERT_TRUE(options.prior_covariance.has_value());
  // Eq. 36: P_0 = diag(1000², 1000², 100², 100²).
  EXPECT_TRUE(
      testing::MatricesNear(*options.prior_covariance,
                            Eigen::Vector4d(1e6, 1e6, 1e4, 1e4).asDiagonal().toDenseMatrix(), 0.0));
  estimation.prior_velocity_sigma_mps = 5.0;
  options = estimation.information_options(1.0);
  EXPECT_TRUE(testing::MatricesNear(*options.prior_covariance,
                                    Eigen::Vector4d(1e6, 1e6, 25, 25).asDiagonal().toDenseMatrix(),
                                    0.0));
  estimation.prior_position_sigma_m = -1.0;
  EXPECT_THAT(message_of([&] { estimation.information_options(1.0); }),
              HasSubstr("estimation.prior_position_sigma_m = -1"));
  EXPECT_THAT(message_of([&] { EstimationOptions().information_options(0.0); }),
              HasSubstr("time.step_s = 0"));
}

TEST(ParseScenarioJson, AcceptsPythonStyleValues) {
  json tree = minimal_json();
  tree["time"]["steps"] = 450.0;  // a Python float that is a count
  tree["wind"] = {{"velocity_mps", {0, 0}}};
  tree["estimation"] = {{"prior_position_sigma_m", nullptr}};  // None = not given
  tree["sensor"] = {{"range_sigma_m", "inf"}, {"bearing_sigma_deg", 1.5}};
  const Scenario scenario = parse_scenario_json(tree);
  EXPECT_EQ(scenario.time.steps, 450);
  EXPECT_EQ(scenario.sensor.range_sigma_m, inf);
  EXPECT_EQ(scenario.sensor.bearing_sigma_rad, 1.5 * radians_per_degree);
  EXPECT_FALSE(scenario.estimation.prior_position_sigma_m.has_value());
}

TEST(ParseScenarioJson, InMemoryInfinityIsAcceptedForSigmas) {
  json tree = minimal_json();
  tree["sensor"] = {{"range_sigma_m", inf}};
  EXPECT_EQ(parse_scenario_json(tree).sensor.range_sigma_m, inf);
}

TEST(LoadScenario, ReadsAFileAndNamesItInMessages) {
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() / ("standoff_io_" + std::to_string(::getpid()));
  std::filesystem::create_directories(directory);
  const std::filesystem::path good = directory / "good.toml";
  std::ofstream(good) << minimal_toml;
  EXPECT_EQ(load_scenario(good).aircraft.size(), 2u);
  const std::filesystem::path bad = directory / "bad.toml";
  std::ofstream(bad) << std::string(minimal_toml) + "[sensor]\nrange_sigma_m = -3\n";
  EXPECT_THAT(message_of([&] { load_scenario(bad); }),
              StartsWith(bad.string() + ":22:17: sensor.range_sigma_m = -3: must be > 0"));
  EXPECT_THAT(message_of([&] { load_scenario(directory); }),
              AllOf(HasSubstr(directory.string()), HasSubstr("is a folder")));
  std::filesystem::remove_all(directory);
  EXPECT_THAT(message_of([&] { load_scenario(good); }),
              AllOf(HasSubstr(good.string()), HasSubstr("does not exist")));
}

// ---- the round trip ----------------------------------------------------------------------------

TEST(ScenarioToJson, WritesTheResolvedScenarioInFileTerms) {
  const json tree = scenario_to_json(parse_scenario_toml(minimal_toml));
  EXPECT_EQ(tree["policy"]["separation_deg"], 90.0);
  EXPECT_EQ(tree["sensor"]["bearing_sigma_deg"], 1.0);
  EXPECT_EQ(tree["sensor"]["range_sigma_m"], 52.35);
  EXPECT_EQ(tree["aircraft"][1]["speed_limits_mps"], json::array({15.0, 25.0}));
  EXPECT_EQ(tree["estimation"]["target_model"], "constant_velocity");
  EXPECT_EQ(tree["estimation"]["prior_position_sigma_m"], 1000.0);  // Eq. 36, filled in
  EXPECT_EQ(tree["estimation"]["prior_velocity_sigma_mps"], 100.0);
  EXPECT_EQ(tree["wind"]["velocity_mps"], json::array({0.0, 0.0}));
}

TEST(ScenarioToJson, RoundTripsThroughTheParserAndThroughJsonText) {
  for (const char* text : {full_toml, minimal_toml}) {
    const Scenario original = parse_scenario_toml(text);
    const json tree = scenario_to_json(original);
    expect_same(parse_scenario_json(tree), original);
    // Through JSON text too (what run.json holds).
    expect_same(parse_scenario_json(json::parse(tree.dump())), original);
    EXPECT_EQ(scenario_to_json(parse_scenario_json(tree)), tree);
  }
}

TEST(ScenarioToJson, InfiniteSigmaIsWrittenAsTheStringInf) {
  Scenario scenario = parse_scenario_toml(minimal_toml);
  scenario.sensor.range_sigma_m = inf;
  const json tree = scenario_to_json(scenario);
  EXPECT_EQ(tree["sensor"]["range_sigma_m"], "inf");
  expect_same(parse_scenario_json(json::parse(tree.dump())), scenario);
  scenario.sensor.range_sigma_m = 3.0;
  scenario.sensor.bearing_sigma_rad = inf;
  EXPECT_EQ(scenario_to_json(scenario)["sensor"]["bearing_sigma_deg"], "inf");
  expect_same(parse_scenario_json(scenario_to_json(scenario)), scenario);
}

TEST(ScenarioToJson, StaticModelWithoutPriorStaysWithoutPrior) {
  Scenario scenario = parse_scenario_toml(minimal_toml);
  scenario.target.velocity_mps.setZero();
  scenario.estimation.target_model = TargetModel::static_position;
  const json tree = scenario_to_json(scenario);
  EXPECT_FALSE(tree["estimation"].contains("prior_position_sigma_m"));
  expect_same(parse_scenario_json(tree), scenario);
}

TEST(ScenarioToJson, DegreesConvertBackToTheSameRadians) {
  // Arbitrary radians: the written degrees must give them back to within one ulp (a double
  // cannot always do better: d ↦ d·π/180 skips some doubles), and exactly in almost all cases.
  Scenario scenario = parse_scenario_toml(minimal_toml);
  int exact = 0;
  const std::vector<double> values{0.1, 1.0, 1.2345678901234567, -2.5, 3.0, M_PI, -M_PI, 1e-3};
  for (const double radians : values) {
    scenario.policy.separation_rad = radians;
    const double back = parse_scenario_json(scenario_to_json(scenario)).policy.separation_rad;
    EXPECT_LE(std::abs(back - radians), std::abs(std::nextafter(radians, 0.0) - radians))
        << radians;
    exact += back == radians;
  }
  EXPECT_GE(exact, static_cast<int>(values.size()) - 2);
}

// ---- rejected input
// ------------------------------------------------------------------------------

struct BadCase {
  std::string name;
  std::function<void(json&)> mutate;
  std::vector<std::string> expected;  // substrings of the message
};

void PrintTo(const BadCase& bad, std::ostream* out) { *out << bad.name; }

class RejectsBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(RejectsBadInput, WithMessageNamingKeyValueAndAllowed) {
  json tree = minimal_json();
  GetParam().mutate(tree);
  const std::string message = message_of([&] { parse_scenario_json(tree, "case.json"); });
  EXPECT_THAT(message, StartsWith("case.json: "));
  for (const std::string& part : GetParam().expected) EXPECT_THAT(message, HasSubstr(part));
}

json& at(json& tree, const char* pointer) { return tree[json::json_pointer(pointer)]; }

std::vector<BadCase> bad_cases() {
  return {
      // time
      {"step_string",
       [](json& t) { at(t, "/time/step_s") = "1"; },
       {"time.step_s = \"1\"", "must be a number", "not a string"}},
      {"step_boolean",
       [](json& t) { at(t, "/time/step_s") = true; },
       {"time.step_s = true", "not a boolean"}},
      {"step_zero", [](json& t) { at(t, "/time/step_s") = 0; }, {"time.step_s = 0", "> 0"}},
      {"step_negative", [](json& t) { at(t, "/time/step_s") = -1.5; }, {"time.step_s = -1.5"}},
      {"step_nan", [](json& t) { at(t, "/time/step_s") = nan_value; }, {"time.step_s = nan"}},
      {"step_inf", [](json& t) { at(t, "/time/step_s") = inf; }, {"time.step_s = inf", "finite"}},
      {"steps_zero",
       [](json& t) { at(t, "/time/steps") = 0; },
       {"time.steps = 0", "[1, 10000000]"}},
      {"steps_negative", [](json& t) { at(t, "/time/steps") = -3; }, {"time.steps = -3"}},
      {"steps_over_cap",
       [](json& t) { at(t, "/time/steps") = 20000000; },
       {"time.steps = 20000000", "cap"}},
      {"steps_beyond_int",
       [](json& t) { at(t, "/time/steps") = 10000000000LL; },
       {"time.steps = 10000000000", "[1, 10000000]"}},
      {"steps_fraction",
       [](json& t) { at(t, "/time/steps") = 4.5; },
       {"time.steps = 4.5", "integer"}},
      {"steps_string",
       [](json& t) { at(t, "/time/steps") = "450"; },
       {"time.steps = \"450\"", "not a string"}},
      {"steps_missing",
       [](json& t) { t["time"].erase("steps"); },
       {"time.steps: required key is missing"}},
      {"time_missing", [](json& t) { t.erase("time"); }, {"[time]: required section is missing"}},
      {"time_unknown_key",
       [](json& t) { at(t, "/time/step_size") = 1; },
       {"time.step_size = 1", "unknown key", "did you mean \"step_s\""}},
      // target and wind
      {"position_three",
       [](json& t) {
         at(t, "/target/position_m") = {1, 2, 3};
       },
       {"target.position_m = [1, 2, 3]", "array of 2 numbers", "3 elements"}},
      {"position_number",
       [](json& t) { at(t, "/target/position_m") = 5; },
       {"target.position_m = 5", "array of 2 numbers"}},
      {"velocity_string_element",
       [](json& t) {
         at(t, "/target/velocity_mps") = {"a", 0};
       },
       {"target.velocity_mps = [\"a\", 0]"}},
      {"velocity_nan",
       [](json& t) {
         at(t, "/target/velocity_mps") = {nan_value, 0};
       },
       {"target.velocity_mps = [nan, 0]", "finite"}},
      {"target_is_array",
       [](json& t) {
         t["target"] = {0, 0};
       },
       {"target = [0, 0]", "must be a table"}},
      {"target_velocity_missing",
       [](json& t) { t["target"].erase("velocity_mps"); },
       {"target.velocity_mps: required key is missing", "[0, 0] for a static target"}},
      {"wind_inf",
       [](json& t) {
         t["wind"] = {{"velocity_mps", {inf, 0}}};
       },
       {"wind.velocity_mps = [inf, 0]", "finite"}},
      {"wind_empty",
       [](json& t) { t["wind"] = json::object(); },
       {"wind.velocity_mps: required key is missing"}},
      {"wind_unknown_key",
       [](json& t) {
         t["wind"] = {{"direction_deg", 3}};  // speed_mps/from_deg are keys now
       },
       {"wind.direction_deg = 3", "unknown key in wind", "velocity_mps, speed_mps, from_deg"}},
      // aircraft
      {"aircraft_empty",
       [](json& t) { t["aircraft"] = json::array(); },
       {"aircraft = []", "at least one aircraft"}},
      {"aircraft_missing",
       [](json& t) { t.erase("aircraft"); },
       {"[[aircraft]]: required section is missing"}},
      {"aircraft_single_table",
       [](json& t) {
         t["aircraft"] = {{"position_m", {1, 2}}, {"heading_rad", 0}};
       },
       {"aircraft = a table", "array of tables", "[[aircraft]]"}},
      {"aircraft_element_number",
       [](json& t) { at(t, "/aircraft/1") = 5; },
       {"aircraft[2] = 5", "must be a table"}},
      {"limits_reversed",
       [](json& t) {
         at(t, "/aircraft/1/speed_limits_mps") = {25, 15};
       },
       {"aircraft[2].speed_limits_mps = [25, 15]", "0 < min <= max"}},
      {"limits_zero_min",
       [](json& t) {
         at(t, "/aircraft/0/speed_limits_mps") = {0, 25};
       },
       {"aircraft[1].speed_limits_mps = [0, 25]", "0 < min"}},
      {"limits_negative",
       [](json& t) {
         at(t, "/aircraft/0/speed_limits_mps") = {-5, 25};
       },
       {"aircraft[1].speed_limits_mps = [-5, 25]"}},
      {"limits_inf",
       [](json& t) {
         at(t, "/aircraft/0/speed_limits_mps") = {15, inf};
       },
       {"aircraft[1].speed_limits_mps = [15, inf]", "finite"}},
      {"limits_one",
       [](json& t) { at(t, "/aircraft/0/speed_limits_mps") = {15}; },
       {"aircraft[1].speed_limits_mps = [15]", "[min, max]"}},
      {"limits_table",
       [](json& t) {
         at(t, "/aircraft/0/speed_limits_mps") = {{"min", 15}};
       },
       {"aircraft[1].speed_limits_mps = a table (keys: min)", "found a table"}},
      {"nominal_above",
       [](json& t) { at(t, "/aircraft/1/nominal_speed_mps") = 30; },
       {"aircraft[2].nominal_speed_mps = 30", "within aircraft[2].speed_limits_mps = [15, 25]"}},
      {"nominal_default_outside",
       [](json& t) {
         at(t, "/aircraft/0/speed_limits_mps") = {30, 40};
       },
       {"aircraft[1].nominal_speed_mps = 20 (the default)", "[30, 40]", "explicitly"}},
      {"turn_rate_zero",
       [](json& t) { at(t, "/aircraft/0/turn_rate_limit_radps") = 0; },
       {"aircraft[1].turn_rate_limit_radps = 0", "> 0"}},
      {"turn_rate_negative",
       [](json& t) { at(t, "/aircraft/1/turn_rate_limit_radps") = -0.2; },
       {"aircraft[2].turn_rate_limit_radps = -0.2"}},
      {"heading_nan",
       [](json& t) { at(t, "/aircraft/0/heading_rad") = nan_value; },
       {"aircraft[1].heading_rad = nan", "finite"}},
      {"heading_inf",
       [](json& t) { at(t, "/aircraft/1/heading_rad") = -inf; },
       {"aircraft[2].heading_rad = -inf"}},
      {"heading_missing",
       [](json& t) { at(t, "/aircraft/1").erase("heading_rad"); },
       {"aircraft[2].heading_rad: required key is missing"}},
      {"aircraft_position_short",
       [](json& t) { at(t, "/aircraft/1/position_m") = {0}; },
       {"aircraft[2].position_m = [0]"}},
      {"aircraft_unknown_key",
       [](json& t) { at(t, "/aircraft/1/nominal_speed") = 20; },
       {"aircraft[2].nominal_speed = 20", "did you mean \"nominal_speed_mps\""}},
      // unknown keys and sections
      {"section_typo",
       [](json& t) { t["polcy"] = t["policy"]; },
       {"polcy = a table", "unknown section", "did you mean \"policy\""}},
      {"policy_key_typo",
       [](json& t) { at(t, "/policy/standof_m") = 300; },
       {"policy.standof_m = 300", "did you mean \"standoff_m\"", "allowed keys: name"}},
      {"sensor_key_typo",
       [](json& t) {
         t["sensor"] = {{"range_sigma", 3}};
       },
       {"sensor.range_sigma = 3", "did you mean \"range_sigma_m\""}},
      {"estimation_key_unrelated",
       [](json& t) {
         t["estimation"] = {{"qqq", 3}};
       },
       {"estimation.qqq = 3", "unknown key in estimation; allowed keys: target_model"}},
      // policy
      {"policy_name_typo",
       [](json& t) { at(t, "/policy/name") = "gvf-rad"; },
       {"policy.name = \"gvf-rad\"", "\"gvf\", \"rad\", \"gvf_rad\", \"ideal\"",
        "did you mean \"gvf_rad\""}},
      {"policy_name_unknown",
       [](json& t) { at(t, "/policy/name") = "magic"; },
       {"policy.name = \"magic\"", "must be one of"}},
      {"policy_name_number",
       [](json& t) { at(t, "/policy/name") = 3; },
       {"policy.name = 3", "must be a string"}},
      {"standoff_zero",
       [](json& t) { at(t, "/policy/standoff_m") = 0; },
       {"policy.standoff_m = 0", "> 0"}},
      {"standoff_negative",
       [](json& t) { at(t, "/policy/standoff_m") = -300; },
       {"policy.standoff_m = -300"}},
      {"standoff_nan",
       [](json& t) { at(t, "/policy/standoff_m") = nan_value; },
       {"policy.standoff_m = nan"}},
      {"standoff_missing",
       [](json& t) { t["policy"].erase("standoff_m"); },
       {"policy.standoff_m: required key is missing"}},
      {"separation_missing",
       [](json& t) { t["policy"].erase("separation_deg"); },
       {"policy.separation_deg: required key is missing", "separation_rad"}},
      {"separation_out_of_range",
       [](json& t) { at(t, "/policy/separation_deg") = 270; },
       {"policy.separation_deg = 270", "[-180, 180]"}},
      {"separation_nan",
       [](json& t) { at(t, "/policy/separation_deg") = nan_value; },
       {"policy.separation_deg = nan"}},
      {"separation_both",
       [](json& t) { at(t, "/policy/separation_rad") = 1.5; },
       {"policy.separation_rad = 1.5", "not both"}},
      {"separation_rad_out_of_range",
       [](json& t) {
         t["policy"].erase("separation_deg");
         at(t, "/policy/separation_rad") = 4;
       },
       {"policy.separation_rad = 4", "[-pi, pi]"}},
      {"heading_gain_zero",
       [](json& t) { at(t, "/policy/heading_gain_per_s") = 0; },
       {"policy.heading_gain_per_s = 0", "> 0"}},
      {"heading_gain_negative",
       [](json& t) { at(t, "/policy/heading_gain_per_s") = -1; },
       {"policy.heading_gain_per_s = -1"}},
      // Eq. 8's discrete loop e_{k+1} = (1 − k_a T_s) e_k: k_a T_s = 2 is unstable.
      {"heading_gain_unstable",
       [](json& t) { at(t, "/policy/heading_gain_per_s") = 2.0; },
       {"policy.heading_gain_per_s = 2", "< 2 / time.step_s"}},
      {"phase_gain_negative",
       [](json& t) { at(t, "/policy/phase_gain") = -0.1; },
       {"policy.phase_gain = -0.1", ">= 0"}},
      {"phase_gain_inf",
       [](json& t) { at(t, "/policy/phase_gain") = inf; },
       {"policy.phase_gain = inf", "finite"}},
      {"rad_three_aircraft",
       [](json& t) {
         at(t, "/policy/name") = "rad";
         t["aircraft"].push_back(t["aircraft"][0]);
       },
       {"aircraft = 3 aircraft", "exactly 2"}},
      {"gvf_rad_one_aircraft",
       [](json& t) {
         at(t, "/policy/name") = "gvf_rad";
         t["aircraft"].erase(1);
       },
       {"aircraft = 1 aircraft", "exactly 2"}},
      // sensor
      {"range_sigma_zero",
       [](json& t) {
         t["sensor"] = {{"range_sigma_m", 0}};
       },
       {"sensor.range_sigma_m = 0", "> 0, or inf"}},
      {"range_sigma_negative",
       [](json& t) {
         t["sensor"] = {{"range_sigma_m", -1}};
       },
       {"sensor.range_sigma_m = -1"}},
      {"range_sigma_nan",
       [](json& t) {
         t["sensor"] = {{"range_sigma_m", nan_value}};
       },
       {"sensor.range_sigma_m = nan"}},
      {"range_sigma_string",
       [](json& t) {
         t["sensor"] = {{"range_sigma_m", "big"}};
       },
       {"sensor.range_sigma_m = \"big\"", "must be a number", "or inf"}},
      {"bearing_sigma_negative",
       [](json& t) {
         t["sensor"] = {{"bearing_sigma_deg", -1}};
       },
       {"sensor.bearing_sigma_deg = -1", "> 0, or inf"}},
      {"sigmas_both_inf",
       [](json& t) {
         t["sensor"] = {{"range_sigma_m", inf}, {"bearing_sigma_deg", "inf"}};
       },
       {"sensor.range_sigma_m = inf", "would measure nothing"}},
      {"sigmas_both_inf_radians",
       [](json& t) {
         t["sensor"] = {{"range_sigma_m", "inf"}, {"bearing_sigma_rad", inf}};
       },
       {"sensor.range_sigma_m = inf", "would measure nothing"}},
      {"bearing_both_units",
       [](json& t) {
         t["sensor"] = {{"bearing_sigma_deg", 1}, {"bearing_sigma_rad", 0.01}};
       },
       {"sensor.bearing_sigma_rad = 0.01", "not both"}},
      {"sensor_not_table",
       [](json& t) { t["sensor"] = "x"; },
       {"sensor = \"x\"", "must be a table"}},
      {"inf_string_not_a_sigma",
       [](json& t) { at(t, "/policy/standoff_m") = "inf"; },
       {"policy.standoff_m = \"inf\"", "must be a number"}},
      // estimation
      {"model_unknown",
       [](json& t) {
         t["estimation"] = {{"target_model", "cv"}};
       },
       {"estimation.target_model = \"cv\"", "\"constant_velocity\" or \"static\""}},
      {"model_typo",
       [](json& t) {
         t["estimation"] = {{"target_model", "statc"}};
       },
       {"estimation.target_model = \"statc\"", "did you mean \"static\""}},
      {"prior_position_zero",
       [](json& t) {
         t["estimation"] = {{"prior_position_sigma_m", 0}};
       },
       {"estimation.prior_position_sigma_m = 0", "> 0"}},
      {"prior_velocity_negative",
       [](json& t) {
         t["estimation"] = {{"prior_velocity_sigma_mps", -1}};
       },
       {"estimation.prior_velocity_sigma_mps = -1"}},
      {"prior_position_inf",
       [](json& t) {
         t["estimation"] = {{"prior_position_sigma_m", inf}};
       },
       {"estimation.prior_position_sigma_m = inf", "finite"}},
      {"static_with_velocity_prior",
       [](json& t) {
         at(t, "/target/velocity_mps") = {0, 0};
         t["estimation"] = {{"target_model", "static"}, {"prior_velocity_sigma_mps", 100}};
       },
       {"estimation.prior_velocity_sigma_mps = 100", "no velocity state"}},
      {"static_with_moving_target",
       [](json& t) {
         t["estimation"] = {{"target_model", "static"}};
       },
       {"estimation.target_model = \"static\"", "target.velocity_mps = [10, 0]"}},
      // the whole tree
      {"root_array",
       [](json& t) {
         t = {1, 2};
       },
       {"scenario = [1, 2]", "table of sections"}},
  };
}

INSTANTIATE_TEST_SUITE_P(ScenarioFiles, RejectsBadInput, ::testing::ValuesIn(bad_cases()),
                         [](const auto& test_info) { return test_info.param.name; });

TEST(RejectsBadInput, TargetFasterThanTheAircraftIsInfeasible) {
  json tree = minimal_json();
  at(tree, "/target/velocity_mps") = {20, 0};
  tree["wind"] = {{"velocity_mps", {-10, 0}}};  // v_m = v_t − v_w = [30, 0]
  try {
    parse_scenario_json(tree, "");
    FAIL() << "no exception";
  } catch (const InfeasibleError& error) {
    EXPECT_THAT(error.what(),
                AllOf(StartsWith("target.velocity_mps = [20, 0]"),
                      HasSubstr("wind.velocity_mps = [-10, 0]"), HasSubstr("= 30 m/s"),
                      HasSubstr("aircraft[1].speed_limits_mps = [15, 25]")));
  }
  // A tail wind of the same speed makes it feasible again: |v_t − v_w| = 10 m/s.
  tree["wind"] = {{"velocity_mps", {10, 0}}};
  EXPECT_NO_THROW(parse_scenario_json(tree));
  // The ideal policy places its aircraft and is exempt.
  tree["wind"] = {{"velocity_mps", {-10, 0}}};
  at(tree, "/policy/name") = "ideal";
  EXPECT_NO_THROW(parse_scenario_json(tree));
}

TEST(RejectsBadInput, EqualSpeedIsAlreadyInfeasible) {
  json tree = minimal_json();
  at(tree, "/target/velocity_mps") = {0, 25};  // |v_m| = v_max exactly: Eq. 7 has no root
  at(tree, "/aircraft/1/speed_limits_mps") = {15, 30};
  EXPECT_THROW(parse_scenario_json(tree), InfeasibleError);
}

// ---- TOML specifics
// ------------------------------------------------------------------------------

TEST(ParseScenarioToml, BrokenTomlGivesSourceLineAndColumn) {
  const std::string message =
      message_of([] { parse_scenario_toml("[time]\nstep_s = 1\nsteps = = 3\n", "broken.toml"); });
  EXPECT_THAT(message, StartsWith("broken.toml:3:"));
}

TEST(ParseScenarioToml, ErrorsPointAtTheOffendingLine) {
  std::string text = minimal_toml;
  text.replace(text.find("standoff_m = 300"), 16, "standoff_m = -300");
  EXPECT_THAT(message_of([&] { parse_scenario_toml(text, "s.toml"); }),
              StartsWith("s.toml:19:14: policy.standoff_m = -300: must be finite and > 0"));
  // A missing key points at its section.
  text = minimal_toml;
  text.replace(text.find("heading_rad = 3.14"), 18, "");
  EXPECT_THAT(message_of([&] { parse_scenario_toml(text, "s.toml"); }),
              StartsWith("s.toml:13:1: aircraft[2].heading_rad: required key is missing"));
  // An unknown key points at itself.
  EXPECT_THAT(
      message_of(
          [] { parse_scenario_toml(std::string(minimal_toml) + "turn_rate = 0.3\n", "s.toml"); }),
      StartsWith(
          "s.toml:21:13: policy.turn_rate = 0.3: unknown key in [policy] for policy \"gvf\""));
}

TEST(ParseScenarioToml, SingleBracketAircraftTableIsExplained) {
  std::string text = minimal_toml;
  const std::string second = "[[aircraft]]\nposition_m = [0, 300]\nheading_rad = 3.14\n";
  text.replace(text.find(second), second.size(), "");
  text.replace(text.find("[[aircraft]]"), 12, "[aircraft]");
  EXPECT_THAT(message_of([&] { parse_scenario_toml(text); }),
              AllOf(HasSubstr("aircraft = a table (keys: heading_rad, position_m)"),
                    HasSubstr("double brackets")));
}

TEST(ParseScenarioToml, NanAndMisplacedInfAreRejected) {
  std::string text = minimal_toml;
  text.replace(text.find("heading_rad = 1.05"), 18, "heading_rad = nan");
  EXPECT_THAT(message_of([&] { parse_scenario_toml(text); }),
              HasSubstr("aircraft[1].heading_rad = nan: must be finite"));
  text = minimal_toml;
  text.replace(text.find("step_s = 1"), 10, "step_s = inf");
  EXPECT_THAT(message_of([&] { parse_scenario_toml(text); }), HasSubstr("time.step_s = inf"));
}

TEST(ParseScenarioToml, DatesAreNotNumbers) {
  std::string text = minimal_toml;
  text.replace(text.find("step_s = 1"), 10, "step_s = 1979-05-27");
  EXPECT_THAT(message_of([&] { parse_scenario_toml(text); }),
              HasSubstr("time.step_s = \"1979-05-27\": must be a number"));
}

TEST(ScenarioValidate, CxxStructsGetTheSameMessagesAsFiles) {
  Scenario scenario = parse_scenario_toml(minimal_toml);
  scenario.aircraft[1].limits.min_speed_mps = 26.0;
  const std::string from_struct = message_of([&] { scenario.validate(); });
  EXPECT_EQ(from_struct,
            "aircraft[2].speed_limits_mps = [26, 25]: must be [min, max] airspeed in m/s with 0 < "
            "min <= max, both finite");
  std::string text = minimal_toml;
  text.replace(text.find("heading_rad = 3.14"), 18,
               "heading_rad = 3.14\nspeed_limits_mps = [26, 25]");
  EXPECT_EQ(message_of([&] { parse_scenario_toml(text, ""); }), "16:20: " + from_struct)
      << "an empty source name still gives the line and column";
}

TEST(ScenarioValidate, DefaultConstructedScenarioNeedsAircraft) {
  EXPECT_THAT(message_of([] { Scenario().validate(); }), HasSubstr("aircraft = []"));
}

TEST(ClosestName, SuggestsPlausibleTyposOnly) {
  constexpr std::array<std::string_view, 3> names{"standoff_m", "separation_deg", "name"};
  EXPECT_EQ(closest_name("standof_m", names), "standoff_m");
  EXPECT_EQ(closest_name("SEPARATION", names), "separation_deg");  // prefix, any case
  EXPECT_EQ(closest_name("nmae", names), "name");
  EXPECT_EQ(closest_name("velocity", names), "");
}

}  // namespace
}  // namespace standoff
