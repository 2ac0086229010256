// Sweeps: expansion and validation of the cases, the metrics of one case, the thread executor and
// the results table (docs/sweeps.md).
#include "standoff/studies/sweep.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <numbers>
#include <thread>

#include "standoff/error.hpp"
#include "standoff/estimation/monte_carlo.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/policies/registry.hpp"
#include "standoff/simulation.hpp"

namespace standoff::studies {
namespace {

using json = nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNever = std::numeric_limits<double>::infinity();  // a time never reached
constexpr double kDegree = std::numbers::pi / 180.0;
constexpr std::string_view kSigmaHatKey = "sensor.sigma_hat";
// Fig. 9's settling threshold (Sec. V.A): ρ_max ≤ 2 m.
constexpr double kSettlingThresholdM = 2.0;

const MetricInfo& metric_info(const std::string& name) {
  for (const MetricInfo& info : metric_catalog()) {
    if (info.name == name) return info;
  }
  throw InputError("metrics", name, "unknown metric");  // parse_sweep_spec has refused it
}

// "5" → "5m", "0.5" → "0p5m": a threshold inside a column name.
std::string threshold_tag(double threshold) {
  std::string text = format_value(threshold);
  std::replace(text.begin(), text.end(), '.', 'p');
  return text + "m";
}

// The columns of one metric request: "min_range_m" → min_range1_m, min_range2_m;
// "time_to_rho_max_s:5" → time_to_rho_max_5m_s.
std::vector<std::string> metric_column_names(const MetricRequest& request, int aircraft) {
  const MetricInfo& info = metric_info(request.name);
  const auto unit_at = request.name.rfind('_');
  const std::string stem = request.name.substr(0, unit_at);
  const std::string unit = request.name.substr(unit_at);  // "_m", "_s", "_deg"
  if (info.per_aircraft) {
    // A fraction has no unit to keep last: measured_fraction → measured_fraction1.
    const bool unitless = info.unit == "-" || !info.unit_in_name;
    std::vector<std::string> names;
    for (int i = 1; i <= aircraft; ++i) {
      names.push_back(unitless ? fmt::format("{}{}", request.name, i)
                               : fmt::format("{}{}{}", stem, i, unit));
    }
    return names;
  }
  if (request.name == "final_eta_hat" && request.threshold) {
    return {fmt::format("final_eta_hat_ref{}", threshold_tag(*request.threshold))};
  }
  if (request.threshold)
    return {fmt::format("{}_{}{}", stem, threshold_tag(*request.threshold), unit)};
  return {request.name};
}

std::string describe_value(const json& value) {
  return value.is_string() ? printable(value.get<std::string>()) : value.dump();
}

// First epoch time with ρ_max ≤ X (inf: never).
double time_to_rho_max(const InformationHistory& history, double step_s, double threshold_m) {
  for (int j = 0; j < history.epochs(); ++j) {
    if (history.rho_max_m(j) <= threshold_m) return history.epoch(j) * step_s;
  }
  return kNever;
}

// The time from which ρ_max stays ≤ X to the end (Fig. 9's settling time: for a static target J
// only grows, so this is the first epoch with ρ_max ≤ 2 m); inf when the last epoch is above X.
double settling_time(const InformationHistory& history, double step_s, double threshold_m) {
  int first = -1;
  for (int j = history.epochs() - 1; j >= 0 && history.rho_max_m(j) <= threshold_m; --j) first = j;
  return first < 0 ? kNever : history.epoch(first) * step_s;
}

// Fills the columns of one metric request at `column` onward; returns the next column.
std::size_t fill_metric(const MetricRequest& request, const Scenario& scenario,
                        const Trajectory& trajectory, const InformationHistory& history,
                        const MonteCarloResult* montecarlo, int aircraft_columns,
                        std::vector<double>& metrics, std::size_t column) {
  const std::string& name = request.name;
  const int last = history.epochs() - 1;
  const double step_s = scenario.time.step_s;
  const int team = trajectory.aircraft();
  const auto set = [&](double value) { metrics[column] = value; };
  if (name == "final_eta_hat" && request.threshold) {
    // Against the ideal team at r_min = X instead of the case's own standoff, so that cases
    // flying different standoffs compare on one scale.
    const InformationHistory reference =
        information_history(trajectory.sensing_geometry(), scenario.sensor,
                            scenario.information_options(), *request.threshold);
    set(reference.eta_hat(reference.epochs() - 1));
  } else if (name == "final_eta_hat") {
    set(history.eta_hat(last));
  } else if (name == "final_rho_max_m") {
    set(history.rho_max_m(last));
  } else if (name == "final_a_position_m2") {
    set(history.a_position_m2(last));
  } else if (name == "time_to_rho_max_s") {
    set(time_to_rho_max(history, step_s, *request.threshold));
  } else if (name == "settling_time_s") {
    set(settling_time(history, step_s, request.threshold.value_or(kSettlingThresholdM)));
  } else if (name == "min_range_m" || name == "max_range_m") {
    for (int i = 0; i < aircraft_columns; ++i) {
      metrics[column + static_cast<std::size_t>(i)] =
          i >= team ? kNaN
                    : (name == "min_range_m" ? trajectory.range_m.col(i).minCoeff()
                                             : trajectory.range_m.col(i).maxCoeff());
    }
    return column + static_cast<std::size_t>(aircraft_columns);
  } else if (name == "measured_fraction") {
    const Visibility visibility = trajectory.visibility(scenario.sensor.limits);
    for (int i = 0; i < aircraft_columns; ++i) {
      metrics[column + static_cast<std::size_t>(i)] =
          i >= team ? kNaN : visibility.measured_fraction(i);
    }
    return column + static_cast<std::size_t>(aircraft_columns);
  } else if (name == "energy_j" || name == "mean_power_w" || name == "turn_effort" ||
             name == "speed_effort") {
    const std::vector<FlightCost> costs = trajectory_flight_cost(scenario, trajectory);
    for (int i = 0; i < aircraft_columns; ++i) {
      double value = kNaN;
      if (i < team) {
        const FlightCost& cost = costs[static_cast<std::size_t>(i)];
        value = name == "energy_j"       ? cost.energy_j
                : name == "mean_power_w" ? cost.mean_power_w
                : name == "turn_effort"  ? cost.turn_effort_rad2ps
                                         : cost.speed_effort_mps;
      }
      metrics[column + static_cast<std::size_t>(i)] = value;
    }
    return column + static_cast<std::size_t>(aircraft_columns);
  } else if (name == "max_standoff_violation_m") {
    set(std::max(0.0, scenario.policy.standoff_m - trajectory.range_m.minCoeff()));
  } else if (name == "min_gamma_deg" || name == "max_gamma_deg") {
    if (trajectory.gamma_rad.size() == 0) {
      set(kNaN);
    } else {
      set((name == "min_gamma_deg" ? trajectory.gamma_rad.minCoeff()
                                   : trajectory.gamma_rad.maxCoeff()) /
          kDegree);
    }
  } else if (name == "placed_steps") {
    set(static_cast<double>(trajectory.placed.rowwise().any().count()));
  } else if (name == "montecarlo_rmse_position_m") {
    set(montecarlo->rmse_position_m(montecarlo->rmse_position_m.size() - 1));
  } else if (name == "montecarlo_crlb_position_m") {
    set(montecarlo->crlb_position_m(montecarlo->crlb_position_m.size() - 1));
  } else if (name == "montecarlo_efficiency") {
    const Eigen::Index k = montecarlo->rmse_position_m.size() - 1;
    set(montecarlo->rmse_position_m(k) / montecarlo->crlb_position_m(k));
  } else if (name == "montecarlo_anees") {
    set(montecarlo->anees(montecarlo->anees.size() - 1));
  }
  return column + 1;
}

// When an axis varies policy.name, a key of the base's [policy] that belongs to other policies
// only (phase_gain of gvf for rad) is dropped for this case; a key no policy declares stays, so
// that the scenario reader still reports a typo.
void drop_foreign_policy_keys(json& tree) {
  if (!tree.contains("policy") || !tree["policy"].is_object()) return;
  json& policy = tree["policy"];
  if (!policy.contains("name") || !policy["name"].is_string()) return;
  std::vector<std::string> own, anyone;
  try {
    for (const PolicyKey& key : find_policy(policy["name"].get<std::string>()).keys) {
      own.push_back(key.name);
    }
  } catch (const InputError&) {
    return;  // an unknown policy: the reader says so
  }
  for (const std::string& name : available_policies()) {
    for (const PolicyKey& key : find_policy(name).keys) anyone.push_back(key.name);
  }
  std::vector<std::string> drop;
  for (const auto& item : policy.items()) {
    const bool declared_elsewhere =
        std::find(anyone.begin(), anyone.end(), item.key()) != anyone.end();
    const bool declared_here = std::find(own.begin(), own.end(), item.key()) != own.end();
    if (declared_elsewhere && !declared_here) drop.push_back(item.key());
  }
  for (const std::string& key : drop) policy.erase(key);
}

}  // namespace

const char* status_name(CaseStatus status) {
  switch (status) {
    case CaseStatus::ok:
      return "ok";
    case CaseStatus::invalid:
      return "invalid";
    case CaseStatus::infeasible:
      return "infeasible";
  }
  return "ok";
}

const std::vector<MetricInfo>& metric_catalog() {
  static const std::vector<MetricInfo> catalog = {
      {"final_eta_hat", "-",
       "eta_hat = det J_K / det J_K^ideal at the last epoch K, the ideal team at the case's "
       "standoff (\"final_eta_hat:R\": at r_min = R m, column final_eta_hat_refRm)",
       false, true, false},
      {"final_rho_max_m", "m",
       "rho_max at the last epoch: sqrt of the largest eigenvalue of the position CRLB", false,
       false, false},
      {"final_a_position_m2", "m^2", "trace of the position CRLB at the last epoch", false, false,
       false},
      {"time_to_rho_max_s", "s",
       "time of the first epoch with rho_max <= X m (\"time_to_rho_max_s:X\"); inf if never", false,
       true, false},
      {"settling_time_s", "s",
       "Fig. 9's settling time: the time from which rho_max stays <= X m (default 2 m) to the "
       "last epoch; inf if it is above X at the end",
       false, true, false},
      {"min_range_m", "m", "smallest horizontal range of aircraft i over rows 0..K", true, false,
       false},
      {"max_range_m", "m", "largest horizontal range of aircraft i over rows 0..K", true, false,
       false},
      {"measured_fraction", "-",
       "fraction of the epochs 1..K at which aircraft i had the target in view (max range and "
       "field of regard; P_d aside, docs/tables.md \"Visibility\")",
       true, false, false},
      {"energy_j", "J",
       "electrical energy of aircraft i over the run, the integral of P / eta (drag polar in the "
       "coordinated turn plus the work of speeding up; docs/flight-cost.md); nan for an aircraft "
       "without [[aircraft]] power",
       true, false, false},
      {"mean_power_w", "W",
       "mean electrical power of aircraft i, energy_j / duration; nan without [[aircraft]] power",
       true, false, false},
      {"turn_effort", "rad^2/s", "integral of the squared turn rate of aircraft i over the run",
       true, false, false, false},
      {"speed_effort", "m/s",
       "integral of |du/dt| of aircraft i: the total change of its airspeed over the run", true,
       false, false, false},
      {"max_standoff_violation_m", "m",
       "largest depth inside policy.standoff_m reached by any aircraft, max(0, r_des - min r)",
       false, false, false},
      {"min_gamma_deg", "deg", "smallest phase separation gamma over rows 0..K (two aircraft)",
       false, false, false},
      {"max_gamma_deg", "deg", "largest phase separation gamma over rows 0..K (two aircraft)",
       false, false, false},
      {"placed_steps", "-", "rows in which the policy placed an aircraft (not flyable)", false,
       false, false},
      {"montecarlo_rmse_position_m", "m",
       "Monte Carlo RMSE of the position estimate at the last epoch ([montecarlo])", false, false,
       true},
      {"montecarlo_crlb_position_m", "m", "sqrt trace of the position CRLB at the last epoch",
       false, false, true},
      {"montecarlo_efficiency", "-", "RMSE / sqrt trace CRLB of the position at the last epoch",
       false, false, true},
      {"montecarlo_anees", "-",
       "average NEES / state dimension at the last epoch (1 when consistent)", false, false, true},
  };
  return catalog;
}

SweepPlan plan_sweep(SweepSpec spec) {
  SweepPlan plan;
  plan.spec = std::move(spec);
  const std::vector<const SweepAxis*> axes = plan.spec.axes();
  for (const SweepAxis* axis : axes) {
    plan.axis_columns.push_back(axis->key);
    plan.axis_is_number.push_back(std::all_of(axis->values.begin(), axis->values.end(),
                                              [](const json& v) { return v.is_number(); }));
  }
  const std::size_t count = plan.spec.case_count();
  plan.cases.resize(count);
  const bool varies_policy = std::any_of(
      axes.begin(), axes.end(), [](const SweepAxis* axis) { return axis->key == "policy.name"; });
  // Mixed-radix counter over the dimensions, the last fastest.
  const std::vector<SweepDimension>& dimensions = plan.spec.dimensions;
  std::vector<std::size_t> digit(dimensions.size(), 0);
  for (std::size_t index = 0; index < count; ++index) {
    SweepCase& sweep_case = plan.cases[index];
    sweep_case.index = index;
    json tree = plan.spec.base;
    std::optional<double> sigma_hat;
    std::string label;
    std::string error;
    for (std::size_t d = 0; d < dimensions.size(); ++d) {
      for (const SweepAxis& axis : dimensions[d].axes) {
        const json& value = axis.values[digit[d]];
        sweep_case.values.push_back(value);
        label +=
            fmt::format("{}{} = {}", label.empty() ? "" : ", ", axis.key, describe_value(value));
        if (axis.key == kSigmaHatKey) {
          if (value.is_number()) {
            sigma_hat = value.get<double>();
          } else {
            error =
                fmt::format("{} = {}: must be a number >= 0", kSigmaHatKey, describe_value(value));
          }
          continue;
        }
        if (error.empty()) {
          try {
            set_key(tree, axis.key, value, axis.key);
          } catch (const InputError& failure) {
            // A key path that does not fit the base is a mistake in the spec, not in a case.
            throw InputError(
                fmt::format("{}: axis {}: {}", plan.spec.source_name, axis.key, failure.what()));
          }
        }
      }
    }
    if (varies_policy && error.empty()) drop_foreign_policy_keys(tree);
    const std::string source = fmt::format("case {} ({})", index, label);
    if (error.empty()) {
      try {
        Scenario scenario = parse_scenario_json(tree, "");
        if (sigma_hat) {
          scenario.sensor.range_sigma_m =
              SensorModel::from_sigma_hat(*sigma_hat, scenario.policy.standoff_m,
                                          scenario.sensor.bearing_sigma_rad)
                  .range_sigma_m;
          scenario.validate();
        }
        plan.aircraft_columns =
            std::max(plan.aircraft_columns, static_cast<int>(scenario.aircraft.size()));
        sweep_case.scenario = std::move(scenario);
      } catch (const Error& failure) {
        error = failure.what();
        // An unknown key is the spec's mistake: it would make every case invalid.
        for (const SweepAxis* axis : axes) {
          if (error.find(axis->key + " = ") != std::string::npos &&
              error.find("unknown key") != std::string::npos) {
            throw InputError(
                fmt::format("{}: axis {}: {}", plan.spec.source_name, axis->key, error));
          }
        }
      }
    }
    if (!error.empty()) sweep_case.error = fmt::format("{}: {}", source, error);
    for (std::size_t d = dimensions.size(); d-- > 0;) {
      if (++digit[d] < dimensions[d].size()) break;
      digit[d] = 0;
    }
  }
  if (plan.aircraft_columns == 0) {
    plan.aircraft_columns = static_cast<int>(plan.spec.base.contains("aircraft") &&
                                                     plan.spec.base["aircraft"].is_array()
                                                 ? plan.spec.base["aircraft"].size()
                                                 : 0);
  }
  for (const MetricRequest& request : plan.spec.metrics) {
    for (std::string& name : metric_column_names(request, plan.aircraft_columns)) {
      plan.metric_columns.push_back(std::move(name));
    }
  }
  return plan;
}

CaseResult run_case(const SweepPlan& plan, std::size_t index) {
  const SweepCase& sweep_case = plan.cases.at(index);
  CaseResult result;
  result.index = index;
  result.metrics.assign(plan.metric_columns.size(), kNaN);
  if (!sweep_case.scenario) {
    result.status = CaseStatus::invalid;
    result.error = sweep_case.error;
    return result;
  }
  const auto start = std::chrono::steady_clock::now();
  const Scenario& scenario = *sweep_case.scenario;
  try {
    const Trajectory trajectory = simulate(scenario);
    const InformationHistory history = scenario_information(scenario, trajectory);
    std::optional<MonteCarloResult> montecarlo;
    const bool wants_montecarlo =
        std::any_of(plan.spec.metrics.begin(), plan.spec.metrics.end(),
                    [](const MetricRequest& m) { return metric_info(m.name).needs_montecarlo; });
    if (wants_montecarlo) {
      MonteCarloOptions options;
      options.runs = plan.spec.montecarlo->runs;
      options.seed = plan.spec.montecarlo->seed;
      options.estimator = plan.spec.montecarlo->estimator;
      options.threads = 1;  // cases run in parallel instead
      if (!scenario.nuisance.empty() &&
          !estimator_definition(options.estimator.name).estimates_nuisance) {
        // montecarlo warns that such an estimator ignores the errors; a sweep's table has no
        // place for that warning yet, so its metrics would read as the estimator's verdict.
        throw NotYetError(fmt::format(
            "case {}: montecarlo.estimator = \"{}\" ignores the scenario's sensor biases and "
            "navigation errors, and a sweep cannot carry that warning yet: use "
            "montecarlo.estimator = \"ekf_augmented\" or \"ekf_schmidt\", or `standoff "
            "montecarlo` on the case's scenario",
            index, options.estimator.name));
      }
      montecarlo = run_monte_carlo(scenario, options);
    }
    std::size_t column = 0;
    for (const MetricRequest& request : plan.spec.metrics) {
      column =
          fill_metric(request, scenario, trajectory, history, montecarlo ? &*montecarlo : nullptr,
                      plan.aircraft_columns, result.metrics, column);
    }
  } catch (const InfeasibleError& failure) {
    result.status = CaseStatus::infeasible;
    result.error = fmt::format("case {}: {}", index, failure.what());
    result.metrics.assign(plan.metric_columns.size(), kNaN);
  } catch (const InputError& failure) {
    result.status = CaseStatus::invalid;
    result.error = fmt::format("case {}: {}", index, failure.what());
    result.metrics.assign(plan.metric_columns.size(), kNaN);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::string format_progress(const SweepProgress& progress) {
  return fmt::format("sweep: {}/{} cases, {:.0f} cases/s, ETA {:.0f} s, {} failed", progress.done,
                     progress.total, progress.cases_per_s, progress.eta_s, progress.failed);
}

void SweepOptions::validate() const {
  if (threads < 1 || threads > 256) {
    throw InputError("--threads", std::to_string(threads), "must be an integer in [1, 256]");
  }
  if (batch_size < 1) throw InputError("batch_size", "0", "must be >= 1");
}

void execute_sweep(const SweepPlan& plan, std::span<const std::size_t> pending,
                   const SweepOptions& options, std::size_t already_done,
                   std::size_t already_failed) {
  options.validate();
  std::atomic<std::size_t> own_cursor{0};
  std::atomic<std::size_t>& next = options.shared_cursor ? *options.shared_cursor : own_cursor;
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable ready;
  std::vector<CaseResult> queue;
  std::exception_ptr failure;
  std::size_t finished_workers = 0;
  const auto worker = [&]() {
    try {
      while (!stop.load()) {
        const std::size_t slot = next.fetch_add(1);
        if (slot >= pending.size()) break;
        CaseResult result = run_case(plan, pending[slot]);
        std::lock_guard lock(mutex);
        queue.push_back(std::move(result));
        if (queue.size() >= options.batch_size) ready.notify_one();
      }
    } catch (...) {
      std::lock_guard lock(mutex);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
    std::lock_guard lock(mutex);
    ++finished_workers;
    ready.notify_one();
  };
  const int thread_count = static_cast<int>(std::min<std::size_t>(
      static_cast<std::size_t>(options.threads), std::max<std::size_t>(pending.size(), 1)));
  std::vector<std::thread> threads;
  for (int t = 0; t < thread_count; ++t) threads.emplace_back(worker);

  const auto start = std::chrono::steady_clock::now();
  auto last_progress = start;
  std::size_t done = 0;
  std::size_t failed = already_failed;
  const std::size_t total = plan.cases.size();
  const auto report = [&](bool final) {
    if (!options.progress) return;
    const auto now = std::chrono::steady_clock::now();
    if (!final && now - last_progress < std::chrono::seconds(1)) return;
    last_progress = now;
    const double elapsed = std::chrono::duration<double>(now - start).count();
    SweepProgress progress;
    progress.done = already_done + done;
    progress.total = total;
    progress.failed = failed;
    progress.cases_per_s = elapsed > 0.0 ? done / elapsed : 0.0;
    progress.eta_s = progress.cases_per_s > 0.0 && pending.size() > done
                         ? double(pending.size() - done) / progress.cases_per_s
                         : 0.0;
    options.progress(progress);
  };
  bool all_finished = false;
  while (!all_finished) {
    std::vector<CaseResult> batch;
    {
      std::unique_lock lock(mutex);
      ready.wait_for(lock, options.batch_interval, [&] {
        return queue.size() >= options.batch_size || finished_workers == threads.size();
      });
      batch.swap(queue);
      all_finished = finished_workers == threads.size();
    }
    if (!batch.empty()) {
      done += batch.size();
      for (const CaseResult& result : batch) failed += result.status != CaseStatus::ok;
      try {
        if (options.on_results) options.on_results(std::move(batch));
      } catch (...) {
        stop = true;
        for (std::thread& thread : threads) thread.join();
        throw;
      }
    }
    report(false);
  }
  for (std::thread& thread : threads) thread.join();
  if (failure) std::rethrow_exception(failure);
  report(true);
}

Table results_table(const SweepPlan& plan, std::span<const CaseResult> results) {
  std::vector<const CaseResult*> rows;
  for (const CaseResult& result : results) rows.push_back(&result);
  std::sort(rows.begin(), rows.end(),
            [](const CaseResult* a, const CaseResult* b) { return a->index < b->index; });
  Table table;
  Table::NumberColumn index;
  Table::TextColumn status, error;
  Table::NumberColumn seconds;
  for (const CaseResult* row : rows) {
    index.push_back(static_cast<double>(row->index));
    status.emplace_back(status_name(row->status));
    error.push_back(row->error);
    seconds.push_back(row->seconds);
  }
  table.add("case", index).add("status", status);
  for (std::size_t a = 0; a < plan.axis_columns.size(); ++a) {
    if (plan.axis_is_number[a]) {
      Table::NumberColumn column;
      for (const CaseResult* row : rows) {
        column.push_back(plan.cases[row->index].values[a].get<double>());
      }
      table.add(plan.axis_columns[a], column);
    } else {
      Table::TextColumn column;
      for (const CaseResult* row : rows) {
        column.push_back(describe_value(plan.cases[row->index].values[a]));
      }
      table.add(plan.axis_columns[a], column);
    }
  }
  for (std::size_t m = 0; m < plan.metric_columns.size(); ++m) {
    Table::NumberColumn column;
    for (const CaseResult* row : rows) column.push_back(row->metrics[m]);
    table.add(plan.metric_columns[m], column);
  }
  table.add("error", error).add("seconds", seconds);
  return table;
}

Table run_sweep(const SweepPlan& plan, int threads) {
  std::vector<std::size_t> pending(plan.cases.size());
  for (std::size_t i = 0; i < pending.size(); ++i) pending[i] = i;
  std::vector<CaseResult> results;
  SweepOptions options;
  options.threads = threads;
  options.on_results = [&](std::vector<CaseResult>&& batch) {
    for (CaseResult& result : batch) results.push_back(std::move(result));
  };
  execute_sweep(plan, pending, options);
  return results_table(plan, results);
}

}  // namespace standoff::studies
