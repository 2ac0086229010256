#pragma once
// Lyapunov guidance vector field of Sec. II (Eq. 7) for counter-clockwise orbits of radius r_des
// about a moving target, the heading law of Eq. 8 and the phase-keeping speed law of Eq. 9.
//
// Frames and symbols: p = aircraft − target position (inertial, m); r = |p|; e_r = p/r and
// e_θ = [−e_r,y, e_r,x] (counter-clockwise); v_m = v_target − v_wind, the target's velocity
// relative to the air mass (Eq. 3). The aircraft's motion relative to the target is
// ṗ = u e_ψ − v_m with airspeed u and heading ψ.
#include <Eigen/Core>
#include <optional>
#include <span>

#include "standoff/kinematics.hpp"

namespace standoff {

// Eq. 7, unit direction of the field at p:
//   d(p) = [−(r² − r_des²) e_r + 2 r r_des e_θ] / (r² + r_des²),   |d| = 1.
// Domain: standoff_m > 0. At p = 0 exactly (direction undefined) e_r is taken as +x.
Eigen::Vector2d field_direction(const Eigen::Vector2d& relative_position_m, double standoff_m);

// Eq. 7, the scale α ≥ 0: the positive root of ‖α d + v_m‖ = u for a unit direction d,
//   α = −d·v_m + √((d·v_m)² + u² − |v_m|²)   (evaluated without cancellation).
// Empty when no positive root exists, i.e. when |v_m| ≥ u (the target outruns the aircraft).
std::optional<double> field_scale(const Eigen::Vector2d& direction,
                                  const Eigen::Vector2d& target_air_velocity_mps, double speed_mps);

// What the field asks of one aircraft at one instant.
struct FieldGuidance {
  Eigen::Vector2d direction;                      // d(p), unit (Eq. 7)
  double scale_mps = 0.0;                         // α (Eq. 7)
  Eigen::Vector2d desired_relative_velocity_mps;  // α d: the field's [v_r, v_θ] (Eq. 7)
  double radial_speed_mps = 0.0;                  // v_r,des = α d·e_r
  double transverse_speed_mps = 0.0;              // v_θ,des = α d·e_θ (Eq. 10)
  double heading_rad = 0.0;                       // ψ_des = direction of α d + v_m (Eq. 8)
};

// The field of Eq. 7 at relative position p for airspeed u (the commanded, saturated one).
// Empty when |v_m| ≥ u. Domain: standoff_m > 0, speed_mps > 0.
std::optional<FieldGuidance> evaluate_field(const Eigen::Vector2d& relative_position_m,
                                            const Eigen::Vector2d& target_air_velocity_mps,
                                            double speed_mps, double standoff_m);

// Time derivative of ψ_des along the aircraft's actual relative motion ṗ = u e_ψ − v_m, with u,
// v_m and r_des frozen (docs/design.md). Closed form by the chain rule through d(p) and α(p):
// d has polar angle φ = θ + β(r) with dβ/dr = 2 r_des/(r² + r_des²), so
//   ḋ = φ̇ J d,   φ̇ = θ̇ + 2 r_des ṙ/(r² + r_des²),   ṙ = e_r·ṗ,   θ̇ = e_θ·ṗ / r;
// differentiating α² + 2α d·v_m + |v_m|² − u² = 0 gives α̇ = −α φ̇ (J d·v_m)/(α + d·v_m), and
// with c = α d + v_m (|c| = u), ψ̇_des = (c × ċ)/u² reduces to
//   ψ̇_des = α φ̇ / (α + d·v_m).
// Domain: as evaluate_field, r > 0 (ψ̇_des grows like 1/r near the target).
double field_heading_rate(const FieldGuidance& field, const Eigen::Vector2d& relative_position_m,
                          double heading_rad, double speed_mps,
                          const Eigen::Vector2d& target_air_velocity_mps, double standoff_m);

// Eq. 8: u₂ = ψ̇_des − k_a wrap(ψ − ψ_des), saturated to ±ω_max.
double heading_command(double heading_rad, double desired_heading_rad,
                       double desired_heading_rate_radps, double heading_gain_per_s,
                       double turn_rate_limit_radps);

// One aircraft's command from the field: α from the given (already saturated) airspeed, ψ_des,
// ψ̇_des along the actual motion, and the turn rate of Eq. 8. Empty when |v_m| ≥ speed_mps.
struct FieldCommand {
  FieldGuidance field;
  double desired_heading_rate_radps = 0.0;  // ψ̇_des
  AircraftCommand command;                  // speed_mps as given, turn rate of Eq. 8
};
std::optional<FieldCommand> field_command(const AircraftState& state,
                                          const Eigen::Vector2d& target_position_m,
                                          const Eigen::Vector2d& target_air_velocity_mps,
                                          double speed_mps, double standoff_m,
                                          double heading_gain_per_s, const AircraftLimits& limits);

// Eq. 9 generalised to a chain of N aircraft ordered by index, each keeping phase to its
// neighbours. With the phase error of the pair (i, i+1)
//   e_i = wrap(θ_{i+1} − θ_i − γ_des),
// aircraft i flies
//   u_i = u_nom,i + k_p (r_{k,i,des}² / r_i²) r_des (e_i − e_{i−1}),
// where a missing neighbour contributes 0. For N = 2 this is Eq. 9 exactly
// (u_1 = u_nom + k_p r_{k,1,des}²/r_1² (γ − γ_des) r_{1,des}, u_2 = u_nom − k_p …), for N = 1
// u = u_nom. As printed, Eq. 9 carries the step index on the radius of the ratio (r_{k,i,des}:
// the radius commanded at step k, which μ_gvf_rad changes) but not on the trailing factor
// (r_{i,des}: the policy's standoff r_des); the two differ only under μ_gvf_rad (docs/policies.md).
// Outputs are NOT saturated. All spans have the team's size; range_m > 0 (floored at
// 1e-9 r_{k,i,des} so that an aircraft exactly over the target gets a finite command).
void phase_keeping_speeds(std::span<const double> theta_rad, std::span<const double> range_m,
                          std::span<const double> commanded_standoff_m, double standoff_m,
                          std::span<const double> nominal_speed_mps, double separation_rad,
                          double phase_gain, std::span<double> speed_mps);

}  // namespace standoff
