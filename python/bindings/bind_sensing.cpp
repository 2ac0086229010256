#include "bindings.hpp"
#include "standoff/error.hpp"
#include "standoff/sensing/sensor_model.hpp"

namespace standoff::python {

void bind_sensing(py::module_& module) {
  py::class_<SensorModel>(module, "SensorModel",
                          "Range-bearing sensor of Eq. 17: z = [r, theta] + noise with "
                          "standard deviations range_sigma_m (m) and bearing_sigma_rad "
                          "(rad). Either may be inf: that channel carries no information.")
      .def(py::init([](double range_sigma_m, double bearing_sigma_rad) {
             SensorModel sensor{range_sigma_m, bearing_sigma_rad};
             sensor.validate();
             return sensor;
           }),
           py::arg("range_sigma_m") = SensorModel{}.range_sigma_m,
           py::arg("bearing_sigma_rad") = SensorModel{}.bearing_sigma_rad)
      .def_readwrite("range_sigma_m", &SensorModel::range_sigma_m, "sigma_R (m)")
      .def_readwrite("bearing_sigma_rad", &SensorModel::bearing_sigma_rad, "sigma_theta (rad)")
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
  module.def("measurement_information", &measurement_information, py::arg("sensor"),
             py::arg("range_m"), py::arg("theta_rad"),
             "Eq. 19 for one aircraft: H^T R^-1 H on the target position (1/m^2).");
}

}  // namespace standoff::python
