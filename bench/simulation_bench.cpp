// Closed-loop simulation throughput: aircraft-steps per second for each policy on the paper's
// Fig. 3 / Table 1 scenario (two aircraft, 450 steps), and for μ_gvf with larger teams; and the
// cost of the flight-cost figures (effort, power, energy) of such a run.
#include <benchmark/benchmark.h>

#include <string>

#include "standoff/paper/artifacts.hpp"
#include "standoff/simulation.hpp"

namespace {

// The paper module's Fig. 3 scenario; larger teams repeat its two aircraft.
standoff::Scenario fig3_scenario(const std::string& policy_name, int aircraft_count) {
  standoff::Scenario scenario = standoff::paper::fig3_scenario(policy_name);
  const standoff::AircraftSpec first = scenario.aircraft[0], second = scenario.aircraft[1];
  for (int i = 2; i < aircraft_count; ++i) scenario.aircraft.push_back(i % 2 ? second : first);
  scenario.aircraft.resize(static_cast<std::size_t>(aircraft_count));
  return scenario;
}

void run(benchmark::State& state, const std::string& policy_name, int aircraft_count) {
  const standoff::Scenario scenario = fig3_scenario(policy_name, aircraft_count);
  for (auto _ : state) {
    standoff::Trajectory trajectory = standoff::simulate(scenario);
    benchmark::DoNotOptimize(trajectory.x_m.data());
  }
  state.SetItemsProcessed(state.iterations() * scenario.time.steps * aircraft_count);
}

void BM_SimulateGvf(benchmark::State& state) { run(state, "gvf", 2); }
void BM_SimulateRad(benchmark::State& state) { run(state, "rad", 2); }
void BM_SimulateGvfRad(benchmark::State& state) { run(state, "gvf_rad", 2); }
void BM_SimulateIdeal(benchmark::State& state) { run(state, "ideal", 2); }
void BM_SimulateGvfTeam(benchmark::State& state) {
  run(state, "gvf", static_cast<int>(state.range(0)));
}

// The flight cost of one stored 450-step run of two aircraft, each with the Aerosonde power
// model of examples/fig3_gvf_power.toml (docs/flight-cost.md): what every run now adds.
void BM_FlightCostGvf(benchmark::State& state) {
  standoff::Scenario scenario = fig3_scenario("gvf", 2);
  for (standoff::AircraftSpec& spec : scenario.aircraft) {
    spec.power = standoff::PowerModel{13.5, 0.55, 0.0437, 0.9, 15.24, 1.2682, 0.5};
  }
  const standoff::Trajectory trajectory = standoff::simulate(scenario);
  for (auto _ : state) {
    const auto cost = standoff::trajectory_flight_cost(scenario, trajectory);
    benchmark::DoNotOptimize(cost.data());
  }
  state.SetItemsProcessed(state.iterations() * scenario.time.steps * 2);
}

BENCHMARK(BM_SimulateGvf);
BENCHMARK(BM_FlightCostGvf);
BENCHMARK(BM_SimulateRad);
BENCHMARK(BM_SimulateGvfRad);
BENCHMARK(BM_SimulateIdeal);
BENCHMARK(BM_SimulateGvfTeam)->Arg(1)->Arg(4)->Arg(16);

}  // namespace
