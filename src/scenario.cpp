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
#include <vector>

#include "standoff/error.hpp"
#include "standoff/flight_cost.hpp"
#include "standoff/guidance/vector_field.hpp"
#include "standoff/information/fisher.hpp"
#include "standoff/policies/registry.hpp"

namespace standoff {
namespace {

constexpr double degrees_per_radian = 180.0 / M_PI;
constexpr double default_prior_position_sigma_m = 1000.0;   // Eq. 36
constexpr double default_prior_velocity_sigma_mps = 100.0;  // Eq. 36

std::string format_vector(const Eigen::Vector2d& vector) {
  return fmt::format("[{}, {}]", format_value(vector.x()), format_value(vector.y()));
}

std::string format_limits(const AircraftLimits& limits) {
  return fmt::format("[{}, {}]", format_value(limits.min_speed_mps),
                     format_value(limits.max_speed_mps));
}

// Magnitudes: max_plausible_magnitude and min_plausible_positive (error.hpp). Found by fuzz/
// (fuzz/regression/scenario/toml-position-1e200.toml: a position of 1e200 m squared to inf in
// the vector field, which then asserted).
constexpr double max_magnitude = max_plausible_magnitude;
constexpr double min_positive = min_plausible_positive;

void require_bounded(double value, std::string_view field, std::string_view what) {
  if (!(std::abs(value) <= max_magnitude)) {
    throw InputError(field, format_value(value),
                     fmt::format("must be finite, within [-1e9, 1e9] ({})", what));
  }
}

void require_finite(const Eigen::Vector2d& vector, std::string_view field, std::string_view what) {
  if (!vector.allFinite()) {
    throw InputError(field, format_vector(vector), fmt::format("must be finite ({})", what));
  }
  if (!(vector.cwiseAbs().maxCoeff() <= max_magnitude)) {
    throw InputError(field, format_vector(vector),
                     fmt::format("each component must be within [-1e9, 1e9] ({})", what));
  }
}

void require_positive(double value, std::string_view field, std::string_view what) {
  require_plausible_positive(value, field, what);
}

// A measurement sigma: > 0, +inf allowed (that channel then carries no information).
void require_sigma(double value, std::string_view field) {
  if (!(value > 0.0)) {  // also false for nan
    throw InputError(field, format_value(value),
                     "must be > 0, or inf for a channel that carries no information");
  }
  // A finite sigma is bounded like every length (1e9): an angle near 1e307 rad would be inf in
  // degrees when the scenario is written back (fuzz finding, fuzz/regression/scenario/).
  if (std::isfinite(value) && value > 1e9) {
    throw InputError(field, format_value(value),
                     "must be at most 1e9, or inf for a channel that carries no information");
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
    require_bounded(value, field, what);  // found by fuzz/: σ_a = 1e300 made Q infinite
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

LocalArea Scenario::terrain_area() const {
  const Eigen::Vector2d end =
      target.position_m + (time.steps * time.step_s) * target.velocity_mps;
  LocalArea area{std::min(target.position_m.x(), end.x()), std::max(target.position_m.x(), end.x()),
                 std::min(target.position_m.y(), end.y()), std::max(target.position_m.y(), end.y())};
  double turn_m = 0.0;
  for (const AircraftSpec& spec : aircraft) {
    area.x_min_m = std::min(area.x_min_m, spec.position_m.x());
    area.x_max_m = std::max(area.x_max_m, spec.position_m.x());
    area.y_min_m = std::min(area.y_min_m, spec.position_m.y());
    area.y_max_m = std::max(area.y_max_m, spec.position_m.y());
    turn_m = std::max(turn_m, spec.limits.max_speed_mps / spec.limits.turn_rate_limit_radps);
  }
  const double margin_m = 1.1 * (policy.standoff_m + 2.0 * turn_m);
  area.x_min_m -= margin_m, area.x_max_m += margin_m;
  area.y_min_m -= margin_m, area.y_max_m += margin_m;
  return area;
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
  require_bounded(target.altitude_m, "target.altitude_m", "target altitude in metres");

  // --- site and terrain
  if (site) site->validate();
  if (terrain) {
    if (!site) {
      throw InputError("terrain.elevation_file", terrain->elevation_file,
                       "needs a [site] (latitude_deg, longitude_deg, height_m): the raster is "
                       "placed in the site's local frame");
    }
  }
  if (target.on_ground && !terrain) {
    throw InputError("target.on_ground", "true",
                     "needs a [terrain] elevation_file (the target's height is the ground's)");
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
    if (std::abs(spec.heading_rad) > max_plausible_heading_rad) {
      throw InputError(
          prefix + "heading_rad", format_value(spec.heading_rad),
          fmt::format("must be within [-2pi, 2pi] = [-6.2832, 6.2832] radians (one turn either "
                      "way); this looks like degrees: {}° is heading_rad = {:.6g}",
                      format_value(spec.heading_rad), spec.heading_rad / degrees_per_radian));
    }
    const AircraftLimits& limits = spec.limits;
    if (!(std::isfinite(limits.min_speed_mps) && std::isfinite(limits.max_speed_mps) &&
          limits.min_speed_mps > 0.0 && limits.min_speed_mps <= limits.max_speed_mps)) {
      throw InputError(prefix + "speed_limits_mps", format_limits(limits),
                       "must be [min, max] airspeed in m/s with 0 < min <= max, both finite");
    }
    if (!(limits.min_speed_mps >= min_positive && limits.max_speed_mps <= max_magnitude)) {
      throw InputError(prefix + "speed_limits_mps", format_limits(limits),
                       "must lie within [1e-9, 1e9] m/s");
    }
    if (!(spec.nominal_speed_mps >= limits.min_speed_mps &&
          spec.nominal_speed_mps <= limits.max_speed_mps)) {
      throw InputError(
          prefix + "nominal_speed_mps", format_value(spec.nominal_speed_mps),
          fmt::format("must lie within {}speed_limits_mps = {}", prefix, format_limits(limits)));
    }
    require_positive(limits.turn_rate_limit_radps, prefix + "turn_rate_limit_radps",
                     "turn-rate limit in rad/s");
    if (limits.turn_rate_limit_radps > max_plausible_turn_rate_radps) {
      throw InputError(
          prefix + "turn_rate_limit_radps", format_value(limits.turn_rate_limit_radps),
          fmt::format("must be at most pi = 3.1416 rad/s (half a turn per second); this looks "
                      "like deg/s: {} deg/s is turn_rate_limit_radps = {:.6g}",
                      format_value(limits.turn_rate_limit_radps),
                      limits.turn_rate_limit_radps / degrees_per_radian));
    }
    if (!(std::isfinite(spec.altitude_m) && spec.altitude_m >= 0.0)) {
      throw InputError(prefix + "altitude_m", format_value(spec.altitude_m),
                       "must be finite and >= 0 (flight altitude in metres above the reference "
                       "plane; the target's is target.altitude_m)");
    }
    require_bounded(spec.altitude_m, prefix + "altitude_m", "flight altitude in metres");
    if (spec.altitude_reference == AltitudeReference::terrain && !terrain) {
      throw InputError(prefix + "altitude_reference", "\"terrain\"",
                       "needs a [terrain] elevation_file (terrain following flies altitude_m "
                       "above the ground); or altitude_reference = \"site\"");
    }
    if (spec.power) validate_power_model(*spec.power, prefix + "power");
  }

  // --- policy: the shared keys, the policy's own keys and the team size are the registry's.
  validate_policy(policy, time.step_s, static_cast<int>(aircraft.size()));

  // --- sensor
  require_sigma(sensor.range_sigma_m, "sensor.range_sigma_m");
  require_sigma(sensor.bearing_sigma_rad, "sensor.bearing_sigma_rad");
  require_sigma(sensor.elevation_sigma_rad, "sensor.elevation_sigma_rad");
  require_sigma(sensor.range_rate_sigma_mps, "sensor.range_rate_sigma_mps");
  // What the channels can observe (docs/design.md, measurement model): range and bearing need
  // nothing else; the elevation ε = atan2(Δh, r) carries information only where Δh ≠ 0, so an
  // elevation-only sensor locates the target from aircraft above (or below) it, and measures
  // nothing when every aircraft flies at the target's altitude.
  if (std::isinf(sensor.range_sigma_m) && std::isinf(sensor.bearing_sigma_rad) &&
      std::isinf(sensor.range_rate_sigma_mps)) {
    if (std::isinf(sensor.elevation_sigma_rad)) {
      throw InputError("sensor.range_sigma_m", "inf",
                       "every channel's noise is inf (sensor.range_sigma_m, bearing_sigma_deg, "
                       "elevation_sigma_deg), so the sensor would measure nothing; give at least "
                       "one a finite sigma");
    }
    const bool any_height_difference = terrain.has_value() ||
        std::any_of(aircraft.begin(), aircraft.end(),
                    [&](const AircraftSpec& spec) { return spec.altitude_m != target.altitude_m; });
    if (!any_height_difference) {
      throw InputError(
          "sensor.elevation_sigma_rad", format_value(sensor.elevation_sigma_rad),
          fmt::format("the elevation is the only channel measured (range and bearing sigmas are "
                      "inf), and it carries no information when every aircraft flies at the "
                      "target's altitude (target.altitude_m = {}: the elevation is 0 at every "
                      "range); give the aircraft an altitude_m above the target's, or a finite "
                      "bearing or range sigma",
                      format_value(target.altitude_m)));
    }
  }
  sensor.validate();  // 1/σ² representable, and the limits
  nuisance.validate(static_cast<int>(aircraft.size()));  // biases and navigation errors

  // --- estimation
  estimation.validate();
  if (estimation.target_model == TargetModel::static_position &&
      target.velocity_mps != Eigen::Vector2d::Zero()) {
    throw InputError("estimation.target_model", "\"static\"",
                     fmt::format("assumes a stationary target, but target.velocity_mps = {}; use "
                                 "\"constant_velocity\" or set target.velocity_mps = [0, 0]",
                                 format_vector(target.velocity_mps)));
  }
  // A channel on the target velocity (range rate) needs a model that estimates it.
  check_velocity_channels(sensor, estimation.target_model);
  if (sensor.measures_velocity() && find_policy(policy.name).depends_on_sensor) {
    throw NotYetError(fmt::format(
        "sensor.range_rate_sigma_mps with policy.name = \"{}\": this policy plans on the "
        "information of the position channels only, and planning on the range rate's velocity "
        "information is not built yet; fly gvf, rad, gvf_rad or ideal with the range rate",
        policy.name));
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
    // Eq. 9 commands u_nom when the phase is right; the field has no solution at u_nom once
    // |v_m| ≥ u_nom, so the run would stop at its first step.
    for (std::size_t index = 0; index < aircraft.size(); ++index) {
      const AircraftSpec& spec = aircraft[index];
      if (relative_speed >= spec.nominal_speed_mps) {
        throw InfeasibleError(fmt::format(
            "aircraft[{}].nominal_speed_mps = {}: must exceed the target's speed relative to the "
            "air, |v_target - v_wind| = {} m/s (target.velocity_mps = {}, wind.velocity_mps = "
            "{}); the vector field (Eq. 7) has no solution at the nominal airspeed, so the run "
            "would stop mid-way; raise nominal_speed_mps above {} m/s (within "
            "speed_limits_mps = {})",
            index + 1, format_value(spec.nominal_speed_mps), format_value(relative_speed),
            format_vector(target.velocity_mps), format_vector(wind_velocity_mps),
            format_value(relative_speed), format_limits(spec.limits)));
      }
    }
    // The turn limit: no airspeed within the limits holds a circle smaller than
    // min_u (u + |v_m|)²/(u ω_max), reached at u = clamp(|v_m|, v_min, v_max).
    for (std::size_t index = 0; index < aircraft.size(); ++index) {
      const AircraftLimits& limits = aircraft[index].limits;
      const double easiest_speed =
          std::clamp(relative_speed, limits.min_speed_mps, limits.max_speed_mps);
      const double tightest =
          tightest_orbit_radius_m(easiest_speed, relative_speed, limits.turn_rate_limit_radps);
      if (policy.standoff_m < tightest) {
        throw InfeasibleError(fmt::format(
            "policy.standoff_m = {}: below the tightest circle aircraft[{}] can fly about this "
            "target, (u + |v_m|)^2/(u w_max) = {:.1f} m at its easiest airspeed u = {} m/s "
            "(speed_limits_mps = {}, turn_rate_limit_radps = {}, |v_target - v_wind| = {} m/s); "
            "the orbit would be wider than asked and the bound optimistic; raise standoff_m to "
            "at least {:.0f} m or the turn-rate limit",
            format_value(policy.standoff_m), index + 1, tightest, format_value(easiest_speed),
            format_limits(limits), format_value(limits.turn_rate_limit_radps),
            format_value(relative_speed), std::ceil(tightest)));
      }
    }
  }
}

double tightest_orbit_radius_m(double speed_mps, double relative_speed_mps,
                               double turn_rate_limit_radps) {
  const double ground = speed_mps + relative_speed_mps;
  return ground * ground / (speed_mps * turn_rate_limit_radps);
}

std::vector<std::string> Scenario::warnings() const {
  std::vector<std::string> messages;
  // A policy that plans on the information scores its candidates with the noise-only filter:
  // the bound it reports includes the nuisance parameters, its plan does not (error-budget.md).
  if (!nuisance.empty() && find_policy(policy.name).depends_on_sensor) {
    messages.push_back(fmt::format(
        "policy.name = \"{}\": this policy plans on the noise-only information; the sensor "
        "biases and navigation errors enter the reported bound, not its plan",
        policy.name));
  }
  // Two aircraft at one point: legal (Sec. V.B starts both at θ = 0 for γ_des = 0 on purpose),
  // but in a user's file usually a copy-paste slip.
  for (std::size_t second = 1; second < aircraft.size(); ++second) {
    for (std::size_t first = 0; first < second; ++first) {
      const AircraftSpec& a = aircraft[first];
      const AircraftSpec& b = aircraft[second];
      if ((a.position_m - b.position_m).norm() < 1.0 && a.altitude_m == b.altitude_m) {
        messages.push_back(fmt::format(
            "aircraft[{}].position_m = {}: starts within 1 m of aircraft[{}].position_m = {} at "
            "the same altitude, so the two begin as one point (the paper's gamma_des = 0 set-up "
            "does this on purpose); give each aircraft its own start if you did not mean it",
            second + 1, format_vector(b.position_m), first + 1, format_vector(a.position_m)));
        break;
      }
    }
  }
  // Speeds typed in km/h: legal, but a small aircraft's nominal airspeed above 50 m/s (180 km/h),
  // a ground target above 40 m/s (144 km/h) or a wind above 30 m/s (108 km/h, beyond what a small
  // aircraft flies in) is more likely km/h than m/s. One warning per key, with the m/s it would be.
  const auto kilometres_per_hour = [&](double value, const std::string& field, double threshold,
                                       std::string_view what) {
    if (std::isfinite(value) && value > threshold) {
      messages.push_back(fmt::format(
          "{} = {}: {} {} m/s ({} km/h) is unusually fast; if you wrote km/h, the value in m/s "
          "is {:.4g} (every speed of a scenario is in m/s)",
          field, format_value(value), what, format_value(value), format_value(value * 3.6),
          value / 3.6));
    }
  };
  for (std::size_t index = 0; index < aircraft.size(); ++index) {
    kilometres_per_hour(aircraft[index].nominal_speed_mps,
                        fmt::format("aircraft[{}].nominal_speed_mps", index + 1), 50.0,
                        "a nominal airspeed of");
  }
  kilometres_per_hour(target.velocity_mps.norm(), "target.speed_mps", 40.0, "a target moving at");
  kilometres_per_hour(wind_velocity_mps.norm(), "wind.speed_mps", 30.0, "a wind of");
  if (!find_policy(policy.name).flies_vector_field) return messages;
  const double relative_speed = (target.velocity_mps - wind_velocity_mps).norm();
  for (std::size_t index = 0; index < aircraft.size(); ++index) {
    const AircraftSpec& spec = aircraft[index];
    const AircraftLimits& limits = spec.limits;
    // The phase law may command any speed in the limits; the circle that every one of them holds
    // is the largest of (u + |v_m|)²/(u ω_max) over [v_min, v_max], at an end of the interval.
    const double at_min =
        tightest_orbit_radius_m(limits.min_speed_mps, relative_speed, limits.turn_rate_limit_radps);
    const double at_max =
        tightest_orbit_radius_m(limits.max_speed_mps, relative_speed, limits.turn_rate_limit_radps);
    const double widest = std::max(at_min, at_max);
    if (policy.standoff_m < widest) {
      messages.push_back(fmt::format(
          "policy.standoff_m = {}: aircraft[{}] holds this circle only at some airspeeds; at u = "
          "{} m/s it needs (u + |v_m|)^2/(u w_max) = {:.1f} m (turn_rate_limit_radps = {}, "
          "|v_target - v_wind| = {} m/s), so when the phase law commands that speed it drifts "
          "outside the standoff",
          format_value(policy.standoff_m), index + 1,
          format_value(at_max >= at_min ? limits.max_speed_mps : limits.min_speed_mps), widest,
          format_value(limits.turn_rate_limit_radps), format_value(relative_speed)));
    }
    if (relative_speed >= limits.min_speed_mps && relative_speed < spec.nominal_speed_mps) {
      messages.push_back(fmt::format(
          "aircraft[{}].speed_limits_mps = {}: the phase law (Eq. 9) may command down to {} m/s, "
          "not faster than the target relative to the air (|v_target - v_wind| = {} m/s); the run "
          "stops if it does; raise the minimum airspeed above {} m/s",
          index + 1, format_limits(limits), format_value(limits.min_speed_mps),
          format_value(relative_speed), format_value(relative_speed)));
    }
  }
  return messages;
}

AircraftState Scenario::on_orbit_start(const AircraftSpec& spec, double polar_angle_rad) const {
  if (!std::isfinite(polar_angle_rad)) {
    throw InputError("start.polar_angle_rad", format_value(polar_angle_rad), "must be finite");
  }
  require_positive(policy.standoff_m, "policy.standoff_m", "standoff radius r_des in metres");
  // Exact at multiples of 90° (so that 90° gives [0, r], not [1.8e-14, r]).
  Eigen::Vector2d direction(std::cos(polar_angle_rad), std::sin(polar_angle_rad));
  const double quarters = polar_angle_rad / (M_PI / 2.0);
  if (std::abs(quarters - std::round(quarters)) < 1e-12) {
    const long turn = ((std::lround(quarters) % 4) + 4) % 4;
    constexpr double cosines[4] = {1.0, 0.0, -1.0, 0.0};
    constexpr double sines[4] = {0.0, 1.0, 0.0, -1.0};
    direction = Eigen::Vector2d(cosines[turn], sines[turn]);
  }
  const Eigen::Vector2d offset = policy.standoff_m * direction;
  AircraftState state;
  state.position_m = target.position_m + offset;
  const Eigen::Vector2d relative_velocity = target.velocity_mps - wind_velocity_mps;
  const auto field =
      evaluate_field(offset, relative_velocity, spec.nominal_speed_mps, policy.standoff_m);
  if (!field) {
    throw InfeasibleError(fmt::format(
        "nominal_speed_mps = {}: the vector field (Eq. 7) has no heading on the orbit when the "
        "target moves at |v_target - v_wind| = {} m/s relative to the air; raise "
        "nominal_speed_mps",
        format_value(spec.nominal_speed_mps), format_value(relative_velocity.norm())));
  }
  state.heading_rad = field->heading_rad;
  return state;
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
