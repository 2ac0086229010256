#include "policy_helpers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "standoff/error.hpp"

namespace standoff::policies_detail {
namespace {

std::string format_vector(const Eigen::Vector2d& vector) {
  return fmt::format("[{}, {}]", format_value(vector.x()), format_value(vector.y()));
}

}  // namespace

void polar_positions(const PolicyContext& step, std::span<const AircraftState> states,
                     std::span<double> range_m, std::span<double> theta_rad) {
  for (std::size_t i = 0; i < states.size(); ++i) {
    const Eigen::Vector2d relative = states[i].position_m - step.target_position_m;
    range_m[i] = relative.norm();
    theta_rad[i] = std::atan2(relative.y(), relative.x());
  }
}

void throw_outrun(const PolicyContext& step, int index, double speed_mps,
                  std::string_view policy_name) {
  const AircraftLimits& limits = step.aircraft[static_cast<std::size_t>(index)].limits;
  const double drift_mps = step.target_air_velocity_mps().norm();
  throw InfeasibleError(fmt::format(
      "policy {} at step {}: aircraft[{}] cannot follow the guidance vector field (Eq. 7): the "
      "target moves relative to the air at |v_target - v_wind| = {} m/s, not slower than the "
      "commanded airspeed u = {} m/s; see target.velocity_mps = {}, wind.velocity_mps = {} and "
      "aircraft[{}].speed_limits_mps = [{}, {}] (the aircraft must be faster than the target "
      "relative to the air: raise the minimum airspeed, which the phase law may command, and "
      "nominal_speed_mps above {} m/s)",
      policy_name, step.step, index + 1, format_value(drift_mps), format_value(speed_mps),
      format_vector(step.target_velocity_mps), format_vector(step.wind_velocity_mps), index + 1,
      format_value(limits.min_speed_mps), format_value(limits.max_speed_mps),
      format_value(drift_mps)));
}

FieldCommand field_command_or_throw(const PolicyContext& step, int index,
                                    const AircraftState& state, double speed_mps, double standoff_m,
                                    double heading_gain_per_s, std::string_view policy_name) {
  const AircraftLimits& limits = step.aircraft[static_cast<std::size_t>(index)].limits;
  std::optional<FieldCommand> result =
      field_command(state, step.target_position_m, step.target_air_velocity_mps(), speed_mps,
                    standoff_m, heading_gain_per_s, limits);
  if (!result) throw_outrun(step, index, speed_mps, policy_name);
  return *result;
}

TransverseRanking rank_transverse_speeds(const PolicyContext& step,
                                         std::span<const AircraftState> states, double standoff_m,
                                         std::string_view policy_name) {
  TransverseRanking ranking;
  const Eigen::Vector2d drift = step.target_air_velocity_mps();
  for (int i = 0; i < 2; ++i) {
    const AircraftSpec& spec = step.aircraft[static_cast<std::size_t>(i)];
    const double speed_mps =
        std::clamp(spec.nominal_speed_mps, spec.limits.min_speed_mps, spec.limits.max_speed_mps);
    const std::optional<FieldGuidance> field =
        evaluate_field(states[static_cast<std::size_t>(i)].position_m - step.target_position_m,
                       drift, speed_mps, standoff_m);
    if (!field) throw_outrun(step, i, speed_mps, policy_name);
    ranking.transverse_speed_mps[i] = field->transverse_speed_mps;
  }
  // Eq. 10; ties go to aircraft 1 as i_max (first index of the argmax).
  ranking.faster = ranking.transverse_speed_mps[1] > ranking.transverse_speed_mps[0] ? 1 : 0;
  ranking.slower = 1 - ranking.faster;
  // Eq. 11: r_max = r_des v_θ,max / v_θ,min. The field's v_θ = 2 α r r_des/(r² + r_des²) is
  // > 0 for r > 0; guard the ratio so that an aircraft over the target cannot make it infinite.
  const double slower_mps = std::max(ranking.transverse_speed_mps[ranking.slower], 1e-12);
  ranking.radius_m = standoff_m * ranking.transverse_speed_mps[ranking.faster] / slower_mps;
  if (!(std::isfinite(ranking.radius_m) && ranking.radius_m > 0.0)) {
    // Both transverse speeds negative (the target's drift beats the field's tangential speed
    // for both aircraft): Eq. 11 has no positive radius. Found by fuzz/ (an assertion in the
    // vector field before).
    throw InfeasibleError(fmt::format(
        "policy {} at step {}: the Eq. 11 radius r_des v_theta,max / v_theta,min = {} m is not a "
        "positive length: the aircraft's transverse speeds are {} and {} m/s (the target moves "
        "relative to the air at {} m/s); see target.velocity_mps, wind.velocity_mps and the "
        "aircraft's nominal_speed_mps",
        policy_name, step.step, format_value(ranking.radius_m),
        format_value(ranking.transverse_speed_mps[0]), format_value(ranking.transverse_speed_mps[1]),
        format_value(drift.norm())));
  }
  return ranking;
}

void require_two_aircraft(int aircraft_count, std::string_view policy_name) {
  if (aircraft_count != 2) {
    throw InputError("aircraft", fmt::format("{} aircraft", aircraft_count),
                     fmt::format("policy {} is defined for exactly 2 aircraft (Eqs. 10-12); use "
                                 "gvf or ideal for other team sizes",
                                 policy_name));
  }
}

void require_any_aircraft(int aircraft_count, std::string_view policy_name) {
  if (aircraft_count < 1) {
    throw InputError("aircraft", fmt::format("{} aircraft", aircraft_count),
                     fmt::format("policy {} needs at least 1 aircraft", policy_name));
  }
}

PolicyKey heading_gain_key() {
  return {"heading_gain_per_s", 1.0, "1/s",
          "heading gain k_a of Eq. 8; > 0 with k_a * time.step_s < 2 (the discrete heading loop "
          "is unstable beyond); 1/T_s is dead-beat (docs/design.md)"};
}

PolicyKey phase_gain_key() {
  return {"phase_gain", 0.01275, "",
          "phase gain k_p of Eq. 9; finite, >= 0 (0 turns phasing off); the default reproduces "
          "Table 1's mu_gvf row (docs/design.md, the k_p calibration)"};
}

void check_heading_gain(const PolicySetup& setup) {
  const double gain = setup.options.at("heading_gain_per_s").get<double>();
  if (!(gain > 0.0)) {
    throw InputError("policy.heading_gain_per_s", format_value(gain),
                     "must be finite and > 0 (heading gain k_a of Eq. 8 in 1/s)");
  }
  // Eq. 8 under a zero-order hold: the heading error obeys e_{k+1} = (1 − k_a T_s) e_k, stable
  // only for 0 < k_a T_s < 2.
  if (!(gain * setup.step_s < 2.0)) {
    throw InputError("policy.heading_gain_per_s", format_value(gain),
                     fmt::format("must be < 2 / time.step_s = {} 1/s (k_a T_s >= 2 makes the "
                                 "discrete heading loop of Eq. 8 unstable)",
                                 format_value(2.0 / setup.step_s)));
  }
}

void check_phase_gain(const PolicySetup& setup) {
  const double gain = setup.options.at("phase_gain").get<double>();
  if (!(gain >= 0.0)) {
    throw InputError("policy.phase_gain", format_value(gain),
                     "must be finite and >= 0 (phase gain k_p of Eq. 9; 0 disables phasing)");
  }
}

}  // namespace standoff::policies_detail
