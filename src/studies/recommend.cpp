// `standoff recommend`: the sweep it needs and the ranking of its results (recommend.hpp).
#include "standoff/studies/recommend.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <tuple>

#include "standoff/error.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/policies/registry.hpp"

namespace standoff::studies {
namespace {

using json = nlohmann::json;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string tag(double value) {
  std::string text = format_value(value);
  std::replace(text.begin(), text.end(), '.', 'p');
  return text + "m";
}

bool minimise(RecommendCriterion criterion) { return criterion != RecommendCriterion::eta_hat; }

std::string criterion_column(RecommendCriterion criterion, double minimum_m,
                             const RecommendRequest& request) {
  switch (criterion) {
    case RecommendCriterion::eta_hat:
      return "final_eta_hat_ref" + tag(minimum_m);
    case RecommendCriterion::rho_max:
      return "final_rho_max_m";
    case RecommendCriterion::time_to_m:
      return "time_to_rho_max_" + tag(*request.target_m) + "_s";
  }
  return "final_rho_max_m";
}

std::string describe_value(RecommendCriterion criterion, double value, double horizon_s,
                           const RecommendRequest& request) {
  switch (criterion) {
    case RecommendCriterion::eta_hat:
      return fmt::format("eta_hat after {} s = {:.3f}", format_value(horizon_s), value);
    case RecommendCriterion::rho_max:
      return fmt::format("rho_max after {} s = {:.3g} m", format_value(horizon_s), value);
    case RecommendCriterion::time_to_m:
      return std::isinf(value)
                 ? fmt::format("rho_max never reaches {} m within {} s",
                               format_value(*request.target_m), format_value(horizon_s))
                 : fmt::format("rho_max <= {} m after {} s", format_value(*request.target_m),
                               format_value(value));
  }
  return {};
}

std::string short_value(RecommendCriterion criterion, double value) {
  if (criterion == RecommendCriterion::eta_hat) return fmt::format("{:.3f}", value);
  if (criterion == RecommendCriterion::rho_max) return fmt::format("{:.3g} m", value);
  return std::isinf(value) ? "never" : fmt::format("{} s", format_value(value));
}

}  // namespace

void RecommendRequest::validate() const {
  if (horizon_s && !(std::isfinite(*horizon_s) && *horizon_s > 0.0)) {
    throw InputError("--horizon-s", format_value(*horizon_s), "must be a time in seconds > 0");
  }
  if (criterion == RecommendCriterion::time_to_m &&
      !(target_m && std::isfinite(*target_m) && *target_m > 0.0)) {
    throw InputError("--target-m", target_m ? format_value(*target_m) : "missing",
                     "--criterion time_to_m needs the rho_max to reach, --target-m X (metres > 0)");
  }
  if (vary_points < 1 || vary_points > 50) {
    throw InputError("--vary-points", std::to_string(vary_points), "must be an integer in [1, 50]");
  }
  for (const UncertainRange& range : vary) {
    if (!(std::isfinite(range.low) && std::isfinite(range.high) && range.low <= range.high)) {
      throw InputError(
          "--vary",
          fmt::format("{}={}:{}", range.key, format_value(range.low), format_value(range.high)),
          "must be KEY=LOW:HIGH with finite LOW <= HIGH");
    }
  }
  if (policies.empty()) throw InputError("--policies", "", "name at least one policy");
  for (const std::string& policy : policies) find_policy(policy);
  for (const double factor : standoff_factors) {
    if (!(std::isfinite(factor) && factor >= 1.0)) {
      throw InputError("--standoff-factors", format_value(factor),
                       "every factor must be >= 1 (the scenario's standoff_m is the minimum)");
    }
  }
  if (separations_deg.empty() || standoff_factors.empty()) {
    throw InputError("--separations-deg", "", "give at least one separation and one standoff");
  }
}

SweepSpec recommend_spec(const nlohmann::json& scenario_tree, const std::string& source_name,
                         const RecommendRequest& request) {
  request.validate();
  const Scenario scenario = parse_scenario_json(scenario_tree, source_name);
  if (scenario.aircraft.size() != 2) {
    throw InputError("aircraft", fmt::format("{} aircraft", scenario.aircraft.size()),
                     "recommend searches the phase separation of a pair: give two [[aircraft]]");
  }
  const double minimum_m = scenario.policy.standoff_m;
  const Eigen::Vector2d offset = scenario.aircraft[0].position_m - scenario.target.position_m;
  double first_deg = std::atan2(offset.y(), offset.x()) * 180.0 / std::numbers::pi;
  first_deg = std::round(first_deg * 1e9) / 1e9;  // 90°, not 89.99999999999999°
  json base = scenario_tree;
  for (std::size_t i = 0; i < 2; ++i) {
    json& aircraft = base["aircraft"][i];
    aircraft.erase("position_m");
    aircraft.erase("heading_rad");
    aircraft["start"] = {{"on_orbit", true}, {"polar_angle_deg", first_deg + 90.0 * double(i)}};
  }
  base["policy"].erase("separation_rad");
  base["policy"]["separation_deg"] = 90.0;
  if (request.horizon_s) {
    const double steps = std::max(1.0, std::round(*request.horizon_s / scenario.time.step_s));
    base["time"]["steps"] = static_cast<long long>(steps);
  }
  json spec = json::object();
  spec["base"] = base;
  json metrics = {"final_rho_max_m", "final_eta_hat:" + format_value(minimum_m), "min_range_m"};
  if (request.criterion == RecommendCriterion::time_to_m) {
    metrics.push_back("time_to_rho_max_s:" + format_value(*request.target_m));
  }
  spec["metrics"] = metrics;
  json standoffs = json::array();
  for (const double factor : request.standoff_factors) {
    // 410 m, not 409.99999999999994 m (400 × 1.025): rounded to the micrometre.
    standoffs.push_back(std::round(minimum_m * factor * 1e6) / 1e6);
  }
  json axes = json::array({{{"key", "policy.name"}, {"values", request.policies}},
                           {{"key", "policy.standoff_m"}, {"values", standoffs}}});
  for (const UncertainRange& range : request.vary) {
    axes.push_back(
        {{"key", range.key},
         {"linspace", {range.low, range.high, range.low == range.high ? 1 : request.vary_points}}});
  }
  spec["axis"] = axes;
  json starts = json::array();
  for (const double separation : request.separations_deg) {
    double start = first_deg + separation;
    while (start > 360.0) start -= 360.0;
    starts.push_back(start);
  }
  spec["zip"] = json::array(
      {{{"axis",
         json::array({{{"key", "policy.separation_deg"}, {"values", request.separations_deg}},
                      {{"key", "aircraft[2].start.polar_angle_deg"}, {"values", starts}}})}}});
  return parse_sweep_spec_json(spec, source_name, std::nullopt);
}

Recommendation recommend(const SweepPlan& plan, std::span<const CaseResult> results,
                         double minimum_standoff_m, const RecommendRequest& request) {
  const auto axis_index = [&](const std::string& key) {
    const auto found = std::find(plan.axis_columns.begin(), plan.axis_columns.end(), key);
    if (found == plan.axis_columns.end()) throw InputError("recommend", key, "axis missing");
    return static_cast<std::size_t>(found - plan.axis_columns.begin());
  };
  const auto metric_index = [&](const std::string& name) {
    const auto found = std::find(plan.metric_columns.begin(), plan.metric_columns.end(), name);
    if (found == plan.metric_columns.end()) throw InputError("recommend", name, "metric missing");
    return static_cast<std::size_t>(found - plan.metric_columns.begin());
  };
  const std::size_t policy_axis = axis_index("policy.name");
  const std::size_t standoff_axis = axis_index("policy.standoff_m");
  const std::size_t separation_axis = axis_index("policy.separation_deg");
  const std::string column = criterion_column(request.criterion, minimum_standoff_m, request);
  const std::size_t value_metric = metric_index(column);
  const std::size_t range1 = metric_index("min_range1_m");
  const std::size_t range2 = metric_index("min_range2_m");
  const bool lower_is_better = minimise(request.criterion);
  const double horizon_s =
      plan.cases.front().scenario
          ? plan.cases.front().scenario->time.steps * plan.cases.front().scenario->time.step_s
          : 0.0;

  // Aggregate over the uncertain samples: worst (or mean) of the criterion, closest range.
  using Key = std::tuple<std::string, double, double>;  // policy, separation, standoff
  std::map<Key, Candidate> candidates;
  std::map<Key, int> samples;
  for (const CaseResult& result : results) {
    const SweepCase& sweep_case = plan.cases[result.index];
    const Key key{sweep_case.values[policy_axis].get<std::string>(),
                  sweep_case.values[separation_axis].get<double>(),
                  sweep_case.values[standoff_axis].get<double>()};
    auto [entry, fresh] = candidates.try_emplace(key);
    Candidate& candidate = entry->second;
    if (fresh) {
      candidate.policy = std::get<0>(key);
      candidate.separation_deg = std::get<1>(key);
      candidate.standoff_m = std::get<2>(key);
      candidate.flyable = !find_policy(candidate.policy).places_aircraft;
      candidate.value = request.use_mean ? 0.0 : (lower_is_better ? -kInf : kInf);
      candidate.closest_range_m = kInf;
    }
    if (result.status != CaseStatus::ok) {
      if (candidate.ok) candidate.error = result.error;
      candidate.ok = false;
      continue;
    }
    const double value = result.metrics[value_metric];
    if (request.use_mean) {
      candidate.value += value;
    } else {
      candidate.value =
          lower_is_better ? std::max(candidate.value, value) : std::min(candidate.value, value);
    }
    ++samples[key];
    candidate.closest_range_m =
        std::min({candidate.closest_range_m, result.metrics[range1], result.metrics[range2]});
  }
  std::vector<Candidate> all;
  for (auto& [key, candidate] : candidates) {
    if (request.use_mean && samples[key] > 0) candidate.value /= samples[key];
    candidate.respects_minimum = candidate.closest_range_m >= minimum_standoff_m;
    all.push_back(candidate);
  }
  const auto better = [&](double a, double b) { return lower_is_better ? a < b : a > b; };
  const auto admissible = [](const Candidate& c) {
    return c.flyable && c.ok && c.respects_minimum;
  };
  std::stable_sort(all.begin(), all.end(), [&](const Candidate& a, const Candidate& b) {
    if (admissible(a) != admissible(b)) return admissible(a);
    if (a.ok != b.ok) return a.ok;
    if (a.value != b.value) return better(a.value, b.value);
    return a.standoff_m < b.standoff_m;
  });
  Recommendation recommendation;
  recommendation.ranked = all;
  if (!all.empty() && admissible(all.front())) recommendation.best = all.front();

  // The best of each other policy (references for those that place aircraft).
  std::map<std::string, const Candidate*> best_of;
  for (const Candidate& candidate : all) {
    if (!candidate.ok) continue;
    if (candidate.flyable && !candidate.respects_minimum) continue;
    auto& slot = best_of[candidate.policy];
    if (slot == nullptr || better(candidate.value, slot->value)) slot = &candidate;
  }
  std::string uncertainty;
  if (!request.vary.empty()) {
    std::string keys;
    for (const UncertainRange& range : request.vary) {
      keys += fmt::format("{}{} in [{}, {}]", keys.empty() ? "" : ", ", range.key,
                          format_value(range.low), format_value(range.high));
    }
    uncertainty = fmt::format(" ({} over {})", request.use_mean ? "mean" : "worst case", keys);
  }
  std::string others;
  for (const auto& [policy, candidate] : best_of) {
    if (recommendation.best && policy == recommendation.best->policy) continue;
    others +=
        fmt::format("; {}{}: {} (gamma_des = {} deg, {} m)", policy,
                    candidate->flyable ? "" : " (reference, not flyable)",
                    short_value(request.criterion, candidate->value),
                    format_value(candidate->separation_deg), format_value(candidate->standoff_m));
  }
  if (recommendation.best) {
    const Candidate& best = *recommendation.best;
    recommendation.answer = fmt::format(
        "Fly {} with gamma_des = {} deg at {} m: {}{}, never inside {} m (closest {:.1f} m){}.",
        best.policy, format_value(best.separation_deg), format_value(best.standoff_m),
        describe_value(request.criterion, best.value, horizon_s, request), uncertainty,
        format_value(minimum_standoff_m), best.closest_range_m, others);
    // Which constraint binds: a smaller standoff of the same policy and γ_des that would be
    // better but is not admissible.
    const Candidate* blocked = nullptr;
    for (const Candidate& candidate : all) {
      if (candidate.policy != best.policy || candidate.separation_deg != best.separation_deg)
        continue;
      if (candidate.standoff_m >= best.standoff_m) continue;
      if (blocked == nullptr || candidate.standoff_m < blocked->standoff_m) blocked = &candidate;
    }
    const double smallest = minimum_standoff_m * *std::min_element(request.standoff_factors.begin(),
                                                                   request.standoff_factors.end());
    if (blocked != nullptr && !blocked->ok) {
      recommendation.binding = fmt::format(
          "The aircraft's limits bind: at {} m the case failed ({}), so {} m is the smallest "
          "standoff that runs.",
          format_value(blocked->standoff_m), blocked->error, format_value(best.standoff_m));
    } else if (blocked != nullptr && !blocked->respects_minimum) {
      recommendation.binding = fmt::format(
          "The standoff minimum binds: at {} m {} comes {:.2f} m inside {} m (the turn-limited "
          "loop dips inside r_des), so it flies {} m.",
          format_value(blocked->standoff_m), best.policy,
          minimum_standoff_m - blocked->closest_range_m, format_value(minimum_standoff_m),
          format_value(best.standoff_m));
    } else if (best.standoff_m == smallest) {
      recommendation.binding = fmt::format(
          "The standoff minimum binds: the smallest allowed standoff ({} m) is the best; a larger "
          "one collects less bearing information.",
          format_value(minimum_standoff_m));
    } else {
      recommendation.binding =
          "No constraint binds: a standoff above the minimum is better for this scenario.";
    }
  } else {
    recommendation.answer = fmt::format(
        "No flyable candidate stays outside {} m in every case{}; try larger standoffs "
        "(--standoff-factors) or another policy{}.",
        format_value(minimum_standoff_m), uncertainty, others);
    recommendation.binding = "The standoff minimum binds for every candidate tried.";
  }

  Table::TextColumn policy, flyable, status, error;
  Table::NumberColumn rank, separation, standoff, value, closest, respects;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Candidate& c = all[i];
    rank.push_back(static_cast<double>(i + 1));
    policy.push_back(c.policy);
    separation.push_back(c.separation_deg);
    standoff.push_back(c.standoff_m);
    flyable.emplace_back(c.flyable ? "yes" : "no (places aircraft)");
    status.emplace_back(c.ok ? "ok" : "failed");
    value.push_back(c.ok ? c.value : std::numeric_limits<double>::quiet_NaN());
    closest.push_back(c.ok ? c.closest_range_m : std::numeric_limits<double>::quiet_NaN());
    respects.push_back(c.respects_minimum ? 1.0 : 0.0);
    error.push_back(c.error);
  }
  const std::string value_name = fmt::format("{}_{}", request.use_mean ? "mean" : "worst", column);
  recommendation.table.add("rank", rank)
      .add("policy", policy)
      .add("separation_deg", separation)
      .add("standoff_m", standoff)
      .add("flyable", flyable)
      .add("status", status)
      .add(value_name, value)
      .add("closest_range_m", closest)
      .add("respects_minimum", respects)
      .add("error", error);

