// Scenario::validate() and EstimationOptions::information_options(): the struct-level checks
// shared by C++ callers, Python and the scenario-file parser (src/io/scenario_file.cpp). Field
// names in the messages are the scenario file's key paths ("aircraft[2].speed_limits_mps"), except
// where the struct holds radians and the file degrees ("policy.separation_rad",
// "sensor.bearing_sigma_rad"); the parser checks the degree keys itself, in degrees.
#include "standoff/scenario.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <string_view>

#include "standoff/error.hpp"
#include "standoff/information/fisher.hpp"
#include "standoff/policies/registry.hpp"

namespace standoff {
namespace {

constexpr double default_prior_position_sigma_m = 1000.0;   // Eq. 36
constexpr double default_prior_velocity_sigma_mps = 100.0;  // Eq. 36

std::string format_vector(const Eigen::Vector2d& vector) {
  return fmt::format("[{}, {}]", format_value(vector.x()), format_value(vector.y()));
}

std::string format_limits(const AircraftLimits& limits) {
  return fmt::format("[{}, {}]", format_value(limits.min_speed_mps),
                     format_value(limits.max_speed_mps));
}

void require_finite(const Eigen::Vector2d& vector, std::string_view field, std::string_view what) {
  if (!vector.allFinite()) {
    throw InputError(field, format_vector(vector), fmt::format("must be finite ({})", what));
  }
}

void require_positive(double value, std::string_view field, std::string_view what) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw InputError(field, format_value(value), fmt::format("must be finite and > 0 ({})", what));
  }
}

// A measurement sigma: > 0, +inf allowed (that channel then carries no information).
void require_sigma(double value, std::string_view field) {
  if (!(value > 0.0)) {  // also false for nan
    throw InputError(field, format_value(value),
                     "must be > 0, or inf for a channel that carries no information");
  }
}

}  // namespace

void EstimationOptions::validate() const {
  const EstimationOptions& estimation = *this;
  if (estimation.prior_position_sigma_m) {
    require_positive(*estimation.prior_position_sigma_m, "estimation.prior_position_sigma_m",
                     "prior standard deviation of the target position in metres");
  }
  if (estimation.prior_velocity_sigma_mps) {
    if (estimation.target_model == TargetModel::static_position) {
      throw InputError("estimation.prior_velocity_sigma_mps",
                       format_value(*estimation.prior_velocity_sigma_mps),
                       "not allowed with estimation.target_model = \"static\" (the static model "
                       "has no velocity state); remove it or use \"constant_velocity\"");
    }
    require_positive(*estimation.prior_velocity_sigma_mps, "estimation.prior_velocity_sigma_mps",
                     "prior standard deviation of the target velocity in m/s");
  }
  auto require_noise = [](double value, const char* field, const char* what) {
    if (!(std::isfinite(value) && value >= 0.0)) {
      throw InputError(field, format_value(value),
                       fmt::format("must be finite and >= 0 ({})", what));
    }
  };
  if (estimation.process_noise_acceleration_sigma_mps2) {
    if (estimation.target_model != TargetModel::constant_velocity) {
      throw InputError("estimation.process_noise_acceleration_sigma_mps2",
                       format_value(*estimation.process_noise_acceleration_sigma_mps2),
                       "needs estimation.target_model = \"constant_velocity\" (the static model "
                       "has no velocity state; use process_noise_position_sigma_m)");
    }
    require_noise(*estimation.process_noise_acceleration_sigma_mps2,
                  "estimation.process_noise_acceleration_sigma_mps2",
                  "standard deviation of the target's acceleration over a step, m/s^2");
  }
  if (estimation.process_noise_position_sigma_m) {
    if (estimation.target_model != TargetModel::static_position) {
      throw InputError("estimation.process_noise_position_sigma_m",
                       format_value(*estimation.process_noise_position_sigma_m),
                       "needs estimation.target_model = \"static\" (for the constant-velocity "
                       "model use process_noise_acceleration_sigma_mps2)");
    }
    require_noise(*estimation.process_noise_position_sigma_m,
                  "estimation.process_noise_position_sigma_m",
                  "random-walk standard deviation of the target position per step, m");
  }
}

