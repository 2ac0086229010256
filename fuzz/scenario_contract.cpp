// The scenario reader's contract (contract.hpp): TOML text (parse_scenario_toml) and the
// dict/JSON path of the Python bindings (parse_scenario_json).
//
// Each input is read as TOML text; as a structured edit of a valid scenario when it starts with
// structured_marker; otherwise as JSON text when it parses as JSON ("__nan__", "__inf__",
// "__-inf__" stand for the doubles Python dicts can hold). When it parses: the warnings are one
// line each; scenario_to_json() is finite and parses back; and, over its first steps (at most
// max_simulated_steps), simulate() (simulate_estimated() for a policy that plans on an
// estimate) succeeds or throws InfeasibleError, and
// every trajectory and information output is finite, except the documented values of a
// singular J (log det −inf, η̂ 0, ρ_max = A = inf).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iterator>
#include <limits>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "contract.hpp"
#include "standoff/standoff.hpp"

namespace standoff::fuzz {
namespace {

using json = nlohmann::json;

// Every parsed scenario is simulated, over its first max_simulated_steps steps at most (the
// rest repeats what a step can do), when it has at most max_simulated_aircraft aircraft.
// Simulation and information cost ~60 µs per aircraft row under ASan + UBSan on a loaded
// machine, so a run stays near 5 ms, far inside the 1 s hang limit, and the fuzzer spends its
// time on inputs rather than on long runs of one.
constexpr int max_simulated_steps = 20;

// Whether parsed scenarios are also simulated (set_scenario_simulation; by default when the
// environment has STANDOFF_FUZZ_SIMULATE=1).
bool& simulation_enabled() {
  static bool enabled = [] {
    const char* value = std::getenv("STANDOFF_FUZZ_SIMULATE");
    return value != nullptr && std::string_view(value) == "1";
  }();
  return enabled;
}
constexpr std::size_t max_simulated_aircraft = 8;

std::string unexpected(std::string_view stage, std::string_view what) {
  return std::string(stage) + ": " + excerpt(what);
}

std::string check_trajectory(const Trajectory& trajectory, const Scenario& scenario) {
  const int rows = scenario.time.steps + 1;
  const int count = static_cast<int>(scenario.aircraft.size());
  if (trajectory.rows() != rows || trajectory.aircraft() != count) {
    return "simulate: trajectory has " + std::to_string(trajectory.rows()) + " rows x " +
           std::to_string(trajectory.aircraft()) + " aircraft, expected " + std::to_string(rows) +
           " x " + std::to_string(count);
  }
  const struct {
    const char* name;
    bool finite;
  } columns[] = {
      {"time_s", trajectory.time_s.allFinite()},
      {"x_m", trajectory.x_m.allFinite()},
      {"y_m", trajectory.y_m.allFinite()},
      {"heading_rad", trajectory.heading_rad.allFinite()},
      {"speed_mps", trajectory.speed_mps.allFinite()},
      {"turn_rate_radps", trajectory.turn_rate_radps.allFinite()},
      {"target_x_m", trajectory.target_x_m.allFinite()},
      {"target_y_m", trajectory.target_y_m.allFinite()},
      {"range_m", trajectory.range_m.allFinite()},
      {"theta_rad", trajectory.theta_rad.allFinite()},
      {"gamma_rad", trajectory.gamma_rad.allFinite()},
      {"aircraft_altitude_m", trajectory.aircraft_altitude_m.allFinite()},
  };
  for (const auto& column : columns) {
    if (!column.finite) return std::string("simulate: trajectory.") + column.name + " not finite";
  }
  return "";
}

std::string check_history(const InformationHistory& history, int epochs) {
  if (history.epochs() != epochs) {
    return "scenario_information: " + std::to_string(history.epochs()) + " epochs, expected " +
           std::to_string(epochs);
  }
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (int j = 0; j < epochs; ++j) {
    const bool singular = history.singular[j];
    const std::string where = "scenario_information: epoch " + std::to_string(j + 1) +
                              (singular ? " (singular)" : "") + ": ";
    const double eta = history.eta_hat[j];
    if (!(std::isfinite(eta) && eta >= 0.0)) return where + "eta_hat = " + format_value(eta);
    // Documented values of a singular J (criteria.hpp, history.hpp); otherwise finite.
    if (singular) {
      if (history.log_det[j] != -inf)
        return where + "log_det = " + format_value(history.log_det[j]);
      if (history.rho_max_m[j] != inf)
        return where + "rho_max = " + format_value(history.rho_max_m[j]);
      if (eta != 0.0) return where + "eta_hat = " + format_value(eta);
      continue;
    }
    for (const double value : {history.log_det[j], history.rho_max_m[j], history.a_position_m2[j],
                               history.a_velocity_m2ps2[j], history.e_velocity_mps[j]}) {
      if (!std::isfinite(value)) return where + "non-finite criterion " + format_value(value);
    }
    if (!history.position_covariance_m2.row(j).allFinite()) {
      return where + "position_covariance_m2 not finite";
    }
  }
  return "";
}

// Everything after a successful parse.
std::string check_parsed(const Scenario& scenario, const std::vector<std::string>& warnings,
                         const std::string& stage) {
  for (const std::string& warning : warnings) {
    if (!is_one_line(warning))
      return stage + ": a warning spans lines: \"" + excerpt(warning) + "\"";
  }
  // The resolved scenario: finite, and accepted back by the JSON reader (scenario_file.hpp).
  json resolved;
  try {
    resolved = scenario_to_json(scenario);
  } catch (const std::exception& error) {
    return unexpected(stage + ": scenario_to_json", error.what());
  }
  if (const std::string bad = non_finite_path(resolved, "scenario"); !bad.empty()) {
    return stage + ": scenario_to_json: " + bad + " is not finite";
  }
  try {
    (void)parse_scenario_json(resolved, "resolved");
  } catch (const std::exception& error) {
    return unexpected(stage +
                          ": parse_scenario_json(scenario_to_json(scenario)) refused the "
                          "resolved scenario",
                      error.what());
  }

  if (!simulation_enabled() || scenario.aircraft.size() > max_simulated_aircraft) return "";
  Scenario run = scenario;
  run.time.steps = std::min(run.time.steps, max_simulated_steps);
  Trajectory trajectory;
  try {
    if (plans_on_estimate(run)) {
      // A policy that plans on an estimate (info, knowledge = "estimate") flies with an
      // estimator in the loop: one realisation, as `standoff simulate` flies it by default.
      EstimatorSettings estimator;
      estimator.init = Initialisation::measurements;
      trajectory = simulate_estimated(run, 1, estimator);
    } else {
      trajectory = simulate(run);
    }
  } catch (const InfeasibleError& error) {
    return expected_error(error, stage + ": simulate");  // the policy has no solution
  } catch (const std::exception& error) {
    // An InputError here means validate() accepted a scenario that cannot run.
    return unexpected(stage + ": simulate threw " + typeid(error).name(), error.what());
  }
  if (std::string bad = check_trajectory(trajectory, run); !bad.empty()) return stage + ": " + bad;
  InformationHistory history;
  try {
    history = scenario_information(run, trajectory);
  } catch (const InfeasibleError& error) {
    return expected_error(error, stage + ": scenario_information");  // e.g. noise beyond double
  } catch (const std::exception& error) {
    return unexpected(stage + ": scenario_information threw " + typeid(error).name(), error.what());
  }
  if (std::string bad = check_history(history, run.time.steps); !bad.empty()) {
    return stage + ": " + bad;
  }
  try {
    const json summary = run_summary(trajectory, history);
    if (const std::string bad = non_finite_path(summary, "run_summary"); !bad.empty()) {
      return stage + ": " + bad + " is not finite";
    }
  } catch (const std::exception& error) {
    return unexpected(stage + ": run_summary", error.what());
  }
  return "";
}

std::string check_toml(std::string_view text) {
  Scenario scenario;
  std::vector<std::string> warnings;
  try {
    scenario = parse_scenario_toml(text, "fuzz", warnings);
  } catch (const Error& error) {
    return expected_error(error, "toml");
  } catch (const std::exception& error) {
    return unexpected(std::string("toml: parse_scenario_toml threw ") + typeid(error).name(),
                      error.what());
  }
  return check_parsed(scenario, warnings, "toml");
}

// ---- structured inputs: edits of a valid scenario ------------------------------------------

// Complete scenarios (every key given, short runs) whose values structured inputs overwrite.
const char* const base_scenarios[] = {
    R"({"time": {"step_s": 1.0, "steps": 40},
        "target": {"position_m": [0, 0], "velocity_mps": [10, 0], "altitude_m": 0},
        "wind": {"velocity_mps": [0, 0]},
        "aircraft": [{"position_m": [300, 0], "heading_rad": 1.05, "speed_limits_mps": [15, 25],
                      "nominal_speed_mps": 20, "turn_rate_limit_radps": 0.2, "altitude_m": 0},
                     {"position_m": [0, 300], "heading_rad": 3.14, "speed_limits_mps": [15, 25],
                      "nominal_speed_mps": 20, "turn_rate_limit_radps": 0.2, "altitude_m": 0}],
        "policy": {"name": "gvf", "standoff_m": 300, "separation_deg": 90,
                   "heading_gain_per_s": 1.0, "phase_gain": 0.01275},
        "sensor": {"range_sigma_m": 52.35, "bearing_sigma_deg": 1.0},
        "estimation": {"target_model": "constant_velocity", "prior_position_sigma_m": 1000,
                       "prior_velocity_sigma_mps": 100,
                       "process_noise_acceleration_sigma_mps2": 0.1}})",
    R"({"time": {"step_s": 0.5, "steps": 60},
        "target": {"position_m": [100, -50], "velocity_mps": [5, 2]},
        "wind": {"speed_mps": 3, "from_deg": 45},
        "aircraft": [{"position_m": [400, 0], "heading_rad": 1.5, "speed_limits_mps": [14, 26],
                      "nominal_speed_mps": 21, "turn_rate_limit_radps": 0.3, "altitude_m": 500},
                     {"position_m": [0, -350], "heading_rad": 0.2, "speed_limits_mps": [15, 25],
                      "nominal_speed_mps": 20, "turn_rate_limit_radps": 0.2, "altitude_m": 800}],
        "policy": {"name": "rad", "standoff_m": 250, "separation_rad": 1.2,
                   "heading_gain_per_s": 0.8},
        "sensor": {"range_sigma_m": 10, "bearing_sigma_rad": 0.01, "elevation_sigma_deg": 0.5,
                   "range_sigma_exponent": 1, "range_sigma_reference_m": 500},
        "estimation": {"target_model": "constant_velocity"}})",
    R"({"time": {"step_s": 2.0, "steps": 30},
        "target": {"position_m": [-20, 30], "velocity_mps": [-4, 3]},
        "aircraft": [{"start": {"on_orbit": true, "polar_angle_deg": 10}},
                     {"position_m": [-300, 0], "heading_rad": 2.5}],
        "policy": {"name": "gvf_rad", "standoff_m": 400, "separation_deg": -60,
                   "heading_gain_per_s": 0.5, "phase_gain": 0.01},
        "sensor": {"range_sigma_m": "inf", "bearing_sigma_deg": 2.0, "max_range_m": 900,
                   "field_of_regard_deg": [45, 135], "detection_probability": 0.9},
        "estimation": {"prior_position_sigma_m": 300, "prior_velocity_sigma_mps": 30}})",
    R"({"time": {"step_s": 1.0, "steps": 50},
        "target": {"position_m": [0, 0], "velocity_mps": [0, 0]},
        "wind": {"velocity_mps": [3, 1]},
        "aircraft": [{"position_m": [300, 0], "heading_rad": 1.6, "nominal_speed_mps": 18},
                     {"position_m": [0, 300], "heading_rad": 3.1},
                     {"position_m": [-300, 0], "heading_rad": -1.6, "turn_rate_limit_radps": 0.5}],
        "policy": {"name": "ideal", "standoff_m": 300, "separation_deg": 120},
        "sensor": {"range_sigma_m": 5, "bearing_sigma_deg": "inf"},
        "estimation": {"target_model": "static", "prior_position_sigma_m": 100,
                       "process_noise_position_sigma_m": 0.5}})",
    R"({"time": {"step_s": 1.0, "steps": 45},
        "target": {"position_m": [50, 50], "velocity_mps": [0, 0], "altitude_m": 20},
        "aircraft": [{"position_m": [600, 50], "heading_rad": 0.0, "speed_limits_mps": [10, 30],
                      "nominal_speed_mps": 25, "turn_rate_limit_radps": 0.1, "altitude_m": 1000}],
        "policy": {"name": "gvf", "standoff_m": 300, "separation_deg": 0},
        "sensor": {"range_sigma_m": "inf", "bearing_sigma_deg": 0.5, "elevation_sigma_rad": 0.01,
                   "field_of_regard_rad": [-2.0, -1.0]},
        "estimation": {"target_model": "static"}})",
};

