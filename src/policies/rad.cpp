#include "standoff/policies/rad.hpp"

#include <algorithm>
#include <cmath>

#include "common.hpp"
#include "standoff/guidance/vector_field.hpp"

namespace standoff {

RadPolicy::RadPolicy(const PolicyParameters& parameters) : parameters_(parameters) {}

void RadPolicy::check_team_size(int aircraft_count) const {
  policies_detail::require_two_aircraft(aircraft_count, name());
}

void RadPolicy::command(const PolicyStep& step, std::span<const AircraftState> states,
                        std::span<AircraftCommand> commands) {
  // Eqs. 10–11 at step k, applied at k+1 by place().
  const policies_detail::TransverseRanking ranking =
      policies_detail::rank_transverse_speeds(step, states, parameters_.standoff_m, name());
  double range_m[2], theta_rad[2];
  policies_detail::polar_positions(step, states, range_m, theta_rad);
  placement_.placed = ranking.faster;
  placement_.reference = ranking.slower;
  placement_.radius_m = ranking.radius_m;
  placement_.offset_rad = wrap_angle_rad(theta_rad[ranking.faster] - theta_rad[ranking.slower]);
  pending_ = true;
  // Both fly the field (r_des) at u_nom; the faster one's resulting state is overwritten.
  for (int i = 0; i < 2; ++i) {
    const AircraftSpec& spec = step.aircraft[i];
    const double speed =
        std::clamp(spec.nominal_speed_mps, spec.limits.min_speed_mps, spec.limits.max_speed_mps);
    commands[i] =
        policies_detail::field_command_or_throw(step, i, states[i], speed, parameters_.standoff_m,
                                                parameters_.heading_gain_per_s, name())
            .command;
  }
}

void RadPolicy::place(const PolicyStep& step, std::span<AircraftState> states,
                      std::span<bool> placed) {
  if (!pending_) return;  // k = 0: nothing computed yet
  pending_ = false;
  const AircraftState& reference = states[placement_.reference];
  const Eigen::Vector2d relative = reference.position_m - step.target_position_m;
  const double theta_rad = std::atan2(relative.y(), relative.x()) + placement_.offset_rad;
  AircraftState& moved = states[placement_.placed];
  moved.position_m =
      step.target_position_m +
      placement_.radius_m * Eigen::Vector2d(std::cos(theta_rad), std::sin(theta_rad));
  // Heading: the field's (r_des, u_nom) heading at the new position.
  const AircraftSpec& spec = step.aircraft[placement_.placed];
  const double speed =
      std::clamp(spec.nominal_speed_mps, spec.limits.min_speed_mps, spec.limits.max_speed_mps);
  const std::optional<FieldGuidance> field =
      evaluate_field(moved.position_m - step.target_position_m, step.target_air_velocity_mps(),
                     speed, parameters_.standoff_m);
  if (!field) policies_detail::throw_outrun(step, placement_.placed, speed, name());
  moved.heading_rad = field->heading_rad;
  placed[placement_.placed] = true;
}

}  // namespace standoff
