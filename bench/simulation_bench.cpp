// Closed-loop simulation throughput: aircraft-steps per second for each policy on the paper's
// Fig. 3 / Table 1 scenario (two aircraft, 450 steps), and for μ_gvf with larger teams.
#include <benchmark/benchmark.h>

#include <numbers>
#include <string>

#include "standoff/simulation.hpp"

namespace {

standoff::Scenario fig3_scenario(const std::string& policy_name, int aircraft_count) {
  standoff::Scenario scenario;
  scenario.time.step_s = 1.0;
  scenario.time.steps = 450;
  scenario.target.velocity_mps = {10.0, 0.0};
  standoff::AircraftSpec first;
  first.position_m = {300.0, 0.0};
  first.heading_rad = 1.05;
  standoff::AircraftSpec second = first;
  second.position_m = {0.0, 300.0};
  second.heading_rad = 3.14;
  scenario.aircraft = {first, second};
  for (int i = 2; i < aircraft_count; ++i) scenario.aircraft.push_back(i % 2 ? second : first);
  scenario.aircraft.resize(static_cast<std::size_t>(aircraft_count));
  scenario.policy.name = policy_name;
  scenario.policy.separation_rad = std::numbers::pi / 2.0;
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

BENCHMARK(BM_SimulateGvf);
BENCHMARK(BM_SimulateRad);
BENCHMARK(BM_SimulateGvfRad);
BENCHMARK(BM_SimulateIdeal);
BENCHMARK(BM_SimulateGvfTeam)->Arg(1)->Arg(4)->Arg(16);

}  // namespace
