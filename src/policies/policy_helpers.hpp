#pragma once
// Internal helpers shared by the policies (not installed).
#include <Eigen/Core>
#include <span>
#include <string_view>
#include <vector>

#include "standoff/guidance/vector_field.hpp"
#include "standoff/kinematics.hpp"
#include "standoff/policies/policy.hpp"
#include "standoff/policies/registry.hpp"

namespace standoff::policies_detail {

// Polar position of every aircraft seen from the target: r_i and θ_i = atan2(y_i − y_t, x_i − x_t).
void polar_positions(const PolicyContext& step, std::span<const AircraftState> states,
                     std::span<double> range_m, std::span<double> theta_rad);

// Throws InfeasibleError for aircraft `index` (0-based) at step k: the field of Eq. 7 has no α
// because |v_m| ≥ the commanded airspeed. The message names the step, both speeds and the
// scenario keys (target.velocity_mps, wind.velocity_mps, aircraft[i].speed_limits_mps, 1-based).
[[noreturn]] void throw_outrun(const PolicyContext& step, int index, double speed_mps,
                               std::string_view policy_name);

// field_command() or throw_outrun().
FieldCommand field_command_or_throw(const PolicyContext& step, int index,
                                    const AircraftState& state, double speed_mps, double standoff_m,
                                    double heading_gain_per_s, std::string_view policy_name);

// Eqs. 10–11 for two aircraft: the transverse speeds v_θ,des of the field (r_des, u_nom) at each
// aircraft's actual position, the faster and slower aircraft (ties: aircraft 1 is the faster,
// the first index of argmax; the other is the slower) and the radius
// r_des v_θ,max / v_θ,min at which the faster one turns at the slower one's angular rate.
struct TransverseRanking {
  double transverse_speed_mps[2] = {0.0, 0.0};
  int faster = 0;         // i_max (0-based)
  int slower = 1;         // i_min (0-based)
  double radius_m = 0.0;  // Eq. 11
};
TransverseRanking rank_transverse_speeds(const PolicyContext& step,
                                         std::span<const AircraftState> states, double standoff_m,
                                         std::string_view policy_name);

// InputError for a two-aircraft policy asked to fly another team size.
void require_two_aircraft(int aircraft_count, std::string_view policy_name);
// InputError for a team of fewer than one aircraft.
void require_any_aircraft(int aircraft_count, std::string_view policy_name);

// The keys the vector-field policies share, declared once: k_a of Eq. 8 and k_p of Eq. 9.
PolicyKey heading_gain_key();
PolicyKey phase_gain_key();
// Range checks of those keys (k_a > 0 with k_a T_s < 2; k_p >= 0), naming "policy.<key>".
void check_heading_gain(const PolicySetup& setup);
void check_phase_gain(const PolicySetup& setup);

}  // namespace standoff::policies_detail
