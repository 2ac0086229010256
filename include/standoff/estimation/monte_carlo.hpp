#pragma once
// Monte Carlo study of an estimator against the Cramér–Rao bound (docs/estimation.md).
//
// Without process noise the scenario is simulated once (the aircraft's closed loop) and its
// bound J_k computed once (scenario_information()). With process noise each run flies its own
// closed loop around its drawn target, and the bound is the posterior CRLB with E[Σ HᵀR⁻¹H]
// averaged over the N runs' targets and geometries, in a first pass. Then N runs each draw
// their truth and measurements from their own stream (random.hpp) and run the estimator; per epoch
// k the driver accumulates Σ‖e_pos‖², Σ‖e_pos‖⁴, Σ‖e_vel‖², Σ‖e_vel‖⁴, Σ NEES, and counts. Memory
// is O(epochs) (64 chunk slots of per-epoch sums), whatever N: runs are processed in chunks of 64,
// 64 chunks per round; each chunk accumulates its runs in run order and the chunks' sums are added
// in chunk order after each round, so the floating-point summation order — and every output bit —
// is the same for any thread count.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "standoff/estimation/estimators.hpp"
#include "standoff/io/table.hpp"
#include "standoff/scenario.hpp"

namespace standoff {

// One run's final epoch (runs.csv).
struct RunRecord {
  long long run = 0;
  double final_position_error_m = 0.0;    // ‖p̂ − p‖ at k = K (nan: no estimate)
  double final_velocity_error_mps = 0.0;  // ‖v̂ − v‖ at k = K (nan for the static model)
  double final_nees = 0.0;                // eᵀP⁻¹e over the estimated state (nan: undefined)
  bool diverged = false;                  // diverged at k = K (see MonteCarloOptions)
  int first_diverged_epoch = 0;           // first epoch at which it was diverged (0: never)
};

struct MonteCarloOptions {
  long long runs = 1000;   // N >= 1
  std::uint64_t seed = 1;  // the study's seed; run r uses run_stream_seed(seed, r)
  EstimatorSettings estimator;
  int threads = 1;  // 1..256; the results do not depend on it
  // A run is diverged at epoch k when its position estimate is not finite or its error exceeds
  // divergence_factor · √trace(CRLB_pos,k). For an efficient estimator with Gaussian errors that
  // happens with probability Pr(χ²₁ > 25) = 5.7e-7 at most (all the bound's position variance
  // in one direction; e^{−12.5}·… far less when it is spread), so a diverged run is not bad luck.
  double divergence_factor = 5.0;
  // The epochs at which every run's estimate is asked for and scored, increasing, in 1..K (the
  // last epoch is always scored); empty: every epoch. The result then has one element per
  // scored epoch. For the batch MLE, which solves when asked (O(k) per solve), this is what a
  // study costs; a closed loop that steers on the estimate scores every epoch.
  std::vector<int> evaluated_epochs;
  // Called with the number of runs done after every chunk of 64 (from worker threads, one call
  // at a time).
  std::function<void(long long runs_done)> progress;
  // Called for every run in run order, from the calling thread (after each round of 4096 runs).
  std::function<void(const RunRecord&)> on_run;

  void validate() const;  // InputError naming "runs", "threads", "divergence_factor"
};

// Per scored epoch (element j is epoch epoch(j): every k = 1..K unless evaluated_epochs says
// otherwise).
struct MonteCarloResult {
  long long runs = 0;
  int dimension = 4;
  bool has_velocity = true;
  Eigen::VectorXi epoch;
  Eigen::VectorXd time_s;
  Eigen::VectorXd rmse_position_m, rmse_position_se_m;  // RMSE and its Monte Carlo standard error
  Eigen::VectorXd crlb_position_m;                      // √trace (J_k⁻¹)_pos (posterior CRLB)
  Eigen::VectorXd rmse_velocity_mps, rmse_velocity_se_mps, crlb_velocity_mps;  // nan if static
  Eigen::VectorXd anees;  // (1/(n d)) Σ NEES over the n runs with a covariance; expected 1
  Eigen::VectorXd anees_lower_95, anees_upper_95;  // χ² band for n runs (chi_square.hpp)
  Eigen::VectorXd runs_diverged;                   // count at epoch k
  Eigen::VectorXd runs_estimated;                  // runs with an estimate at epoch k
  long long runs_ever_diverged = 0;                // runs diverged at some epoch
  long long runs_diverged_final = 0;               // runs diverged at k = K
  // One line each, for stderr and run.json (empty: none): e.g. an estimator that ignores the
  // scenario's biases and navigation errors.
  std::vector<std::string> warnings;
};

// Runs the study. Throws InputError for bad options or an estimator that does not fit the
// scenario (the batch MLE with process noise), InfeasibleError from the simulation.
MonteCarloResult run_monte_carlo(const Scenario& scenario, const MonteCarloOptions& options);

// One closed-loop realisation: Monte Carlo run 0 of a study seeded with `seed` (the same truth,
// measurements and estimator), recorded row by row. For a policy that plans on an estimate
// (info with knowledge = "estimate") the aircraft fly on the run's own estimates; with process
// noise around its drawn target. The trajectory's target is the truth. InputError for a scenario
// that is neither (simulate() flies it; there is nothing random in its trajectory) or an
// estimator that does not fit; InfeasibleError from the closed loop.
Trajectory simulate_estimated(const Scenario& scenario, std::uint64_t seed,
                              const EstimatorSettings& settings = {});

// montecarlo.csv: k, t_s, rmse_position_m, crlb_position_m, rmse_velocity_mps,
// crlb_velocity_mps, anees, anees_lower_95, anees_upper_95, runs_diverged, runs_estimated,
// rmse_position_se_m, rmse_velocity_se_mps.
Table monte_carlo_table(const MonteCarloResult& result);

}  // namespace standoff
