// The cost of flying a policy: effort of the commands and, with a power model, power and energy
// (flight_cost.hpp; derivations in docs/flight-cost.md).
#include "standoff/flight_cost.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <tuple>

#include "standoff/error.hpp"

namespace standoff {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A command counts as at a limit within this relative distance of it: saturate() clamps to the
// limit exactly, and a policy's own arithmetic lands within round-off of it.
constexpr double kAtLimitTolerance = 1e-9;

// P(V) = a V³ + b / V of level flight: a = ½ ρ S C_D0, b = 2 W² / (ρ S π e AR).
double parasitic_coefficient(const PowerModel& model) {
  return 0.5 * model.air_density_kgpm3 * model.wing_area_m2 * model.cd0;
}
double induced_coefficient(const PowerModel& model) {
  const double weight_n = model.mass_kg * standard_gravity_mps2;
  return 2.0 * weight_n * weight_n /
         (model.air_density_kgpm3 * model.wing_area_m2 * std::numbers::pi *
          model.oswald_efficiency * model.aspect_ratio);
}

}  // namespace

void validate_power_model(const PowerModel& model, std::string_view field) {
  const auto key = [&](std::string_view name) { return fmt::format("{}.{}", field, name); };
  require_plausible_positive(model.mass_kg, key("mass_kg"), "aircraft mass in kg");
  require_plausible_positive(model.wing_area_m2, key("wing_area_m2"), "wing area S in m^2");
  require_plausible_positive(model.cd0, key("cd0"), "parasitic drag coefficient C_D0");
  require_plausible_positive(model.aspect_ratio, key("aspect_ratio"),
                             "wing aspect ratio AR = b^2 / S");
  require_plausible_positive(model.air_density_kgpm3, key("air_density_kgpm3"),
                             "air density in kg/m^3, 1.225 at sea level");
  for (const auto& [name, value, what] :
       {std::tuple{"oswald_efficiency", model.oswald_efficiency, "span efficiency e"},
        std::tuple{"propulsive_efficiency", model.propulsive_efficiency,
                   "thrust power / electrical power of propeller, motor and controller"}}) {
    if (!(value > 0.0 && value <= 1.0)) {  // NaN fails too
      throw InputError(key(name), format_value(value),
                       fmt::format("must be an efficiency in (0, 1] ({})", what));
    }
  }
}

double load_factor(double speed_mps, double turn_rate_radps) {
  return std::hypot(1.0, speed_mps * turn_rate_radps / standard_gravity_mps2);
}

SteadyFlightPower steady_flight_power(const PowerModel& model, double speed_mps,
                                      double turn_rate_radps) {
  // n² = 1 + (V ω / g)² directly (load_factor() squared, without its square root).
  const double bank_tangent = speed_mps * turn_rate_radps / standard_gravity_mps2;
  const double n_squared = 1.0 + bank_tangent * bank_tangent;
  SteadyFlightPower power;
  power.parasitic_w = parasitic_coefficient(model) * speed_mps * speed_mps * speed_mps;
  power.induced_w = induced_coefficient(model) * n_squared / speed_mps;
  return power;
}

LevelFlightMinimum least_level_flight_power(const PowerModel& model,
                                            const AircraftLimits& limits) {
  const double best = std::pow(induced_coefficient(model) / (3.0 * parasitic_coefficient(model)),
                               0.25);
  LevelFlightMinimum minimum;
  minimum.speed_mps = std::clamp(best, limits.min_speed_mps, limits.max_speed_mps);
  minimum.electrical_power_w =
      steady_flight_power(model, minimum.speed_mps, 0.0).thrust_w() / model.propulsive_efficiency;
  return minimum;
}

FlightCostAccumulator::FlightCostAccumulator(std::span<const AircraftSpec> aircraft,
                                             double step_s)
    : aircraft_(aircraft.begin(), aircraft.end()),
      step_s_(step_s),
      costs_(aircraft.size()),
      previous_speed_mps_(aircraft.size(), kNaN) {
  for (std::size_t i = 0; i < aircraft_.size(); ++i) {
    costs_[i].has_power = aircraft_[i].power.has_value();
  }
}

