// The sweep engine's own cost per case against the simulation + information it runs
// (docs/sweeps.md): a 10 000-case sweep of 450-step two-aircraft simulations (Fig. 3 scenario,
// γ_des × σ̂ = 100 × 100), expansion, metrics and SQLite measured separately, and whole sweeps on
// 1 and 2 threads. Report: counters per_case_us (per case) and cases_per_s.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "standoff/simulation.hpp"
#include "standoff/studies/sweep.hpp"

namespace {

using namespace standoff;
using namespace standoff::studies;

const std::string kSpec = std::string("base = \"") + STANDOFF_BENCH_SOURCE_DIR +
                          "/examples/fig3_gvf.toml\"\n"
                          "metrics = [\"final_eta_hat\", \"final_rho_max_m\", \"min_range_m\", "
                          "\"max_standoff_violation_m\", \"min_gamma_deg\", \"max_gamma_deg\"]\n"
                          "[[axis]]\nkey = \"policy.separation_deg\"\nlinspace = [0, 180, 100]\n"
                          "[[axis]]\nkey = \"sensor.sigma_hat\"\nlogspace = [0.01, 100, 100]\n";

const SweepPlan& plan() {
  static const SweepPlan value = plan_sweep(parse_sweep_spec(kSpec, "bench", std::filesystem::path(".")));
  return value;
}

void per_case(benchmark::State& state, double cases) {
  state.counters["per_case_us"] =
      benchmark::Counter(cases * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["cases_per_s"] = benchmark::Counter(cases, benchmark::Counter::kIsRate);
}

// The work a case needs: simulate + scenario_information (what the engine's overhead is
// compared with).
void BM_SimulationAndInformation(benchmark::State& state) {
  const Scenario& scenario = *plan().cases[4321].scenario;
  for (auto _ : state) {
    const Trajectory trajectory = simulate(scenario);
    benchmark::DoNotOptimize(scenario_information(scenario, trajectory));
  }
  per_case(state, double(state.iterations()));
}
BENCHMARK(BM_SimulationAndInformation)->Unit(benchmark::kMicrosecond);

// run_case = the above + the metrics.
void BM_RunCase(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(run_case(plan(), 4321));
  per_case(state, double(state.iterations()));
}
BENCHMARK(BM_RunCase)->Unit(benchmark::kMicrosecond);

// Expansion and validation of all 10 000 cases (parse of every case's scenario tree).
void BM_Expansion(benchmark::State& state) {
  const SweepSpec spec = parse_sweep_spec(kSpec, "bench", std::filesystem::path("."));
  for (auto _ : state) benchmark::DoNotOptimize(plan_sweep(spec));
  per_case(state, double(state.iterations()) * 10'000);
}
BENCHMARK(BM_Expansion)->Unit(benchmark::kMillisecond)->Iterations(3);

std::filesystem::path scratch(const char* name) {
  auto path = std::filesystem::temp_directory_path() /
              (std::string("standoff-bench-") + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
  return path;
}

// SQLite: 10 000 results in batches of 512 (as the executor hands them over).
void BM_StoreWrite(benchmark::State& state) {
  std::vector<CaseResult> results;
  const CaseResult sample = run_case(plan(), 4321);
  for (std::size_t i = 0; i < plan().cases.size(); ++i) {
    CaseResult result = sample;
    result.index = i;
    results.push_back(result);
  }
  for (auto _ : state) {
    state.PauseTiming();
    const auto dir = scratch("store");
    state.ResumeTiming();
    {
      ResultStore store(dir / "results.sqlite", plan(), false);
      for (std::size_t i = 0; i < results.size(); i += 512) {
        store.write(std::span(results).subspan(i, std::min<std::size_t>(512, results.size() - i)));
      }
    }
    state.PauseTiming();
    std::filesystem::remove_all(dir);
    state.ResumeTiming();
  }
  per_case(state, double(state.iterations()) * double(results.size()));
}
BENCHMARK(BM_StoreWrite)->Unit(benchmark::kMillisecond)->Iterations(3);

// The whole sweep (cases run and stored), on 1 and 2 threads.
void BM_Sweep(benchmark::State& state) {
  std::vector<std::size_t> pending(plan().cases.size());
  for (std::size_t i = 0; i < pending.size(); ++i) pending[i] = i;
  for (auto _ : state) {
    state.PauseTiming();
    const auto dir = scratch("sweep");
    state.ResumeTiming();
    {
      ResultStore store(dir / "results.sqlite", plan(), false);
      SweepOptions options;
      options.threads = static_cast<int>(state.range(0));
      options.on_results = [&](std::vector<CaseResult>&& batch) { store.write(batch); };
      execute_sweep(plan(), pending, options);
    }
    state.PauseTiming();
    std::filesystem::remove_all(dir);
    state.ResumeTiming();
  }
  per_case(state, double(state.iterations()) * double(pending.size()));
}
BENCHMARK(BM_Sweep)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

}  // namespace
