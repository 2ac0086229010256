#include "bindings.hpp"
#include "standoff/analysis/sensitivity.hpp"

namespace standoff::python {

void bind_analysis(py::module_& module) {
  using Scalar3 = double (*)(double, double, double);
  using Scalar2 = double (*)(double, double);
  using Scalar1 = double (*)(double);
  // py::vectorize needs the non-vectorised sensor argument by value.
  auto with_sensor = [](double (*function)(double, double, double, const SensorModel&)) {
    return [function](double a, double b, double c, SensorModel sensor) {
      return function(a, b, c, sensor);
    };
  };

  module.def("eta_d", py::vectorize(with_sensor(&eta_d)), py::arg("r1_m"), py::arg("r2_m"),
             py::arg("gamma_rad"), py::arg("sensor"),
             "Eq. 21: det of the two aircraft's summed measurement information (1/m^4). "
             "Vectorised over r1_m, r2_m, gamma_rad.");
  module.def("d_eta_d_d_gamma", py::vectorize(with_sensor(&d_eta_d_d_gamma)), py::arg("r1_m"),
             py::arg("r2_m"), py::arg("gamma_rad"), py::arg("sensor"),
             "Corrected Eq. 26: sin(2 gamma) (a - b1)(a - b2), a = 1/sigma_R^2, "
             "b_i = 1/(r_i^2 sigma_theta^2).");
  module.def("d_eta_d_d_r2", py::vectorize(with_sensor(&d_eta_d_d_r2)), py::arg("r1_m"),
             py::arg("r2_m"), py::arg("gamma_rad"), py::arg("sensor"),
             "Eq. 27 at any point: derivative of eta_D with respect to r2 (1/m^5).");
  module.def("d_eta_d_d_r_at_optimum", &d_eta_d_d_r_at_optimum, py::arg("r_min_m"),
             py::arg("sensor"), "Eq. 27 at the optimum.");
  module.def("eta_d_star", &eta_d_star, py::arg("r_min_m"), py::arg("sensor"),
             "Eq. 23: (1/sigma_R^2 + 1/(r_min^2 sigma_theta^2))^2.");
  module.def("eta_d_pure_ranging", py::vectorize(&eta_d_pure_ranging), py::arg("gamma_rad"),
             py::arg("range_sigma_m"), "Eq. 24: sin^2(gamma)/sigma_R^4.");
  py::class_<TwoAircraftConfiguration>(module, "TwoAircraftConfiguration")
      .def_readonly("r1_m", &TwoAircraftConfiguration::r1_m)
      .def_readonly("r2_m", &TwoAircraftConfiguration::r2_m)
      .def_readonly("gamma_rad", &TwoAircraftConfiguration::gamma_rad);
  module.def("optimal_configuration", &optimal_configuration, py::arg("r_min_m"),
             "Eq. 22: [r_min, r_min, pi/2].");
  module.def("eta_hat_d", py::vectorize(static_cast<Scalar3>(&eta_hat_d)), py::arg("r_hat"),
             py::arg("gamma_hat_rad"), py::arg("sigma_hat"),
             "Eq. 28: eta_hat_D(r_hat, gamma_hat; sigma_hat), vectorised (NumPy broadcasting).");
  module.def("j_r", py::vectorize(static_cast<Scalar2>(&j_r)), py::arg("r_hat"),
             py::arg("sigma_hat"), "Eq. 29: J_r(r_hat) = eta_hat_D(r_hat, 0).");
  module.def("j_gamma", py::vectorize(static_cast<Scalar2>(&j_gamma)), py::arg("gamma_hat_rad"),
             py::arg("sigma_hat"), "Eq. 30: J_gamma(gamma_hat) = eta_hat_D(0, gamma_hat).");
  module.def("j_r_min", py::vectorize(static_cast<Scalar1>(&j_r_min)), py::arg("sigma_hat"),
             "Eq. 31: sigma_hat^2/(sigma_hat^2 + 1).");
  module.def("j_gamma_min", py::vectorize(static_cast<Scalar1>(&j_gamma_min)), py::arg("sigma_hat"),
             "Eq. 32: 4 sigma_hat^2/(sigma_hat^2 + 1)^2.");
  module.def("j_crossings", &j_crossings, py::arg("sigma_hat"),
             "x in (0, pi] where J_gamma(x) = J_r(x), ascending.");
  module.def("phase_versus_range_threshold", &phase_versus_range_threshold,
             "The sigma_hat below which min J_gamma > min J_r (sqrt(3)).");
}

}  // namespace standoff::python