  json record;
  record["answer"] = recommendation.answer;
  record["binding"] = recommendation.binding;
  record["criterion"] = {{"name", column},
                         {"aggregate", request.use_mean ? "mean" : "worst"},
                         {"better", lower_is_better ? "lower" : "higher"},
                         {"horizon_s", horizon_s}};
  if (request.target_m) record["criterion"]["target_m"] = *request.target_m;
  record["minimum_standoff_m"] = minimum_standoff_m;
  record["vary"] = json::array();
  for (const UncertainRange& range : request.vary) {
    record["vary"].push_back({{"key", range.key},
                              {"low", range.low},
                              {"high", range.high},
                              {"points", request.vary_points}});
  }
  const auto candidate_json = [&](const Candidate& c) {
    return json{{"policy", c.policy},
                {"separation_deg", c.separation_deg},
                {"standoff_m", c.standoff_m},
                {"flyable", c.flyable},
                {"value", std::isfinite(c.value) ? json(c.value) : json(format_value(c.value))},
                {"closest_range_m", c.closest_range_m}};
  };
  record["recommended"] = recommendation.best ? candidate_json(*recommendation.best) : json();
  record["best_per_policy"] = json::object();
  for (const auto& [name, candidate] : best_of)
    record["best_per_policy"][name] = candidate_json(*candidate);
  recommendation.record = record;
  return recommendation;
}

}  // namespace standoff::studies
