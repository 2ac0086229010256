// Monte Carlo estimators: time per run-epoch (examples/fig3_gvf.toml: 2 aircraft, constant-
// velocity target, 450 epochs; the PF with 1000 particles from the prior). Target (issue 14):
// EKF <= 0.5 µs per run-epoch on one core and >= 1.8x that throughput on 2 threads. The
// "run_epochs/s" counter is the throughput; the time per iteration covers whole studies
// (simulation and bound included, a fixed ~ms overhead).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "standoff/estimation/monte_carlo.hpp"
#include "standoff/io/scenario_file.hpp"

namespace {

using namespace standoff;

void monte_carlo(benchmark::State& state, const char* kind, Initialisation init, int steps,
                 long long particles = 1000, const char* example = "fig3_gvf.toml") {
  // The example file is the one copy of the set-up; found beside this source (CMake passes
  // absolute paths, so __FILE__ is absolute).
  Scenario scenario = load_scenario(std::filesystem::path(__FILE__).parent_path().parent_path() /
                                    "examples" / example);
  scenario.time.steps = steps;
  MonteCarloOptions options;
  options.runs = state.range(0);
  options.threads = static_cast<int>(state.range(1));
  options.seed = 1;
  options.estimator.name = kind;
  options.estimator.init = init;
  options.estimator.particles = particles;
  for (auto _ : state) {
    MonteCarloResult result = run_monte_carlo(scenario, options);
    benchmark::DoNotOptimize(result.rmse_position_m.data());
  }
  state.counters["run_epochs/s"] = benchmark::Counter(
      static_cast<double>(options.runs) * steps, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["us_per_run_epoch"] = benchmark::Counter(
      static_cast<double>(options.runs) * steps,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Ekf(benchmark::State& state) {
  monte_carlo(state, "ekf", Initialisation::measurements, 450);
}
void BM_EkfPrior(benchmark::State& state) { monte_carlo(state, "ekf", Initialisation::prior, 450); }
void BM_Ukf(benchmark::State& state) {
  monte_carlo(state, "ukf", Initialisation::measurements, 450);
}
void BM_Mle(benchmark::State& state) {
  monte_carlo(state, "mle", Initialisation::measurements, 450);
}
// The particle filter at its default 1000 particles from the paper's prior (its showcase).
void BM_Pf(benchmark::State& state) { monte_carlo(state, "pf", Initialisation::prior, 450, 1000); }

// The error budget's camera pair (examples/camera_pair_budget.toml, 300 epochs, 2 aircraft with
// 2 biases and 3 navigation axes each: a 14-state filter): the EKF that ignores them (4 states),
// the augmented-state EKF and the Schmidt EKF (issue 22).
void BM_BudgetEkf(benchmark::State& state) {
  monte_carlo(state, "ekf", Initialisation::measurements, 300, 1000, "camera_pair_budget.toml");
}
void BM_BudgetEkfAugmented(benchmark::State& state) {
  monte_carlo(state, "ekf_augmented", Initialisation::measurements, 300, 1000,
              "camera_pair_budget.toml");
}
void BM_BudgetEkfSchmidt(benchmark::State& state) {
  monte_carlo(state, "ekf_schmidt", Initialisation::measurements, 300, 1000,
              "camera_pair_budget.toml");
}

// Args: runs, threads. 1 thread is the per-core figure; 2 threads the scaling.
BENCHMARK(BM_Ekf)->Args({2000, 1})->Args({2000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EkfPrior)->Args({2000, 1})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Ukf)->Args({1000, 1})->Args({1000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Mle)->Args({100, 1})->Args({100, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Pf)->Args({20, 1})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BudgetEkf)->Args({1000, 1})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BudgetEkfAugmented)->Args({1000, 1})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BudgetEkfSchmidt)->Args({1000, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
