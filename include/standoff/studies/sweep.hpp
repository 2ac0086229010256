#pragma once
// Running a sweep (docs/sweeps.md): the spec is expanded into cases, every case validated before
// any runs, then the valid ones are simulated and measured on worker threads. A case's result
// depends on the case alone, never on the thread (or process) that ran it or on the order, so the
// results are identical for every thread count and for the MPI driver of the CLI.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "standoff/io/table.hpp"
#include "standoff/scenario.hpp"
#include "standoff/studies/sweep_spec.hpp"

namespace standoff::studies {

// How a case ended (the `status` column).
enum class CaseStatus {
  ok,          // simulated and measured
  invalid,     // the case's scenario failed validation (recorded before any case ran)
  infeasible,  // the run became physically impossible (InfeasibleError), e.g. the target outran
               // an aircraft
};
const char* status_name(CaseStatus status);

// One expanded case.
struct SweepCase {
  std::size_t index = 0;
  std::vector<nlohmann::json> values;  // one per axis, in SweepSpec::axes() order
  std::optional<Scenario> scenario;    // empty when invalid
  std::string error;                   // why it is invalid
};

// The metric columns and their documentation (docs/sweeps.md has the same list).
struct MetricInfo {
  std::string name;  // as written in `metrics`
  std::string unit;
  std::string description;
  bool per_aircraft = false;  // one column per aircraft (min_range{i}_m)
  bool takes_threshold = false;
  bool needs_montecarlo = false;
  // The name ends in its unit (min_range_m → min_range{i}_m); false for a name without one
  // (turn_effort → turn_effort{i}), whose unit is only documented.
  bool unit_in_name = true;
};
const std::vector<MetricInfo>& metric_catalog();

// The spec expanded: cases (validated) and the columns of the results.
struct SweepPlan {
  SweepSpec spec;
  std::vector<SweepCase> cases;
  std::vector<std::string> axis_columns;    // the axis keys
  std::vector<bool> axis_is_number;         // every value of the axis is a number
  std::vector<std::string> metric_columns;  // one per metric (per aircraft for some)
  int aircraft_columns = 0;                 // largest team among the valid cases
};

// Expands and validates every case. Throws InputError for a spec that cannot give any meaningful
// case (an unknown key path, a metric that needs [montecarlo] without it).
SweepPlan plan_sweep(SweepSpec spec);

// The result of one case (a row of the results).
struct CaseResult {
  std::size_t index = 0;
  CaseStatus status = CaseStatus::ok;
  std::string error;
  double seconds = 0.0;         // wall time of the case (not part of the equality of runs)
  std::vector<double> metrics;  // plan.metric_columns order; nan where not applicable
};

// Runs case `index` of the plan (threads: 1 inside). An invalid case returns its recorded error.
CaseResult run_case(const SweepPlan& plan, std::size_t index);

// Progress of a running sweep, reported about once a second.
struct SweepProgress {
  std::size_t done = 0;      // cases with a result, including those of a resumed run
  std::size_t total = 0;     // all cases
  std::size_t failed = 0;    // invalid or infeasible so far
  double cases_per_s = 0.0;  // over this run
  double eta_s = 0.0;
};
// "sweep: 1200/10000 cases, 3950 cases/s, ETA 2 s, 3 failed"
std::string format_progress(const SweepProgress& progress);

struct SweepOptions {
  int threads = 1;  // 1..256; results do not depend on it
  // Results are handed over in batches, in no particular order, from the calling thread.
  std::function<void(std::vector<CaseResult>&&)> on_results;
  std::function<void(const SweepProgress&)> progress;
  // Results are handed over at least this often (and every batch_size results).
  std::chrono::milliseconds batch_interval{200};
  std::size_t batch_size = 512;
  // When set, the workers take pending[cursor++] from this shared cursor instead of their own, so
  // that another consumer (the CLI's MPI driver) hands out cases from the same list.
  std::atomic<std::size_t>* shared_cursor = nullptr;
  void validate() const;  // InputError naming "--threads"
};

// Runs the cases `pending` (indices into plan.cases) on options.threads worker threads; the
// calling thread collects results and calls on_results and progress. `already_done` and
// `already_failed` count results from an earlier run (for progress only).
void execute_sweep(const SweepPlan& plan, std::span<const std::size_t> pending,
                   const SweepOptions& options, std::size_t already_done = 0,
                   std::size_t already_failed = 0);

// The results table (case order): case, status, the axes, the metrics, error, seconds.
// Columns of numbers hold nan where a metric does not apply (or the case failed).
Table results_table(const SweepPlan& plan, std::span<const CaseResult> results);

// Runs every case in memory and returns the table (what standoff.sweep() calls).
Table run_sweep(const SweepPlan& plan, int threads);

// results.sqlite: the spec, one row per case (axis values, metrics, status, error, seconds),
// written in transactions (WAL journal), so that a sweep killed at any moment leaves every
// committed case intact and --resume finishes the others.
class ResultStore {
 public:
  // Creates the database (a new sweep), or with resume opens an existing one and checks that it
  // holds the same sweep (same canonical spec). InputError naming "--out" / "--resume" otherwise.
  ResultStore(const std::filesystem::path& path, const SweepPlan& plan, bool resume);
  ~ResultStore();
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;

  // The case indices with a stored result.
  std::vector<bool> stored() const;
  std::size_t stored_failures() const;
  // Stores results in one transaction.
  void write(std::span<const CaseResult> results);
  // Every stored row, in case order.
  std::vector<CaseResult> read() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The canonical spec stored in a results.sqlite (SweepSpec::canonical(); parse_sweep_spec_json
// reads it back), for --export. InputError when the file is not a sweep database.
nlohmann::json stored_spec(const std::filesystem::path& database);

}  // namespace standoff::studies