void collect_leaves(json& node, std::vector<json*>& leaves) {
  if (node.is_structured()) {
    for (json& child : node) collect_leaves(child, leaves);
  } else {
    leaves.push_back(&node);
  }
}

// The value an edit writes: kind 0 a raw double (any bit pattern: nan, inf, subnormal, huge),
// kind 1 an integer, kind 2 a decimal m·10^e (|e| <= 330), kind 3 a special value.
json edit_value(int kind, const unsigned char* payload) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, payload, sizeof bits);
  switch (kind) {
    case 0: {
      double value = 0.0;
      std::memcpy(&value, &bits, sizeof value);
      return value;
    }
    case 1:
      return static_cast<std::int64_t>(static_cast<std::int32_t>(bits));
    case 2: {
      const auto mantissa = static_cast<std::int32_t>(bits);
      const int exponent = static_cast<int>(static_cast<std::int8_t>(bits >> 32)) * 330 / 128;
      return static_cast<double>(mantissa) * std::pow(10.0, exponent);
    }
    default: {
      static const json specials[] = {nullptr,
                                      "inf",
                                      "-inf",
                                      "+inf",
                                      "Infinity",
                                      "",
                                      "gvf",
                                      "rad",
                                      "gvf_rad",
                                      "ideal",
                                      "static",
                                      "constant_velocity",
                                      "g\nvf",
                                      true,
                                      false,
                                      json::array(),
                                      json::object(),
                                      0,
                                      -1,
                                      1,
                                      2,
                                      10000000,
                                      10000001,
                                      4294967296LL,
                                      -0.0,
                                      5e-324,
                                      2.2250738585072014e-308,
                                      1e-300,
                                      1e300,
                                      1.7976931348623157e308,
                                      3.141592653589793,
                                      3.1415926535897967,
                                      -3.1415926535897967,
                                      180.0,
                                      180.00000000000003,
                                      -180.0,
                                      360.0,
                                      6.283185307179586,
                                      1e9,
                                      1e20,
                                      1e154,
                                      1e155,
                                      std::numeric_limits<double>::infinity(),
                                      std::numeric_limits<double>::quiet_NaN()};
      return specials[bits % std::size(specials)];
    }
  }
}

