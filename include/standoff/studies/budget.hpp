#pragma once
// The error budget of a scenario (docs/error-budget.md): the hybrid bound of one trajectory with
// each error source alone and all together, so that a designer sees which source dominates
// ("a better GPS matters, a better gimbal does not"). The trajectory does not depend on the
// nuisance parameters (the policies steer on the truth), so it is flown once.
#include <string>
#include <vector>

#include "standoff/information/criteria.hpp"
#include "standoff/information/nuisance.hpp"
#include "standoff/io/table.hpp"
#include "standoff/scenario.hpp"
#include "standoff/simulation.hpp"

namespace standoff {

struct BudgetEntry {
  std::string source;        // "noise_only", "range_bias", "bearing_bias", ..., "navigation", "all"
  std::string description;   // "+ bearing bias 0.5° per aircraft", for tables and plots
  NuisanceModel nuisance;    // the nuisance parameters of this row
  Criteria criteria;         // the final bound (position and, constant velocity, velocity)
  double sqrt_trace_m = 0.0; // √trace of the position bound (RMS radius), m
  double cep50_m = 0.0;      // circle holding the position error with probability 1/2, m
  double cep95_m = 0.0;      // ... with probability 0.95, m
};

struct ErrorBudget {
  double horizon_s = 0.0;           // the time of the final epoch
  std::vector<BudgetEntry> entries;  // noise only first, all last
};

// The sources of the scenario's nuisance model, one row each: noise only; each channel's bias
// that the scenario gives (σ > 0, channel measured); the navigation errors of all aircraft; all
// together. A scenario without nuisance parameters gets the noise-only row alone.
ErrorBudget error_budget(const Scenario& scenario, const Trajectory& trajectory);
// Simulates the scenario first (simulate(); a policy that plans on an estimate is refused there).
ErrorBudget error_budget(const Scenario& scenario);

// budget.csv: source, description, rho_max_m, sqrt_trace_m, cep50_m, cep95_m,
// rho_max_ratio (to noise only), and e_velocity_mps with the constant-velocity model.
Table budget_table(const ErrorBudget& budget);

}  // namespace standoff
