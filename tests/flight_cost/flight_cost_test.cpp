// The cost of flying: effort and power (flight_cost.hpp) against hand formulas, a closed-form
// coordinated turn, the mass scaling of the induced power, finite differences and a second
// derivation of the acceleration work; bad power models.
#include "standoff/flight_cost.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "standoff/error.hpp"
#include "standoff/scenario.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

// Beard & McLain's Aerosonde (docs/scenario-files.md), with an assumed η = 0.5.
PowerModel aerosonde() {
  PowerModel model;
  model.mass_kg = 13.5;
  model.wing_area_m2 = 0.55;
  model.cd0 = 0.0437;
  model.oswald_efficiency = 0.9;
  model.aspect_ratio = 2.8956 * 2.8956 / 0.55;
  model.air_density_kgpm3 = 1.2682;
  model.propulsive_efficiency = 0.5;
  return model;
}

AircraftSpec powered() {
  AircraftSpec spec;
  spec.power = aerosonde();
  return spec;
}

// Level flight by hand: D = ½ρV²S(C_D0 + C_L²/(πeAR)), C_L = W/(½ρV²S), P = D V.
double hand_level_power_w(const PowerModel& m, double v) {
  const double q = 0.5 * m.air_density_kgpm3 * v * v;
  const double weight = m.mass_kg * 9.80665;
  const double lift_coefficient = weight / (q * m.wing_area_m2);
  const double drag_coefficient =
      m.cd0 + lift_coefficient * lift_coefficient /
                  (std::numbers::pi * m.oswald_efficiency * m.aspect_ratio);
  return q * m.wing_area_m2 * drag_coefficient * v;
}

TEST(FlightCost, LevelFlightAtConstantSpeedMatchesTheHandFormula) {
  const AircraftSpec spec = powered();
  const int rows = 101;
  const double step_s = 0.5;
  const Eigen::MatrixXd speed = Eigen::MatrixXd::Constant(rows, 1, 20.0);
  const Eigen::MatrixXd turn = Eigen::MatrixXd::Zero(rows, 1);
  const FlightCost cost = flight_costs({&spec, 1}, speed, turn, step_s).front();
  const double expected_w = hand_level_power_w(*spec.power, 20.0) / 0.5;
  // Two arrangements of the same products: round-off only (1e-13 relative).
  EXPECT_NEAR(cost.mean_power_w, expected_w, 1e-13 * expected_w);
  EXPECT_NEAR(cost.energy_j, expected_w * 100 * step_s, 1e-13 * expected_w * 50);
  EXPECT_NEAR(cost.max_power_w, expected_w, 1e-13 * expected_w);
  EXPECT_DOUBLE_EQ(cost.duration_s, 50.0);
  EXPECT_EQ(cost.turn_effort_rad2ps, 0.0);
  EXPECT_EQ(cost.speed_effort_mps, 0.0);
  EXPECT_EQ(cost.acceleration_energy_j, 0.0);
  // The numbers of docs/scenario-files.md's example: about 180 W of thrust power at 20 m/s.
  EXPECT_NEAR(hand_level_power_w(*spec.power, 20.0), 180.2, 0.1);
}

