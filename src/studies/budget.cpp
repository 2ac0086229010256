// The error budget of a scenario (budget.hpp, docs/error-budget.md).
#include "standoff/studies/budget.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "standoff/error.hpp"
#include "standoff/information/circular_error.hpp"
#include "standoff/information/history.hpp"
#include "standoff/sensing/channels.hpp"

namespace standoff {

namespace {

std::string sigma_text(const MeasurementChannel& channel, double sigma) {
  if (channel.unit() == "rad") return fmt::format("{:.3g}°", sigma * 180.0 / std::numbers::pi);
  return fmt::format("{:.3g} {}", sigma, channel.unit());
}

std::string navigation_text(const std::vector<NavigationError>& navigation) {
  // One description when every aircraft has the same error (the usual case), else "per aircraft".
  bool same = true;
  for (const NavigationError& error : navigation) {
    same = same && error.horizontal_sigma_m == navigation.front().horizontal_sigma_m &&
           error.vertical_sigma_m == navigation.front().vertical_sigma_m &&
           error.correlation_time_s == navigation.front().correlation_time_s;
  }
  if (!same) return "+ navigation errors (per aircraft, as given)";
  const NavigationError& error = navigation.front();
  return fmt::format("+ navigation {:.3g} m horizontal / {:.3g} m vertical{}",
                     error.horizontal_sigma_m, error.vertical_sigma_m,
                     std::isfinite(error.correlation_time_s)
                         ? fmt::format(" (Gauss-Markov, tau {:.3g} s)", error.correlation_time_s)
                         : std::string(" (constant)"));
}

BudgetEntry evaluate(const Scenario& scenario, const SensingGeometry& geometry, std::string source,
                     std::string description, const NuisanceModel& nuisance) {
  BudgetEntry entry;
  entry.source = std::move(source);
  entry.description = std::move(description);
  entry.nuisance = nuisance;
  const InformationHistory history =
      information_history(geometry, scenario.sensor, scenario.information_options(),
                          scenario.policy.standoff_m, nuisance);
  const int last = history.epochs() - 1;
  Criteria& criteria = entry.criteria;
  criteria.rho_max_m = criteria.e_position_m = history.rho_max_m(last);
  criteria.a_position_m2 = history.a_position_m2(last);
  criteria.a_velocity_m2ps2 = history.a_velocity_m2ps2(last);
  criteria.e_velocity_mps = history.e_velocity_mps(last);
  criteria.has_velocity = history.has_velocity;
  criteria.singular = history.singular(last);
  criteria.log_det = history.log_det(last);
  Eigen::Matrix2d covariance;
  covariance << history.position_covariance_m2(last, 0), history.position_covariance_m2(last, 1),
      history.position_covariance_m2(last, 1), history.position_covariance_m2(last, 2);
  entry.sqrt_trace_m = std::sqrt(criteria.a_position_m2);
  entry.cep50_m = circular_error_probable_m(covariance);
  entry.cep95_m = circular_error_radius_m(covariance, 0.95);
  return entry;
}

}  // namespace

ErrorBudget error_budget(const Scenario& scenario, const Trajectory& trajectory) {
  scenario.validate();
  const SensingGeometry geometry = trajectory.sensing_geometry();
  ErrorBudget budget;
  budget.horizon_s = geometry.epochs() * scenario.time.step_s;
  if (geometry.epochs() == 0) {
    throw InputError("time.steps", "0", "must be >= 1 for an error budget (no epoch is measured)");
  }
  const NuisanceModel& given = scenario.nuisance;
  budget.entries.push_back(evaluate(scenario, geometry, "noise_only", "measurement noise only", {}));
  int sources = 0;
  for (const MeasurementChannel* channel : measurement_channels()) {
    const std::size_t c = static_cast<std::size_t>(channel->channel());
    if (!(given.bias_sigma[c] > 0.0) || !std::isfinite(channel->sigma(scenario.sensor))) continue;
    NuisanceModel only;
    only.bias_sigma[c] = given.bias_sigma[c];
    budget.entries.push_back(evaluate(
        scenario, geometry, fmt::format("{}_bias", channel->name()),
        fmt::format("+ {} bias {} per aircraft", channel->name(),
                    sigma_text(*channel, given.bias_sigma[c])),
        only));
    ++sources;
  }
  NuisanceModel navigation;
  navigation.navigation = given.navigation;
  if (!navigation.empty()) {
    budget.entries.push_back(evaluate(scenario, geometry, "navigation",
                                      navigation_text(given.navigation), navigation));
    ++sources;
  }
  if (sources > 0) {
    budget.entries.push_back(
        evaluate(scenario, geometry, "all", "all error sources together", given));
  }
  return budget;
}

ErrorBudget error_budget(const Scenario& scenario) {
  return error_budget(scenario, simulate(scenario));
}

Table budget_table(const ErrorBudget& budget) {
  Table::TextColumn source, description;
  Table::NumberColumn rho, root_trace, cep50, cep95, ratio, velocity;
  const double reference = budget.entries.front().criteria.rho_max_m;
  for (const BudgetEntry& entry : budget.entries) {
    source.push_back(entry.source);
    description.push_back(entry.description);
    rho.push_back(entry.criteria.rho_max_m);
    root_trace.push_back(entry.sqrt_trace_m);
    cep50.push_back(entry.cep50_m);
    cep95.push_back(entry.cep95_m);
    ratio.push_back(entry.criteria.rho_max_m / reference);
    velocity.push_back(entry.criteria.e_velocity_mps);
  }
  Table table;
  table.add("source", source)
      .add("description", description)
      .add("rho_max_m", rho)
      .add("sqrt_trace_m", root_trace)
      .add("cep50_m", cep50)
      .add("cep95_m", cep95)
      .add("rho_max_ratio", ratio);
  if (budget.entries.front().criteria.has_velocity) table.add("e_velocity_mps", velocity);
  return table;
}

}  // namespace standoff
