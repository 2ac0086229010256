#include "standoff/estimation/monte_carlo.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <type_traits>

#include "standoff/error.hpp"
#include "standoff/estimation/chi_square.hpp"
#include "standoff/estimation/measurements.hpp"
#include "standoff/information/filter.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

constexpr long long kChunkRuns = 64;
constexpr long long kRoundChunks = 64;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// The sums of one chunk (or of the whole study), per epoch.
struct Sums {
  explicit Sums(int epochs = 0) { resize(epochs); }
  void resize(int epochs) {
    for (auto* v :
         {&p2, &p4, &v2, &v4, &nees, &nees_runs, &estimated, &diverged, &m00, &m01, &m11}) {
      v->assign(static_cast<std::size_t>(epochs), 0.0);
    }
  }
  void clear() { resize(static_cast<int>(p2.size())); }
  void add(const Sums& other) {
    for (std::size_t j = 0; j < p2.size(); ++j) {
      p2[j] += other.p2[j];
      p4[j] += other.p4[j];
      v2[j] += other.v2[j];
      v4[j] += other.v4[j];
      nees[j] += other.nees[j];
      nees_runs[j] += other.nees_runs[j];
      estimated[j] += other.estimated[j];
      diverged[j] += other.diverged[j];
      m00[j] += other.m00[j];
      m01[j] += other.m01[j];
      m11[j] += other.m11[j];
    }
  }
  std::vector<double> p2, p4, v2, v4, nees, nees_runs, estimated, diverged;
  std::vector<double> m00, m01, m11;  // Σ over runs of the measurement information at the truth
};

// One worker's state: simulator, estimator and scratch, reused over its runs.
class Worker {
 public:
  Worker(const EstimationProblem& problem, const MonteCarloOptions& options,
         const Eigen::VectorXd& divergence_threshold_m)
      : problem_(problem),
        options_(options),
        threshold_(divergence_threshold_m),
        simulator_(problem),
        estimator_(make_estimator(problem, options.estimator)) {
    observations_.reserve(static_cast<std::size_t>(problem.aircraft));
  }

  // Pass 1 with process noise: the truth of run `index` only, adding the team's measurement
  // information at the true target, Σ_i P_d·vis·H_iᵀR⁻¹H_i (sensing/'s measurement_information),
  // to the sums.
  // An estimate-planning policy's trajectory depends on the run's estimates, so this pass runs
  // the estimator too (the same draws, hence the same trajectory as run()).
  void truth_information(long long index, Sums& sums) {
    simulator_.reset(options_.seed, static_cast<std::uint64_t>(index));
    const Eigen::Vector4d initial = simulator_.draw_initial_estimate();
    const bool steered = problem_.plans_on_estimate;
    if (steered) {
      estimator_->reset(initial);
      simulator_.steer(estimator_->estimate(), 0);
    }
    for (int k = 1; k <= problem_.epochs; ++k) {
      simulator_.advance(k, observations_);
      if (steered) {
        estimator_->process(k, observations_);
        simulator_.steer(estimator_->estimate(), k);
      }
      const Eigen::Matrix2d m = simulator_.truth_information(k);
      const std::size_t j = static_cast<std::size_t>(k - 1);
      sums.m00[j] += m(0, 0);
      sums.m01[j] += m(0, 1);
      sums.m11[j] += m(1, 1);
    }
  }

