#pragma once
// The scenario of the paper's Fig. 3 / Table 1 (Sec. II), built directly as a C++ struct.
#include <numbers>
#include <string>

#include "standoff/simulation.hpp"

namespace standoff::testing {

// Aircraft at [300, 0] m heading 1.05 rad and [0, 300] m heading 3.14 rad, 15–25 m/s, nominal
// 20 m/s, |u₂| ≤ 0.2 rad/s, r_des = 300 m, γ_des = 90°, target from the origin at [10, 0] m/s,
// T_s = 1 s, 450 steps (rows 0..450).
inline Scenario fig3_scenario(const std::string& policy_name) {
  Scenario scenario;
  scenario.time.step_s = 1.0;
  scenario.time.steps = 450;
  scenario.target.position_m = {0.0, 0.0};
  scenario.target.velocity_mps = {10.0, 0.0};
  scenario.wind_velocity_mps = {0.0, 0.0};
  AircraftSpec first;
  first.position_m = {300.0, 0.0};
  first.heading_rad = 1.05;
  first.limits = {15.0, 25.0, 0.2};
  first.nominal_speed_mps = 20.0;
  AircraftSpec second = first;
  second.position_m = {0.0, 300.0};
  second.heading_rad = 3.14;
  scenario.aircraft = {first, second};
  scenario.policy.name = policy_name;
  scenario.policy.standoff_m = 300.0;
  scenario.policy.separation_rad = std::numbers::pi / 2.0;
  scenario.estimation.target_model = TargetModel::constant_velocity;
  return scenario;
}

}  // namespace standoff::testing
