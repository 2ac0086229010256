#include "standoff/information/fisher.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

#include "recursion.hpp"
#include "spd.hpp"
#include "standoff/error.hpp"

namespace standoff {
namespace {

std::string shape_of(const Eigen::MatrixXd& matrix) {
  return fmt::format("{}x{} matrix", matrix.rows(), matrix.cols());
}

void check_square(std::string_view field, const Eigen::MatrixXd& matrix, int dimension) {
  if (matrix.rows() != dimension || matrix.cols() != dimension) {
    throw InputError(
        field, shape_of(matrix),
        fmt::format("must be {0}x{0} (the state dimension of the target model)", dimension));
  }
  if (!matrix.allFinite()) {
    throw InputError(field, "a matrix with a non-finite entry", "every entry must be finite");
  }
  const double scale = matrix.cwiseAbs().maxCoeff();
  const double asymmetry = (matrix - matrix.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-12 * scale) {
    throw InputError(field,
                     fmt::format("a matrix with max |M - M^T| = {}", format_value(asymmetry)),
                     "must be symmetric");
  }
}

double smallest_eigenvalue(const Eigen::MatrixXd& symmetric) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(
      0.5 * (symmetric + symmetric.transpose()), Eigen::EigenvaluesOnly);
  return solver.eigenvalues()(0);
}

template <int N>
detail::Square<N> prior_information_fixed(const InformationOptions& options) {
  return detail::Square<N>(options.prior_information());
}

// The recursion of Eqs. 15–16 with optional process noise, calling visit(J_k) for k = 1..K:
//   J_k = (Φ J_{k-1}⁻¹ Φᵀ + Q)⁻¹ + M_k,
// computed as Ĵ = Φ⁻ᵀ J_{k-1} Φ⁻¹ followed (only when Q ≠ 0) by the positive semidefinite
// process-noise step of recursion.hpp — the kernels InformationFilter runs; no inverse of J.
// `velocity(row, J)` adds the information of the channels on the full state (range rate).
template <int N, typename Measurement, typename Visit, typename Velocity>
detail::Square<N> run_recursion(int epochs, const InformationOptions& options,
                                Measurement&& measurement, Visit&& visit, Velocity&& velocity) {
  detail::Square<N> information = prior_information_fixed<N>(options);
  detail::ProcessNoiseFactor<N> noise;
  if (options.process_noise) noise = detail::factor_process_noise<N>(*options.process_noise);
  for (int row = 0; row < epochs; ++row) {
    information = detail::predict<N>(information, options.step_s, noise);
    detail::add_to_position<N>(information, measurement(row));
    velocity(row, information);
    visit(information);
  }
  return information;
}

template <int N, typename Measurement, typename Visit>
detail::Square<N> run_recursion(int epochs, const InformationOptions& options,
                                Measurement&& measurement, Visit&& visit) {
  return run_recursion<N>(epochs, options, measurement, visit, [](int, detail::Square<N>&) {});
}

template <int N>
std::vector<Eigen::MatrixXd> fisher_information_fixed(const SensingGeometry& geometry,
                                                      const SensorModel& sensor,
                                                      const InformationOptions& options,
                                                      bool keep_all) {
  const std::array<double, channel_count> weights = sensor.weights();
  const bool planar = detail::is_planar_unlimited(geometry, sensor.limits);
  std::vector<Eigen::MatrixXd> history;
  if (keep_all) history.reserve(static_cast<std::size_t>(geometry.epochs()));
  const bool velocity_channels = sensor.measures_velocity();
  const detail::Square<N> last = run_recursion<N>(
      geometry.epochs(), options,
      [&](int row) {
        return detail::epoch_information(
            detail::epoch_channels(geometry, sensor.limits, planar, row), weights);
      },
      [&](const detail::Square<N>& information) {
        if (keep_all) history.emplace_back(information);
      },
      [&](int row, detail::Square<N>& information) {
        if (!velocity_channels) return;
        if constexpr (N == 4) {
          for (int i = 0; i < geometry.aircraft(); ++i) {
            information += velocity_channel_information(sensor, geometry.pose(row, i));
          }
        }
      });
  if (!keep_all) history.emplace_back(last);
  return history;
}

}  // namespace