  // `evaluated` (one flag per epoch, empty: every epoch) says at which epochs the estimate is
  // asked for and scored; the estimator still processes every epoch's measurements.
  RunRecord run(long long index, Sums& sums, const std::vector<char>& evaluated) {
    simulator_.reset(options_.seed, static_cast<std::uint64_t>(index));
    estimator_->reset(simulator_.draw_initial_estimate());
    simulator_.steer(estimator_->estimate(), 0);
    RunRecord record;
    record.run = index;
    const int d = problem_.dimension;
    const bool velocity = d == 4;
    for (int k = 1; k <= problem_.epochs; ++k) {
      simulator_.advance(k, observations_);
      estimator_->process(k, observations_);
      if (!evaluated.empty() && !evaluated[static_cast<std::size_t>(k - 1)]) continue;
      const Estimate estimate = estimator_->estimate();
      simulator_.steer(estimate, k);
      const std::size_t j = static_cast<std::size_t>(k - 1);
      double position_error = kNan, velocity_error = kNan, nees = kNan;
      bool diverged = false;
      if (estimate.available) {
        Eigen::Vector4d error = estimate.state - simulator_.truth();
        if (!velocity) error.tail<2>().setZero();
        const double p2 = error.head<2>().squaredNorm();
        const double v2 = error.tail<2>().squaredNorm();
        position_error = std::sqrt(p2);
        sums.estimated[j] += 1.0;
        sums.p2[j] += p2;
        sums.p4[j] += p2 * p2;
        if (velocity) {
          velocity_error = std::sqrt(v2);
          sums.v2[j] += v2;
          sums.v4[j] += v2 * v2;
        }
        if (estimate.covariance_valid) {
          Eigen::Matrix4d covariance = estimate.covariance;
          if (!velocity) covariance.bottomRightCorner<2, 2>().setIdentity();  // e = 0 there
          const Eigen::LLT<Eigen::Matrix4d> factor(covariance);
          if (factor.info() == Eigen::Success) {
            nees = error.dot(factor.solve(error));
            if (std::isfinite(nees)) {
              sums.nees[j] += nees;
              sums.nees_runs[j] += 1.0;
            } else {
              nees = kNan;
            }
          }
        }
        diverged = !std::isfinite(p2) || position_error > threshold_(static_cast<Eigen::Index>(j));
        if (diverged) {
          sums.diverged[j] += 1.0;
          if (record.first_diverged_epoch == 0) record.first_diverged_epoch = k;
        }
      }
      if (k == problem_.epochs) {
        record.final_position_error_m = position_error;
        record.final_velocity_error_mps = velocity_error;
        record.final_nees = nees;
        record.diverged = diverged;
      }
    }
    return record;
  }

 private:
  const EstimationProblem& problem_;
  const MonteCarloOptions& options_;
  const Eigen::VectorXd& threshold_;
  MeasurementSimulator simulator_;
  std::unique_ptr<Estimator> estimator_;
  std::vector<Observation> observations_;
};

}  // namespace

void MonteCarloOptions::validate() const {
  if (runs < 1) {
    throw InputError("runs", std::to_string(runs), "must be an integer >= 1 (Monte Carlo runs)");
  }
  if (threads < 1 || threads > 256) {
    throw InputError("threads", std::to_string(threads), "must be an integer in [1, 256]");
  }
  if (!(divergence_factor > 0.0) || !std::isfinite(divergence_factor)) {
    throw InputError("divergence_factor", format_value(divergence_factor),
                     "must be finite and > 0");
  }
}

namespace {

// Runs `one(worker, run, sums, records)` for every run, in chunks of 64 and rounds of 64 chunks;
// after each round the chunks' sums are added to `total` and their records passed to `merge` in
// chunk order. The result does not depend on `threads`.
void for_each_run(
    const EstimationProblem& problem, const MonteCarloOptions& options,
    const Eigen::VectorXd& threshold, Sums& total,
    const std::function<void(Worker&, long long, Sums&, std::vector<RunRecord>&)>& one,
    const std::function<void(const RunRecord&)>& merge, bool report_progress) {
  const int epochs = problem.epochs;
  std::vector<Sums> slots(static_cast<std::size_t>(kRoundChunks), Sums(epochs));
  std::vector<std::vector<RunRecord>> records(static_cast<std::size_t>(kRoundChunks));
  std::mutex progress_mutex;
  std::atomic<long long> runs_done{0};
  const long long chunks = (options.runs + kChunkRuns - 1) / kChunkRuns;
  for (long long round_start = 0; round_start < chunks; round_start += kRoundChunks) {
    const long long round_end = std::min(chunks, round_start + kRoundChunks);
    std::atomic<long long> next{round_start};
    auto work = [&](Worker& worker) {
      for (long long chunk = next++; chunk < round_end; chunk = next++) {
        const std::size_t slot = static_cast<std::size_t>(chunk - round_start);
        slots[slot].clear();
        records[slot].clear();
        const long long first = chunk * kChunkRuns;
        const long long last = std::min(options.runs, first + kChunkRuns);
        for (long long run = first; run < last; ++run) one(worker, run, slots[slot], records[slot]);
        const long long done = runs_done += last - first;
        if (report_progress && options.progress) {
          const std::lock_guard<std::mutex> lock(progress_mutex);
          options.progress(done);
        }
      }
    };
    const int threads =
        static_cast<int>(std::min<long long>(options.threads, round_end - round_start));
    if (threads <= 1) {
      Worker worker(problem, options, threshold);
      work(worker);
    } else {
      std::vector<std::thread> pool;
      std::vector<std::exception_ptr> failures(static_cast<std::size_t>(threads));
      for (int t = 0; t < threads; ++t) {
        pool.emplace_back([&, t] {
          try {
            Worker worker(problem, options, threshold);
            work(worker);
          } catch (...) {
            failures[static_cast<std::size_t>(t)] = std::current_exception();
            next = round_end;  // stop the others early
          }
        });
      }
      for (std::thread& thread : pool) thread.join();
      for (const std::exception_ptr& failure : failures) {
        if (failure) std::rethrow_exception(failure);
      }
    }
    for (long long chunk = round_start; chunk < round_end; ++chunk) {
      const std::size_t slot = static_cast<std::size_t>(chunk - round_start);
      total.add(slots[slot]);
      for (const RunRecord& record : records[slot]) merge(record);
    }
  }
}

}  // namespace

