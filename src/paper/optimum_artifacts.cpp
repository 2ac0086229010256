// Beyond the paper: every policy against the open-loop optimum (optimal/optimum.hpp,
// docs/optimum.md) on the three scenarios of the info comparison at σ̂ ∈ {0.1, 1, 10}.
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "setup.hpp"
#include "standoff/error.hpp"
#include "standoff/optimal/optimum.hpp"
#include "standoff/paper/artifacts.hpp"

namespace standoff::paper {

double optimum_gap_percent(OptimumCriterion criterion, double policy, double optimum) {
  if (criterion == OptimumCriterion::log_det) return 100.0 * (1.0 - std::exp(policy - optimum));
  return 100.0 * (policy - optimum) / optimum;
}

Artifact optimum_comparison(const OptimumOptions& options,
                            const std::function<void(const std::string&)>& progress) {
  constexpr double kSigmaHats[] = {0.1, 1.0, 10.0};
  Table::TextColumn scenario_column, policy_column, verdict_column, stop_column;
  Table::NumberColumn sigma_column, places_column, policy_value, optimum_value, gap_column,
      min_range_column, seconds_column;
  nlohmann::json runs = nlohmann::json::array();
  for (const setup::InfoCase& info_case : setup::dominance_cases()) {
    for (const double sigma_hat : kSigmaHats) {
      Scenario scenario =
          setup::team_scenario(info_case, "gvf", std::numbers::pi / 2.0, 2, std::numbers::pi / 2.0);
      scenario.sensor =
          SensorModel::from_sigma_hat(sigma_hat, setup::kStandoffM, setup::kBearingSigmaRad);
      if (progress) progress(fmt::format("optimum: {} at sigma_hat {}", info_case.name, sigma_hat));
      const OptimumResult result = optimize_trajectories(scenario, options);
      for (const OptimumStart& start : result.starts) {
        if (!start.simulated) continue;
        const double gap =
            optimum_gap_percent(options.criterion, start.policy_criterion, result.criterion_value);
        scenario_column.push_back(info_case.name);
        sigma_column.push_back(sigma_hat);
        policy_column.push_back(start.name);
        places_column.push_back(start.places_aircraft ? 1.0 : 0.0);
        policy_value.push_back(start.policy_criterion);
        optimum_value.push_back(result.criterion_value);
        gap_column.push_back(gap);
        min_range_column.push_back(start.policy_min_range_m);
        seconds_column.push_back(result.seconds);
        stop_column.push_back(result.stop_reason);
        // A flyable policy is bound by the optimum; one that places its aircraft breaks the
        // limits and is not. A flyable policy above the optimum means the optimiser fell short
        // (a local optimum, the knots), unless it may have bought the excess by coming more than
        // 0.1 m inside the standoff (the optimum may not; 1 m is worth ~0.7 % of bearing
        // information per aircraft at 300 m, nothing of the range's).
        std::string verdict = "below the optimum";
        if (start.places_aircraft) {
          verdict = "places aircraft: not bound by the optimum";
        } else if (gap < 0.0) {
          verdict = start.policy_min_range_m < scenario.policy.minimum_range_m() - 0.1
                        ? "above the optimum: came inside the standoff"
                        : "above the optimum: the optimiser fell short";
        }
        verdict_column.push_back(verdict);
      }
      runs.push_back({{"scenario", info_case.name},
                      {"sigma_hat", sigma_hat},
                      {"criterion_value", result.criterion_value},
                      {"best_start", result.starts[static_cast<std::size_t>(result.best_start)].name},
                      {"evaluations", result.evaluations},
                      {"max_violation_m", result.max_violation_m},
                      {"gradient_relative_error", result.gradient_relative_error},
                      {"stop_reason", result.stop_reason},
                      {"seconds", result.seconds}});
    }
  }
  Artifact artifact;
  artifact.name = "optimum_comparison";
  artifact.table.add("scenario", scenario_column)
      .add("sigma_hat", sigma_column)
      .add("policy", policy_column)
      .add("places_aircraft", places_column)
      .add(fmt::format("policy_{}", optimum_criterion_name(options.criterion)), policy_value)
      .add(fmt::format("optimum_{}", optimum_criterion_name(options.criterion)), optimum_value)
      .add("gap_percent", gap_column)
      .add("policy_min_range_m", min_range_column)
      .add("verdict", verdict_column)
      .add("optimizer_stop_reason", stop_column)
      .add("optimizer_seconds", seconds_column);
  nlohmann::json record = setup::moving_target_record();
  record["criterion"] = std::string(optimum_criterion_name(options.criterion));
  record["algorithm"] = options.algorithm;
  record["block_steps"] = options.block_steps;
  record["max_evaluations_per_start"] = options.max_evaluations;
  record["relative_tolerance"] = options.relative_tolerance;
  record["gap_percent"] =
      options.criterion == OptimumCriterion::log_det
          ? "100 (1 - det J_K / det J_K^opt): the share of the optimum's information the policy misses"
          : "100 (policy - optimum) / optimum: how much larger the policy's bound is";
  record["runs"] = runs;
  artifact.parameters = record;
  return artifact;
}

}  // namespace standoff::paper
