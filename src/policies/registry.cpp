// The policy registry (registry.hpp). The built-in policies are listed here, one line each; a
// policy's definition lives in its own source file.
#include "standoff/policies/registry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "standoff/error.hpp"

namespace standoff {

// Each built-in policy's source file defines one of these.
PolicyDefinition gvf_policy_definition();
PolicyDefinition rad_policy_definition();
PolicyDefinition gvf_rad_policy_definition();
PolicyDefinition ideal_policy_definition();
PolicyDefinition info_policy_definition();

namespace {

// The registered definitions, built-ins first. Built once; register_policy() appends under the
// lock. Definitions are never removed, so references handed out stay valid (a deque-like list of
// unique_ptr).
struct Registry {
  std::mutex mutex;
  std::vector<std::unique_ptr<PolicyDefinition>> definitions;
  Registry() {
    for (PolicyDefinition (*make)() :
         {gvf_policy_definition, rad_policy_definition, gvf_rad_policy_definition,
          ideal_policy_definition, info_policy_definition}) {
      definitions.push_back(std::make_unique<PolicyDefinition>(make()));
    }
  }
};

Registry& registry() {
  static Registry instance;
  return instance;
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& name : names) list += fmt::format("{}\"{}\"", list.empty() ? "" : ", ", name);
  return list;
}

const char* type_word(const nlohmann::json& value) {
  if (value.is_boolean()) return "a boolean";
  if (value.is_number_integer()) return "an integer";
  if (value.is_number()) return "a number";
  if (value.is_string()) return "a string";
  return "a value";
}

std::string describe(const nlohmann::json& value) {
  if (value.is_number_float()) return format_value(value.get<double>());
  return value.dump();
}

// A value of the declared key's type: numbers accept integers; integers accept whole floats.
nlohmann::json checked_value(const PolicyKey& key, const nlohmann::json& value) {
  const std::string field = "policy." + key.name;
  const nlohmann::json& expected = key.default_value;
  if (expected.is_number_integer()) {
    if (value.is_number_integer()) return value;
    if (value.is_number_float() && std::isfinite(value.get<double>()) &&
        std::floor(value.get<double>()) == value.get<double>() &&
        std::abs(value.get<double>()) < 9.0e15) {
      return static_cast<std::int64_t>(value.get<double>());
    }
  } else if (expected.is_number()) {
    if (value.is_number()) {
      const double number = value.get<double>();
      if (!std::isfinite(number)) {
        throw InputError(field, format_value(number),
                         fmt::format("must be finite ({})", key.description));
      }
      return number;
    }
  } else if (expected.is_string()    ? value.is_string()
             : expected.is_boolean() ? value.is_boolean()
                                     : true) {
    return value;
  }
  throw InputError(field, describe(value),
                   fmt::format("must be {} ({}), not {}", type_word(expected), key.description,
                               type_word(value)));
}

}  // namespace

const PolicyDefinition& find_policy(std::string_view name) {
  Registry& instance = registry();
  {
    const std::lock_guard lock(instance.mutex);
    for (const auto& definition : instance.definitions) {
      if (definition->name == name) return *definition;
    }
  }
  const std::vector<std::string> names = available_policies();
  std::string allowed = fmt::format("must be one of {}", quoted_list(names));
  std::vector<std::string_view> views(names.begin(), names.end());
  const std::string suggestion = closest_name(name, views);
  if (!suggestion.empty()) allowed += fmt::format("; did you mean \"{}\"?", suggestion);
  throw InputError("policy.name", fmt::format("\"{}\"", name), allowed);
}

void register_policy(PolicyDefinition definition) {
  if (definition.name.empty() || !definition.make) {
    throw InputError("policy definition", fmt::format("\"{}\"", definition.name),
                     "needs a name and a make function");
  }
  Registry& instance = registry();
  const std::lock_guard lock(instance.mutex);
  for (const auto& existing : instance.definitions) {
    if (existing->name == definition.name) {
      throw InputError("policy definition", fmt::format("\"{}\"", definition.name),
                       "is already registered");
    }
  }
  instance.definitions.push_back(std::make_unique<PolicyDefinition>(std::move(definition)));
}

