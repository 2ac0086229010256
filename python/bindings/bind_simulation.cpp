#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "standoff/error.hpp"
#include "standoff/estimation/monte_carlo.hpp"
#include "standoff/io/run_tables.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/policies/registry.hpp"
#include "standoff/simulation.hpp"

namespace standoff::python {
namespace {

// Emits each parser warning as a Python UserWarning (the CLI prints them on stderr).
void emit_warnings(const std::vector<std::string>& warnings) {
  if (warnings.empty()) return;
  const py::object warn = py::module_::import("warnings").attr("warn");
  for (const std::string& warning : warnings)
    warn(warning, py::module_::import("builtins").attr("UserWarning"), 2);
}

Scenario parse_with_warnings(const nlohmann::json& tree) {
  std::vector<std::string> warnings;
  Scenario scenario = parse_scenario_json(tree, "", warnings);
  emit_warnings(warnings);
  return scenario;
}

// One section of the scenario as the file writes it (resolved).
py::object section(const Scenario& scenario, const char* name) {
  return from_json(scenario_to_json(scenario)[name]);
}

// Sets one section through the file parser, so the value is validated exactly as from a file.
// merge: the given keys update the section (a degree key replaces its radian twin and back);
// otherwise the section is replaced.
void set_section(Scenario& scenario, const char* name, const py::dict& values, bool merge) {
  nlohmann::json tree = scenario_to_json(scenario);
  const nlohmann::json given = to_json(values, name);
  if (merge) {
    for (const auto& item : given.items()) {
      const std::string& key = item.key();
      for (const auto& [from, to] : {std::pair{"_deg", "_rad"}, std::pair{"_rad", "_deg"}}) {
        const std::string suffix(from);
        if (key.size() > suffix.size() &&
            key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0) {
          tree[name].erase(key.substr(0, key.size() - suffix.size()) + to);
        }
      }
      tree[name][key] = item.value();
    }
  } else {
    tree[name] = given;
  }
  scenario = parse_with_warnings(tree);
}

}  // namespace

void bind_simulation(py::module_& module) {
  py::class_<AircraftLimits>(module, "AircraftLimits",
                             "Speed range (m/s) and turn-rate bound (rad/s).")
      .def(py::init<>())
      .def_readwrite("min_speed_mps", &AircraftLimits::min_speed_mps)
      .def_readwrite("max_speed_mps", &AircraftLimits::max_speed_mps)
      .def_readwrite("turn_rate_limit_radps", &AircraftLimits::turn_rate_limit_radps);
  py::class_<AircraftSpec>(module, "AircraftSpec", "Initial state and limits of one aircraft.")
      .def(py::init<>())
      .def_readwrite("position_m", &AircraftSpec::position_m)
      .def_readwrite("heading_rad", &AircraftSpec::heading_rad)
      .def_readwrite("limits", &AircraftSpec::limits)
      .def_readwrite("nominal_speed_mps", &AircraftSpec::nominal_speed_mps)
      .def_readwrite("altitude_m", &AircraftSpec::altitude_m);
  py::class_<PolicyParameters>(module, "PolicyParameters",
                               "Policy name (see available_policies()), standoff_m, "
                               "separation_rad, and options: a dict of the policy's own keys "
                               "(e.g. {'phase_gain': 0.02}; absent keys take the defaults).")
      .def(py::init<>())
      .def_readwrite("name", &PolicyParameters::name)
      .def_readwrite("standoff_m", &PolicyParameters::standoff_m)
      .def_readwrite("separation_rad", &PolicyParameters::separation_rad)
      .def_readwrite("minimum_standoff_m", &PolicyParameters::minimum_standoff_m,
                     "the range no aircraft may come inside, m (None: standoff_m)")
      .def("minimum_range_m", &PolicyParameters::minimum_range_m,
           "minimum_standoff_m, or standoff_m when it is not set (m)")
      .def_property(
          "options", [](const PolicyParameters& p) { return from_json(p.options); },
          [](PolicyParameters& p, const py::dict& options) {
            p.options = to_json(options, "policy");
          })
      .def(
          "resolved_options",
          [](const PolicyParameters& p) { return from_json(resolve_policy_options(p)); },
          "The policy's own keys with every default filled in (ValueError for an unknown key).");
  module.def("available_policies", &available_policies,
             "The registered policy names (gvf, rad, gvf_rad, ideal, ...).");
  module.def(
      "policy_keys",
      [](const std::string& name) {
        py::list keys;
        for (const PolicyKey& key : find_policy(name).keys) {
          py::dict entry;
          entry["name"] = key.name;
          entry["default"] = from_json(key.default_value);
          entry["unit"] = key.unit;
          entry["description"] = key.description;
          keys.append(entry);
        }
        return keys;
      },
      py::arg("name"), "The policy's own [policy] keys: name, default, unit, description.");

  py::class_<Scenario>(module, "Scenario",
                       "A complete run: time, target, wind, aircraft, policy, sensor, "
                       "estimation. Build with Scenario.from_dict (the keys of a scenario file, "
                       "see docs/scenario-files.md) or load_scenario(path).")
      .def_static(
          "from_dict",
          [](const py::dict& tree) { return parse_with_warnings(to_json(tree, "scenario")); },
          py::arg("tree"),
          "Validate and build a scenario from a dict with the keys of a scenario file; raises "
          "ValueError naming the key, the value and what is allowed, and issues a UserWarning "
          "for each setting that is legal but probably unintended.")
      .def_static(
          "from_toml",
          [](const std::string& text, const std::string& source_name) {
            std::vector<std::string> warnings;
            Scenario scenario = parse_scenario_toml(text, source_name, warnings);
            emit_warnings(warnings);
            return scenario;
          },
          py::arg("text"), py::arg("source_name") = "scenario",
          "Parse TOML text (a UserWarning for each setting that is legal but probably "
          "unintended).")
      .def(
          "to_dict", [](const Scenario& scenario) { return from_json(scenario_to_json(scenario)); },
          "The scenario as resolved (defaults filled in), with the file's keys.")
      .def("validate", &Scenario::validate)
      .def("warnings", &Scenario::warnings,
           "Settings that are legal but probably unintended (list of one-line messages).")
      .def("information_options", &Scenario::information_options,
           "The InformationOptions of this scenario (its estimation model at its step), never "
           "rebuilt by hand.")
      .def(
          "on_orbit_start",
          [](const Scenario& scenario, int aircraft, double polar_angle_rad) {
            if (aircraft < 1 || aircraft > static_cast<int>(scenario.aircraft.size())) {
              throw InputError(
                  "aircraft", std::to_string(aircraft),
                  "must be an aircraft number, 1.." + std::to_string(scenario.aircraft.size()));
            }
            const AircraftState state = scenario.on_orbit_start(
                scenario.aircraft[static_cast<std::size_t>(aircraft - 1)], polar_angle_rad);
            return py::make_tuple(state.position_m, state.heading_rad);
          },
          py::arg("aircraft"), py::arg("polar_angle_rad"),
          "(position_m, heading_rad) on the standoff circle at this polar angle with the vector "
          "field's heading; aircraft counts from 1.")
      .def_property(
          "target", [](const Scenario& s) { return section(s, "target"); },
          [](Scenario& s, const py::dict& values) { set_section(s, "target", values, true); },
          "dict of [target] keys (position_m, velocity_mps, altitude_m); assigning a dict "
          "updates those keys, validated as from a file.")
      .def_property(
          "wind", [](const Scenario& s) { return section(s, "wind"); },
          [](Scenario& s, const py::dict& values) { set_section(s, "wind", values, false); },
          "dict of [wind] keys; assigning replaces the section: {'velocity_mps': [x, y]} or "
          "{'speed_mps': 5, 'from_deg': 270} (meteorological), validated as from a file.")
      .def_property(
          "sensor_settings", [](const Scenario& s) { return section(s, "sensor"); },
          [](Scenario& s, const py::dict& values) { set_section(s, "sensor", values, true); },
          "dict of [sensor] keys (range_sigma_m, bearing_sigma_deg, ...); assigning a dict "
          "updates those keys, validated as from a file.")
      .def_property(
          "estimation", [](const Scenario& s) { return section(s, "estimation"); },
          [](Scenario& s, const py::dict& values) { set_section(s, "estimation", values, true); },
          "dict of [estimation] keys (target_model, priors, process noise); assigning a dict "
          "updates those keys, validated as from a file.")
      .def_readwrite("aircraft", &Scenario::aircraft)
      .def_readwrite("policy", &Scenario::policy)
      .def_property(
          "sensor", [](const Scenario& s) { return s.sensor; },
          [](Scenario& s, const SensorModel& sensor) {
            Scenario candidate = s;
            candidate.sensor = sensor;
            candidate.validate();  // the same checks as a file's [sensor]
            s = std::move(candidate);
          },
          "The SensorModel (a copy); assigning one validates it with the scenario. For the "
          "file's keys use sensor_settings.")
      .def_readwrite("wind_velocity_mps", &Scenario::wind_velocity_mps)
      .def_property(
          "steps", [](const Scenario& s) { return s.time.steps; },
          [](Scenario& s, int steps) { s.time.steps = steps; })
      .def_property(
          "step_s", [](const Scenario& s) { return s.time.step_s; },
          [](Scenario& s, double step_s) { s.time.step_s = step_s; })
      .def("__repr__", [](const Scenario& scenario) {
        return "Scenario(" + scenario_to_json(scenario).dump() + ")";
      });
  module.def(
      "load_scenario",
      [](const std::string& path) {
        std::vector<std::string> warnings;
        Scenario scenario = load_scenario(std::filesystem::path(path), warnings);
        emit_warnings(warnings);
        return scenario;
      },
      py::arg("path"),
      "Read and validate a TOML scenario file (a UserWarning for each setting that is legal "
      "but probably unintended, located file:line:col).");
  module.def("tightest_orbit_radius_m", &tightest_orbit_radius_m, py::arg("speed_mps"),
             py::arg("relative_speed_mps"), py::arg("turn_rate_limit_radps"),
             "(u + |v_m|)^2 / (u w_max): the smallest circle about the target an aircraft at "
             "airspeed u holds when the target moves at |v_m| relative to the air.");
  module.def(
      "range_warnings",
      [](const Trajectory& trajectory, double standoff_m, double tolerance_m) {
        return range_warnings(trajectory, standoff_m, tolerance_m);
      },
      py::arg("trajectory"), py::arg("standoff_m"), py::arg("tolerance_m") = 0.0,
      "One message per aircraft that came more than tolerance_m inside the standoff.");

  const auto view = py::return_value_policy::reference_internal;
  py::class_<Trajectory>(module, "Trajectory",
                         "One row per step k = 0..steps (arrays rows x aircraft, no copies). Row "
                         "k's commands are those applied over [k, k+1]. columns() gives the "
                         "arrays named like the columns of trajectory.csv.")
      .def_readonly("step_s", &Trajectory::step_s)
      .def_property_readonly(
          "time_s", [](const Trajectory& t) -> const Eigen::VectorXd& { return t.time_s; }, view)
      .def_property_readonly(
          "x_m", [](const Trajectory& t) -> const Eigen::MatrixXd& { return t.x_m; }, view)
      .def_property_readonly(
          "y_m", [](const Trajectory& t) -> const Eigen::MatrixXd& { return t.y_m; }, view)
      .def_property_readonly(
          "heading_rad",
          [](const Trajectory& t) -> const Eigen::MatrixXd& { return t.heading_rad; }, view)
      .def_property_readonly(
          "speed_mps", [](const Trajectory& t) -> const Eigen::MatrixXd& { return t.speed_mps; },
          view)
      .def_property_readonly(
          "turn_rate_radps",
          [](const Trajectory& t) -> const Eigen::MatrixXd& { return t.turn_rate_radps; }, view)
      .def_property_readonly(
          "placed", [](const Trajectory& t) -> const auto& { return t.placed; }, view)
      .def_property_readonly(
          "target_x_m", [](const Trajectory& t) -> const Eigen::VectorXd& { return t.target_x_m; },
          view)
      .def_property_readonly(
          "target_y_m", [](const Trajectory& t) -> const Eigen::VectorXd& { return t.target_y_m; },
          view)
      .def_property_readonly(
          "range_m", [](const Trajectory& t) -> const Eigen::MatrixXd& { return t.range_m; }, view)
      .def_property_readonly(
          "theta_rad", [](const Trajectory& t) -> const Eigen::MatrixXd& { return t.theta_rad; },
          view)
      .def_property_readonly(
          "gamma_rad", [](const Trajectory& t) -> const Eigen::VectorXd& { return t.gamma_rad; },
          view)
      .def_property_readonly(
          "aircraft_altitude_m",
          [](const Trajectory& t) -> const Eigen::VectorXd& { return t.aircraft_altitude_m; }, view)
      .def_readonly("target_altitude_m", &Trajectory::target_altitude_m)
      .def("slant_range_m", &Trajectory::slant_range_m,
           "sqrt(r^2 + dh^2) per row and aircraft (m).")
      .def_property_readonly("rows", &Trajectory::rows)
      .def_property_readonly("aircraft", &Trajectory::aircraft)
      .def("sensing_geometry", &Trajectory::sensing_geometry,
           "Geometry of the sensing epochs k = 1..steps.")
      .def(
          "columns",
          [](const Trajectory& t, const SensorLimits& limits) {
            return table_to_dict(trajectory_table(t, limits));
          },
          py::arg("limits") = SensorLimits{},
          "dict: column name of trajectory.csv -> 1-D array (k, t_s, x1_m, ..., gamma_rad).");
  module.def(
      "simulate",
      [](const Scenario& scenario, std::optional<std::int64_t> seed, const std::string& estimator,
         const std::string& init) {
        if (!plans_on_estimate(scenario)) return simulate(scenario);
        if (seed && *seed < 0) {
          throw InputError("seed", std::to_string(*seed), "must be an integer >= 0");
        }
        EstimatorSettings settings;
        settings.name = parse_estimator(estimator, "estimator");
        settings.init = parse_initialisation(init, "init");
        return simulate_estimated(scenario, static_cast<std::uint64_t>(seed.value_or(1)), settings);
      },
      py::arg("scenario"), py::arg("seed") = py::none(), py::arg("estimator") = "ekf",
      py::arg("init") = "measurements",
      "Run the scenario (Sec. II). A policy that plans on an estimate (info with "
      "policy.knowledge = \"estimate\") flies one closed-loop realisation: measurement noise "
      "from `seed` (default 1; Monte Carlo run 0 of that seed), `estimator` (\"ekf\", \"ukf\" "
      "or \"mle\") initialised by `init` (\"measurements\" or \"prior\") in the loop; ignored "
      "otherwise. Raises ValueError for "
      "an invalid scenario or an infeasible run (a target faster than the aircraft).",
      py::call_guard<py::gil_scoped_release>());
  py::class_<RunSummary>(module, "RunSummary",
                         "A streamed run: final_criteria, final_eta_hat, min/max_range_m and "
                         "measured_epochs per aircraft, min/max_gamma_rad, placed_steps.")
      .def_readonly("steps", &RunSummary::steps)
      .def_readonly("final_criteria", &RunSummary::final_criteria)
      .def_readonly("final_eta_hat", &RunSummary::final_eta_hat)
      .def_readonly("final_noise_only_criteria", &RunSummary::final_noise_only_criteria)
      .def_readonly("min_range_m", &RunSummary::min_range_m)
      .def_readonly("min_range_t_s", &RunSummary::min_range_t_s)
      .def_readonly("max_range_m", &RunSummary::max_range_m)
      .def_readonly("measured_epochs", &RunSummary::measured_epochs)
      .def_readonly("min_gamma_rad", &RunSummary::min_gamma_rad)
      .def_readonly("max_gamma_rad", &RunSummary::max_gamma_rad)
      .def_readonly("placed_steps", &RunSummary::placed_steps);
  module.def("simulate_summary", &simulate_summary, py::arg("scenario"),
             "Simulate and compute the information without storing the trajectory (memory does "
             "not grow with the steps).",
             py::call_guard<py::gil_scoped_release>());
  module.def("scenario_information", &scenario_information, py::arg("scenario"),
             py::arg("trajectory"),
             "The information history of a simulated scenario with its own sensor and "
             "estimation options.");
  module.def(
      "information_columns",
      [](const InformationHistory& history, double step_s, double nominal_speed_mps,
         double standoff_m) {
        return table_to_dict(information_table(history, step_s, nominal_speed_mps, standoff_m));
      },
      py::arg("history"), py::arg("step_s"), py::arg("nominal_speed_mps"), py::arg("standoff_m"),
      "dict: column name of information.csv -> 1-D array.");
}

}  // namespace standoff::python
