#pragma once
// The optimum the paper asks its policies to be compared with (Sec. VI; docs/optimum.md): the
// open-loop airspeed and turn-rate histories of every aircraft, within their limits, that
// maximise the scenario's information criterion at the horizon with the target known, the
// minimum standoff a hard constraint at every epoch and the sensor's limits respected (a
// measurement out of view carries nothing, as in the bound).
//
// Parameterisation: each aircraft's airspeed and turn rate at knots every `block_steps` steps
// (k = 0, L, 2L, ..., the last at or beyond K − 1), scaled to [−1, 1] between its limits; the
// command of step k is linear between the knots around it and held over the step, so it stays
// within the limits. The trajectory is the exact zero-order-hold unicycle (propagate()), so
// knots every step are the simulation's own command sequence.
//
// OptimumProblem evaluates the criterion, its analytic gradient (forward sensitivities of the
// unicycle; the adjoint of the Fisher recursion), and the standoff constraints with their
// Jacobian; it needs no optimiser. optimize_trajectories() runs NLopt's SLSQP (or MMA) on it from
// several starts, every registered policy's own command history among them; without NLopt in the
// build it throws NotYetError.
#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "standoff/scenario.hpp"
#include "standoff/simulation.hpp"

namespace standoff {

enum class OptimumCriterion {
  log_det,     // maximise log det J_K (the D criterion; default)
  a_position,  // minimise the trace of the position block of J_K⁻¹, m²
  rho_max,     // minimise ρ_max = √λ_max of the position block of J_K⁻¹, m (not smooth where
               // the two eigenvalues meet; docs/optimum.md)
};
// "log_det", "a_position", "rho_max".
std::string_view optimum_criterion_name(OptimumCriterion criterion);
// The criterion of that name; InputError naming `field` otherwise.
OptimumCriterion parse_optimum_criterion(std::string_view name, std::string_view field);
// The criterion's value of an information matrix J_K (log det J_K, trace in m², ρ_max in m).
double optimum_criterion_value(OptimumCriterion criterion, const Eigen::MatrixXd& information);
// True when `a` is a better value of the criterion than `b` (larger log det, smaller trace or
// ρ_max).
bool optimum_criterion_better(OptimumCriterion criterion, double a, double b);

struct OptimumOptions {
  OptimumCriterion criterion = OptimumCriterion::log_det;
  int block_steps = 10;             // steps between control knots L, >= 1
  std::string algorithm = "slsqp";  // NLopt's "slsqp" or "mma"
  int max_evaluations = 3000;       // per start
  double relative_tolerance = 1e-8;  // on the criterion (NLopt ftol_rel)
  // A point is feasible when no aircraft is more than this inside the minimum standoff at any
  // epoch, m (round-off of an active constraint; reported as max_violation_m).
  double constraint_tolerance_m = 1e-3;
  // The policies whose command histories start the optimisation; empty: every registered policy.
  std::vector<std::string> start_policies;
};

// One starting point and what came of it.
struct OptimumStart {
  std::string name;               // the policy whose commands it is
  bool places_aircraft = false;   // the policy places aircraft (its own run breaks the limits)
  bool simulated = false;         // false: the policy could not fly this scenario (see note)
  std::string note;               // why not, when not simulated
  double policy_criterion = 0.0;  // of the policy's own closed-loop run (what simulate reports)
  double policy_min_range_m = 0.0;  // its closest horizontal range over rows 0..K
  double start_criterion = 0.0;     // of its commands fitted to the knots (controls_from())
  double start_violation_m = 0.0;   // how far that start comes inside the standoff (0: feasible)
  double final_criterion = 0.0;     // of the best feasible point the optimiser found from it
  double final_violation_m = 0.0;
  bool found_feasible = false;  // the optimiser found a feasible point from this start
  int evaluations = 0;
  std::string stop_reason;  // NLopt's result, e.g. "FTOL_REACHED", "MAXEVAL_REACHED"
  bool converged = false;   // the result is a stopping test of convergence (not a limit/failure)
};

struct OptimumResult {
  OptimumCriterion criterion = OptimumCriterion::log_det;
  std::string algorithm;
  int block_steps = 0;
  int blocks = 0;  // knots
  Eigen::MatrixXd speed_mps, turn_rate_radps;  // the optimal controls at the knots × aircraft
  Trajectory trajectory;                       // what simulate would store for them
  double criterion_value = 0.0;                // of the optimum
  double max_violation_m = 0.0;                // how far inside the standoff it comes (<= tolerance)
  int best_start = -1;                         // index into starts
  std::vector<OptimumStart> starts;
  int evaluations = 0;  // over all starts
  // Analytic gradient against central finite differences at the optimum: ‖g − g_fd‖/‖g_fd‖.
  double gradient_relative_error = 0.0;
  double finite_difference_step = 0.0;  // in the scaled controls
  std::string stop_reason;              // of the run that found the optimum
  double seconds = 0.0;                 // wall time of the optimisation (all starts)
};

// The optimisation problem of a scenario: variables, criterion, constraints. Validates the
// scenario; NotYetError for what it does not model yet (a sensor measuring the range rate,
// sensor biases or navigation errors, process noise), InputError for bad options.
class OptimumProblem {
 public:
  OptimumProblem(const Scenario& scenario, const OptimumOptions& options);