void FlightCostAccumulator::add(std::span<const AircraftCommand> commands) {
  if (commands.size() != aircraft_.size()) {
    throw InternalError(fmt::format("flight cost: {} commands for {} aircraft", commands.size(),
                                    aircraft_.size()));
  }
  ++steps_;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const double u = commands[i].speed_mps;
    const double omega = commands[i].turn_rate_radps;
    const AircraftLimits& limits = aircraft_[i].limits;
    FlightCost& cost = costs_[i];
    const double previous = previous_speed_mps_[i];
    const double jump = std::isnan(previous) ? 0.0 : u - previous;
    previous_speed_mps_[i] = u;
    cost.turn_effort_rad2ps += omega * omega * step_s_;
    cost.speed_effort_mps += std::abs(jump);
    const auto at = [](double value, double limit) {
      return std::abs(value - limit) <= kAtLimitTolerance * std::abs(limit);
    };
    if (std::abs(omega) >= limits.turn_rate_limit_radps * (1.0 - kAtLimitTolerance)) {
      cost.turn_limit_fraction += 1.0;
    }
    if (at(u, limits.min_speed_mps)) cost.min_speed_fraction += 1.0;
    if (at(u, limits.max_speed_mps)) cost.max_speed_fraction += 1.0;
    if (!aircraft_[i].power) continue;
    const PowerModel& model = *aircraft_[i].power;
    const SteadyFlightPower steady = steady_flight_power(model, u, omega);
    // The jump's kinetic energy ½ m (u² − u_prev²), when it grows: no regeneration.
    const double kinetic_j =
        std::isnan(previous) ? 0.0 : std::max(0.0, 0.5 * model.mass_kg * (u * u - previous * previous));
    cost.parasitic_energy_j += steady.parasitic_w * step_s_;
    cost.induced_energy_j += steady.induced_w * step_s_;
    cost.acceleration_energy_j += kinetic_j;
    cost.max_power_w = std::max(cost.max_power_w, (steady.thrust_w() + kinetic_j / step_s_) /
                                                      model.propulsive_efficiency);
  }
}

std::vector<FlightCost> FlightCostAccumulator::result() const {
  std::vector<FlightCost> result = costs_;
  for (std::size_t i = 0; i < result.size(); ++i) {
    FlightCost& cost = result[i];
    cost.duration_s = steps_ * step_s_;
    const double steps = std::max(1, steps_);
    cost.turn_limit_fraction /= steps;
    cost.min_speed_fraction /= steps;
    cost.max_speed_fraction /= steps;
    if (aircraft_[i].power) {
      const double efficiency = aircraft_[i].power->propulsive_efficiency;
      cost.energy_j =
          (cost.parasitic_energy_j + cost.induced_energy_j + cost.acceleration_energy_j) /
          efficiency;
      cost.mean_power_w = steps_ > 0 ? cost.energy_j / cost.duration_s : kNaN;
    } else {
      cost.energy_j = cost.mean_power_w = cost.max_power_w = kNaN;
      cost.parasitic_energy_j = cost.induced_energy_j = cost.acceleration_energy_j = kNaN;
    }
  }
  return result;
}

std::vector<FlightCost> flight_costs(std::span<const AircraftSpec> aircraft,
                                     const Eigen::MatrixXd& speed_mps,
                                     const Eigen::MatrixXd& turn_rate_radps, double step_s) {
  if (speed_mps.rows() != turn_rate_radps.rows() || speed_mps.cols() != turn_rate_radps.cols() ||
      speed_mps.cols() != static_cast<Eigen::Index>(aircraft.size())) {
    throw InternalError("flight_costs: the histories and the aircraft do not match");
  }
  FlightCostAccumulator accumulator(aircraft, step_s);
  std::vector<AircraftCommand> commands(aircraft.size());
  for (Eigen::Index k = 0; k + 1 < speed_mps.rows(); ++k) {  // the last row is not applied
    for (Eigen::Index i = 0; i < speed_mps.cols(); ++i) {
      commands[static_cast<std::size_t>(i)] = {speed_mps(k, i), turn_rate_radps(k, i)};
    }
    accumulator.add(commands);
  }
  return accumulator.result();
}

}  // namespace standoff
