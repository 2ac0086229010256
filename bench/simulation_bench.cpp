// Closed-loop simulation throughput: aircraft-steps per second for each policy on the paper's
// Fig. 3 / Table 1 scenario (two aircraft, 450 steps), and for μ_gvf with larger teams.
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

BENCHMARK(BM_SimulateGvf);
BENCHMARK(BM_SimulateRad);
BENCHMARK(BM_SimulateGvfRad);
BENCHMARK(BM_SimulateIdeal);
BENCHMARK(BM_SimulateGvfTeam)->Arg(1)->Arg(4)->Arg(16);

}  // namespace