namespace {

// The Monte Carlo study draws every bias and navigation error per run (measurements.hpp) and
// compares the estimators with the hybrid bound (docs/error-budget.md). Not yet: with process
// noise or an estimate-planning policy (the posterior CRLB averaged over the runs' truths is the
// noise-only one), and simulate_estimated (the closed loop).
void refuse_closed_loop_nuisance(const Scenario& scenario, std::string_view what) {
  if (scenario.nuisance.empty()) return;
  throw NotYetError(fmt::format(
      "the scenario has sensor biases or navigation errors ([sensor] *_bias_sigma_*, "
      "[[aircraft]] navigation_sigma_m) and {}: the hybrid bound averaged over random truths is "
      "not built yet; montecarlo runs such a scenario with a deterministic target and a policy "
      "on the true state, and `standoff simulate` / `standoff budget` give its bound",
      what));
}

}  // namespace

MonteCarloResult run_monte_carlo(const Scenario& scenario, const MonteCarloOptions& options) {
  options.validate();
  scenario.validate();
  // An estimate-planning policy has no nominal path: every run flies its own closed loop.
  const bool steered = plans_on_estimate(scenario);
  const Trajectory trajectory = steered ? Trajectory{} : simulate(scenario);
  const EstimationProblem problem = steered
                                        ? EstimationProblem::from_scenario(scenario)
                                        : EstimationProblem::from_scenario(scenario, trajectory);
  make_estimator(problem, options.estimator);  // refuses a misfit before any run
  if (problem.has_nuisance() && problem.closed_loop()) {
    refuse_closed_loop_nuisance(scenario,
                                steered ? "an estimate-planning policy" : "process noise");
  }
  std::vector<std::string> warnings;
  if (problem.has_nuisance() && !estimator_definition(options.estimator.name).estimates_nuisance) {
    warnings.push_back(fmt::format(
        "estimator {} ignores the scenario's sensor biases and navigation errors (the Monte "
        "Carlo draws them per run): its covariance leaves them out, so expect its ANEES far "
        "above the chi-square band and its RMSE above the hybrid bound; {} estimates them",
        options.estimator.name, "ekf_augmented"));
  }
  const int epochs = problem.epochs;
  Eigen::VectorXi epoch_numbers;
  Eigen::VectorXd a_position, a_velocity;
  if (steered) {
    epoch_numbers = Eigen::VectorXi::LinSpaced(epochs, 1, epochs);
    a_position.resize(epochs);
    a_velocity.resize(epochs);
  } else {
    const InformationHistory nominal = scenario_information(scenario, trajectory);
    epoch_numbers = nominal.epoch;
    a_position = nominal.a_position_m2;
    a_velocity = nominal.a_velocity_m2ps2;
  }
  if (problem.closed_loop()) {
    // The posterior CRLB of the simulated problem (Tichavský et al. 1998): with linear-Gaussian
    // dynamics J_k = (Φ J_{k−1}⁻¹ Φᵀ + Q)⁻¹ + E[Σ_i H_iᵀR⁻¹H_i], the expectation over the true
    // (drawn) target and the geometry of the run's closed loop around it; it is the mean over
    // the same N runs the estimators see (pass 1, summed in the same fixed order). The
    // aircraft positions are known to the estimators and treated as given (docs/estimation.md).
    Sums truth(epochs);
    for_each_run(
        problem, options, Eigen::VectorXd::Zero(epochs), truth,
        [](Worker& worker, long long run, Sums& sums, std::vector<RunRecord>&) {
          worker.truth_information(run, sums);
        },
        [](const RunRecord&) {}, false);
    InformationFilter filter(problem.information);
    const double n = static_cast<double>(options.runs);
    for (int j = 0; j < epochs; ++j) {
      const std::size_t s = static_cast<std::size_t>(j);
      filter.predict();
      Eigen::Matrix2d mean;
      mean << truth.m00[s] / n, truth.m01[s] / n, truth.m01[s] / n, truth.m11[s] / n;
      filter.add_position_information(mean);
      const Criteria criteria = filter.criteria();
      a_position(j) = criteria.a_position_m2;
      a_velocity(j) = criteria.a_velocity_m2ps2;
    }
  }
  const Eigen::VectorXd crlb_position = a_position.cwiseSqrt();
  const Eigen::VectorXd threshold = options.divergence_factor * crlb_position;
  // The epochs scored (options.evaluated_epochs; the last always): one flag per epoch.
  std::vector<char> evaluated;
  if (!options.evaluated_epochs.empty()) {
    evaluated.assign(static_cast<std::size_t>(epochs), 0);
    int previous = 0;
    for (std::size_t i = 0; i < options.evaluated_epochs.size(); ++i) {
      const int k = options.evaluated_epochs[i];
      if (k <= previous || k > epochs) {
        throw InputError(
            fmt::format("evaluated_epochs[{}]", i), std::to_string(k),
            fmt::format("must increase and lie in 1..{} (the scenario's epochs)", epochs));
      }
      evaluated[static_cast<std::size_t>(k - 1)] = 1;
      previous = k;
    }
    evaluated.back() = 1;
    if (steered) evaluated.clear();  // the loop steers on every epoch's estimate anyway
  }

  Sums total(epochs);
  long long ever_diverged = 0, diverged_final = 0;
  for_each_run(
      problem, options, threshold, total,
      [&](Worker& worker, long long run, Sums& sums, std::vector<RunRecord>& records) {
        records.push_back(worker.run(run, sums, evaluated));
      },
      [&](const RunRecord& record) {
        ever_diverged += record.first_diverged_epoch != 0;
        diverged_final += record.diverged;
        if (options.on_run) options.on_run(record);
      },
      true);

  MonteCarloResult result;
  result.warnings = warnings;
  result.runs = options.runs;
  result.dimension = problem.dimension;
  result.has_velocity = problem.dimension == 4;
  result.runs_ever_diverged = ever_diverged;
  result.runs_diverged_final = diverged_final;
  result.epoch = epoch_numbers;
  result.time_s = epoch_numbers.cast<double>() * problem.step_s;
  result.crlb_position_m = crlb_position;
  result.crlb_velocity_mps = result.has_velocity ? Eigen::VectorXd(a_velocity.cwiseSqrt())
                                                 : Eigen::VectorXd::Constant(epochs, kNan);
  for (auto* v : {&result.rmse_position_m, &result.rmse_position_se_m, &result.rmse_velocity_mps,
                  &result.rmse_velocity_se_mps, &result.anees, &result.anees_lower_95,
                  &result.anees_upper_95, &result.runs_diverged, &result.runs_estimated}) {
    v->setConstant(epochs, kNan);
  }
  // RMSE = √m with m = mean ‖e‖²; its standard error by the delta method,
  // se(√m) = se(m) / (2√m), se(m) = √(var(‖e‖²)/n) with the unbiased variance.
  auto rmse = [](double sum2, double sum4, double n, double& value, double& se) {
    if (!(n > 0.0)) return;
    const double mean = sum2 / n;
    value = std::sqrt(mean);
    if (n > 1.0) {
      const double variance = std::max(0.0, (sum4 - n * mean * mean) / (n - 1.0));
      se = std::sqrt(variance / n) / (2.0 * value);
    }
  };
  long long band_runs = -1;
  AneesBand band;
  for (int j = 0; j < epochs; ++j) {
    const std::size_t s = static_cast<std::size_t>(j);
    const double n = total.estimated[s];
    result.runs_estimated(j) = n;
    result.runs_diverged(j) = total.diverged[s];
    rmse(total.p2[s], total.p4[s], n, result.rmse_position_m(j), result.rmse_position_se_m(j));
    if (result.has_velocity) {
      rmse(total.v2[s], total.v4[s], n, result.rmse_velocity_mps(j),
           result.rmse_velocity_se_mps(j));
    }
    const long long nees_runs = static_cast<long long>(total.nees_runs[s]);
    if (nees_runs > 0) {
      result.anees(j) = total.nees[s] / (static_cast<double>(nees_runs) * problem.dimension);
      if (nees_runs != band_runs) {
        band = anees_band(nees_runs, problem.dimension);
        band_runs = nees_runs;
      }
      result.anees_lower_95(j) = band.lower;
      result.anees_upper_95(j) = band.upper;
    }
  }
  if (!evaluated.empty()) {  // keep the scored epochs' rows only
    std::vector<int> rows;
    for (int j = 0; j < epochs; ++j)
      if (evaluated[static_cast<std::size_t>(j)]) rows.push_back(j);
    const auto keep = [&](auto& vector) {
      using Vector = std::decay_t<decltype(vector)>;
      Vector kept(static_cast<Eigen::Index>(rows.size()));
      for (std::size_t r = 0; r < rows.size(); ++r)
        kept(static_cast<Eigen::Index>(r)) = vector(rows[r]);
      vector = kept;
    };
    keep(result.epoch);
    keep(result.time_s);
    for (auto* v : {&result.crlb_position_m, &result.crlb_velocity_mps, &result.rmse_position_m,
                    &result.rmse_position_se_m, &result.rmse_velocity_mps,
                    &result.rmse_velocity_se_mps, &result.anees, &result.anees_lower_95,
                    &result.anees_upper_95, &result.runs_diverged, &result.runs_estimated}) {
      keep(*v);
    }
  }
  return result;
}

