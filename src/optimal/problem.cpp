// The optimum's problem (optimal/optimum.hpp): the open-loop controls, the criterion at the
// horizon with its analytic gradient, and the standoff constraints with their Jacobian. No
// optimiser here: optimizer.cpp drives NLopt on it.
//
// Gradient. The criterion s depends on the controls z only through the aircraft positions p_{i,k}
// at the epochs k = 1..K (the headings enter only the field of regard, a mask that is piecewise
// constant in them, whose boundary has no derivative; docs/optimum.md). So
//   ds/dz = Σ_k Σ_i (∂s/∂p_{i,k}) (∂p_{i,k}/∂z),
// with ∂p/∂z the forward sensitivities of the exact unicycle step (3 × variables per aircraft,
// updated each step by the step's Jacobian), and ∂s/∂p_{i,k} = ⟨G_k, ∂M_{i,k}/∂p⟩, where
// G_k = ∂s/∂M_k comes from the adjoint of the recursion J_k = Φ⁻ᵀ J_{k−1} Φ⁻¹ + M_k:
// G_K = ∂s/∂J_K and G_{k−1} = Φ⁻¹ G_k Φ⁻ᵀ. ∂M/∂p is the derivative of the measurement
// information of one aircraft (every position channel, P_d and the range-dependent factor), by
// forward-mode automatic differentiation of the formulas of sensing/sensor_model.hpp.
#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <unsupported/Eigen/AutoDiff>

#include "standoff/error.hpp"
#include "standoff/information/criteria.hpp"
#include "standoff/optimal/optimum.hpp"

