// simulate() and Trajectory::sensing_geometry(). Scenario::validate() and
// EstimationOptions::information_options() live in scenario.cpp.
#include "standoff/simulation.hpp"

#include <cassert>
#include <cmath>
#include <memory>
#include <vector>

#include "standoff/kinematics.hpp"
#include "standoff/policies/policy.hpp"

namespace standoff {

SensingGeometry Trajectory::sensing_geometry() const {
  // Epochs k = 1..steps: row 0 (the initial state) is not sensed (docs/design.md).
  SensingGeometry geometry;
  const Eigen::Index epochs = std::max<Eigen::Index>(range_m.rows() - 1, 0);
  geometry.range_m = range_m.bottomRows(epochs);
  geometry.bearing_rad = theta_rad.bottomRows(epochs);
  return geometry;
}

Trajectory simulate(const Scenario& scenario) {
  scenario.validate();
  const std::unique_ptr<Policy> policy = make_policy(scenario.policy);
  const int count = static_cast<int>(scenario.aircraft.size());
  policy->check_team_size(count);

  const int steps = scenario.time.steps;
  const int rows = steps + 1;
  const double step_s = scenario.time.step_s;

  Trajectory trajectory;
  trajectory.step_s = step_s;
  trajectory.time_s.resize(rows);
  for (Eigen::MatrixXd* matrix :
       {&trajectory.x_m, &trajectory.y_m, &trajectory.heading_rad, &trajectory.speed_mps,
        &trajectory.turn_rate_radps, &trajectory.range_m, &trajectory.theta_rad}) {
    matrix->resize(rows, count);
  }
  trajectory.placed.setConstant(rows, count, false);
  trajectory.target_x_m.resize(rows);
  trajectory.target_y_m.resize(rows);
  if (count == 2) trajectory.gamma_rad.resize(rows);

  std::vector<AircraftState> states(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    states[i].position_m = scenario.aircraft[i].position_m;
    states[i].heading_rad = wrap_angle_rad(scenario.aircraft[i].heading_rad);
  }
  std::vector<AircraftCommand> commands(static_cast<std::size_t>(count));
  const std::unique_ptr<bool[]> placed(new bool[static_cast<std::size_t>(count)]);

  PolicyStep step;
  step.step_s = step_s;
  step.target_velocity_mps = scenario.target.velocity_mps;
  step.wind_velocity_mps = scenario.wind_velocity_mps;
  step.aircraft = scenario.aircraft;

  for (int k = 0; k < rows; ++k) {
    step.step = k;
    // The target moves at constant velocity: p_t(k) = p_t(0) + k T_s v_t.
    step.target_position_m =
        scenario.target.position_m + (k * step_s) * scenario.target.velocity_mps;
    std::fill(placed.get(), placed.get() + count, false);
    policy->place(step, states, std::span<bool>(placed.get(), static_cast<std::size_t>(count)));
    policy->command(step, states, commands);

    trajectory.time_s(k) = k * step_s;
    trajectory.target_x_m(k) = step.target_position_m.x();
    trajectory.target_y_m(k) = step.target_position_m.y();
    for (int i = 0; i < count; ++i) {
      const AircraftState& state = states[i];
      assert(state.position_m.allFinite() && std::isfinite(state.heading_rad));
      assert(std::isfinite(commands[i].speed_mps) && std::isfinite(commands[i].turn_rate_radps));
      trajectory.x_m(k, i) = state.position_m.x();
      trajectory.y_m(k, i) = state.position_m.y();
      trajectory.heading_rad(k, i) = state.heading_rad;
      trajectory.speed_mps(k, i) = commands[i].speed_mps;
      trajectory.turn_rate_radps(k, i) = commands[i].turn_rate_radps;
      trajectory.placed(k, i) = placed[i];
      const Eigen::Vector2d relative = state.position_m - step.target_position_m;
      trajectory.range_m(k, i) = relative.norm();
      trajectory.theta_rad(k, i) = std::atan2(relative.y(), relative.x());
    }
    if (count == 2) {
      trajectory.gamma_rad(k) =
          wrap_angle_rad(trajectory.theta_rad(k, 1) - trajectory.theta_rad(k, 0));
    }
    if (k == steps) break;  // the last row's commands are not applied
    for (int i = 0; i < count; ++i) {
      states[i] = propagate(states[i], commands[i], scenario.wind_velocity_mps, step_s);
    }
  }
  return trajectory;
}

}  // namespace standoff
