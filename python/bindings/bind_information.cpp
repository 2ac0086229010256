#include <limits>
#include <vector>

#include "bindings.hpp"
#include "standoff/error.hpp"
#include "standoff/information/basis.hpp"
#include "standoff/information/criteria.hpp"
#include "standoff/information/filter.hpp"
#include "standoff/information/fisher.hpp"
#include "standoff/information/history.hpp"
#include "standoff/information/nuisance.hpp"

namespace standoff::python {
namespace {

// A stack of square matrices as one (K, n, n) array.
py::array_t<double> stack(const std::vector<Eigen::MatrixXd>& matrices) {
  const auto count = static_cast<py::ssize_t>(matrices.size());
  const py::ssize_t n = matrices.empty() ? 0 : matrices.front().rows();
  py::array_t<double> out({count, n, n});
  auto view = out.mutable_unchecked<3>();
  for (py::ssize_t k = 0; k < count; ++k)
    for (py::ssize_t i = 0; i < n; ++i)
      for (py::ssize_t j = 0; j < n; ++j)
        view(k, i, j) = matrices[static_cast<std::size_t>(k)](i, j);
  return out;
}

}  // namespace

void bind_information(py::module_& module) {
  py::enum_<TargetModel>(module, "TargetModel", "Target motion model of the estimator.")
      .value("static_position", TargetModel::static_position, "state [x, y] (m), Phi = I")
      .value("constant_velocity", TargetModel::constant_velocity,
             "state [x, y, vx, vy] (m, m/s), Phi of Eq. 34");
  module.def("state_dimension", &state_dimension, py::arg("model"));

  py::class_<SensingGeometry>(module, "SensingGeometry",
                              "Relative geometry of each sensing epoch: row j is epoch k = j + 1, "
                              "column i aircraft i. range_m (m) > 0; bearing_rad (rad) is the "
                              "polar angle of the aircraft seen from the target.")
      .def(py::init([](Eigen::MatrixXd range_m, Eigen::MatrixXd bearing_rad,
                       Eigen::MatrixXd height_m, Eigen::MatrixXd heading_rad) {
             SensingGeometry geometry{std::move(range_m), std::move(bearing_rad),
                                      std::move(height_m), std::move(heading_rad)};
             geometry.validate();
             return geometry;
           }),
           py::arg("range_m"), py::arg("bearing_rad"), py::arg("height_m") = Eigen::MatrixXd(),
           py::arg("heading_rad") = Eigen::MatrixXd(),
           "height_m (aircraft above target, m) and heading_rad (aircraft heading, for a field "
           "of regard) are optional: empty means 0 / unknown.")
      .def_readwrite("range_m", &SensingGeometry::range_m)
      .def_readwrite("bearing_rad", &SensingGeometry::bearing_rad)
      .def_readwrite("height_m", &SensingGeometry::height_m)
      .def_readwrite("heading_rad", &SensingGeometry::heading_rad)
      .def_property_readonly("epochs", &SensingGeometry::epochs)
      .def_property_readonly("aircraft", &SensingGeometry::aircraft)
      .def("validate", &SensingGeometry::validate);

  py::class_<InformationOptions>(module, "InformationOptions",
                                 "Target model, step T_s (s), prior covariance P_0 (None: the "
                                 "model's default) and process noise Q per step (None: none).")
      .def(py::init([](TargetModel model, double step_s, std::optional<Eigen::MatrixXd> prior,
                       std::optional<Eigen::MatrixXd> noise) {
             InformationOptions options{model, step_s, std::move(prior), std::move(noise)};
             options.validate();
             return options;
           }),
           py::arg("model") = TargetModel::static_position, py::arg("step_s") = 1.0,
           py::arg("prior_covariance") = py::none(), py::arg("process_noise") = py::none())
      .def_readwrite("model", &InformationOptions::model)
      .def_readwrite("step_s", &InformationOptions::step_s)
      .def_readwrite("prior_covariance", &InformationOptions::prior_covariance)
      .def_readwrite("process_noise", &InformationOptions::process_noise)
      .def("validate", &InformationOptions::validate)
      .def("transition", &InformationOptions::transition, "Phi (Eq. 34)")
      .def("prior_information", &InformationOptions::prior_information, "J_0 = P_0^-1");

  module.def("transition_matrix", &transition_matrix, py::arg("model"), py::arg("step_s"));
  module.def("default_prior_covariance", &default_prior_covariance,
             py::arg("position_sigma_m") = 1000.0, py::arg("velocity_sigma_mps") = 100.0,
             "Eq. 36: diag(p^2, p^2, v^2, v^2).");
  module.def(
      "fisher_information",
      [](const SensingGeometry& geometry, const SensorModel& sensor,
         const InformationOptions& options) {
        return stack(fisher_information(geometry, sensor, options));
      },
      py::arg("geometry"), py::arg("sensor"), py::arg("options"),
      "J_1 ... J_K (Eqs. 15-16, with process noise the posterior CRLB recursion) as a "
      "(K, n, n) array.");
  module.def("final_fisher_information", &final_fisher_information, py::arg("geometry"),
             py::arg("sensor"), py::arg("options"), "J_K only.");
  module.def(
      "ideal_fisher_information",
      [](int epochs, double standoff_m, const SensorModel& sensor,
         const InformationOptions& options, int aircraft) {
        return stack(ideal_fisher_information(epochs, standoff_m, sensor, options, aircraft));
      },
      py::arg("epochs"), py::arg("standoff_m"), py::arg("sensor"), py::arg("options"),
      py::arg("aircraft") = 2,
      "The ideal team's J_1 ... J_K, (K, n, n): measurement information "
      "(aircraft/2)(1/sigma_R^2 + 1/(r_min^2 sigma_theta^2)) I on the position at every epoch.");

  py::class_<Criteria>(module, "Criteria",
                       "det, log_det; per block of J^-1: a_position_m2 (trace, m^2), "
                       "e_position_m (sqrt of the largest eigenvalue, m; = rho_max_m), "
                       "a_velocity_m2ps2 ((m/s)^2), e_velocity_mps (m/s; 0 without velocity "
                       "states); singular.")
      .def_readonly("det", &Criteria::det)
      .def_readonly("log_det", &Criteria::log_det)
      .def_readonly("a_position_m2", &Criteria::a_position_m2)
      .def_readonly("e_position_m", &Criteria::e_position_m)
      .def_readonly("a_velocity_m2ps2", &Criteria::a_velocity_m2ps2)
      .def_readonly("e_velocity_mps", &Criteria::e_velocity_mps)
      .def_readonly("rho_max_m", &Criteria::rho_max_m)
      .def_readonly("has_velocity", &Criteria::has_velocity)
      .def_readonly("singular", &Criteria::singular)
      .def("__repr__", [](const Criteria& c) {
        return "Criteria(det=" + format_value(c.det) + ", log_det=" + format_value(c.log_det) +
               ", a_position_m2=" + format_value(c.a_position_m2) +
               ", a_velocity_m2ps2=" + format_value(c.a_velocity_m2ps2) +
               ", e_velocity_mps=" + format_value(c.e_velocity_mps) +
               ", rho_max_m=" + format_value(c.rho_max_m) +
               ", singular=" + (c.singular ? "True" : "False") + ")";
      });
  module.def("evaluate_criteria", &evaluate_criteria, py::arg("information"),
             "Criteria of a 2x2 or 4x4 Fisher information matrix; singular -> det 0, rho inf.");
  module.def("log_determinant", &log_determinant, py::arg("information"));
  module.def("position_covariance_bound", &position_covariance_bound, py::arg("information"),
             "(J^-1) on the position (m^2); ValueError when J is singular.");

  py::class_<InformationBasis>(
      module, "InformationBasis",
      "J_k(sigma_R, sigma_theta) = C_k + A_k/sigma_R^2 + B_k/sigma_theta^2 "
      "accumulated once per trajectory (no process noise).")
      .def(py::init<const SensingGeometry&, const InformationOptions&, const SensorLimits&>(),
           py::arg("geometry"), py::arg("options"), py::arg("limits") = SensorLimits{})
      .def_property_readonly("epochs", &InformationBasis::epochs)
      .def_property_readonly("dimension", &InformationBasis::dimension)
      .def("information", &InformationBasis::information, py::arg("k"), py::arg("sensor"),
           "J_k for epoch k in 1..epochs.")
      .def("prior_part", &InformationBasis::prior_part, py::arg("k"))
      .def("range_part", &InformationBasis::range_part, py::arg("k"))
      .def("bearing_part", &InformationBasis::bearing_part, py::arg("k"))
      .def("eta_hat", &InformationBasis::eta_hat, py::arg("k"), py::arg("sigma_hat"),
           py::arg("standoff_m"), py::arg("bearing_sigma_rad"),
           py::arg("elevation_sigma_rad") = std::numeric_limits<double>::infinity(),
           "eta_hat_k = det J_k / det J_k^ideal for each sigma_hat of the array "
           "(sigma_theta = bearing_sigma_rad, sigma_R = r_min sigma_theta / sigma_hat).",
           py::call_guard<py::gil_scoped_release>());

  py::class_<InformationHistory>(module, "InformationHistory",
                                 "Criteria epoch by epoch, k = 1..K; arrays named like the "
                                 "columns of information.csv.")
      .def_readonly("epoch", &InformationHistory::epoch)
      .def_readonly("log_det", &InformationHistory::log_det)
      .def_readonly("eta_hat", &InformationHistory::eta_hat)
      .def_readonly("rho_max_m", &InformationHistory::rho_max_m)
      .def_readonly("a_position_m2", &InformationHistory::a_position_m2)
      .def_readonly("a_velocity_m2ps2", &InformationHistory::a_velocity_m2ps2)
      .def_readonly("e_velocity_mps", &InformationHistory::e_velocity_mps)
      .def_readonly("position_covariance_m2", &InformationHistory::position_covariance_m2,
                    "epochs x 3: xx, xy, yy of the 2x2 position CRLB (m^2)")
      .def_readonly("has_velocity", &InformationHistory::has_velocity)
      .def_readonly("singular", &InformationHistory::singular)
      .def_readonly("hybrid", &InformationHistory::hybrid)
      .def_readonly("rho_max_noise_only_m", &InformationHistory::rho_max_noise_only_m)
      .def_property_readonly("epochs", &InformationHistory::epochs);
  py::class_<InformationFilter>(module, "InformationFilter",
                                "The step-wise information filter: predict() (Phi, Q), then "
                                "update(sensor, poses) with one SensingPose per aircraft; "
                                "information() is J_k, criteria() its criteria.")
      .def(py::init<const InformationOptions&>(), py::arg("options"))
      .def_property_readonly("dimension", &InformationFilter::dimension)
      .def_property_readonly("epoch", &InformationFilter::epoch)
      .def("predict", &InformationFilter::predict)
      .def("add_position_information", &InformationFilter::add_position_information,
           py::arg("information"))
      .def(
          "update",
          [](InformationFilter& filter, const SensorModel& sensor,
             const std::vector<SensingPose>& poses) { filter.update(sensor, poses); },
          py::arg("sensor"), py::arg("poses"))
      .def(
          "step",
          [](InformationFilter& filter, const SensorModel& sensor,
             const std::vector<SensingPose>& poses) { filter.step(sensor, poses); },
          py::arg("sensor"), py::arg("poses"))
      .def("information", &InformationFilter::information)
      .def("criteria", &InformationFilter::criteria);
  py::class_<NavigationError>(module, "NavigationError",
                              "One aircraft's own position error: horizontal and vertical sigma "
                              "(m), constant or Gauss-Markov with correlation_time_s.")
      .def(py::init([](double horizontal, double vertical, double correlation_time_s) {
             return NavigationError{horizontal, vertical, correlation_time_s};
           }),
           py::arg("horizontal_sigma_m") = 0.0, py::arg("vertical_sigma_m") = 0.0,
           py::arg("correlation_time_s") = std::numeric_limits<double>::infinity())
      .def_readwrite("horizontal_sigma_m", &NavigationError::horizontal_sigma_m)
      .def_readwrite("vertical_sigma_m", &NavigationError::vertical_sigma_m)
      .def_readwrite("correlation_time_s", &NavigationError::correlation_time_s);
  py::class_<NuisanceModel>(module, "NuisanceModel",
                            "Sensor biases per channel (bias_sigma, in the channel's unit, "
                            "radians for angles) and navigation errors per aircraft: the error "
                            "budget of docs/error-budget.md.")
      .def(py::init<>())
      .def_property(
          "bias_sigma",
          [](const NuisanceModel& model) {
            return std::vector<double>(model.bias_sigma.begin(), model.bias_sigma.end());
          },
          [](NuisanceModel& model, const std::vector<double>& values) {
            if (values.size() != model.bias_sigma.size()) {
              throw InputError("bias_sigma", std::to_string(values.size()) + " values",
                               "must be one per channel (" +
                                   std::to_string(model.bias_sigma.size()) + ")");
            }
            std::copy(values.begin(), values.end(), model.bias_sigma.begin());
          })
      .def_readwrite("navigation", &NuisanceModel::navigation)
      .def("empty", &NuisanceModel::empty)
      .def("validate", &NuisanceModel::validate, py::arg("aircraft"));
  py::class_<HybridInformationFilter>(module, "HybridInformationFilter",
                                      "The information of the target and every nuisance "
                                      "parameter; criteria() is the hybrid bound on the target.")
      .def(py::init<const InformationOptions&, const SensorModel&, const NuisanceModel&, int>(),
           py::arg("options"), py::arg("sensor"), py::arg("nuisance"), py::arg("aircraft"))
      .def_property_readonly("dimension", &HybridInformationFilter::dimension)
      .def_property_readonly("parameter_names", &HybridInformationFilter::parameter_names)
      .def("predict", &HybridInformationFilter::predict)
      .def(
          "update",
          [](HybridInformationFilter& filter, const SensorModel& sensor,
             const std::vector<SensingPose>& poses) { filter.update(sensor, poses); },
          py::arg("sensor"), py::arg("poses"))
      .def(
          "step",
          [](HybridInformationFilter& filter, const SensorModel& sensor,
             const std::vector<SensingPose>& poses) { filter.step(sensor, poses); },
          py::arg("sensor"), py::arg("poses"))
      .def("information", &HybridInformationFilter::information)
      .def("target_information", &HybridInformationFilter::target_information)
      .def("criteria", &HybridInformationFilter::criteria);
  module.def(
      "information_history",
      [](const SensingGeometry& geometry, const SensorModel& sensor,
         const InformationOptions& options, double standoff_m, const NuisanceModel& nuisance) {
        return information_history(geometry, sensor, options, standoff_m, nuisance);
      },
      py::arg("geometry"), py::arg("sensor"), py::arg("options"), py::arg("standoff_m"),
      py::arg("nuisance") = NuisanceModel{},
      "Criteria and eta_hat (normalised by the ideal team at r_min = standoff_m) at every "
      "epoch; with a nuisance model the criteria are the hybrid bound (eta_hat stays "
      "noise-only).",
      py::call_guard<py::gil_scoped_release>());
}

}  // namespace standoff::python
