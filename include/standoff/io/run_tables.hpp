#pragma once
// The tables `standoff simulate` writes, as library functions so that C++ and Python users get
// exactly what the CLI writes.
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "standoff/information/history.hpp"
#include "standoff/io/table.hpp"
#include "standoff/simulation.hpp"

namespace standoff {

// trajectory.csv: k, t_s, then per aircraft i = 1..N x{i}_m, y{i}_m, psi{i}_rad, speed{i}_mps,
// turn_rate{i}_radps, placed{i}; target_x_m, target_y_m; r{i}_m (horizontal), theta{i}_rad per
// aircraft; gamma_rad when N = 2; then per aircraft slant_range{i}_m and measured{i} (1 when
// the sensor with these limits sees the target at that row; row 0 is never sensed). Row k's
// commands are those applied over [k, k+1].
Table trajectory_table(const Trajectory& trajectory, const SensorLimits& limits = {});

// information.csv: k, t_s, t_hat (k T_s u_nom / r_des), log_det_J, eta_hat, rho_max_m (the
// position E criterion, m), a_position_m2; for the constant-velocity model also
// a_velocity_m2ps2 and e_velocity_mps; then p_xx_m2, p_xy_m2, p_yy_m2, the position block of
// J_k⁻¹ (the 2×2 position CRLB, m²; inf on the diagonal when J_k is singular), from which the
// error ellipses of the run plot are drawn.
Table information_table(const InformationHistory& history, double step_s, double nominal_speed_mps,
                        double standoff_m);

// One warning per aircraft whose horizontal range came inside the minimum standoff `standoff_m`
// (PolicyParameters::minimum_range_m(); comes_inside_standoff, by any amount unless tolerance_m
// > 0 allows that much), saying by how much and when (the first row of the minimum): such a run
// measures closer than r_min, so its bound is better than the standoff allows.
std::vector<std::string> range_warnings(const Trajectory& trajectory, double standoff_m,
                                        double tolerance_m = 0.0);

// run.json's "visibility": epochs, P_d, team_measured_fraction and per aircraft
// measured_fraction, in_view_epochs, beyond_max_range_epochs, outside_field_of_regard_epochs,
// expected_measured_epochs (docs/tables.md, "Visibility").
nlohmann::json visibility_json(const Visibility& visibility);

// run.json's "flight_cost": one entry per aircraft with duration_s, turn_effort_rad2ps,
// speed_effort_mps, turn_limit_fraction, min_speed_fraction, max_speed_fraction and, for an
// aircraft with a power model, energy_j, mean_power_w, max_power_w and the thrust-side
// parasitic_energy_j, induced_energy_j, acceleration_energy_j; without one, "power" says why
// these are absent (docs/flight-cost.md).
nlohmann::json flight_cost_json(std::span<const FlightCost> costs);

// Summary for run.json: min/max γ (deg), min/max r_i (m), placed steps, final η̂, final ρ_max.
nlohmann::json run_summary(const Trajectory& trajectory, const InformationHistory& history);

}  // namespace standoff
