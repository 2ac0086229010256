// The optimum (optimal/optimum.hpp) by NLopt: SLSQP (or MMA) on OptimumProblem from several
// starts, every registered policy's own command history among them. Compiled with NLopt when the
// build found it (STANDOFF_WITH_NLOPT); otherwise optimize_trajectories() says so (NotYetError).
// src/optimal/ is not among the folders the WebAssembly explorer compiles (web/CMakeLists.txt).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "standoff/error.hpp"
#include "standoff/optimal/optimum.hpp"
#include "standoff/policies/registry.hpp"

#ifdef STANDOFF_WITH_NLOPT
#include <nlopt.h>
#endif

namespace standoff {

bool optimizer_available() {
#ifdef STANDOFF_WITH_NLOPT
  return true;
#else
  return false;
#endif
}

#ifndef STANDOFF_WITH_NLOPT

OptimumResult optimize_trajectories(const Scenario&, const OptimumOptions&) {
  throw NotYetError(
      "optimize: this standoff was built without NLopt (install libnlopt-dev and "
      "libnlopt-cxx-dev, as scripts/setup.sh does, and configure again)");
}

#else

namespace {

std::string_view result_name(nlopt_result result) {
  switch (result) {
    case NLOPT_SUCCESS:
      return "SUCCESS";
    case NLOPT_STOPVAL_REACHED:
      return "STOPVAL_REACHED";
    case NLOPT_FTOL_REACHED:
      return "FTOL_REACHED";
    case NLOPT_XTOL_REACHED:
      return "XTOL_REACHED";
    case NLOPT_MAXEVAL_REACHED:
      return "MAXEVAL_REACHED";
    case NLOPT_MAXTIME_REACHED:
      return "MAXTIME_REACHED";
    case NLOPT_FAILURE:
      return "FAILURE";
    case NLOPT_INVALID_ARGS:
      return "INVALID_ARGS";
    case NLOPT_OUT_OF_MEMORY:
      return "OUT_OF_MEMORY";
    case NLOPT_ROUNDOFF_LIMITED:
      return "ROUNDOFF_LIMITED";
    case NLOPT_FORCED_STOP:
      return "FORCED_STOP";
    default:
      return "UNKNOWN";
  }
}

// A stopping test of convergence was met (rather than a limit or a failure).
bool is_converged(nlopt_result result) {
  return result == NLOPT_SUCCESS || result == NLOPT_STOPVAL_REACHED ||
         result == NLOPT_FTOL_REACHED || result == NLOPT_XTOL_REACHED;
}

// What the callbacks share: the problem, the evaluation count and the best feasible point seen
// (NLopt's SLSQP returns its last iterate, which need not be the best feasible one).
struct RunState {
  const OptimumProblem* problem = nullptr;
  double tolerance_m = 0.0;
  int evaluations = 0;
  bool found = false;
  double best_score = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd best;
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto& state = *static_cast<RunState*>(data);
  const Eigen::Map<const Eigen::VectorXd> controls(x, n);
  ++state.evaluations;
  Eigen::VectorXd gradient;
  const double value = state.problem->score(controls, grad ? &gradient : nullptr);
  if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = gradient;
  if (value > state.best_score && state.problem->violation_m(controls) <= state.tolerance_m) {
    state.found = true;
    state.best_score = value;
    state.best = controls;
  }
  return value;
}

void standoff_constraints(unsigned m, double* result, unsigned n, const double* x, double* grad,
                          void* data) {
  const auto& state = *static_cast<RunState*>(data);
  const Eigen::Map<const Eigen::VectorXd> controls(x, n);
  Eigen::MatrixXd jacobian;
  const Eigen::VectorXd values =
      state.problem->aggregated_constraint_values(controls, grad ? &jacobian : nullptr);
  Eigen::Map<Eigen::VectorXd>(result, m) = values;
  if (grad) {
    // NLopt's layout: row-major m × n.
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(grad, m,
                                                                                      n) = jacobian;
  }
}

// ‖g − g_fd‖ / ‖g_fd‖ with central differences of step h in the scaled controls (one-sided,
// inward, at a bound).
double gradient_check(const OptimumProblem& problem, const Eigen::VectorXd& controls, double h) {
  Eigen::VectorXd analytic;
  problem.score(controls, &analytic);
  Eigen::VectorXd numeric(controls.size());
  for (Eigen::Index j = 0; j < controls.size(); ++j) {
    Eigen::VectorXd plus = controls, minus = controls;
    const double up = std::min(h, 1.0 - controls(j)), down = std::min(h, controls(j) + 1.0);
    plus(j) += up;
    minus(j) -= down;
    numeric(j) = (problem.score(plus) - problem.score(minus)) / (up + down);
  }
  const double scale = numeric.norm();
  return scale > 0.0 ? (analytic - numeric).norm() / scale : (analytic - numeric).norm();
}

}  // namespace

OptimumResult optimize_trajectories(const Scenario& scenario, const OptimumOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const OptimumProblem problem(scenario, options);
  nlopt_algorithm algorithm;
  if (options.algorithm == "slsqp") {
    algorithm = NLOPT_LD_SLSQP;
  } else if (options.algorithm == "mma") {
    algorithm = NLOPT_LD_MMA;
  } else {
    throw InputError("--algorithm", options.algorithm,
                     "must be slsqp (sequential quadratic programming) or mma (method of moving "
                     "asymptotes), NLopt's gradient-based algorithms with nonlinear constraints");
  }
  if (options.max_evaluations < 1) {
    throw InputError("--max-evaluations", std::to_string(options.max_evaluations),
                     "must be an integer >= 1 (evaluations per start)");
  }
  if (!(options.relative_tolerance > 0.0 && options.relative_tolerance < 1.0)) {
    throw InputError("--relative-tolerance", format_value(options.relative_tolerance),
                     "must be in (0, 1)");
  }
  const std::vector<std::string> names =
      options.start_policies.empty() ? available_policies() : options.start_policies;
  for (const std::string& name : names) find_policy(name);  // InputError for an unknown one

  OptimumResult result;
  result.criterion = options.criterion;
  result.algorithm = options.algorithm;
  result.block_steps = options.block_steps;
  result.blocks = problem.blocks();
  const auto sign = [&](double score) {
    return options.criterion == OptimumCriterion::log_det ? score : -score;
  };
  double best_score = -std::numeric_limits<double>::infinity();
  Eigen::VectorXd best;
  for (const std::string& name : names) {
    OptimumStart start;
    start.name = name;
    start.places_aircraft = find_policy(name).places_aircraft;
    Scenario own = scenario;
    own.policy.name = name;
    if (name != scenario.policy.name) own.policy.options = nlohmann::json::object();
    Trajectory flown;
    try {
      flown = simulate(own);
      start.simulated = true;
    } catch (const InputError& error) {
      start.note = error.what();
    } catch (const InfeasibleError& error) {
      start.note = error.what();
    }
    if (!start.simulated) {
      result.starts.push_back(start);
      continue;
    }
    start.policy_criterion = optimum_criterion_value(
        options.criterion, final_fisher_information(flown.sensing_geometry(), scenario.sensor,
                                                    scenario.information_options()));
    start.policy_min_range_m = flown.range_m.minCoeff();
    Eigen::VectorXd controls = problem.controls_from(flown);
    start.start_criterion = problem.criterion_value(controls);
    start.start_violation_m = problem.violation_m(controls);

    RunState state;
    state.problem = &problem;
    state.tolerance_m = options.constraint_tolerance_m;
    nlopt_opt optimiser = nlopt_create(algorithm, static_cast<unsigned>(problem.variables()));
    if (optimiser == nullptr) throw InternalError("optimize: nlopt_create failed");
    std::vector<double> lower(problem.variables(), -1.0), upper(problem.variables(), 1.0);
    nlopt_set_lower_bounds(optimiser, lower.data());
    nlopt_set_upper_bounds(optimiser, upper.data());
    nlopt_set_max_objective(optimiser, objective, &state);
    // Constraint tolerance in the constraint's unit (a fraction of r_min).
    const std::vector<double> tolerances(problem.aggregated_constraints(),
                                         1e-3 * options.constraint_tolerance_m /
                                             problem.minimum_range_m());
    nlopt_add_inequality_mconstraint(optimiser,
                                     static_cast<unsigned>(problem.aggregated_constraints()),
                                     standoff_constraints, &state, tolerances.data());
    nlopt_set_ftol_rel(optimiser, options.relative_tolerance);
    nlopt_set_maxeval(optimiser, options.max_evaluations);
    std::vector<double> x(controls.data(), controls.data() + controls.size());
    double value = 0.0;
    const nlopt_result code = nlopt_optimize(optimiser, x.data(), &value);
    nlopt_destroy(optimiser);
    start.evaluations = state.evaluations;
    start.stop_reason = std::string(result_name(code));
    start.converged = is_converged(code);
    start.found_feasible = state.found;
    if (state.found) {
      start.final_criterion = sign(state.best_score);
      start.final_violation_m = problem.violation_m(state.best);
    } else {
      const Eigen::Map<const Eigen::VectorXd> last(x.data(), problem.variables());
      start.final_criterion = problem.criterion_value(last);
      start.final_violation_m = problem.violation_m(last);
    }
    result.evaluations += state.evaluations;
    if (state.found && state.best_score > best_score) {
      best_score = state.best_score;
      best = state.best;
      result.best_start = static_cast<int>(result.starts.size());
    }
    result.starts.push_back(start);
  }
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (result.best_start < 0) {
    std::string tried;
    for (const OptimumStart& start : result.starts) {
      tried += fmt::format("{}{} ({})", tried.empty() ? "" : ", ", start.name,
                           start.simulated ? start.stop_reason : "not simulated");
    }
    throw NotConvergedError(fmt::format(
        "optimize: no start reached a point that keeps every aircraft outside the minimum "
        "standoff {} m (tolerance {} m); starts: {}",
        format_value(problem.minimum_range_m()), format_value(options.constraint_tolerance_m),
        tried));
  }
  const OptimumStart& winner = result.starts[static_cast<std::size_t>(result.best_start)];
  result.stop_reason = winner.stop_reason;
  if (!winner.converged) {
    throw NotConvergedError(fmt::format(
        "optimize: {} stopped with {} after {} evaluations from the {} start (best feasible "
        "{} = {}); raise --max-evaluations or loosen --relative-tolerance",
        options.algorithm, winner.stop_reason, winner.evaluations, winner.name,
        optimum_criterion_name(options.criterion), format_value(winner.final_criterion)));
  }
  result.speed_mps = problem.speeds_mps(best);
  result.turn_rate_radps = problem.turn_rates_radps(best);
  result.trajectory = problem.trajectory(best);
  result.criterion_value = sign(best_score);
  result.max_violation_m = problem.violation_m(best);
  result.finite_difference_step = 1e-6;
  result.gradient_relative_error = gradient_check(problem, best, result.finite_difference_step);
  // The optimum is no worse than any feasible start (the policies' own commands included):
  // otherwise the optimiser is wrong, and says so.
  for (const OptimumStart& start : result.starts) {
    if (start.simulated && start.start_violation_m <= options.constraint_tolerance_m &&
        optimum_criterion_better(options.criterion, start.start_criterion,
                                 result.criterion_value)) {
      throw InternalError(fmt::format("optimize: the {} start ({}) is better than the optimum ({})",
                                      start.name, format_value(start.start_criterion),
                                      format_value(result.criterion_value)));
    }
  }
  return result;
}

#endif

}  // namespace standoff