Trajectory simulate_estimated(const Scenario& scenario, std::uint64_t seed,
                              const EstimatorSettings& settings) {
  scenario.validate();
  refuse_closed_loop_nuisance(scenario, "a closed loop flown on an estimator");
  const EstimationProblem problem = EstimationProblem::from_scenario(scenario);
  MeasurementSimulator simulator(problem);
  const std::unique_ptr<Estimator> estimator = make_estimator(problem, settings);
  // Monte Carlo run 0 of a study seeded with `seed`, step for step as Worker::run.
  simulator.reset(seed, 0);
  estimator->reset(simulator.draw_initial_estimate());
  simulator.steer(estimator->estimate(), 0);
  std::vector<Observation> observations;
  observations.reserve(static_cast<std::size_t>(problem.aircraft));
  int k = 0;
  return record_trajectory(*simulator.loop(), [&] {
    if (k >= problem.epochs) return false;
    ++k;
    simulator.advance(k, observations);
    estimator->process(k, observations);
    simulator.steer(estimator->estimate(), k);
    return true;
  });
}

Table monte_carlo_table(const MonteCarloResult& result) {
  Table table;
  table.add("k", to_number_column(result.epoch))
      .add("t_s", to_number_column(result.time_s))
      .add("rmse_position_m", to_number_column(result.rmse_position_m))
      .add("crlb_position_m", to_number_column(result.crlb_position_m))
      .add("rmse_velocity_mps", to_number_column(result.rmse_velocity_mps))
      .add("crlb_velocity_mps", to_number_column(result.crlb_velocity_mps))
      .add("anees", to_number_column(result.anees))
      .add("anees_lower_95", to_number_column(result.anees_lower_95))
      .add("anees_upper_95", to_number_column(result.anees_upper_95))
      .add("runs_diverged", to_number_column(result.runs_diverged))
      .add("runs_estimated", to_number_column(result.runs_estimated))
      .add("rmse_position_se_m", to_number_column(result.rmse_position_se_m))
      .add("rmse_velocity_se_mps", to_number_column(result.rmse_velocity_se_mps));
  return table;
}

}  // namespace standoff
