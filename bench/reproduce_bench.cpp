// The whole computation of the paper's artifacts in `standoff reproduce`, without rendering or file
// writing, and fig11 alone at 1001 σ̂ points (the speed target: the paper's artifacts under
// 1 s on one core). The estimators artifact (beyond the paper: 36 Monte Carlo studies, ~20 s of
// CPU by design, docs/estimation.md) is measured apart.
#include <benchmark/benchmark.h>

#include "standoff/paper/artifacts.hpp"

namespace {

void BM_ReproduceAllArtifacts(benchmark::State& state) {
  const standoff::paper::ReproduceOptions options;
  for (auto _ : state) {
    std::size_t rows = 0;
    for (const auto& info : standoff::paper::artifact_catalog()) {
      if (info.name == "estimators") continue;
      for (const auto& artifact : standoff::paper::compute_artifact(info.name, options)) {
        rows += artifact.table.rows();
      }
    }
    benchmark::DoNotOptimize(rows);
  }
}
BENCHMARK(BM_ReproduceAllArtifacts)->Unit(benchmark::kMillisecond);

void BM_ReproduceOne(benchmark::State& state, const char* name) {
  const standoff::paper::ReproduceOptions options;
  for (auto _ : state) benchmark::DoNotOptimize(standoff::paper::compute_artifact(name, options));
}
BENCHMARK_CAPTURE(BM_ReproduceOne, fig3_table1, "fig3")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReproduceOne, fig5, "fig5")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReproduceOne, fig8, "fig8")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReproduceOne, fig9, "fig9")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReproduceOne, fig10, "fig10")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReproduceOne, fig11, "fig11")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReproduceOne, estimators, "estimators")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_Fig11At1001Sigmas(benchmark::State& state) {
  standoff::paper::ReproduceOptions options;
  options.sigma_points = 1001;
  for (auto _ : state) benchmark::DoNotOptimize(standoff::paper::fig11_final_information(options));
  state.SetItemsProcessed(state.iterations() * 6 * 1001);  // (policy, separation, σ̂) points
}
BENCHMARK(BM_Fig11At1001Sigmas)->Unit(benchmark::kMillisecond);

}  // namespace