TEST(FlightCost, SteadyCoordinatedTurnHasTheClosedFormLoadFactorAndPower) {
  // A 60° bank: tan φ = √3 = V ω / g, n = 1 / cos 60° = 2, so the induced power is 4× level's.
  const double v = 22.0;
  const double omega = std::sqrt(3.0) * 9.80665 / v;
  EXPECT_NEAR(load_factor(v, omega), 2.0, 1e-15);
  const PowerModel model = aerosonde();
  const SteadyFlightPower level = steady_flight_power(model, v, 0.0);
  const SteadyFlightPower turn = steady_flight_power(model, v, omega);
  EXPECT_NEAR(turn.induced_w, 4.0 * level.induced_w, 1e-13 * turn.induced_w);
  EXPECT_EQ(turn.parasitic_w, level.parasitic_w);
  // Independently: lift n W balanced by the bank, drag from C_L = n W / (q S).
  const double q = 0.5 * model.air_density_kgpm3 * v * v;
  const double lift_coefficient = 2.0 * model.mass_kg * 9.80665 / (q * model.wing_area_m2);
  const double induced_drag_n = q * model.wing_area_m2 * lift_coefficient * lift_coefficient /
                                (std::numbers::pi * model.oswald_efficiency * model.aspect_ratio);
  EXPECT_NEAR(turn.induced_w, induced_drag_n * v, 1e-12 * turn.induced_w);

  // Flown as a trajectory: the turn effort is ω² times the duration, and the aircraft spends all
  // of its time at its turn-rate limit when the limit is that ω.
  AircraftSpec spec = powered();
  spec.limits.min_speed_mps = 15.0;
  spec.limits.max_speed_mps = 25.0;
  spec.limits.turn_rate_limit_radps = omega;
  const Eigen::MatrixXd speed = Eigen::MatrixXd::Constant(11, 1, v);
  const Eigen::MatrixXd turn_rate = Eigen::MatrixXd::Constant(11, 1, -omega);  // either sense
  const FlightCost cost = flight_costs({&spec, 1}, speed, turn_rate, 1.0).front();
  EXPECT_NEAR(cost.turn_effort_rad2ps, omega * omega * 10.0, 1e-13);
  EXPECT_EQ(cost.turn_limit_fraction, 1.0);
  EXPECT_EQ(cost.min_speed_fraction, 0.0);
  EXPECT_EQ(cost.max_speed_fraction, 0.0);
  EXPECT_NEAR(cost.mean_power_w, turn.thrust_w() / 0.5, 1e-12 * cost.mean_power_w);
}

TEST(FlightCost, DoublingTheMassMultipliesTheInducedPartByFourExactly) {
  PowerModel heavy = aerosonde();
  heavy.mass_kg *= 2.0;
  for (const double v : {15.0, 19.3, 25.0}) {
    for (const double omega : {0.0, 0.07, 0.2}) {
      const SteadyFlightPower light = steady_flight_power(aerosonde(), v, omega);
      const SteadyFlightPower doubled = steady_flight_power(heavy, v, omega);
      // ×2 twice on W: powers of two are exact in binary floating point.
      EXPECT_EQ(doubled.induced_w, 4.0 * light.induced_w) << v << " " << omega;
      EXPECT_EQ(doubled.parasitic_w, light.parasitic_w);
    }
  }
}

TEST(FlightCost, APolicyThatNeverChangesSpeedHasZeroSpeedEffort) {
  // A hand-made trajectory at constant speed with a varying turn rate.
  AircraftSpec spec = powered();
  Eigen::MatrixXd speed = Eigen::MatrixXd::Constant(50, 2, 18.0);
  Eigen::MatrixXd turn(50, 2);
  for (int k = 0; k < 50; ++k) turn.row(k) << 0.1 * std::sin(0.3 * k), 0.2;
  const AircraftSpec team[] = {spec, spec};
  for (const FlightCost& cost : flight_costs(team, speed, turn, 1.0)) {
    EXPECT_EQ(cost.speed_effort_mps, 0.0);
    EXPECT_EQ(cost.acceleration_energy_j, 0.0);
  }
  // Policies flying the paper's scenario: μ_gvf changes speed to keep the phase; μ_rad places
  // the aircraft on the circle and always commands the nominal speed.
  Scenario scenario;
  scenario.time.steps = 200;
  scenario.target.velocity_mps = {0.0, 0.0};
  scenario.policy.name = "gvf";
  scenario.policy.standoff_m = 300.0;
  for (int i = 0; i < 2; ++i) {
    AircraftSpec aircraft = powered();
    const AircraftState start = scenario.on_orbit_start(aircraft, i * std::numbers::pi / 4.0);
    aircraft.position_m = start.position_m;
    aircraft.heading_rad = start.heading_rad;
    scenario.aircraft.push_back(aircraft);
  }
  const Trajectory gvf = simulate(scenario);
  const auto gvf_cost = flight_costs(scenario.aircraft, gvf.speed_mps, gvf.turn_rate_radps, 1.0);
  EXPECT_GT(gvf_cost[0].speed_effort_mps + gvf_cost[1].speed_effort_mps, 1.0);  // it does change
  scenario.policy.name = "rad";
  const Trajectory rad = simulate(scenario);
  ASSERT_TRUE((rad.speed_mps.array() == rad.speed_mps(0, 0)).all());
  for (const FlightCost& cost :
       flight_costs(scenario.aircraft, rad.speed_mps, rad.turn_rate_radps, 1.0)) {
    EXPECT_EQ(cost.speed_effort_mps, 0.0);
    EXPECT_EQ(cost.acceleration_energy_j, 0.0);
  }
}