  int aircraft() const { return aircraft_; }
  int blocks() const { return blocks_; }  // knots per aircraft
  int steps() const { return steps_; }
  // Variables: per aircraft i, per knot b, the scaled speed then the scaled turn rate, at
  // index 2 (i·blocks + b) (+1); each in [−1, 1].
  int variables() const { return 2 * aircraft_ * blocks_; }
  // Constraints: one per aircraft and epoch k = 1..K, at index i·K + (k − 1):
  // 1 − r_{i,k}/r_min <= 0.
  int constraints() const { return aircraft_ * steps_; }
  double minimum_range_m() const { return minimum_range_m_; }
  OptimumCriterion criterion() const { return options_.criterion; }

  // The score to maximise: log det J_K, −trace or −ρ_max; with its gradient when `gradient` is
  // not null (resized to variables()).
  double score(const Eigen::VectorXd& controls, Eigen::VectorXd* gradient = nullptr) const;
  // The criterion's own value (score with the sign of the criterion).
  double criterion_value(const Eigen::VectorXd& controls) const;
  // The constraint values (constraints()), and their Jacobian (constraints() × variables())
  // when `jacobian` is not null.
  Eigen::VectorXd constraint_values(const Eigen::VectorXd& controls,
                                    Eigen::MatrixXd* jacobian = nullptr) const;
  // The constraints the optimiser sees: per aircraft and interval of L epochs (k = bL + 1 ..
  // (b+1)L), the smooth maximum of its constraint values (Kreisselmeier–Steinhauser,
  // max + log Σ exp(ρ(c_k − max))/ρ with ρ = kAggregationSharpness): never below the largest, at
  // most log(L)/ρ above it (L = 10: 2.3e-4 of r_min, 0.07 m at 300 m), so a point feasible for it
  // keeps the standoff at every epoch. Ten times fewer constraints make SLSQP's subproblem ~10×
  // cheaper. Index i·intervals + b; with the Jacobian when `jacobian` is not null.
  static constexpr double kAggregationSharpness = 1e4;
  int aggregated_constraints() const { return aircraft_ * intervals_; }
  Eigen::VectorXd aggregated_constraint_values(const Eigen::VectorXd& controls,
                                               Eigen::MatrixXd* jacobian = nullptr) const;
  // The largest distance any aircraft comes inside the minimum standoff at k = 1..K, m (0 if
  // none).
  double violation_m(const Eigen::VectorXd& controls) const;
  // J_K of the controls.
  Eigen::MatrixXd final_information(const Eigen::VectorXd& controls) const;
  // The trajectory the controls fly, as simulate() stores one (row k's commands act on
  // [k, k+1]; the last row holds the last knot's command).
  Trajectory trajectory(const Eigen::VectorXd& controls) const;
  // The scaled controls closest to a trajectory: each knot's mean command nearby, saturated, then
  // fitted to the trajectory's positions (damped Gauss–Newton in the bounds).
  Eigen::VectorXd controls_from(const Trajectory& trajectory) const;
  // Speeds (m/s) and turn rates (rad/s) at the knots, knots × aircraft.
  Eigen::MatrixXd speeds_mps(const Eigen::VectorXd& controls) const;
  Eigen::MatrixXd turn_rates_radps(const Eigen::VectorXd& controls) const;

 private:
  struct Pass;  // one forward pass: states and their sensitivities
  Pass forward(const Eigen::VectorXd& controls, bool sensitivities) const;
  Scenario scenario_;
  OptimumOptions options_;
  int aircraft_ = 0, blocks_ = 0, intervals_ = 0, steps_ = 0, dimension_ = 2;
  double minimum_range_m_ = 0.0;
  Eigen::MatrixXd transition_inverse_;  // Φ⁻¹
  Eigen::MatrixXd prior_;               // J_0
};

// Runs the optimisation (NLopt) from every start and returns the best feasible point. Throws
// NotConvergedError (exit 4) with NLopt's reason when the run that found it stopped at a limit or
// failed, or when no start reached a feasible point; NotYetError when built without NLopt.
OptimumResult optimize_trajectories(const Scenario& scenario, const OptimumOptions& options = {});

// Whether this build has NLopt (optimize_trajectories() works).
bool optimizer_available();

}  // namespace standoff