std::vector<std::string> available_policies() {
  Registry& instance = registry();
  const std::lock_guard lock(instance.mutex);
  std::vector<std::string> names;
  for (const auto& definition : instance.definitions) names.push_back(definition->name);
  return names;
}

nlohmann::json resolve_policy_options(const PolicyParameters& parameters) {
  const PolicyDefinition& definition = find_policy(parameters.name);
  if (!parameters.options.is_object()) {
    throw InputError("policy.options", parameters.options.dump(),
                     "must be a table of the policy's own keys");
  }
  std::vector<std::string_view> known;
  for (const PolicyKey& key : definition.keys) known.push_back(key.name);
  for (const auto& item : parameters.options.items()) {
    if (std::find(known.begin(), known.end(), item.key()) != known.end()) continue;
    const std::string suggestion = closest_name(item.key(), known);
    std::string keys;
    for (const auto name : known) keys += fmt::format("{}{}", keys.empty() ? "" : ", ", name);
    throw InputError(
        "policy." + item.key(), describe(item.value()),
        fmt::format(
            "unknown key for policy \"{}\"; {}{}", definition.name,
            suggestion.empty() ? std::string() : fmt::format("did you mean \"{}\"? ", suggestion),
            keys.empty() ? "this policy has no keys besides name, standoff_m and "
                           "separation_deg"
                         : fmt::format("its keys besides name, standoff_m and "
                                       "separation_deg: {}",
                                       keys)));
  }
  nlohmann::json resolved = nlohmann::json::object();
  for (const PolicyKey& key : definition.keys) {
    const auto found = parameters.options.find(key.name);
    resolved[key.name] = (found == parameters.options.end() || found->is_null())
                             ? key.default_value
                             : checked_value(key, *found);
  }
  return resolved;
}

namespace {

void check_shared(const PolicyParameters& parameters) {
  // Bounded like every length of a scenario: a standoff of 1.8e279 m (found by fuzz/, now
  // fuzz/regression/scenario/) made μ_gvf's commands non-finite.
  require_plausible_positive(parameters.standoff_m, "policy.standoff_m",
                             "standoff radius r_des in metres, horizontal");
  // γ_des lives where γ does, in [−π, π] (a few ulps of slack for a degree conversion of ±180°).
  if (!(std::abs(parameters.separation_rad) <= M_PI * (1.0 + 1e-15))) {
    throw InputError("policy.separation_rad", format_value(parameters.separation_rad),
                     "must be finite, in [-pi, pi] (desired phase separation γ_des)");
  }
  if (parameters.minimum_standoff_m) {
    const double minimum = *parameters.minimum_standoff_m;
    require_plausible_positive(minimum, "policy.minimum_standoff_m",
                               "the range no aircraft may come inside, metres, horizontal");
    if (!(minimum <= parameters.standoff_m)) {
      throw InputError("policy.minimum_standoff_m", format_value(minimum),
                       fmt::format("must be at most policy.standoff_m = {} (the orbit flown; the "
                                   "minimum is the range no aircraft may come inside)",
                                   format_value(parameters.standoff_m)));
    }
  }
}

}  // namespace

void validate_policy(const PolicyParameters& parameters, double step_s, int aircraft_count) {
  const PolicyDefinition& definition = find_policy(parameters.name);
  check_shared(parameters);
  const nlohmann::json options = resolve_policy_options(parameters);
  const PolicySetup setup{parameters, options, step_s, aircraft_count};
  if (definition.validate) definition.validate(setup);
}

std::unique_ptr<Policy> make_policy(const PolicyParameters& parameters, double step_s,
                                    int aircraft_count) {
  const PolicyDefinition& definition = find_policy(parameters.name);
  check_shared(parameters);
  const nlohmann::json options = resolve_policy_options(parameters);
  const PolicySetup setup{parameters, options, step_s, aircraft_count};
  if (definition.validate) definition.validate(setup);
  return definition.make(setup);
}

void Policy::place(const PolicyContext& /*context*/, std::span<AircraftState> /*states*/,
                   std::span<bool> /*placed*/) {}

}  // namespace standoff
