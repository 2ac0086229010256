// μ_info (docs/info-policy.md): one closed-loop run of the Table 1 scenario (two aircraft, 450
// steps, constant-velocity target with the Eq. 36 prior) per iteration, for horizons H = 10, 20,
// 30 (the default) and teams of 3 and 4 at H = 10. The budget: H = 10, two aircraft, <= 0.5 s.
// BM_InfoEstimateRun: the same run planning on an EKF (knowledge = "estimate",
// simulate_estimated(): measurements drawn, the EKF from its first fixes, the policy on its
// estimate) at H = 10 and 30, two aircraft: what one closed-loop realisation or one Monte Carlo
// run costs (a Monte Carlo run flies it twice: the bound's pass and the estimator's).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "standoff/estimation/monte_carlo.hpp"
#include "standoff/guidance/vector_field.hpp"
#include "standoff/simulation.hpp"

namespace {

standoff::Scenario table1_scenario(int horizon_steps, int aircraft_count) {
  standoff::Scenario scenario;
  scenario.time.step_s = 1.0;
  scenario.time.steps = 450;
  scenario.target.velocity_mps = {10.0, 0.0};
  scenario.estimation.target_model = standoff::TargetModel::constant_velocity;
  scenario.policy.name = "info";
  scenario.policy.options = {{"horizon_steps", horizon_steps}};
  for (int i = 0; i < aircraft_count; ++i) {
    standoff::AircraftSpec aircraft;
    const double theta = 2.0 * std::numbers::pi * i / aircraft_count;
    aircraft.position_m = 300.0 * Eigen::Vector2d(std::cos(theta), std::sin(theta));
    aircraft.heading_rad =
        standoff::evaluate_field(aircraft.position_m, scenario.target.velocity_mps, 20.0, 300.0)
            ->heading_rad;
    scenario.aircraft.push_back(aircraft);
  }
  if (aircraft_count == 2) {  // Table 1's printed initial states
    scenario.aircraft[0].position_m = {300.0, 0.0};
    scenario.aircraft[0].heading_rad = 1.05;
    scenario.aircraft[1].position_m = {0.0, 300.0};
    scenario.aircraft[1].heading_rad = 3.14;
  }
  return scenario;
}

void BM_InfoPolicyRun(benchmark::State& state) {
  const standoff::Scenario scenario =
      table1_scenario(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    standoff::Trajectory trajectory = standoff::simulate(scenario);
    benchmark::DoNotOptimize(trajectory.x_m.data());
  }
  state.SetItemsProcessed(state.iterations() * scenario.time.steps);
}

BENCHMARK(BM_InfoPolicyRun)
    ->ArgNames({"horizon", "aircraft"})
    ->Args({10, 2})
    ->Args({20, 2})
    ->Args({30, 2})
    ->Args({10, 3})
    ->Args({10, 4})
    ->Unit(benchmark::kMillisecond);

void BM_InfoEstimateRun(benchmark::State& state) {
  standoff::Scenario scenario = table1_scenario(static_cast<int>(state.range(0)), 2);
  scenario.policy.options["knowledge"] = "estimate";
  standoff::EstimatorSettings settings;
  settings.init = standoff::Initialisation::measurements;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    standoff::Trajectory trajectory = standoff::simulate_estimated(scenario, seed++, settings);
    benchmark::DoNotOptimize(trajectory.x_m.data());
  }
  state.SetItemsProcessed(state.iterations() * scenario.time.steps);
}

BENCHMARK(BM_InfoEstimateRun)->ArgName("horizon")->Arg(10)->Arg(30)->Unit(benchmark::kMillisecond);

}  // namespace
