#include <pybind11/stl.h>

#include "bindings.hpp"
#include "standoff/error.hpp"
#include "standoff/sensing/channels.hpp"
#include "standoff/sensing/sensor_model.hpp"

namespace standoff::python {

void bind_sensing(py::module_& module) {
  py::class_<SensorLimits>(module, "SensorLimits",
                           "What the sensor sees: max_range_m (slant, m; inf = no limit), "
                           "field_of_regard_rad ([from, to] azimuth from the heading, "
                           "counter-clockwise, rad; None = all around), detection_probability "
                           "in (0, 1], range noise sigma_R (r / range_sigma_reference_m)^"
                           "range_sigma_exponent.")
      .def(py::init<>())
      .def_readwrite("max_range_m", &SensorLimits::max_range_m)
      .def_readwrite("field_of_regard_rad", &SensorLimits::field_of_regard_rad)
      .def_readwrite("detection_probability", &SensorLimits::detection_probability)
      .def_readwrite("range_sigma_exponent", &SensorLimits::range_sigma_exponent)
      .def_readwrite("range_sigma_reference_m", &SensorLimits::range_sigma_reference_m)
      .def("unlimited", &SensorLimits::unlimited)
      .def("validate", &SensorLimits::validate);

  py::class_<SensorModel>(module, "SensorModel",
                          "Measurement model: slant range (range_sigma_m, m), bearing "
                          "(azimuth, bearing_sigma_rad), elevation (elevation_sigma_rad; "
                          "inf = not measured) and range rate (range_rate_sigma_mps, m/s; inf = "
                          "not measured; needs the constant-velocity model) with Gaussian noise, "
                          "and SensorLimits. Any sigma may be inf: that channel carries no "
                          "information.")
      .def(py::init([](double range_sigma_m, double bearing_sigma_rad, double elevation_sigma_rad,
                       const SensorLimits& limits) {
             SensorModel sensor{range_sigma_m, bearing_sigma_rad, elevation_sigma_rad, limits};
             sensor.validate();
             return sensor;
           }),
           py::arg("range_sigma_m") = SensorModel{}.range_sigma_m,
           py::arg("bearing_sigma_rad") = SensorModel{}.bearing_sigma_rad,
           py::arg("elevation_sigma_rad") = SensorModel{}.elevation_sigma_rad,
           py::arg("limits") = SensorLimits{})
      .def_readwrite("range_sigma_m", &SensorModel::range_sigma_m, "sigma_R (m)")
      .def_readwrite("bearing_sigma_rad", &SensorModel::bearing_sigma_rad, "sigma_theta (rad)")
      .def_readwrite("elevation_sigma_rad", &SensorModel::elevation_sigma_rad,
                     "sigma_epsilon (rad), inf = not measured")
      .def_readwrite("range_rate_sigma_mps", &SensorModel::range_rate_sigma_mps,
                     "sigma of the range rate (Doppler), m/s; inf = not measured")
      .def_readwrite("limits", &SensorModel::limits)
      .def("measures_velocity", &SensorModel::measures_velocity,
           "True when a measured channel depends on the target velocity (range rate).")
      .def("validate", &SensorModel::validate, "Raise ValueError unless the sigmas are valid.")
      .def("range_weight", &SensorModel::range_weight, "1/sigma_R^2 (1/m^2), 0 when inf")
      .def("bearing_weight", &SensorModel::bearing_weight, "1/sigma_theta^2 (1/rad^2), 0 when inf")
      .def("sigma_hat", &SensorModel::sigma_hat, py::arg("standoff_m"),
           "sigma_hat = r_min*sigma_theta/sigma_R (dimensionless)")
      .def_static("from_sigma_hat", &SensorModel::from_sigma_hat, py::arg("sigma_hat"),
                  py::arg("standoff_m"), py::arg("bearing_sigma_rad"),
                  "The sensor with sigma_theta = bearing_sigma_rad and sigma_R = "
                  "r_min*sigma_theta/sigma_hat.")
      .def("__repr__", [](const SensorModel& sensor) {
        return "SensorModel(range_sigma_m=" + format_value(sensor.range_sigma_m) +
               ", bearing_sigma_rad=" + format_value(sensor.bearing_sigma_rad) + ")";
      });

  module.def("measurement_jacobian_position", &measurement_jacobian_position, py::arg("range_m"),
             py::arg("theta_rad"),
             "Eq. 18: 2x2 Jacobian of [r, theta] with respect to the target position, for an "
             "aircraft at polar position (range_m, theta_rad) seen from the target.");
  module.def("measurement_jacobian_constant_velocity", &measurement_jacobian_constant_velocity,
             py::arg("range_m"), py::arg("theta_rad"),
             "Eq. 35: 2x4 Jacobian for the state [x, y, vx, vy].");
  module.def("measurement_information",
             py::overload_cast<const SensorModel&, double, double>(&measurement_information),
             py::arg("sensor"), py::arg("range_m"), py::arg("theta_rad"),
             "Eq. 19 for one aircraft: H^T R^-1 H on the target position (1/m^2).");

  py::class_<SensingPose>(module, "SensingPose",
                          "One aircraft seen from the target: range_m (horizontal, m), "
                          "bearing_rad, height_m (aircraft above target, m), heading_rad, "
                          "relative_velocity_mps (v_aircraft - v_target, ground plane, m/s; "
                          "used by the range rate).")
      .def(py::init([](double range_m, double bearing_rad, double height_m, double heading_rad,
                       const Eigen::Vector2d& relative_velocity_mps) {
             SensingPose pose{range_m, bearing_rad, height_m, heading_rad};
             pose.relative_velocity_mps = relative_velocity_mps;
             return pose;
           }),
           py::arg("range_m"), py::arg("bearing_rad"), py::arg("height_m") = 0.0,
           py::arg("heading_rad") = 0.0,
           py::arg("relative_velocity_mps") = Eigen::Vector2d::Zero().eval())
      .def_readwrite("range_m", &SensingPose::range_m)
      .def_readwrite("bearing_rad", &SensingPose::bearing_rad)
      .def_readwrite("height_m", &SensingPose::height_m)
      .def_readwrite("heading_rad", &SensingPose::heading_rad)
      .def_readwrite("relative_velocity_mps", &SensingPose::relative_velocity_mps)
      .def_readwrite("occluded", &SensingPose::occluded,
                     "True when the terrain blocks the line of sight: not measured");
  module.def("measure", &measure, py::arg("pose"),
             "h = [slant range (m), bearing (rad), elevation (rad), range rate (m/s)] of one "
             "aircraft: one entry per measurement_channels() entry, in that order.");
  module.def("measurement_jacobian", &measurement_jacobian, py::arg("pose"),
             "Jacobian of h (one row per channel, as measure()) with respect to the target state "
             "[x, y, vx, vy]; the position channels' velocity columns are zero.");
  module.def("pose_information",
             py::overload_cast<const SensorModel&, const SensingPose&>(&measurement_information),
             py::arg("sensor"), py::arg("pose"),
             "H^T R^-1 H of one measurement from this pose, every channel, limits and P_d.");
  module.def(
      "measurement_channels",
      [] {
        py::list channels;
        for (const MeasurementChannel* channel : measurement_channels()) {
          py::dict entry;
          entry["name"] = std::string(channel->name());
          entry["unit"] = std::string(channel->unit());
          entry["sigma_key"] = std::string(channel->sigma_key());
          entry["description"] = std::string(channel->description());
          entry["angular"] = channel->angular();
          entry["uses_velocity"] = channel->uses_velocity();
          channels.append(entry);
        }
        return channels;
      },
      "The registered measurement channels in the order of h (measure(), measurement_jacobian()): "
      "a list of dicts with name, unit (of h), sigma_key (its noise key of [sensor]), "
      "description, angular (innovations wrapped) and uses_velocity.");
  module.def("in_view", &in_view, py::arg("limits"), py::arg("pose"),
             "Whether the sensor sees the target (max range, field of regard).");
}

}  // namespace standoff::python