void check_velocity_channels(const SensorModel& sensor, TargetModel model) {
  if (model == TargetModel::static_position && sensor.measures_velocity()) {
    throw InputError("sensor.range_rate_sigma_mps", format_value(sensor.range_rate_sigma_mps),
                     "the range rate depends on the target's velocity, which the static target "
                     "model does not estimate: set estimation.target_model = "
                     "\"constant_velocity\" or leave range_rate_sigma_mps out");
  }
}

int state_dimension(TargetModel model) {
  switch (model) {
    case TargetModel::static_position:
      return 2;
    case TargetModel::constant_velocity:
      return 4;
  }
  throw InputError("model", std::to_string(static_cast<int>(model)),
                   "must be static_position or constant_velocity");
}

SensingPose SensingGeometry::pose(int row, int aircraft) const {
  SensingPose pose;
  pose.range_m = range_m(row, aircraft);
  pose.bearing_rad = bearing_rad(row, aircraft);
  if (has_heights()) pose.height_m = height_m(row, aircraft);
  if (has_headings()) pose.heading_rad = heading_rad(row, aircraft);
  if (occluded.size() != 0) pose.occluded = occluded(row, aircraft);
  if (has_velocities()) {
    pose.relative_velocity_mps << relative_velocity_x_mps(row, aircraft),
        relative_velocity_y_mps(row, aircraft);
  }
  return pose;
}

void SensingGeometry::validate() const {
  const auto same_shape = [&](const Eigen::MatrixXd& matrix, std::string_view field) {
    if (matrix.rows() != range_m.rows() || matrix.cols() != range_m.cols()) {
      throw InputError(
          field, shape_of(matrix),
          fmt::format("must have the shape of geometry.range_m ({})", shape_of(range_m)));
    }
  };
  same_shape(bearing_rad, "geometry.bearing_rad");
  if (has_heights()) same_shape(height_m, "geometry.height_m");
  if (has_headings()) same_shape(heading_rad, "geometry.heading_rad");
  if (occluded.size() != 0 &&
      (occluded.rows() != range_m.rows() || occluded.cols() != range_m.cols())) {
    throw InputError("geometry.occluded", fmt::format("{}x{}", occluded.rows(), occluded.cols()),
                     fmt::format("must have the shape of geometry.range_m ({})", shape_of(range_m)));
  }
  if (has_velocities() || relative_velocity_y_mps.size() != 0) {
    same_shape(relative_velocity_x_mps, "geometry.relative_velocity_x_mps");
    same_shape(relative_velocity_y_mps, "geometry.relative_velocity_y_mps");
    if (!relative_velocity_x_mps.allFinite() || !relative_velocity_y_mps.allFinite()) {
      throw InputError("geometry.relative_velocity_x_mps", "a non-finite entry", "must be finite");
    }
  }
  for (Eigen::Index j = 0; j < range_m.rows(); ++j) {
    for (Eigen::Index i = 0; i < range_m.cols(); ++i) {
      const double range = range_m(j, i);
      if (!(range > 0.0) || !std::isfinite(range)) {
        throw InputError(fmt::format("geometry.range_m({}, {})", j, i), format_value(range),
                         "must be finite and > 0");
      }
      if (!std::isfinite(bearing_rad(j, i))) {
        throw InputError(fmt::format("geometry.bearing_rad({}, {})", j, i),
                         format_value(bearing_rad(j, i)), "must be finite");
      }
      if (has_heights() && !std::isfinite(height_m(j, i))) {
        throw InputError(fmt::format("geometry.height_m({}, {})", j, i),
                         format_value(height_m(j, i)), "must be finite");
      }
      if (has_headings() && !std::isfinite(heading_rad(j, i))) {
        throw InputError(fmt::format("geometry.heading_rad({}, {})", j, i),
                         format_value(heading_rad(j, i)), "must be finite");
      }
    }
  }
}