void Scenario::validate() const {
  // --- time
  require_positive(time.step_s, "time.step_s", "sample time T_s in seconds");
  if (time.steps < 1 || time.steps > max_time_steps) {
    throw InputError("time.steps", std::to_string(time.steps),
                     fmt::format("must be an integer in [1, {}] (the cap guards against "
                                 "exhausting memory: every step stores each aircraft's state)",
                                 max_time_steps));
  }

  // --- target and wind
  require_finite(target.position_m, "target.position_m", "initial target position [x, y] in m");
  require_finite(target.velocity_mps, "target.velocity_mps", "target velocity [x, y] in m/s");
  require_finite(wind_velocity_mps, "wind.velocity_mps", "wind velocity [x, y] in m/s");
  if (!(std::isfinite(target.altitude_m) && target.altitude_m >= 0.0)) {
    throw InputError("target.altitude_m", format_value(target.altitude_m),
                     "must be finite and >= 0 (target altitude in metres above the reference "
                     "plane)");
  }

  // --- aircraft
  if (aircraft.empty()) {
    throw InputError("aircraft", "[]", "at least one aircraft is required ([[aircraft]] tables)");
  }
  for (std::size_t index = 0; index < aircraft.size(); ++index) {
    const AircraftSpec& spec = aircraft[index];
    const std::string prefix = fmt::format("aircraft[{}].", index + 1);
    require_finite(spec.position_m, prefix + "position_m", "initial position [x, y] in m");
    if (!std::isfinite(spec.heading_rad)) {
      throw InputError(prefix + "heading_rad", format_value(spec.heading_rad),
                       "must be finite (radians, counter-clockwise from +x)");
    }
    const AircraftLimits& limits = spec.limits;
    if (!(std::isfinite(limits.min_speed_mps) && std::isfinite(limits.max_speed_mps) &&
          limits.min_speed_mps > 0.0 && limits.min_speed_mps <= limits.max_speed_mps)) {
      throw InputError(prefix + "speed_limits_mps", format_limits(limits),
                       "must be [min, max] airspeed in m/s with 0 < min <= max, both finite");
    }
    if (!(spec.nominal_speed_mps >= limits.min_speed_mps &&
          spec.nominal_speed_mps <= limits.max_speed_mps)) {
      throw InputError(
          prefix + "nominal_speed_mps", format_value(spec.nominal_speed_mps),
          fmt::format("must lie within {}speed_limits_mps = {}", prefix, format_limits(limits)));
    }
    require_positive(limits.turn_rate_limit_radps, prefix + "turn_rate_limit_radps",
                     "turn-rate limit in rad/s");
    if (!(std::isfinite(spec.altitude_m) && spec.altitude_m >= 0.0)) {
      throw InputError(prefix + "altitude_m", format_value(spec.altitude_m),
                       "must be finite and >= 0 (flight altitude in metres above the reference "
                       "plane; the target's is target.altitude_m)");
    }
  }

  // --- policy: the shared keys, the policy's own keys and the team size are the registry's.
  validate_policy(policy, time.step_s, static_cast<int>(aircraft.size()));

  // --- sensor
  require_sigma(sensor.range_sigma_m, "sensor.range_sigma_m");
  require_sigma(sensor.bearing_sigma_rad, "sensor.bearing_sigma_rad");
  require_sigma(sensor.elevation_sigma_rad, "sensor.elevation_sigma_rad");
  if (std::isinf(sensor.range_sigma_m) && std::isinf(sensor.bearing_sigma_rad) &&
      std::isinf(sensor.elevation_sigma_rad)) {
    throw InputError("sensor.range_sigma_m", "inf",
                     "sensor.range_sigma_m and sensor.bearing_sigma_rad cannot both be inf (the "
                     "sensor would measure nothing)");
  }
  sensor.validate();  // 1/σ² representable, and the limits

  // --- estimation
  estimation.validate();
  if (estimation.target_model == TargetModel::static_position &&
      target.velocity_mps != Eigen::Vector2d::Zero()) {
    throw InputError("estimation.target_model", "\"static\"",
                     fmt::format("assumes a stationary target, but target.velocity_mps = {}; use "
                                 "\"constant_velocity\" or set target.velocity_mps = [0, 0]",
                                 format_vector(target.velocity_mps)));
  }

  // --- feasibility: the vector field (Eq. 7) has no solution once |v_m| ≥ u, and the commanded
  // airspeed u never exceeds v_max. A policy that only places its aircraft (μ_ideal) is exempt.
  if (find_policy(policy.name).flies_vector_field) {
    const Eigen::Vector2d relative_velocity = target.velocity_mps - wind_velocity_mps;
    const double relative_speed = relative_velocity.norm();
    for (std::size_t index = 0; index < aircraft.size(); ++index) {
      const AircraftLimits& limits = aircraft[index].limits;
      if (relative_speed >= limits.max_speed_mps) {
        throw InfeasibleError(fmt::format(
            "target.velocity_mps = {} with wind.velocity_mps = {}: the target moves at "
            "|v_target - v_wind| = {} m/s relative to the air, but aircraft[{}].speed_limits_mps "
            "= {} allows at most {} m/s; no orbit can keep up (Eq. 7 needs |v_m| < airspeed)",
            format_vector(target.velocity_mps), format_vector(wind_velocity_mps),
            format_value(relative_speed), index + 1, format_limits(limits),
            format_value(limits.max_speed_mps)));
      }
    }
  }
}

InformationOptions EstimationOptions::information_options(double step_s) const {
  validate();
  require_positive(step_s, "time.step_s", "sample time T_s in seconds");
  InformationOptions options;
  options.model = target_model;
  options.step_s = step_s;
  if (target_model == TargetModel::constant_velocity) {
    // Eq. 36, with either sigma overridable.
    options.prior_covariance = default_prior_covariance(
        prior_position_sigma_m.value_or(default_prior_position_sigma_m),
        prior_velocity_sigma_mps.value_or(default_prior_velocity_sigma_mps));
  } else if (prior_position_sigma_m) {
    // Static model: no prior unless one is given (Sec. V.A uses J_0 = 0).
    const double variance = *prior_position_sigma_m * *prior_position_sigma_m;
    options.prior_covariance = Eigen::MatrixXd::Identity(2, 2) * variance;
  }
  if (process_noise_acceleration_sigma_mps2.value_or(0.0) > 0.0) {
    // Discrete white-noise acceleration: Γ = [T²/2 I₂; T I₂], Q = σ_a² Γ Γᵀ (rank 2).
    Eigen::Matrix<double, 4, 2> gamma = Eigen::Matrix<double, 4, 2>::Zero();
    gamma.topRows<2>() = 0.5 * step_s * step_s * Eigen::Matrix2d::Identity();
    gamma.bottomRows<2>() = step_s * Eigen::Matrix2d::Identity();
    const double sigma = *process_noise_acceleration_sigma_mps2;
    options.process_noise = Eigen::MatrixXd(sigma * sigma * gamma * gamma.transpose());
  }
  if (process_noise_position_sigma_m.value_or(0.0) > 0.0) {
    const double sigma = *process_noise_position_sigma_m;
    options.process_noise = Eigen::MatrixXd(sigma * sigma * Eigen::Matrix2d::Identity());
  }
  return options;
}

}  // namespace standoff