TEST(FlightCost, SpeedEffortAndAccelerationWorkOfJumps) {
  // u = 15 → 25 → 20: |Δu| sums to 15; kinetic energy only for the rise, ½ m (25² − 15²).
  AircraftSpec spec = powered();
  Eigen::MatrixXd speed(4, 1), turn = Eigen::MatrixXd::Zero(4, 1);
  speed << 15.0, 25.0, 20.0, 20.0;
  const FlightCost cost = flight_costs({&spec, 1}, speed, turn, 2.0).front();
  EXPECT_EQ(cost.speed_effort_mps, 15.0);
  EXPECT_DOUBLE_EQ(cost.acceleration_energy_j, 0.5 * 13.5 * (625.0 - 225.0));
  EXPECT_DOUBLE_EQ(cost.min_speed_fraction, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(cost.max_speed_fraction, 1.0 / 3.0);
  const PowerModel& m = *spec.power;
  const double steady_j = 2.0 * (steady_flight_power(m, 15.0, 0.0).thrust_w() +
                                 steady_flight_power(m, 25.0, 0.0).thrust_w() +
                                 steady_flight_power(m, 20.0, 0.0).thrust_w());
  EXPECT_NEAR(cost.energy_j, (steady_j + cost.acceleration_energy_j) / 0.5, 1e-12 * cost.energy_j);
  // The step with the jump to 25 m/s has the largest power: steady power plus ΔE / T_s.
  EXPECT_NEAR(cost.max_power_w,
              (steady_flight_power(m, 25.0, 0.0).thrust_w() + 0.5 * 13.5 * 400.0 / 2.0) / 0.5,
              1e-12 * cost.max_power_w);
}

TEST(FlightCost, AccelerationWorkIsTheIntegralOfMVdVdt) {
  // A second derivation: for a smooth speed profile u(t) sampled finely, the sum of the jumps'
  // kinetic energies (clamped at zero) converges to ∫ max(0, m u u̇) dt, evaluated here by the
  // midpoint rule with the analytic derivative u̇. Also checks that derivative by central
  // differences. u(t) = 20 + 5 sin(t / 10) over 0..60 s: rises, falls and rises again.
  const auto u = [](double t) { return 20.0 + 5.0 * std::sin(t / 10.0); };
  const auto du = [](double t) { return 0.5 * std::cos(t / 10.0); };
  for (const double t : {0.0, 7.0, 31.0}) {
    const double h = 1e-4;
    EXPECT_NEAR((u(t + h) - u(t - h)) / (2 * h), du(t), 1e-8);
  }
  const double mass = 13.5;
  double integral = 0.0, total_variation = 0.0;
  const int fine = 600000;
  for (int j = 0; j < fine; ++j) {
    const double t = (j + 0.5) * 60.0 / fine;
    integral += std::max(0.0, mass * u(t) * du(t)) * 60.0 / fine;
    total_variation += std::abs(du(t)) * 60.0 / fine;
  }
  AircraftSpec spec = powered();
  const int rows = 6001;
  Eigen::MatrixXd speed(rows, 1);
  for (int k = 0; k < rows; ++k) speed(k, 0) = u(k * 0.01);
  const FlightCost cost =
      flight_costs({&spec, 1}, speed, Eigen::MatrixXd::Zero(rows, 1), 0.01).front();
  // The flown rows are 0..rows−2, so the profile ends one step early: the missing last step
  // changes the work by at most m u |u̇| T_s ≈ 13.5·25·0.5·0.01 = 1.7 J.
  EXPECT_NEAR(cost.acceleration_energy_j, integral, 2.0);
  EXPECT_NEAR(cost.speed_effort_mps, total_variation, 0.006);
}

TEST(FlightCost, WithoutAPowerModelOnlyTheEffortIsReported) {
  AircraftSpec spec;  // no power
  const Eigen::MatrixXd speed = Eigen::MatrixXd::Constant(5, 1, 20.0);
  const FlightCost cost =
      flight_costs({&spec, 1}, speed, Eigen::MatrixXd::Constant(5, 1, 0.1), 1.0).front();
  EXPECT_FALSE(cost.has_power);
  EXPECT_TRUE(std::isnan(cost.energy_j));
  EXPECT_TRUE(std::isnan(cost.mean_power_w));
  EXPECT_NEAR(cost.turn_effort_rad2ps, 0.04, 1e-15);
}

TEST(FlightCost, LeastLevelFlightPowerIsTheMinimumOfTheConvexCurve) {
  const PowerModel model = aerosonde();
  AircraftLimits wide{5.0, 40.0, 0.2};
  const LevelFlightMinimum inside = least_level_flight_power(model, wide);
  // Stationary: P'(V) = 0 by central differences, and no grid point of the range is lower.
  const auto power = [&](double v) { return steady_flight_power(model, v, 0.0).thrust_w() / 0.5; };
  const double h = 1e-4;
  EXPECT_NEAR((power(inside.speed_mps + h) - power(inside.speed_mps - h)) / (2 * h), 0.0, 1e-5);
  for (double v = 5.0; v <= 40.0; v += 0.01) EXPECT_GE(power(v), inside.electrical_power_w - 1e-9);
  // The Aerosonde's minimum-power speed is about 13 m/s: below the default 15 m/s floor, where
  // the least power is then at v_min.
  const LevelFlightMinimum clamped = least_level_flight_power(model, AircraftLimits{});
  EXPECT_EQ(clamped.speed_mps, 15.0);
  EXPECT_DOUBLE_EQ(clamped.electrical_power_w, power(15.0));
}

TEST(FlightCost, BadPowerModelsNameTheFieldAndWhatIsAllowed) {
  const auto message = [](const PowerModel& model) {
    try {
      validate_power_model(model, "aircraft[1].power");
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_EQ(message(aerosonde()), "");
  PowerModel model = aerosonde();
  model.mass_kg = 0.0;
  EXPECT_NE(message(model).find("aircraft[1].power.mass_kg = 0: must be finite and > 0"),
            std::string::npos)
      << message(model);
  model = aerosonde();
  model.cd0 = -0.02;
  EXPECT_NE(message(model).find("aircraft[1].power.cd0 = -0.02"), std::string::npos);
  model = aerosonde();
  model.propulsive_efficiency = 1.2;
  EXPECT_NE(message(model).find("aircraft[1].power.propulsive_efficiency = 1.2: must be an "
                                "efficiency in (0, 1]"),
            std::string::npos)
      << message(model);
  model = aerosonde();
  model.oswald_efficiency = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(model).find("aircraft[1].power.oswald_efficiency = nan"), std::string::npos)
      << message(model);
  model = aerosonde();
  model.oswald_efficiency = 1.0;  // the end of (0, 1] is allowed
  EXPECT_EQ(message(model), "");
}

}  // namespace
}  // namespace standoff
