// The policy registry: selection by name, unknown names and keys, option types and domains,
// team sizes, a policy added at run time, and the documentation of every key.
#include "standoff/policies/registry.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "standoff/error.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

using ::testing::HasSubstr;

std::string message_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& error) {
    return error.what();
  }
  return "(no error)";
}

std::unique_ptr<Policy> make(const PolicyParameters& parameters, int aircraft = 2) {
  return make_policy(parameters, 1.0, aircraft);
}

TEST(PolicyRegistry, KnowsEveryBuiltInName) {
  const std::vector<std::string> names = available_policies();
  ASSERT_GE(names.size(), 4u);
  EXPECT_EQ(std::vector<std::string>(names.begin(), names.begin() + 4),
            (std::vector<std::string>{"gvf", "rad", "gvf_rad", "ideal"}));
  for (const std::string& name : names) {
    PolicyParameters parameters;
    parameters.name = name;
    const std::unique_ptr<Policy> policy = make(parameters);
    ASSERT_NE(policy, nullptr);
    EXPECT_EQ(policy->name(), name);
  }
  EXPECT_TRUE(find_policy("rad").places_aircraft);
  EXPECT_TRUE(find_policy("ideal").places_aircraft);
  EXPECT_FALSE(find_policy("gvf").places_aircraft);
  for (const char* name : {"gvf", "rad", "gvf_rad", "ideal"}) {
    EXPECT_FALSE(find_policy(name).depends_on_sensor) << name << ": docs/design.md, fact 1";
  }
}

TEST(PolicyRegistry, UnknownNameNamesFieldValueChoicesAndSuggestion) {
  PolicyParameters parameters;
  parameters.name = "gfv";
  EXPECT_THAT(message_of([&] { make(parameters); }),
              HasSubstr("policy.name = \"gfv\": must be one of \"gvf\", \"rad\", \"gvf_rad\", "
                        "\"ideal\""));
  EXPECT_THAT(message_of([&] { make(parameters); }), HasSubstr("did you mean \"gvf\"?"));
}

TEST(PolicyRegistry, OptionsResolveWithDefaultsTypesAndSuggestions) {
  PolicyParameters parameters;  // gvf
  nlohmann::json resolved = resolve_policy_options(parameters);
  EXPECT_EQ(resolved, (nlohmann::json{{"heading_gain_per_s", 1.0}, {"phase_gain", 0.01275}}));
  parameters.options = {{"phase_gain", 2}};  // an integer is a number
  EXPECT_EQ(resolve_policy_options(parameters).at("phase_gain").get<double>(), 2.0);
  parameters.options = {{"phase_gian", 0.1}};
  EXPECT_THAT(message_of([&] { resolve_policy_options(parameters); }),
              HasSubstr("policy.phase_gian = 0.1: unknown key for policy \"gvf\"; did you mean "
                        "\"phase_gain\"?"));
  parameters.options = {{"phase_gain", "fast"}};
  EXPECT_THAT(message_of([&] { resolve_policy_options(parameters); }),
              HasSubstr("policy.phase_gain = \"fast\": must be a number"));
  parameters.options = {{"phase_gain", std::nan("")}};
  EXPECT_THAT(message_of([&] { resolve_policy_options(parameters); }),
              HasSubstr("policy.phase_gain = nan: must be finite"));
  // μ_ideal has no keys of its own: a gain there is a mistake, not silently ignored.
  parameters.name = "ideal";
  parameters.options = {{"phase_gain", 0.01}};
  EXPECT_THAT(message_of([&] { resolve_policy_options(parameters); }),
              HasSubstr("this policy has no keys besides"));
}

TEST(PolicyRegistry, RejectsParametersOutsideTheirDomain) {
  PolicyParameters parameters;
  parameters.standoff_m = -1.0;
  EXPECT_THAT(message_of([&] { make(parameters); }), HasSubstr("policy.standoff_m = -1"));
  // Bounded like every length of a scenario (fuzz/regression/scenario/
  // structured-policy-standoff-1.8e279.bin made μ_gvf's commands non-finite); 1e9 m itself is
  // accepted, the next double above it is not.
  parameters.standoff_m = 1.8e279;
  EXPECT_THAT(message_of([&] { make(parameters); }),
              HasSubstr("policy.standoff_m = 1.8e+279: must be in [1e-9, 1e9]"));
  parameters.standoff_m = std::nextafter(1e9, 2e9);
  EXPECT_THAT(message_of([&] { make(parameters); }), HasSubstr("must be in [1e-9, 1e9]"));
  parameters.standoff_m = 1e9;
  EXPECT_NO_THROW(validate_policy(parameters, 1.0, 2));
  parameters = {};
  parameters.options = {{"phase_gain", -0.5}};
  EXPECT_THAT(message_of([&] { make(parameters); }), HasSubstr("policy.phase_gain = -0.5"));
  parameters.options = {{"heading_gain_per_s", 2.0}};  // k_a T_s = 2: unstable
  EXPECT_THAT(message_of([&] { make(parameters); }), HasSubstr("< 2 / time.step_s"));
  parameters = {};
  parameters.separation_rad = 4.0;
  EXPECT_THAT(message_of([&] { make(parameters); }), HasSubstr("policy.separation_rad = 4"));
}