namespace standoff {

std::string_view optimum_criterion_name(OptimumCriterion criterion) {
  switch (criterion) {
    case OptimumCriterion::log_det:
      return "log_det";
    case OptimumCriterion::a_position:
      return "a_position";
    case OptimumCriterion::rho_max:
      return "rho_max";
  }
  throw InternalError("optimum_criterion_name: an OptimumCriterion without a name");
}

OptimumCriterion parse_optimum_criterion(std::string_view name, std::string_view field) {
  for (const OptimumCriterion criterion :
       {OptimumCriterion::log_det, OptimumCriterion::a_position, OptimumCriterion::rho_max}) {
    if (name == optimum_criterion_name(criterion)) return criterion;
  }
  throw InputError(field, name,
                   "must be log_det (maximise log det J_K), a_position (minimise the trace of "
                   "the position bound, m^2) or rho_max (minimise the final rho_max, m)");
}

double optimum_criterion_value(OptimumCriterion criterion, const Eigen::MatrixXd& information) {
  const Criteria criteria = evaluate_criteria(information);
  switch (criterion) {
    case OptimumCriterion::log_det:
      return criteria.log_det;
    case OptimumCriterion::a_position:
      return criteria.a_position_m2;
    case OptimumCriterion::rho_max:
      return criteria.rho_max_m;
  }
  throw InternalError("optimum_criterion_value: unknown criterion");
}

bool optimum_criterion_better(OptimumCriterion criterion, double a, double b) {
  return criterion == OptimumCriterion::log_det ? a > b : a < b;
}

namespace {

using Dual = Eigen::AutoDiffScalar<Eigen::Vector2d>;

// Σ_c w_c P_d U_c of one aircraft in view at horizontal offset d = p_a − p_t and height Δh, as
// sensing/sensor_model.hpp writes it in d: U_range = (s/r_ref)^(−2p) ddᵀ/s²,
// U_bearing = qqᵀ/ρ⁴ with q = [d_y, −d_x], U_elevation = Δh² ddᵀ/(s⁴ρ²). Templated so that the
// same lines give the value (double) and its derivative in d (Dual).
template <class T>
Eigen::Matrix<T, 2, 2> measurement_information_of(const T& dx, const T& dy, double height_m,
                                                  const SensorModel& sensor) {
  using std::pow;
  using std::sqrt;
  const T rho2 = dx * dx + dy * dy;
  const T s2 = rho2 + height_m * height_m;
  Eigen::Matrix<T, 2, 2> information;
  information.setZero();
  const double range_weight = sensor.range_weight();
  if (range_weight > 0.0) {
    T factor = range_weight / s2;
    const double exponent = sensor.limits.range_sigma_exponent;
    if (exponent != 0.0) {
      factor *= pow(sqrt(s2) / sensor.limits.range_sigma_reference_m, -2.0 * exponent);
    }
    information(0, 0) += factor * dx * dx;
    information(0, 1) += factor * dx * dy;
    information(1, 1) += factor * dy * dy;
  }
  const double bearing_weight = sensor.bearing_weight();
  if (bearing_weight > 0.0) {
    const T factor = bearing_weight / (rho2 * rho2);
    information(0, 0) += factor * dy * dy;
    information(0, 1) -= factor * dx * dy;
    information(1, 1) += factor * dx * dx;
  }
  const double elevation_weight = sensor.elevation_weight();
  if (elevation_weight > 0.0 && height_m != 0.0) {
    const T factor = elevation_weight * height_m * height_m / (s2 * s2 * rho2);
    information(0, 0) += factor * dx * dx;
    information(0, 1) += factor * dx * dy;
    information(1, 1) += factor * dy * dy;
  }
  information(1, 0) = information(0, 1);
  return information * T(sensor.limits.detection_probability);
}

// d/dh of sinc(h) = (h cos h − sin h)/h², with its series near 0.
double sinc_derivative(double h) {
  if (std::abs(h) < 1e-3) return h * (-1.0 / 3.0 + h * h / 30.0);
  return (h * std::cos(h) - std::sin(h)) / (h * h);
}

}  // namespace

// The states of one forward pass: per aircraft, rows k = 0..K, and (optionally) the sensitivity
// of each row's position to the aircraft's own variables (2 × 2B per row).
struct OptimumProblem::Pass {
  std::vector<std::vector<AircraftState>> states;          // [aircraft][row]
  // [aircraft]: rows 2k, 2k + 1 are ∂(x, y)_k/∂z of the aircraft's own variables (2(K+1) × 2B)
  std::vector<Eigen::MatrixXd> sensitivity;
  std::vector<Eigen::Vector2d> target_m;                   // [row]
};

OptimumProblem::OptimumProblem(const Scenario& scenario, const OptimumOptions& options)
    : scenario_(scenario), options_(options) {
  scenario_.validate();
  if (options.block_steps < 1 || options.block_steps > max_time_steps) {
    throw InputError("--block-steps", std::to_string(options.block_steps),
                     "must be an integer >= 1 (the steps between two control knots)");
  }
  if (!(options.constraint_tolerance_m >= 0.0) || !std::isfinite(options.constraint_tolerance_m)) {
    throw InputError("constraint_tolerance_m", format_value(options.constraint_tolerance_m),
                     "must be finite and >= 0");
  }
  if (scenario_.sensor.measures_velocity()) {
    throw NotYetError(
        "optimize with a sensor that measures the range rate (sensor.range_rate_sigma_mps): its "
        "information depends on the airspeeds, whose gradient is not built yet");
  }
  if (!scenario_.nuisance.empty()) {
    throw NotYetError(
        "optimize with sensor biases or navigation errors: the optimum is of the noise-only "
        "bound; remove the <channel>_bias_sigma_* and navigation_sigma_m keys");
  }
  const InformationOptions information = scenario_.information_options();
  if (information.process_noise && information.process_noise->cwiseAbs().maxCoeff() > 0.0) {
    throw NotYetError(
        "optimize with process noise (estimation.process_noise_*): the adjoint of the "
        "posterior CRLB recursion is not built yet");
  }
  aircraft_ = static_cast<int>(scenario_.aircraft.size());
  steps_ = scenario_.time.steps;
  if (steps_ < 1) {
    throw InputError("time.steps", std::to_string(steps_),
                     "must be >= 1 for an optimisation (the criterion is at the horizon K)");
  }
  // Knots at steps 0, L, 2L, ... until one lies at or beyond the last applied step K − 1.
  blocks_ = (std::max(steps_ - 1, 0) + options.block_steps - 1) / options.block_steps + 1;
  intervals_ = (steps_ + options.block_steps - 1) / options.block_steps;
  dimension_ = state_dimension(information.model);
  minimum_range_m_ = scenario_.policy.minimum_range_m();
  transition_inverse_ = information.transition().inverse();
  prior_ = information.prior_information();
}

Eigen::MatrixXd OptimumProblem::speeds_mps(const Eigen::VectorXd& controls) const {
  Eigen::MatrixXd speeds(blocks_, aircraft_);
  for (int i = 0; i < aircraft_; ++i) {
    const AircraftLimits& limits = scenario_.aircraft[i].limits;
    const double mid = 0.5 * (limits.min_speed_mps + limits.max_speed_mps);
    const double half = 0.5 * (limits.max_speed_mps - limits.min_speed_mps);
    for (int b = 0; b < blocks_; ++b) {
      speeds(b, i) = mid + half * std::clamp(controls(2 * (i * blocks_ + b)), -1.0, 1.0);
    }
  }
  return speeds;
}

Eigen::MatrixXd OptimumProblem::turn_rates_radps(const Eigen::VectorXd& controls) const {
  Eigen::MatrixXd rates(blocks_, aircraft_);
  for (int i = 0; i < aircraft_; ++i) {
    const double limit = scenario_.aircraft[i].limits.turn_rate_limit_radps;
    for (int b = 0; b < blocks_; ++b) {
      rates(b, i) = limit * std::clamp(controls(2 * (i * blocks_ + b) + 1), -1.0, 1.0);
    }
  }
  return rates;
}

OptimumProblem::Pass OptimumProblem::forward(const Eigen::VectorXd& controls,
                                             bool sensitivities) const {
  if (controls.size() != variables()) {
    throw InputError("controls", std::to_string(controls.size()),
                     fmt::format("must have {} entries (2 per aircraft and block)", variables()));
  }
  const double step_s = scenario_.time.step_s;
  const Eigen::MatrixXd speeds = speeds_mps(controls);
  const Eigen::MatrixXd rates = turn_rates_radps(controls);
  Pass pass;
  pass.target_m.resize(static_cast<std::size_t>(steps_) + 1);
  for (int k = 0; k <= steps_; ++k) {
    pass.target_m[k] = scenario_.target.position_m + (k * step_s) * scenario_.target.velocity_mps;
  }
  pass.states.resize(aircraft_);
  if (sensitivities) pass.sensitivity.resize(aircraft_);
  const int own = 2 * blocks_;
  for (int i = 0; i < aircraft_; ++i) {
    const AircraftSpec& spec = scenario_.aircraft[i];
    const double half_speed = 0.5 * (spec.limits.max_speed_mps - spec.limits.min_speed_mps);
    const double turn_limit = spec.limits.turn_rate_limit_radps;
    std::vector<AircraftState>& states = pass.states[i];
    states.resize(static_cast<std::size_t>(steps_) + 1);
    states[0] = {spec.position_m, spec.heading_rad};
    Eigen::MatrixXd sensitivity;  // 3 × 2B: ∂(x, y, ψ)/∂z of the current row
    if (sensitivities) {
      sensitivity.setZero(3, own);
      pass.sensitivity[i].setZero(2 * (steps_ + 1), own);
    }
    for (int k = 0; k < steps_; ++k) {
      // The command of step k, linear between knots b and b + 1 (weight α on b + 1).
      const int b = k / options_.block_steps;
      const double alpha =
          static_cast<double>(k - b * options_.block_steps) / options_.block_steps;
      const int next = std::min(b + 1, blocks_ - 1);
      const AircraftCommand command{(1.0 - alpha) * speeds(b, i) + alpha * speeds(next, i),
                                    (1.0 - alpha) * rates(b, i) + alpha * rates(next, i)};
      const AircraftState& state = states[k];
      states[k + 1] = propagate(state, command, scenario_.wind_velocity_mps, step_s);
      if (!sensitivities) continue;
      // The step's Jacobian (kinematics.hpp's exact step): with h = ωT/2, m = ψ + h and the chord
      // c = u T sinc(h), p' = p + c [cos m, sin m] + v_w T and ψ' = ψ + 2h.
      const double h = 0.5 * command.turn_rate_radps * step_s;
      const double m = state.heading_rad + h;
      const double cos_m = std::cos(m), sin_m = std::sin(m);
      const double chord = command.speed_mps * step_s * sinc(h);
      // ∂p'/∂ψ: the chord rotates with the heading.
      sensitivity.row(0) += (-chord * sin_m) * sensitivity.row(2);
      sensitivity.row(1) += (chord * cos_m) * sensitivity.row(2);
      // ∂/∂u and ∂/∂ω of this step, spread over the variables of knots b and b + 1.
      const double du_sinc = step_s * sinc(h);
      const double dchord_domega = command.speed_mps * step_s * sinc_derivative(h) * 0.5 * step_s;
      const Eigen::Vector3d d_speed(du_sinc * cos_m, du_sinc * sin_m, 0.0);
      const Eigen::Vector3d d_rate(dchord_domega * cos_m - chord * sin_m * 0.5 * step_s,
                                   dchord_domega * sin_m + chord * cos_m * 0.5 * step_s, step_s);
      for (const auto& [knot, weight] : {std::pair{b, 1.0 - alpha}, std::pair{next, alpha}}) {
        if (weight == 0.0) continue;
        sensitivity.col(2 * knot) += (weight * half_speed) * d_speed;
        sensitivity.col(2 * knot + 1) += (weight * turn_limit) * d_rate;
      }
      pass.sensitivity[i].middleRows(2 * (k + 1), 2) = sensitivity.topRows(2);
    }
  }
  return pass;
}

double OptimumProblem::score(const Eigen::VectorXd& controls, Eigen::VectorXd* gradient) const {
  const bool want_gradient = gradient != nullptr;
  const Pass pass = forward(controls, want_gradient);
  const int d = dimension_;
  const SensorModel& sensor = scenario_.sensor;
  // ∂M_{i,k}/∂d_x and ∂/∂d_y per epoch and aircraft (zero when out of view).
  std::vector<Eigen::Matrix2d> dm_dx, dm_dy;
  if (want_gradient) {
    dm_dx.assign(static_cast<std::size_t>(steps_) * aircraft_, Eigen::Matrix2d::Zero());
    dm_dy = dm_dx;
  }
  Eigen::MatrixXd information = prior_;
  const Eigen::MatrixXd transition_inverse_t = transition_inverse_.transpose();
  for (int k = 1; k <= steps_; ++k) {
    information = transition_inverse_t * information * transition_inverse_;
    for (int i = 0; i < aircraft_; ++i) {
      const AircraftState& state = pass.states[i][k];
      const Eigen::Vector2d offset = state.position_m - pass.target_m[k];
      SensingPose pose;
      pose.range_m = offset.norm();
      pose.bearing_rad = std::atan2(offset.y(), offset.x());
      pose.height_m = scenario_.aircraft[i].altitude_m - scenario_.target.altitude_m;
      pose.heading_rad = state.heading_rad;
      if (!in_view(sensor.limits, pose) || !(pose.range_m > 0.0)) continue;
      if (!want_gradient) {
        information.topLeftCorner<2, 2>() +=
            measurement_information_of<double>(offset.x(), offset.y(), pose.height_m, sensor);
        continue;
      }
      const Dual dx(offset.x(), Eigen::Vector2d::UnitX());
      const Dual dy(offset.y(), Eigen::Vector2d::UnitY());
      const Eigen::Matrix<Dual, 2, 2> m = measurement_information_of<Dual>(dx, dy, pose.height_m,
                                                                            sensor);
      const std::size_t slot = static_cast<std::size_t>(k - 1) * aircraft_ + i;
      for (int r = 0; r < 2; ++r) {
        for (int c = 0; c < 2; ++c) {
          information(r, c) += m(r, c).value();
          dm_dx[slot](r, c) = m(r, c).derivatives()(0);
          dm_dy[slot](r, c) = m(r, c).derivatives()(1);
        }
      }
    }
  }
  // The score and G = ∂s/∂J_K (ds = ⟨G, dJ⟩), from a Cholesky factorisation of J_K.
  const Eigen::LLT<Eigen::MatrixXd> factor(information);
  if (factor.info() != Eigen::Success) {
    // J_K not positive definite (nothing measured in some direction): the worst score, flat.
    if (gradient) gradient->setZero(variables());
    return -1e300;
  }
  const Eigen::MatrixXd inverse = factor.solve(Eigen::MatrixXd::Identity(d, d));
  double value = 0.0;
  Eigen::MatrixXd g;
  switch (options_.criterion) {
    case OptimumCriterion::log_det:
      value = 2.0 * factor.matrixLLT().diagonal().array().log().sum();
      g = inverse;
      break;
    case OptimumCriterion::a_position: {
      value = -inverse.topLeftCorner<2, 2>().trace();
      // −tr(E J⁻¹ Eᵀ) has the derivative J⁻¹ Eᵀ E J⁻¹.
      g = inverse.leftCols(2) * inverse.topRows(2);
      break;
    }
    case OptimumCriterion::rho_max: {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(inverse.topLeftCorner<2, 2>());
      const double largest = eigen.eigenvalues()(1);
      const Eigen::Vector2d direction = eigen.eigenvectors().col(1);
      const double rho = std::sqrt(std::max(largest, 0.0));
      value = -rho;
      // dλ = vᵀ dP v with dP = −E J⁻¹ dJ J⁻¹ Eᵀ; s = −√λ.
      const Eigen::VectorXd w = inverse.leftCols(2) * direction;
      g = (w * w.transpose()) / (2.0 * rho);
      break;
    }
  }
  if (!want_gradient) return value;
  gradient->setZero(variables());
  Eigen::MatrixXd adjoint = 0.5 * (g + g.transpose());
  const int own = 2 * blocks_;
  for (int k = steps_; k >= 1; --k) {
    const Eigen::Matrix2d block = adjoint.topLeftCorner<2, 2>();
    for (int i = 0; i < aircraft_; ++i) {
      const std::size_t slot = static_cast<std::size_t>(k - 1) * aircraft_ + i;
      const Eigen::Vector2d ds_dp(block.cwiseProduct(dm_dx[slot]).sum(),
                                  block.cwiseProduct(dm_dy[slot]).sum());
      if (ds_dp.isZero(0.0)) continue;
      gradient->segment(i * own, own).noalias() +=
          pass.sensitivity[i].middleRows(2 * k, 2).transpose() * ds_dp;
    }
    adjoint = transition_inverse_ * adjoint * transition_inverse_t;
  }
  return value;
}

double OptimumProblem::criterion_value(const Eigen::VectorXd& controls) const {
  return options_.criterion == OptimumCriterion::log_det ? score(controls) : -score(controls);
}

Eigen::MatrixXd OptimumProblem::final_information(const Eigen::VectorXd& controls) const {
  const Trajectory flown = trajectory(controls);
  return final_fisher_information(flown.sensing_geometry(), scenario_.sensor,
                                  scenario_.information_options());
}

Eigen::VectorXd OptimumProblem::constraint_values(const Eigen::VectorXd& controls,
                                                  Eigen::MatrixXd* jacobian) const {
  const Pass pass = forward(controls, jacobian != nullptr);
  Eigen::VectorXd values(constraints());
  if (jacobian) jacobian->setZero(constraints(), variables());
  const int own = 2 * blocks_;
  for (int i = 0; i < aircraft_; ++i) {
    for (int k = 1; k <= steps_; ++k) {
      const Eigen::Vector2d offset = pass.states[i][k].position_m - pass.target_m[k];
      const double range = offset.norm();
      const int row = i * steps_ + (k - 1);
      values(row) = 1.0 - range / minimum_range_m_;
      if (jacobian && range > 0.0) {
        jacobian->block(row, i * own, 1, own) =
            -(offset / (range * minimum_range_m_)).transpose() *
            pass.sensitivity[i].middleRows(2 * k, 2);
      }
    }
  }
  return values;
}

Eigen::VectorXd OptimumProblem::aggregated_constraint_values(const Eigen::VectorXd& controls,
                                                             Eigen::MatrixXd* jacobian) const {
  Eigen::MatrixXd full;
  const Eigen::VectorXd values = constraint_values(controls, jacobian ? &full : nullptr);
  Eigen::VectorXd aggregated(aggregated_constraints());
  if (jacobian) jacobian->setZero(aggregated_constraints(), variables());
  const int spacing = options_.block_steps;
  for (int i = 0; i < aircraft_; ++i) {
    for (int b = 0; b < intervals_; ++b) {
      const int first = i * steps_ + b * spacing;  // epoch b L + 1
      const int count = std::min(spacing, steps_ - b * spacing);
      const auto part = values.segment(first, count);
      const double largest = part.maxCoeff();
      const Eigen::ArrayXd weights = (kAggregationSharpness * (part.array() - largest)).exp();
      const double total = weights.sum();
      const int row = i * intervals_ + b;
      aggregated(row) = largest + std::log(total) / kAggregationSharpness;
      if (jacobian) {
        jacobian->row(row) = (weights / total).matrix().transpose() * full.middleRows(first, count);
      }
    }
  }
  return aggregated;
}

double OptimumProblem::violation_m(const Eigen::VectorXd& controls) const {
  return std::max(0.0, constraint_values(controls).maxCoeff() * minimum_range_m_);
}

Trajectory OptimumProblem::trajectory(const Eigen::VectorXd& controls) const {
  const Pass pass = forward(controls, false);
  const Eigen::MatrixXd speeds = speeds_mps(controls);
  const Eigen::MatrixXd rates = turn_rates_radps(controls);
  const int rows = steps_ + 1;
  Trajectory trajectory;
  trajectory.step_s = scenario_.time.step_s;
  trajectory.resize_motion(rows, aircraft_);
  trajectory.placed.setConstant(rows, aircraft_, false);
  trajectory.target_x_m.resize(rows);
  trajectory.target_y_m.resize(rows);
  if (aircraft_ == 2) trajectory.gamma_rad.resize(rows);
  trajectory.aircraft_altitude_m.resize(aircraft_);
  for (int i = 0; i < aircraft_; ++i) {
    trajectory.aircraft_altitude_m(i) = scenario_.aircraft[i].altitude_m;
  }
  trajectory.target_altitude_m = scenario_.target.altitude_m;
  for (int k = 0; k < rows; ++k) {
    trajectory.time_s(k) = k * scenario_.time.step_s;
    trajectory.target_x_m(k) = pass.target_m[k].x();
    trajectory.target_y_m(k) = pass.target_m[k].y();
    const int b = std::min(k / options_.block_steps, blocks_ - 1);
    const double alpha =
        std::min(1.0, static_cast<double>(k - b * options_.block_steps) / options_.block_steps);
    const int next = std::min(b + 1, blocks_ - 1);
    for (int i = 0; i < aircraft_; ++i) {
      const AircraftState& state = pass.states[i][k];
      trajectory.x_m(k, i) = state.position_m.x();
      trajectory.y_m(k, i) = state.position_m.y();
      trajectory.heading_rad(k, i) = state.heading_rad;
      trajectory.speed_mps(k, i) = (1.0 - alpha) * speeds(b, i) + alpha * speeds(next, i);
      trajectory.turn_rate_radps(k, i) = (1.0 - alpha) * rates(b, i) + alpha * rates(next, i);
      const Eigen::Vector2d relative = state.position_m - pass.target_m[k];
      trajectory.range_m(k, i) = relative.norm();
      trajectory.theta_rad(k, i) = std::atan2(relative.y(), relative.x());
    }
    if (aircraft_ == 2) {
      trajectory.gamma_rad(k) =
          wrap_angle_rad(trajectory.theta_rad(k, 1) - trajectory.theta_rad(k, 0));
    }
  }
  return trajectory;
}

Eigen::VectorXd OptimumProblem::controls_from(const Trajectory& flown) const {
  if (flown.aircraft() != aircraft_ || flown.rows() != steps_ + 1) {
    throw InputError("trajectory", fmt::format("{} rows of {} aircraft", flown.rows(),
                                               flown.aircraft()),
                     fmt::format("must have {} rows of {} aircraft (the scenario's)", steps_ + 1,
                                 aircraft_));
  }
  // First guess: each knot takes the mean command over the steps nearest to it, saturated.
  const int spacing = options_.block_steps;
  Eigen::VectorXd controls(variables());
  for (int i = 0; i < aircraft_; ++i) {
    const AircraftLimits& limits = scenario_.aircraft[i].limits;
    const double mid = 0.5 * (limits.min_speed_mps + limits.max_speed_mps);
    const double half = 0.5 * (limits.max_speed_mps - limits.min_speed_mps);
    for (int b = 0; b < blocks_; ++b) {
      const int first = std::clamp(b * spacing - spacing / 2, 0, steps_ - 1);
      const int last = std::clamp(b * spacing + (spacing - 1) / 2, first, steps_ - 1);
      const int count = last - first + 1;
      const AircraftCommand mean = saturate(
          {flown.speed_mps.col(i).segment(first, count).mean(),
           flown.turn_rate_radps.col(i).segment(first, count).mean()},
          limits);
      controls(2 * (i * blocks_ + b)) = half > 0.0 ? (mean.speed_mps - mid) / half : 0.0;
      controls(2 * (i * blocks_ + b) + 1) = mean.turn_rate_radps / limits.turn_rate_limit_radps;
    }
  }
  if (spacing == 1) return controls;  // the commands themselves: nothing to fit
  // Open loop, averaged commands drift from the policy's closed-loop path (tens of metres over
  // 450 s), so the start is fitted to the path: damped Gauss–Newton on the position residuals
  // p(z) − p_policy at every epoch, with the forward sensitivities, kept in the bounds.
  const int own = 2 * blocks_;
  for (int iteration = 0; iteration < 8; ++iteration) {
    const Pass pass = forward(controls, true);
    for (int i = 0; i < aircraft_; ++i) {
      Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(own, own);
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(own);
      for (int k = 1; k <= steps_; ++k) {
        const Eigen::Vector2d residual =
            pass.states[i][k].position_m - Eigen::Vector2d(flown.x_m(k, i), flown.y_m(k, i));
        const auto jacobian = pass.sensitivity[i].middleRows(2 * k, 2);
        normal.noalias() += jacobian.transpose() * jacobian;
        rhs.noalias() -= jacobian.transpose() * residual;
      }
      normal.diagonal().array() += 1e-3 * (normal.diagonal().maxCoeff() + 1.0);
      const Eigen::VectorXd step = normal.ldlt().solve(rhs);
      controls.segment(i * own, own) =
          (controls.segment(i * own, own) + step).cwiseMax(-1.0).cwiseMin(1.0);
    }
  }
  return controls;
}

}  // namespace standoff
