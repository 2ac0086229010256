#pragma once
// Random scenarios for the info policy's constraint tests (tests/policies/info_test.cpp in the
// truth mode, tests/estimation/info_estimate_test.cpp in the estimate mode): a random team on
// its standoff circle with the field's headings, a random target and wind (slower than the
// slowest aircraft), random limits and σ̂; optionally a sensor that sees only 2.5 r_des far and
// only to the left (the side a counter-clockwise orbit shows the target).
#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "standoff/guidance/vector_field.hpp"
#include "standoff/scenario.hpp"

namespace standoff::testing {

// The draws come in a fixed order, whatever the flags, so a scenario depends only on the
// generator's state and the flags. A static target gets the static model (which refuses a
// moving target); otherwise the constant-velocity model. policy.options: horizon_steps = 6.
inline Scenario random_info_scenario(std::mt19937& generator, int aircraft_count,
                                     bool static_target, bool limited_sensor) {
  constexpr double pi = std::numbers::pi;
  constexpr double degree = pi / 180.0;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scenario scenario;
  scenario.time.steps = 120;
  scenario.policy.name = "info";
  scenario.policy.standoff_m = 200.0 + 300.0 * unit(generator);
  scenario.policy.options = {{"horizon_steps", 6}};
  scenario.estimation.target_model =
      static_target ? TargetModel::static_position : TargetModel::constant_velocity;
  const double min_speed = 12.0 + 4.0 * unit(generator);
  const double max_speed = min_speed + 5.0 + 7.0 * unit(generator);
  const double turn_rate = 0.15 + 0.15 * unit(generator);
  const double target_speed = (static_target ? 0.0 : 0.5) * min_speed * unit(generator);
  const double target_direction = 2.0 * pi * unit(generator);
  scenario.target.velocity_mps =
      target_speed * Eigen::Vector2d(std::cos(target_direction), std::sin(target_direction));
  const double wind_speed = 0.25 * min_speed * unit(generator);
  const double wind_direction = 2.0 * pi * unit(generator);
  scenario.wind_velocity_mps =
      wind_speed * Eigen::Vector2d(std::cos(wind_direction), std::sin(wind_direction));
  const Eigen::Vector2d drift = scenario.target.velocity_mps - scenario.wind_velocity_mps;
  for (int i = 0; i < aircraft_count; ++i) {
    AircraftSpec spec;
    spec.limits = {min_speed, max_speed, turn_rate};
    spec.nominal_speed_mps = 0.5 * (min_speed + max_speed);
    const double theta = 2.0 * pi * unit(generator);
    const Eigen::Vector2d offset =
        scenario.policy.standoff_m * Eigen::Vector2d(std::cos(theta), std::sin(theta));
    spec.position_m = offset;
    spec.heading_rad =
        evaluate_field(offset, drift, spec.nominal_speed_mps, scenario.policy.standoff_m)
            ->heading_rad;
    scenario.aircraft.push_back(spec);
  }
  const double sigma_hat = std::pow(10.0, -2.0 + 4.0 * unit(generator));
  scenario.sensor =
      SensorModel::from_sigma_hat(sigma_hat, scenario.policy.standoff_m, 1.0 * degree);
  if (limited_sensor) {
    scenario.sensor.limits.max_range_m = 2.5 * scenario.policy.standoff_m;
    scenario.sensor.limits.field_of_regard_rad =
        std::array<double, 2>{20.0 * degree, 160.0 * degree};
  }
  return scenario;
}

}  // namespace standoff::testing