void SensingGeometry::validate_for(const SensorModel& sensor) const {
  validate();
  if (sensor.limits.field_of_regard_rad && !has_headings()) {
    throw InputError("geometry.heading_rad", "empty",
                     "the sensor has a field of regard, which needs the aircraft headings");
  }
  if (sensor.measures_velocity() && !has_velocities()) {
    throw InputError("geometry.relative_velocity_x_mps", "empty",
                     "the sensor measures the range rate, which needs the aircraft's velocity "
                     "relative to the target");
  }
}

void InformationOptions::validate() const {
  if (!(step_s > 0.0) || !std::isfinite(step_s)) {
    throw InputError("options.step_s", format_value(step_s), "must be finite and > 0");
  }
  const int dimension = state_dimension(model);
  if (prior_covariance) {
    check_square("options.prior_covariance", *prior_covariance, dimension);
    const Eigen::MatrixXd symmetric = 0.5 * (*prior_covariance + prior_covariance->transpose());
    bool regular = false;
    if (dimension == 2) {
      regular = !detail::factor_spd<2>(detail::Square<2>(symmetric)).singular;
    } else {
      regular = !detail::factor_spd<4>(detail::Square<4>(symmetric)).singular;
    }
    if (!regular) {
      throw InputError("options.prior_covariance",
                       fmt::format("a matrix with smallest eigenvalue {}",
                                   format_value(smallest_eigenvalue(symmetric))),
                       "must be symmetric positive definite (P_0; leave unset for no prior)");
    }
  }
  if (process_noise) {
    check_square("options.process_noise", *process_noise, dimension);
    const double smallest = smallest_eigenvalue(*process_noise);
    const double scale = process_noise->cwiseAbs().maxCoeff();
    if (smallest < -1e-12 * scale) {
      throw InputError("options.process_noise",
                       fmt::format("a matrix with smallest eigenvalue {}", format_value(smallest)),
                       "must be symmetric positive semidefinite");
    }
  }
}

Eigen::MatrixXd InformationOptions::transition() const { return transition_matrix(model, step_s); }

Eigen::MatrixXd InformationOptions::prior_information() const {
  validate();
  const int dimension = state_dimension(model);
  if (prior_covariance) {
    const Eigen::MatrixXd symmetric = 0.5 * (*prior_covariance + prior_covariance->transpose());
    const Eigen::LLT<Eigen::MatrixXd> cholesky(symmetric);
    Eigen::MatrixXd information = cholesky.solve(Eigen::MatrixXd::Identity(dimension, dimension));
    return 0.5 * (information + information.transpose());
  }
  if (model == TargetModel::static_position) return Eigen::MatrixXd::Zero(2, 2);
  // Eq. 36 inverted exactly: diag(1/p², 1/p², 1/v², 1/v²).
  return default_prior_covariance().diagonal().cwiseInverse().asDiagonal();
}

// Eq. 34 (identity for the static model). Domain: step_s finite and > 0.
Eigen::MatrixXd transition_matrix(TargetModel model, double step_s) {
  if (!(step_s > 0.0) || !std::isfinite(step_s)) {
    throw InputError("step_s", format_value(step_s), "must be finite and > 0");
  }
  const int dimension = state_dimension(model);
  Eigen::MatrixXd transition = Eigen::MatrixXd::Identity(dimension, dimension);
  if (model == TargetModel::constant_velocity) {
    transition(0, 2) = step_s;
    transition(1, 3) = step_s;
  }
  return transition;
}

