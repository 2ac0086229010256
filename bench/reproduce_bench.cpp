// The computation of `standoff reproduce` without rendering or file writing (issue targets: the
// whole of it under 10 s of wall time on 2 cores, the paper's own artifacts under 1 s):
//  - BM_ReproduceEverything: every artifact at the default options on every core (what
//    `standoff reproduce` computes), one iteration;
//  - BM_ReproducePaperArtifacts: the paper's own artifacts (all but estimators and info);
//  - each artifact alone, the two studies beyond the paper on one and on two threads;
//  - fig11 at 1001 σ̂ points.
#include <benchmark/benchmark.h>

#include <string>

#include "standoff/paper/artifacts.hpp"

namespace {

bool beyond_the_paper(const std::string& name) { return name == "estimators" || name == "info"; }

void BM_ReproduceEverything(benchmark::State& state) {
  const standoff::paper::ReproduceOptions options;  // threads = 0: every core
  for (auto _ : state) {
    std::size_t rows = 0;
    for (const auto& info : standoff::paper::artifact_catalog()) {
      for (const auto& artifact : standoff::paper::compute_artifact(info.name, options)) {
        rows += artifact.table.rows();
      }
    }
    benchmark::DoNotOptimize(rows);
  }
}
BENCHMARK(BM_ReproduceEverything)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();

void BM_ReproducePaperArtifacts(benchmark::State& state) {
  const standoff::paper::ReproduceOptions options;
  for (auto _ : state) {
    std::size_t rows = 0;
    for (const auto& info : standoff::paper::artifact_catalog()) {
      if (beyond_the_paper(info.name)) continue;
      for (const auto& artifact : standoff::paper::compute_artifact(info.name, options)) {
        rows += artifact.table.rows();
      }
    }
    benchmark::DoNotOptimize(rows);
  }
}
BENCHMARK(BM_ReproducePaperArtifacts)->Unit(benchmark::kMillisecond);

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

// The two studies beyond the paper, on `threads` threads (range(0)); wall time.
void BM_ReproduceStudy(benchmark::State& state, const char* name) {
  standoff::paper::ReproduceOptions options;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(standoff::paper::compute_artifact(name, options));
}
BENCHMARK_CAPTURE(BM_ReproduceStudy, estimators, "estimators")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_ReproduceStudy, info, "info")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

void BM_Fig11At1001Sigmas(benchmark::State& state) {
  standoff::paper::ReproduceOptions options;
  options.sigma_points = 1001;
  for (auto _ : state) benchmark::DoNotOptimize(standoff::paper::fig11_final_information(options));
  state.SetItemsProcessed(state.iterations() * 6 * 1001);  // (policy, separation, σ̂) points
}
BENCHMARK(BM_Fig11At1001Sigmas)->Unit(benchmark::kMillisecond);

}  // namespace