std::string check_json(std::string_view text) {
  json tree = structured_scenario(text);
  if (tree.is_null()) {
    tree = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (tree.is_discarded()) return "";  // not JSON text: the TOML path covers it
    substitute_non_finite(tree);
  }
  Scenario scenario;
  std::vector<std::string> warnings;
  try {
    scenario = parse_scenario_json(tree, "fuzz", warnings);
  } catch (const Error& error) {
    return expected_error(error, "json");
  } catch (const std::exception& error) {
    return unexpected(std::string("json: parse_scenario_json threw ") + typeid(error).name(),
                      error.what());
  }
  return check_parsed(scenario, warnings, "json");
}

}  // namespace

std::size_t structured_base_count() { return std::size(base_scenarios); }

void set_scenario_simulation(bool enabled) { simulation_enabled() = enabled; }

json structured_scenario(std::string_view bytes) {
  if (bytes.size() < 2 || static_cast<unsigned char>(bytes[0]) != structured_marker) {
    return json(nullptr);
  }
  json tree =
      json::parse(base_scenarios[static_cast<unsigned char>(bytes[1]) % std::size(base_scenarios)]);
  std::vector<json*> leaves;
  collect_leaves(tree, leaves);
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  constexpr std::size_t edit_size = 9;  // 1 byte: which leaf and which kind; 8 bytes: the value
  for (std::size_t at = 2; at + edit_size <= bytes.size(); at += edit_size) {
    const unsigned char op = data[at];
    *leaves[(op & 0x3f) % leaves.size()] = edit_value(op >> 6, data + at + 1);
  }
  return tree;
}

std::string check_scenario_input(std::string_view bytes) {
  try {
    if (std::string violation = check_toml(bytes); !violation.empty()) return violation;
    return check_json(bytes);
  } catch (const std::exception& error) {
    // Anything that escaped the per-stage handlers (e.g. thrown while describing an error).
    return unexpected("escaped exception", error.what());
  } catch (...) {
    return "escaped exception of a non-standard type";
  }
}

}  // namespace standoff::fuzz
