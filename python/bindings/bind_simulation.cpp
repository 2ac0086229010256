#include <filesystem>

#include "bindings.hpp"
#include "standoff/io/run_tables.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/policies/registry.hpp"
#include "standoff/simulation.hpp"

namespace standoff::python {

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
          [](const py::dict& tree) { return parse_scenario_json(to_json(tree, "scenario"), ""); },
          py::arg("tree"),
          "Validate and build a scenario from a dict with the keys of a scenario file; raises "
          "ValueError naming the key, the value and what is allowed.")
      .def_static("from_toml", &parse_scenario_toml, py::arg("text"),
                  py::arg("source_name") = "scenario", "Parse TOML text.")
      .def(
          "to_dict", [](const Scenario& scenario) { return from_json(scenario_to_json(scenario)); },
          "The scenario as resolved (defaults filled in), with the file's keys.")
      .def("validate", &Scenario::validate)
      .def_readwrite("aircraft", &Scenario::aircraft)
      .def_readwrite("policy", &Scenario::policy)
      .def_readwrite("sensor", &Scenario::sensor)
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
      [](const std::string& path) { return load_scenario(std::filesystem::path(path)); },
      py::arg("path"), "Read and validate a TOML scenario file.");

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
  module.def("simulate", &simulate, py::arg("scenario"),
             "Run the scenario (Sec. II). Raises ValueError for an invalid scenario or an "
             "infeasible run (a target faster than the aircraft).",
             py::call_guard<py::gil_scoped_release>());
  py::class_<RunSummary>(module, "RunSummary",
                         "A streamed run: final_criteria, final_eta_hat, min/max_range_m and "
                         "measured_epochs per aircraft, min/max_gamma_rad, placed_steps.")
      .def_readonly("steps", &RunSummary::steps)
      .def_readonly("final_criteria", &RunSummary::final_criteria)
      .def_readonly("final_eta_hat", &RunSummary::final_eta_hat)
      .def_readonly("min_range_m", &RunSummary::min_range_m)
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