// Eq. 36: P_0 = diag(p_max², p_max², v_max², v_max²).
Eigen::MatrixXd default_prior_covariance(double position_sigma_m, double velocity_sigma_mps) {
  if (!(position_sigma_m > 0.0) || !std::isfinite(position_sigma_m)) {
    throw InputError("position_sigma_m", format_value(position_sigma_m), "must be finite and > 0");
  }
  if (!(velocity_sigma_mps > 0.0) || !std::isfinite(velocity_sigma_mps)) {
    throw InputError("velocity_sigma_mps", format_value(velocity_sigma_mps),
                     "must be finite and > 0");
  }
  const double p2 = position_sigma_m * position_sigma_m;
  const double v2 = velocity_sigma_mps * velocity_sigma_mps;
  return Eigen::Vector4d(p2, p2, v2, v2).asDiagonal();
}

std::vector<Eigen::MatrixXd> fisher_information(const SensingGeometry& geometry,
                                                const SensorModel& sensor,
                                                const InformationOptions& options) {
  sensor.validate();
  geometry.validate_for(sensor);
  options.validate();
  check_velocity_channels(sensor, options.model);
  if (state_dimension(options.model) == 2) {
    return fisher_information_fixed<2>(geometry, sensor, options, true);
  }
  return fisher_information_fixed<4>(geometry, sensor, options, true);
}

Eigen::MatrixXd final_fisher_information(const SensingGeometry& geometry, const SensorModel& sensor,
                                         const InformationOptions& options) {
  sensor.validate();
  geometry.validate_for(sensor);
  options.validate();
  check_velocity_channels(sensor, options.model);
  if (state_dimension(options.model) == 2) {
    return fisher_information_fixed<2>(geometry, sensor, options, false).front();
  }
  return fisher_information_fixed<4>(geometry, sensor, options, false).front();
}

Eigen::Matrix2d ideal_measurement_information(const SensorModel& sensor, double standoff_m,
                                              int aircraft) {
  if (!(standoff_m > 0.0) || !std::isfinite(standoff_m)) {
    throw InputError("standoff_m", format_value(standoff_m), "must be finite and > 0");
  }
  if (aircraft < 1) {
    throw InputError("aircraft", std::to_string(aircraft), "must be >= 1");
  }
  sensor.validate();
  return detail::ideal_weight(sensor, standoff_m, aircraft) * Eigen::Matrix2d::Identity();
}

// The ideal team of docs/design.md: measurement information w·I₂ on the position at every epoch
// (recursion.hpp's ideal_weight; two aircraft at [r_min, r_min, π/2]), same prior, model and Q.
std::vector<Eigen::MatrixXd> ideal_fisher_information(int epochs, double standoff_m,
                                                      const SensorModel& sensor,
                                                      const InformationOptions& options,
                                                      int aircraft) {
  if (epochs < 0) {
    throw InputError("epochs", std::to_string(epochs), "must be >= 0");
  }
  if (!(standoff_m > 0.0) || !std::isfinite(standoff_m)) {
    throw InputError("standoff_m", format_value(standoff_m), "must be finite and > 0");
  }
  if (aircraft < 1) {
    throw InputError("aircraft", std::to_string(aircraft), "must be >= 1");
  }
  sensor.validate();
  options.validate();
  const double weight = detail::ideal_weight(sensor, standoff_m, aircraft);
  const Eigen::Matrix2d measurement = weight * Eigen::Matrix2d::Identity();
  std::vector<Eigen::MatrixXd> history;
  history.reserve(static_cast<std::size_t>(epochs));
  auto run = [&]<int N>() {
    run_recursion<N>(
        epochs, options, [&](int) { return measurement; },
        [&](const detail::Square<N>& information) { history.emplace_back(information); });
  };
  if (state_dimension(options.model) == 2) {
    run.template operator()<2>();
  } else {
    run.template operator()<4>();
  }
  return history;
}

}  // namespace standoff