TEST(PolicyRegistry, TeamSizes) {
  // rad and gvf_rad are defined for two aircraft (Eqs. 10–12); gvf and ideal for N ≥ 1.
  for (const char* name : {"rad", "gvf_rad"}) {
    PolicyParameters parameters;
    parameters.name = name;
    EXPECT_NO_THROW(make(parameters, 2));
    for (int count : {1, 3}) {
      EXPECT_THAT(message_of([&] { make(parameters, count); }), HasSubstr("exactly 2 aircraft"))
          << name << " with " << count;
    }
  }
  for (const char* name : {"gvf", "ideal"}) {
    PolicyParameters parameters;
    parameters.name = name;
    for (int count : {1, 2, 5}) EXPECT_NO_THROW(make(parameters, count));
    EXPECT_THROW(make(parameters, 0), InputError);
  }
}

// A policy added by a user's program: one class, one definition, one register_policy() call
// (for a built-in, that call is one line in src/policies/registry.cpp). It flies straight at a
// speed given by its own key, and must run from a scenario file like any other.
class StraightPolicy final : public Policy {
 public:
  explicit StraightPolicy(double speed_mps) : speed_mps_(speed_mps) {}
  std::string_view name() const override { return "straight_test"; }
  void command(const PolicyContext& context, std::span<const AircraftState> states,
               std::span<AircraftCommand> commands) override {
    EXPECT_NE(context.sensor, nullptr);  // the context carries the sensor model
    seen_information = seen_information || context.information != nullptr;
    for (std::size_t i = 0; i < states.size(); ++i) commands[i] = {speed_mps_, 0.0};
  }
  static inline bool seen_information = false;

 private:
  double speed_mps_;
};

TEST(PolicyRegistry, APolicyAddedAtRunTimeRunsFromAScenarioFile) {
  PolicyDefinition definition;
  definition.name = "straight_test";
  definition.summary = "flies straight (a test of the registry)";
  definition.keys = {{"cruise_speed_mps", 20.0, "m/s", "airspeed, > 0"}};
  definition.depends_on_sensor = true;  // so that the loop hands it the filter
  definition.validate = [](const PolicySetup& setup) {
    if (!(setup.options.at("cruise_speed_mps").get<double>() > 0.0)) {
      throw InputError("policy.cruise_speed_mps",
                       format_value(setup.options.at("cruise_speed_mps").get<double>()), "> 0");
    }
  };
  definition.make = [](const PolicySetup& setup) -> std::unique_ptr<Policy> {
    return std::make_unique<StraightPolicy>(setup.options.at("cruise_speed_mps").get<double>());
  };
  register_policy(definition);
  EXPECT_THROW(register_policy(definition), InputError);  // the name is taken

  const std::string toml = R"(
[time]
step_s = 1.0
steps = 10
[target]
position_m = [0, 0]
velocity_mps = [0, 0]
[[aircraft]]
position_m = [300, 0]
heading_rad = 1.5707963267948966
[policy]
name = "straight_test"
standoff_m = 300
separation_deg = 0
cruise_speed_mps = 18
[estimation]
target_model = "static"
)";
  const Scenario scenario = parse_scenario_toml(toml, "straight.toml");
  const Trajectory trajectory = simulate(scenario);
  // Straight north at 18 m/s for 10 s: closed form.
  EXPECT_NEAR(trajectory.y_m(10, 0), 180.0, 1e-9);
  EXPECT_NEAR(trajectory.x_m(10, 0), 300.0, 1e-9);
  EXPECT_TRUE(StraightPolicy::seen_information);
  EXPECT_EQ(scenario_to_json(scenario)["policy"]["cruise_speed_mps"], 18.0);
  std::string bad = toml;
  bad.replace(bad.find("cruise_speed_mps = 18"), 21, "cruise_sped_mps = 18");
  EXPECT_THAT(message_of([&] { parse_scenario_toml(bad, "straight.toml"); }),
              HasSubstr("did you mean \"cruise_speed_mps\"?"));
}

TEST(PolicyRegistry, DocsListEveryKeyOfEveryBuiltInPolicy) {
  // docs/scenario-files.md documents each policy's own keys in its [policy] table: a key the
  // registry knows but the page does not mention fails here.
  std::ifstream file(std::string(STANDOFF_SOURCE_DIR) + "/docs/scenario-files.md");
  ASSERT_TRUE(file) << "cannot read docs/scenario-files.md";
  std::stringstream contents;
  contents << file.rdbuf();
  const std::string page = contents.str();
  std::vector<std::string> names = available_policies();
  std::erase(names, "straight_test");  // registered by a test above; not the library's
  ASSERT_GE(names.size(), 5u) << "the paper's four policies and info";
  for (const std::string& name : names) {
    EXPECT_THAT(page, HasSubstr(fmt::format("`{}`", name))) << "policy " << name;
    for (const PolicyKey& key : find_policy(name).keys) {
      EXPECT_THAT(page, HasSubstr(fmt::format("| `{}` |", key.name)))
          << "policy " << name << ", key " << key.name;
    }
  }
}

TEST(Policy, IsNotCopyable) {
  static_assert(!std::is_copy_constructible_v<Policy>);
  static_assert(!std::is_copy_assignable_v<Policy>);
  static_assert(std::has_virtual_destructor_v<Policy>);
}

}  // namespace
}  // namespace standoff
