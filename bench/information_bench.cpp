// Information engine: the Fisher recursion per epoch, the basis build, and η̂ over a σ̂ sweep
// (fig11 evaluates 1001 σ̂ at k = 450 per trajectory).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "standoff/information/basis.hpp"
#include "standoff/information/criteria.hpp"
#include "standoff/information/fisher.hpp"
#include "standoff/information/history.hpp"
#include "standoff/information/nuisance.hpp"

namespace {

using namespace standoff;

constexpr int kEpochs = 450;
constexpr double kStandoff = 300.0;
constexpr double kDegree = std::numbers::pi / 180.0;

SensingGeometry orbit(int epochs) {
  SensingGeometry geometry;
  geometry.range_m.resize(epochs, 2);
  geometry.bearing_rad.resize(epochs, 2);
  for (int j = 0; j < epochs; ++j) {
    const double theta = (j + 1) * 20.0 / kStandoff;
    geometry.range_m(j, 0) = kStandoff;
    geometry.range_m(j, 1) = kStandoff * (1.3 + 0.3 * std::cos(0.02 * j));
    geometry.bearing_rad(j, 0) = theta;
    geometry.bearing_rad(j, 1) = theta + 1.2 + 0.3 * std::sin(0.02 * j);
  }
  return geometry;
}

InformationOptions options_for(int states, bool process_noise) {
  InformationOptions options;
  options.model = states == 2 ? TargetModel::static_position : TargetModel::constant_velocity;
  if (process_noise) options.process_noise = 1e-2 * Eigen::MatrixXd::Identity(states, states);
  return options;
}

// The direct recursion over 450 epochs of two aircraft; items = epochs.
void BM_FisherRecursion(benchmark::State& state) {
  const int states = static_cast<int>(state.range(0));
  const bool noise = state.range(1) != 0;
  const SensingGeometry geometry = orbit(kEpochs);
  const InformationOptions options = options_for(states, noise);
  const SensorModel sensor{52.35, kDegree};
  for (auto _ : state) {
    benchmark::DoNotOptimize(final_fisher_information(geometry, sensor, options));
  }
  state.SetItemsProcessed(state.iterations() * kEpochs);
}
BENCHMARK(BM_FisherRecursion)
    ->ArgNames({"states", "process_noise"})
    ->Args({2, 0})
    ->Args({4, 0})
    ->Args({2, 1})
    ->Args({4, 1});

// Every epoch kept (the history the tables need); items = epochs.
void BM_FisherHistory(benchmark::State& state) {
  const int states = static_cast<int>(state.range(0));
  const SensingGeometry geometry = orbit(kEpochs);
  const InformationOptions options = options_for(states, false);
  const SensorModel sensor{52.35, kDegree};
  for (auto _ : state) {
    benchmark::DoNotOptimize(fisher_information(geometry, sensor, options));
  }
  state.SetItemsProcessed(state.iterations() * kEpochs);
}
BENCHMARK(BM_FisherHistory)->ArgName("states")->Arg(2)->Arg(4);

// The history simulate writes (information.csv), without and with the error budget's nuisance
// parameters: range, bearing and elevation with a bias each and a 3-axis navigation error per
// aircraft (16 parameters for the constant-velocity pair), constant (0) or Gauss–Markov (1);
// items = epochs. Without nuisance parameters this is the noise-only path (arg nuisance = -1).
void BM_HistoryWithNuisance(benchmark::State& state) {
  const int mode = static_cast<int>(state.range(0));
  SensingGeometry geometry = orbit(kEpochs);
  geometry.height_m = Eigen::MatrixXd::Constant(kEpochs, 2, 600.0);
  const InformationOptions options = options_for(4, false);
  const SensorModel sensor{20.0, 0.5 * kDegree, 0.5 * kDegree};
  NuisanceModel nuisance;
  if (mode >= 0) {
    nuisance.bias_sigma = {2.0, 0.5 * kDegree, 0.5 * kDegree, 0.0};
    nuisance.navigation.assign(2, NavigationError{3.0, 5.0, mode == 1 ? 60.0 : INFINITY});
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(information_history(geometry, sensor, options, kStandoff, nuisance));
  }
  state.SetItemsProcessed(state.iterations() * kEpochs);
}
BENCHMARK(BM_HistoryWithNuisance)->ArgName("nuisance")->Arg(-1)->Arg(0)->Arg(1);

// Building C, A, B, D for 450 epochs; items = epochs.
void BM_BasisBuild(benchmark::State& state) {
  const int states = static_cast<int>(state.range(0));
  const SensingGeometry geometry = orbit(kEpochs);
  const InformationOptions options = options_for(states, false);
  for (auto _ : state) {
    InformationBasis basis(geometry, options);
    benchmark::DoNotOptimize(basis);
  }
  state.SetItemsProcessed(state.iterations() * kEpochs);
}
BENCHMARK(BM_BasisBuild)->ArgName("states")->Arg(2)->Arg(4);

// η̂ at k = 450 for 1001 log-spaced σ̂ in [1e-2, 1e3]; items = σ̂ values.
void BM_EtaHat(benchmark::State& state) {
  const int states = static_cast<int>(state.range(0));
  const InformationBasis basis(orbit(kEpochs), options_for(states, false));
  Eigen::VectorXd sigma_hat(1001);
  for (int i = 0; i < 1001; ++i) sigma_hat(i) = std::pow(10.0, -2.0 + 5.0 * i / 1000.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(basis.eta_hat(kEpochs, sigma_hat, kStandoff, kDegree));
  }
  state.SetItemsProcessed(state.iterations() * sigma_hat.size());
}
BENCHMARK(BM_EtaHat)->ArgName("states")->Arg(2)->Arg(4)->Unit(benchmark::kMicrosecond);

// The criteria of one 4×4 information matrix (det, log det, A, E, ρ_max).
void BM_Criteria(benchmark::State& state) {
  const int states = static_cast<int>(state.range(0));
  const Eigen::MatrixXd information = final_fisher_information(
      orbit(kEpochs), SensorModel{52.35, kDegree}, options_for(states, false));
  for (auto _ : state) benchmark::DoNotOptimize(evaluate_criteria(information));
}
BENCHMARK(BM_Criteria)->ArgName("states")->Arg(2)->Arg(4);

}  // namespace
