#include "standoff/policies/gvf_rad.hpp"

#include <algorithm>

#include "common.hpp"
#include "standoff/guidance/vector_field.hpp"

namespace standoff {

GvfRadPolicy::GvfRadPolicy(const PolicyParameters& parameters) : parameters_(parameters) {}

void GvfRadPolicy::check_team_size(int aircraft_count) const {
  policies_detail::require_two_aircraft(aircraft_count, name());
}

void GvfRadPolicy::command(const PolicyStep& step, std::span<const AircraftState> states,
                           std::span<AircraftCommand> commands) {
  // Eqs. 10–11: the faster aircraft's radius, from the field (r_des, u_nom).
  const policies_detail::TransverseRanking ranking =
      policies_detail::rank_transverse_speeds(step, states, parameters_.standoff_m, name());
  double standoff_m[2];
  standoff_m[ranking.faster] = ranking.radius_m;
  standoff_m[ranking.slower] = parameters_.standoff_m;

  double range_m[2], theta_rad[2], nominal_speed_mps[2], speed_mps[2];
  for (int i = 0; i < 2; ++i) nominal_speed_mps[i] = step.aircraft[i].nominal_speed_mps;
  policies_detail::polar_positions(step, states, range_m, theta_rad);
  // Eq. 9 with each aircraft's commanded radius in the ratio r_{k,i,des}²/r_i².
  phase_keeping_speeds(theta_rad, range_m, standoff_m, parameters_.standoff_m, nominal_speed_mps,
                       parameters_.separation_rad, parameters_.phase_gain, speed_mps);
  for (int i = 0; i < 2; ++i) {
    const AircraftLimits& limits = step.aircraft[i].limits;
    const double speed = std::clamp(speed_mps[i], limits.min_speed_mps, limits.max_speed_mps);
    // Eq. 12: the field with the commanded radius, then Eq. 8.
    commands[i] = policies_detail::field_command_or_throw(step, i, states[i], speed, standoff_m[i],
                                                          parameters_.heading_gain_per_s, name())
                      .command;
  }
}

}  // namespace standoff
