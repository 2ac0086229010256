#include <filesystem>

#include "bindings.hpp"
#include "standoff/io/run_tables.hpp"
#include "standoff/io/scenario_file.hpp"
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
      .def_readwrite("nominal_speed_mps", &AircraftSpec::nominal_speed_mps);
  py::class_<PolicyParameters>(module, "PolicyParameters",
                               "Policy name (gvf, rad, gvf_rad, ideal), standoff_m, "
                               "separation_rad, heading_gain_per_s, phase_gain.")
      .def(py::init<>())
      .def_readwrite("name", &PolicyParameters::name)
      .def_readwrite("standoff_m", &PolicyParameters::standoff_m)
      .def_readwrite("separation_rad", &PolicyParameters::separation_rad)
      .def_readwrite("heading_gain_per_s", &PolicyParameters::heading_gain_per_s)
      .def_readwrite("phase_gain", &PolicyParameters::phase_gain);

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
      .def_property_readonly("rows", &Trajectory::rows)
      .def_property_readonly("aircraft", &Trajectory::aircraft)
      .def("sensing_geometry", &Trajectory::sensing_geometry,
           "Geometry of the sensing epochs k = 1..steps.")
      .def(
          "columns", [](const Trajectory& t) { return table_to_dict(trajectory_table(t)); },
          "dict: column name of trajectory.csv -> 1-D array (k, t_s, x1_m, ..., gamma_rad).");
  module.def("simulate", &simulate, py::arg("scenario"),
             "Run the scenario (Sec. II). Raises ValueError for an invalid scenario or an "
             "infeasible run (a target faster than the aircraft).",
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
