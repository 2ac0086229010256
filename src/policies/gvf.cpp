#include "standoff/policies/gvf.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "common.hpp"
#include "standoff/error.hpp"
#include "standoff/guidance/vector_field.hpp"

namespace standoff {

GvfPolicy::GvfPolicy(const PolicyParameters& parameters) : parameters_(parameters) {}

void GvfPolicy::check_team_size(int aircraft_count) const {
  if (aircraft_count < 1) {
    throw InputError("aircraft", fmt::format("{} aircraft", aircraft_count),
                     "policy gvf needs at least 1 aircraft");
  }
}

void GvfPolicy::command(const PolicyStep& step, std::span<const AircraftState> states,
                        std::span<AircraftCommand> commands) {
  const std::size_t count = states.size();
  range_m_.resize(count);
  theta_rad_.resize(count);
  standoff_m_.assign(count, parameters_.standoff_m);
  nominal_speed_mps_.resize(count);
  speed_mps_.resize(count);
  for (std::size_t i = 0; i < count; ++i)
    nominal_speed_mps_[i] = step.aircraft[i].nominal_speed_mps;
  policies_detail::polar_positions(step, states, range_m_, theta_rad_);
  // Eq. 9 (chain form for N ≠ 2).
  phase_keeping_speeds(theta_rad_, range_m_, standoff_m_, parameters_.standoff_m,
                       nominal_speed_mps_, parameters_.separation_rad, parameters_.phase_gain,
                       speed_mps_);
  for (std::size_t i = 0; i < count; ++i) {
    const AircraftLimits& limits = step.aircraft[i].limits;
    const double speed = std::clamp(speed_mps_[i], limits.min_speed_mps, limits.max_speed_mps);
    // Eqs. 7–8 with the saturated speed.
    commands[i] = policies_detail::field_command_or_throw(step, static_cast<int>(i), states[i],
                                                          speed, parameters_.standoff_m,
                                                          parameters_.heading_gain_per_s, name())
                      .command;
  }
}

}  // namespace standoff
