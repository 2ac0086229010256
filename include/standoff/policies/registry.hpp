#pragma once
// The policy registry: every policy declares, validates, serialises and documents its own
// [policy] keys, and is made by name.
//
// The keys every policy shares (name, standoff_m, separation_deg/separation_rad) are
// PolicyParameters' fields; a policy's own keys (gains, horizons, ...) are PolicyKey entries of
// its PolicyDefinition. make_policy() resolves the options (type checks, defaults, "did you
// mean" for unknown keys), lets the definition check their ranges and the team, and builds the
// policy. Adding a policy: a source file defining the Policy subclass and a function returning
// its PolicyDefinition, plus one line in src/policies/registry.cpp; register_policy() adds one
// at run time (tests, plug-ins in a user's program).
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "standoff/policies/policy.hpp"

namespace standoff {

// One key of a policy's own: its name in the [policy] section, its default (whose JSON type —
// number, integer, string, boolean — is the type the key must have), unit and meaning.
struct PolicyKey {
  std::string name;              // e.g. "phase_gain"
  nlohmann::json default_value;  // e.g. 0.01275
  std::string unit;              // e.g. "1/s", "" for a pure number
  std::string description;       // what it is and what is allowed, one sentence
};

// What make_policy() hands a definition: the shared parameters, the policy's options with every
// default filled in and type-checked, and what the scenario knows that the policy may check.
struct PolicySetup {
  const PolicyParameters& parameters;
  const nlohmann::json& options;  // resolved: every PolicyKey present, of the declared type
  double step_s = 1.0;            // T_s
  int aircraft_count = 2;
};

struct PolicyDefinition {
  std::string name;     // "gvf"
  std::string summary;  // one line for --help and the docs
  std::vector<PolicyKey> keys;
  // The trajectory ignores the limits and sets states directly (μ_rad, μ_ideal): not flyable.
  bool places_aircraft = false;
  // The trajectory depends on the sensor or the information (an information-seeking policy).
  // The paper's policies do not (docs/design.md, fact 1); code that reuses one trajectory for
  // many sensors (the information basis of fig11) checks this flag.
  bool depends_on_sensor = false;
  // The policy flies the guidance vector field (Eq. 7), which has no solution once the target
  // moves relative to the air as fast as an aircraft can fly; Scenario::validate() refuses such
  // a scenario up front. False for a policy that only places aircraft (μ_ideal).
  bool flies_vector_field = true;
  // The policy keeps the phase separation γ_des (policy.separation_deg). False for a policy that
  // finds its own (info): the key is then optional and ignored, and recommend tries it once.
  bool uses_separation = true;
  // Range checks of the options and the team size; throws InputError naming "policy.<key>" or
  // "aircraft". May be empty.
  std::function<void(const PolicySetup&)> validate;
  // Builds the policy (after validate).
  std::function<std::unique_ptr<Policy>(const PolicySetup&)> make;
};

// The definition named `name`; InputError("policy.name", ...) listing the registered names, with
// a "did you mean", for an unknown one.
const PolicyDefinition& find_policy(std::string_view name);

// Adds a definition (InputError if the name is taken or empty, or make is empty).
void register_policy(PolicyDefinition definition);

// The registered names, built-ins first in the paper's order (gvf, rad, gvf_rad, ideal).
std::vector<std::string> available_policies();

// The policy's options with every default filled in. InputError naming "policy.<key>" for an
// unknown key (with "did you mean"), a value of the wrong type, or a non-finite number.
nlohmann::json resolve_policy_options(const PolicyParameters& parameters);

// Validates everything (shared parameters, options, team) without building.
void validate_policy(const PolicyParameters& parameters, double step_s, int aircraft_count);

// The policy named parameters.name, validated and built. Throws InputError naming the policy.*
// field (or "aircraft" for a team size the policy is not defined for).
std::unique_ptr<Policy> make_policy(const PolicyParameters& parameters, double step_s,
                                    int aircraft_count);

}  // namespace standoff
