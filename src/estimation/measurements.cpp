#include "standoff/estimation/measurements.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <string>

#include "standoff/error.hpp"
#include "standoff/estimation/estimators.hpp"
#include "standoff/estimation/random.hpp"
#include "standoff/kinematics.hpp"
#include "standoff/policies/registry.hpp"
#include "standoff/sensing/channels.hpp"

namespace standoff {

bool plans_on_estimate(const Scenario& scenario) {
  return make_policy(scenario.policy, scenario.time.step_s,
                     static_cast<int>(scenario.aircraft.size()))
      ->plans_on_estimate();
}

namespace {

// Everything of the problem but the nominal path (epochs, aircraft and altitudes set by the
// caller first).
void fill_problem(const Scenario& scenario, EstimationProblem& problem);

// The three built-in channels (range, bearing, elevation) keep the simulator's own formulas of
// the truth; the channels after them are evaluated by their plug-ins (sensing/channels.hpp).
constexpr int kFirstPluginChannel = 3;

void fill_plugin_channels(const SensorModel& sensor, const ChannelGeometry& geometry,
                          std::array<double, channel_count>& value,
                          std::array<double, channel_count>& sigma) {
  for (int c = kFirstPluginChannel; c < channel_count; ++c) {
    const MeasurementChannel& channel = measurement_channel(static_cast<Channel>(c));
    const double nominal = channel.sigma(sensor);
    if (!std::isfinite(nominal)) continue;
    value[static_cast<std::size_t>(c)] = channel.value(geometry);
    sigma[static_cast<std::size_t>(c)] = channel.sigma_at(nominal, sensor.limits, geometry.slant_m);
  }
}

}  // namespace

EstimationProblem EstimationProblem::from_scenario(const Scenario& scenario) {
  EstimationProblem problem;
  problem.epochs = scenario.time.steps;
  problem.aircraft = static_cast<int>(scenario.aircraft.size());
  problem.aircraft_altitude_m.resize(problem.aircraft);
  for (int i = 0; i < problem.aircraft; ++i)
    problem.aircraft_altitude_m(i) = scenario.aircraft[static_cast<std::size_t>(i)].altitude_m;
  problem.target_altitude_m = scenario.target.altitude_m;
  fill_problem(scenario, problem);
  if (scenario.terrain) {
    throw NotYetError(
        "terrain.elevation_file: a Monte Carlo study whose runs fly their own closed loop "
        "(process noise, or a policy planning on the estimate) over terrain; the study of the "
        "nominal trajectory (no process noise, knowledge = \"truth\") is built");
  }
  if (!problem.closed_loop()) {
    throw InputError("scenario", "without process noise or an estimate-planning policy",
                     "needs its nominal trajectory (EstimationProblem::from_scenario(scenario, "
                     "simulate(scenario)))");
  }
  return problem;
}

EstimationProblem EstimationProblem::from_scenario(const Scenario& scenario,
                                                   const Trajectory& trajectory) {
  EstimationProblem problem;
  problem.epochs = trajectory.rows() - 1;
  problem.aircraft = trajectory.aircraft();
  const int epochs = problem.epochs;
  problem.aircraft_x_m = trajectory.x_m.bottomRows(epochs);
  problem.aircraft_y_m = trajectory.y_m.bottomRows(epochs);
  problem.aircraft_heading_rad = trajectory.heading_rad.bottomRows(epochs);
  if (trajectory.ground_vx_mps.rows() == trajectory.rows()) {
    problem.aircraft_vx_mps = trajectory.ground_vx_mps.bottomRows(epochs);
    problem.aircraft_vy_mps = trajectory.ground_vy_mps.bottomRows(epochs);
  } else {
    problem.aircraft_vx_mps.setZero(epochs, problem.aircraft);
    problem.aircraft_vy_mps.setZero(epochs, problem.aircraft);
  }
  problem.aircraft_altitude_m = trajectory.aircraft_altitude_m;
  problem.target_altitude_m = trajectory.target_altitude_m;
  if (trajectory.has_terrain()) {
    problem.occluded = trajectory.occluded.bottomRows(epochs);
    problem.terrain_height_m.resize(epochs, problem.aircraft);
    for (int k = 1; k <= epochs; ++k) {
      for (int i = 0; i < problem.aircraft; ++i) problem.terrain_height_m(k - 1, i) = trajectory.height_m(k, i);
    }
  }
  fill_problem(scenario, problem);
  if (trajectory.has_terrain() && problem.closed_loop()) {
    throw NotYetError(
        "terrain.elevation_file: a Monte Carlo study whose runs fly their own closed loop "
        "(process noise, or a policy planning on the estimate) over terrain; the study of the "
        "nominal trajectory (no process noise, knowledge = \"truth\") is built");
  }
  return problem;
}

namespace {

void fill_problem(const Scenario& scenario, EstimationProblem& problem) {
  const int epochs = problem.epochs;
  problem.information = scenario.information_options();
  problem.information.validate();
  problem.model = problem.information.model;
  problem.dimension = state_dimension(problem.model);
  problem.step_s = scenario.time.step_s;
  problem.plans_on_estimate = plans_on_estimate(scenario);
  problem.initial_state << scenario.target.position_m, scenario.target.velocity_mps;
  if (problem.model == TargetModel::static_position) problem.initial_state.tail<2>().setZero();
  problem.sensor = scenario.sensor;
  problem.scenario = scenario;
  problem.nuisance = scenario.nuisance;
  const int d = problem.dimension;
  const Eigen::MatrixXd prior_information = problem.information.prior_information();
  problem.has_prior = prior_information.cwiseAbs().maxCoeff() > 0.0;
  if (problem.has_prior) {
    problem.prior_information.topLeftCorner(d, d) = prior_information;
    problem.prior_covariance.topLeftCorner(d, d) =
        prior_information.llt().solve(Eigen::MatrixXd::Identity(d, d));
  }
  const EstimationOptions& estimation = scenario.estimation;
  if (problem.model == TargetModel::constant_velocity) {
    problem.process_noise_sigma = estimation.process_noise_acceleration_sigma_mps2.value_or(0.0);
  } else {
    problem.process_noise_sigma = estimation.process_noise_position_sigma_m.value_or(0.0);
  }
  if (problem.closed_loop() && problem.sensor.measures_velocity()) {
    throw NotYetError(
        "sensor.range_rate_sigma_mps with process noise: the posterior CRLB of the Monte Carlo "
        "study averages the position channels' information only; the range rate with a random "
        "target is not built yet (leave the process noise out, or the range rate)");
  }
  if (!problem.closed_loop()) {
    // The deterministic truth, propagated exactly as MeasurementSimulator::advance() does.
    const SensorLimits& limits = problem.sensor.limits;
    Eigen::Vector4d truth = problem.initial_state;
    problem.nominal_view.resize(static_cast<std::size_t>(epochs) * problem.aircraft);
    for (int k = 1; k <= epochs; ++k) {
      if (problem.model == TargetModel::constant_velocity) {
        truth.head<2>() += problem.step_s * truth.tail<2>();
      }
      for (int i = 0; i < problem.aircraft; ++i) {
        const Eigen::Vector2d aircraft(problem.aircraft_x_m(k - 1, i),
                                       problem.aircraft_y_m(k - 1, i));
        const Eigen::Vector2d offset = aircraft - truth.head<2>();
        SensingPose pose;
        pose.range_m = offset.norm();
        pose.bearing_rad = std::atan2(offset.y(), offset.x());
        pose.height_m = problem.height_m(k, i);
        pose.heading_rad = problem.aircraft_heading_rad(k - 1, i);
        pose.occluded = problem.occluded_at(k, i);
        EstimationProblem::NominalView& view =
            problem.nominal_view[static_cast<std::size_t>(k - 1) * problem.aircraft + i];
        view.slant_range_m = slant_range_m(pose);
        view.bearing_rad = pose.bearing_rad;
        view.elevation_rad = std::atan2(pose.height_m, pose.range_m);
        view.range_sigma_m = problem.sensor.range_sigma_m;
        if (limits.range_sigma_exponent != 0.0) {
          view.range_sigma_m *= std::pow(view.slant_range_m / limits.range_sigma_reference_m,
                                         limits.range_sigma_exponent);
        }
        view.visible = pose.range_m > 0.0 && in_view(limits, pose);
        if (pose.range_m > 0.0) {
          const Eigen::Vector2d velocity(problem.aircraft_vx_mps(k - 1, i),
                                         problem.aircraft_vy_mps(k - 1, i));
          fill_plugin_channels(problem.sensor,
                               ChannelGeometry::between(aircraft, truth.head<2>(), pose.height_m,
                                                        velocity - truth.tail<2>()),
                               view.channel_value, view.channel_sigma);
        }
      }
    }
  }
}

}  // namespace

MeasurementSimulator::MeasurementSimulator(const EstimationProblem& problem) : problem_(problem) {
  const SensorModel& sensor = problem.sensor;
  for (int c = 0; c < channel_count; ++c) {
    sigma_[static_cast<std::size_t>(c)] =
        measurement_channel(static_cast<Channel>(c)).sigma(sensor);
  }
  for (int c = 0; c < channel_count; ++c) measured_[c] = std::isfinite(sigma_[c]);
  for (int c = kFirstPluginChannel; c < channel_count; ++c) {
    plugin_channels_ = plugin_channels_ || measured_[static_cast<std::size_t>(c)];
  }
  if (problem.has_prior) {
    const int d = problem.dimension;
    prior_factor_.topLeftCorner(d, d) =
        Eigen::MatrixXd(problem.prior_covariance.topLeftCorner(d, d)).llt().matrixL();
  }
  const auto aircraft = static_cast<std::size_t>(problem.aircraft);
  bias_.assign(aircraft, std::array<double, channel_count>{});
  navigation_.assign(aircraft, Eigen::Vector3d::Zero());
  navigation_sigma_.assign(aircraft, Eigen::Vector3d::Zero());
  navigation_decay_.assign(aircraft, 1.0);
  for (std::size_t i = 0; i < aircraft && !problem.nuisance.navigation.empty(); ++i) {
    const NavigationError& error = problem.nuisance.navigation[i];
    navigation_sigma_[i] << error.horizontal_sigma_m, error.horizontal_sigma_m,
        error.vertical_sigma_m;
    if (std::isfinite(error.correlation_time_s)) {
      navigation_decay_[i] = std::exp(-problem.step_s / error.correlation_time_s);
    }
  }
}

void MeasurementSimulator::draw_nuisance() {
  for (std::size_t i = 0; i < bias_.size(); ++i) {
    for (int c = 0; c < channel_count; ++c) {
      const double sigma = problem_.nuisance.bias_sigma[static_cast<std::size_t>(c)];
      bias_[i][static_cast<std::size_t>(c)] =
          sigma > 0.0 && measured_[static_cast<std::size_t>(c)] ? sigma * normal() : 0.0;
    }
    for (int axis = 0; axis < 3; ++axis) {
      const double sigma = navigation_sigma_[i](axis);
      navigation_[i](axis) = sigma > 0.0 ? sigma * normal() : 0.0;  // stationary: N(0, σ²)
    }
  }
}

void MeasurementSimulator::propagate_navigation() {
  for (std::size_t i = 0; i < navigation_.size(); ++i) {
    const double a = navigation_decay_[i];
    if (a == 1.0) continue;
    for (int axis = 0; axis < 3; ++axis) {
      const double sigma = navigation_sigma_[i](axis);
      if (!(sigma > 0.0)) continue;
      // Var w = σ²(1 − a²) = −σ² expm1(−2T/τ), as the hybrid bound's Q.
      navigation_[i](axis) = a * navigation_[i](axis) + sigma * std::sqrt(1.0 - a * a) * normal();
    }
  }
}

MeasurementSimulator::~MeasurementSimulator() = default;

void MeasurementSimulator::reset(std::uint64_t seed, std::uint64_t run) {
  engine_.seed(run_stream_seed(seed, run));
  normal_.reset();
  truth_ = problem_.initial_state;
  run_ = run;
  if (problem_.closed_loop()) loop_ = std::make_unique<Simulation>(problem_.scenario);
}

Eigen::Vector2d MeasurementSimulator::aircraft_position_m(int k, int i) const {
  if (loop_) return loop_->states()[static_cast<std::size_t>(i)].position_m;
  return {problem_.aircraft_x_m(k - 1, i), problem_.aircraft_y_m(k - 1, i)};
}

Eigen::Vector2d MeasurementSimulator::aircraft_velocity_mps(int k, int i) const {
  if (loop_) return loop_->ground_velocity_mps(i);
  return {problem_.aircraft_vx_mps(k - 1, i), problem_.aircraft_vy_mps(k - 1, i)};
}

double MeasurementSimulator::aircraft_heading_rad(int k, int i) const {
  if (loop_) return loop_->states()[static_cast<std::size_t>(i)].heading_rad;
  return problem_.aircraft_heading_rad(k - 1, i);
}

Eigen::Vector4d MeasurementSimulator::draw_initial_estimate() {
  Eigen::Vector4d w = Eigen::Vector4d::Zero();
  for (int i = 0; i < problem_.dimension; ++i) w(i) = normal();
  initial_estimate_ = problem_.has_prior ? Eigen::Vector4d(truth_ + prior_factor_ * w) : truth_;
  if (problem_.has_nuisance()) draw_nuisance();
  return initial_estimate_;
}

void MeasurementSimulator::steer(const Estimate& estimate, int k) {
  if (!loop_ || !loop_->needs_estimate()) return;
  const int d = problem_.dimension;
  steering_.information.setZero(d, d);
  if (estimate.available) {
    steering_.position_m = estimate.state.head<2>();
    steering_.velocity_mps =
        d == 4 ? Eigen::Vector2d(estimate.state.tail<2>()) : Eigen::Vector2d::Zero();
    if (estimate.covariance_valid) {
      const Eigen::MatrixXd covariance = estimate.covariance.topLeftCorner(d, d);
      const Eigen::LLT<Eigen::MatrixXd> factor(covariance);
      if (factor.info() == Eigen::Success) {
        const Eigen::MatrixXd information = factor.solve(Eigen::MatrixXd::Identity(d, d));
        steering_.information = 0.5 * (information + information.transpose());
      }
    }
  } else {
    // No estimate yet: the initial one, moved at its own velocity (0 for the static model).
    const Eigen::Vector2d velocity =
        d == 4 ? Eigen::Vector2d(initial_estimate_.tail<2>()) : Eigen::Vector2d::Zero();
    steering_.position_m = initial_estimate_.head<2>() + (k * problem_.step_s) * velocity;
    steering_.velocity_mps = velocity;
  }
  loop_->set_target_estimate(steering_);
}

void MeasurementSimulator::advance(int k, std::vector<Observation>& out) {
  out.clear();
  const double step = problem_.step_s;
  if (problem_.model == TargetModel::constant_velocity) {
    truth_.head<2>() += step * truth_.tail<2>();
    if (problem_.has_process_noise()) {
      const Eigen::Vector2d a(problem_.process_noise_sigma * normal(),
                              problem_.process_noise_sigma * normal());
      truth_.head<2>() += 0.5 * step * step * a;
      truth_.tail<2>() += step * a;
    }
  } else if (problem_.has_process_noise()) {
    truth_.x() += problem_.process_noise_sigma * normal();
    truth_.y() += problem_.process_noise_sigma * normal();
  }
  if (problem_.has_nuisance()) propagate_navigation();
  if (!problem_.nominal_view.empty() && !problem_.has_nuisance()) {
    // The shared truth: only the draws are per run (same stream order as below).
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double detection_probability = problem_.sensor.limits.detection_probability;
    const EstimationProblem::NominalView* view =
        &problem_.nominal_view[static_cast<std::size_t>(k - 1) * problem_.aircraft];
    for (int i = 0; i < problem_.aircraft; ++i, ++view) {
      const double detection = uniform();
      std::array<double, channel_count> noise{};
      for (int c = 0; c < channel_count; ++c) noise[c] = measured_[c] ? normal() : 0.0;
      if (!view->visible || !(detection < detection_probability)) continue;
      Observation& observation = out.emplace_back();
      observation.aircraft = i;
      observation.aircraft_position_m << problem_.aircraft_x_m(k - 1, i),
          problem_.aircraft_y_m(k - 1, i);
      observation.height_m = problem_.height_m(k, i);
      if (plugin_channels_) {
        observation.aircraft_velocity_mps << problem_.aircraft_vx_mps(k - 1, i),
            problem_.aircraft_vy_mps(k - 1, i);
      }
      observation.value(0) =
          measured_[0] ? view->slant_range_m + view->range_sigma_m * noise[0] : nan;
      observation.value(1) =
          measured_[1] ? wrap_angle_rad(view->bearing_rad + sigma_[1] * noise[1]) : nan;
      observation.value(2) = measured_[2] ? view->elevation_rad + sigma_[2] * noise[2] : nan;
      for (int c = kFirstPluginChannel; c < channel_count; ++c) {
        const auto n = static_cast<std::size_t>(c);
        observation.value(c) = plugin_channels_ && measured_[n]
                                   ? view->channel_value[n] + view->channel_sigma[n] * noise[n]
                                   : nan;
      }
    }
    return;
  }
  if (loop_) {
    // The run's closed loop: row k's placement and commands from the drawn target at k.
    loop_->set_next_target(truth_.head<2>(), truth_.tail<2>());
    try {
      loop_->advance();
    } catch (const InfeasibleError& error) {
      throw InfeasibleError("Monte Carlo run " + std::to_string(run_) +
                            ": the drawn target (process noise) outran the aircraft's closed "
                            "loop: " +
                            error.what() +
                            "; lower estimation.process_noise_acceleration_sigma_mps2 or "
                            "time.steps");
    }
  }
  const SensorLimits& limits = problem_.sensor.limits;
  for (int i = 0; i < problem_.aircraft; ++i) {
    Observation observation;
    observation.aircraft = i;
    observation.aircraft_position_m = aircraft_position_m(k, i);
    observation.height_m = problem_.height_m(k, i);
    if (plugin_channels_) observation.aircraft_velocity_mps = aircraft_velocity_mps(k, i);
    // The sensor measures from the true position p = p̂ − e (e = 0 without nuisance).
    const Eigen::Vector3d& error = navigation_[static_cast<std::size_t>(i)];
    const Eigen::Vector2d true_position = observation.aircraft_position_m - error.head<2>();
    const double true_height = observation.height_m - error.z();
    const std::array<double, channel_count>& bias = bias_[static_cast<std::size_t>(i)];
    const Eigen::Vector2d d = true_position - truth_.head<2>();
    SensingPose pose;
    pose.range_m = d.norm();
    pose.bearing_rad = std::atan2(d.y(), d.x());
    pose.height_m = true_height;
    pose.heading_rad = aircraft_heading_rad(k, i);
    pose.occluded = problem_.occluded_at(k, i);
    const double slant = slant_range_m(pose);
    const double detection = uniform();
    std::array<double, channel_count> noise{};
    for (int c = 0; c < channel_count; ++c) noise[c] = measured_[c] ? normal() : 0.0;
    if (!(pose.range_m > 0.0) || !in_view(limits, pose) ||
        !(detection < limits.detection_probability)) {
      continue;
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    double range_sigma = sigma_[0];
    if (limits.range_sigma_exponent != 0.0) {
      range_sigma *= std::pow(slant / limits.range_sigma_reference_m, limits.range_sigma_exponent);
    }
    if (!problem_.has_nuisance()) {
      observation.value(0) = measured_[0] ? slant + range_sigma * noise[0] : nan;
      observation.value(1) =
          measured_[1] ? wrap_angle_rad(pose.bearing_rad + sigma_[1] * noise[1]) : nan;
      observation.value(2) =
          measured_[2] ? std::atan2(pose.height_m, pose.range_m) + sigma_[2] * noise[2] : nan;
    } else {
      observation.value(0) = measured_[0] ? slant + bias[0] + range_sigma * noise[0] : nan;
      observation.value(1) =
          measured_[1] ? wrap_angle_rad(pose.bearing_rad + bias[1] + sigma_[1] * noise[1]) : nan;
      observation.value(2) =
          measured_[2] ? std::atan2(pose.height_m, pose.range_m) + bias[2] + sigma_[2] * noise[2]
                       : nan;
    }
    for (int c = kFirstPluginChannel; c < channel_count; ++c) observation.value(c) = nan;
    if (plugin_channels_) {
      std::array<double, channel_count> value{}, sigma{};
      fill_plugin_channels(
          problem_.sensor,
          ChannelGeometry::between(true_position, truth_.head<2>(), true_height,
                                   observation.aircraft_velocity_mps - truth_.tail<2>()),
          value, sigma);
      for (int c = kFirstPluginChannel; c < channel_count; ++c) {
        const auto n = static_cast<std::size_t>(c);
        if (measured_[n]) observation.value(c) = value[n] + bias[n] + sigma[n] * noise[n];
      }
    }
    out.push_back(observation);
  }
}

Eigen::Matrix2d MeasurementSimulator::truth_information(int k) const {
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
  for (int i = 0; i < problem_.aircraft; ++i) {
    const Eigen::Vector2d d = aircraft_position_m(k, i) - truth_.head<2>();
    SensingPose pose;
    pose.range_m = d.norm();
    pose.bearing_rad = std::atan2(d.y(), d.x());
    pose.height_m = problem_.height_m(k, i);
    pose.heading_rad = aircraft_heading_rad(k, i);
    pose.occluded = problem_.occluded_at(k, i);
    if (pose.range_m > 0.0) information += measurement_information(problem_.sensor, pose);
  }
  return information;
}

}  // namespace standoff
