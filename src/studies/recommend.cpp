// `standoff recommend`: the sweep it needs and the ranking of its results (recommend.hpp).
#include "standoff/studies/recommend.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include "standoff/error.hpp"
#include "standoff/flight_cost.hpp"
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

// " with gamma_des = X deg" for a candidate that keeps a separation, "" for one that finds its own.
std::string with_separation(const Candidate& candidate) {
  return candidate.uses_separation
             ? fmt::format(" with gamma_des = {} deg", format_value(candidate.separation_deg))
             : std::string();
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
  if (!(std::isfinite(tolerance) && tolerance >= 0.0 && tolerance < 1.0)) {
    throw InputError("--tolerance", format_value(tolerance),
                     "must be a fraction in [0, 1), e.g. 0.02 for 2 %");
  }
  if (!(min_measured_fraction >= 0.0 && min_measured_fraction <= 1.0)) {  // NaN fails too
    throw InputError("--min-measured-fraction", format_value(min_measured_fraction),
                     "must be a fraction in [0, 1], e.g. 0.95 (every aircraft has the target in "
                     "view at 95 % of the epochs or more); 0 turns the check off");
  }
  if (max_mean_power_w && !(std::isfinite(*max_mean_power_w) && *max_mean_power_w > 0.0)) {
    throw InputError("--max-mean-power-w", format_value(*max_mean_power_w),
                     "must be a power in watts > 0 (the largest mean electrical power any "
                     "aircraft may draw)");
  }
  if (separations_deg.empty() || standoff_factors.empty()) {
    throw InputError("--separations-deg", "", "give at least one separation and one standoff");
  }
}

namespace {

// The sweep's base: the user's tree with both aircraft started on the orbit (aircraft 1 at its
// own polar angle, aircraft 2 90° ahead), the user's minimum kept as policy.minimum_standoff_m,
// and the horizon applied. `first_deg` is aircraft 1's polar angle.
struct RecommendBase {
  json tree;
  double first_deg = 0.0;
  double minimum_m = 0.0;
  bool has_power = false;  // every aircraft has a power model
};

bool every_aircraft_has_power(const Scenario& scenario) {
  return std::all_of(scenario.aircraft.begin(), scenario.aircraft.end(),
                     [](const AircraftSpec& spec) { return spec.power.has_value(); });
}

// --max-mean-power-w needs a power model on every aircraft, and at least what level flight at
// the least-power airspeed within the limits needs: no run can average less (turning and
// speeding up only add power), so a smaller cap would exclude every candidate.
void check_power_cap(const Scenario& scenario, const RecommendRequest& request) {
  if (!request.max_mean_power_w) return;
  const double cap = *request.max_mean_power_w;
  for (std::size_t i = 0; i < scenario.aircraft.size(); ++i) {
    const AircraftSpec& spec = scenario.aircraft[i];
    if (!spec.power) {
      throw InputError("--max-mean-power-w", format_value(cap),
                       fmt::format("needs a power model on every aircraft, and aircraft[{}] has "
                                   "none: add [[aircraft]] power = {{ mass_kg, wing_area_m2, cd0, "
                                   "oswald_efficiency, aspect_ratio, air_density_kgpm3, "
                                   "propulsive_efficiency }} (docs/scenario-files.md)",
                                   i + 1));
    }
    const LevelFlightMinimum least = least_level_flight_power(*spec.power, spec.limits);
    if (cap < least.electrical_power_w) {
      throw InputError(
          "--max-mean-power-w", format_value(cap),
          fmt::format("below what level flight needs: aircraft[{}] draws at least {:.4g} W "
                      "(straight and level at {} m/s, its least-power airspeed within "
                      "speed_limits_mps = [{}, {}]), so no candidate could meet it",
                      i + 1, least.electrical_power_w, format_value(least.speed_mps),
                      format_value(spec.limits.min_speed_mps),
                      format_value(spec.limits.max_speed_mps)));
    }
  }
}

RecommendBase recommend_base(const json& scenario_tree, const std::string& source_name,
                             const RecommendRequest& request) {
  request.validate();
  const Scenario scenario = parse_scenario_json(scenario_tree, source_name);
  if (scenario.aircraft.size() != 2) {
    throw InputError("aircraft", fmt::format("{} aircraft", scenario.aircraft.size()),
                     "recommend searches the phase separation of a pair: give two [[aircraft]]");
  }
  check_power_cap(scenario, request);
  RecommendBase base;
  base.has_power = every_aircraft_has_power(scenario);
  base.minimum_m = scenario.policy.minimum_range_m();
  const Eigen::Vector2d offset = scenario.aircraft[0].position_m - scenario.target.position_m;
  base.first_deg = std::atan2(offset.y(), offset.x()) * 180.0 / std::numbers::pi;
  base.first_deg = std::round(base.first_deg * 1e9) / 1e9;  // 90°, not 89.99999999999999°
  base.tree = scenario_tree;
  for (std::size_t i = 0; i < 2; ++i) {
    json& aircraft = base.tree["aircraft"][i];
    aircraft.erase("position_m");
    aircraft.erase("heading_rad");
    aircraft["start"] = {{"on_orbit", true},
                         {"polar_angle_deg", base.first_deg + 90.0 * double(i)}};
  }
  base.tree["policy"].erase("separation_rad");
  base.tree["policy"]["separation_deg"] = 90.0;
  base.tree["policy"]["minimum_standoff_m"] = base.minimum_m;
  if (request.horizon_s) {
    const double steps = std::max(1.0, std::round(*request.horizon_s / scenario.time.step_s));
    base.tree["time"]["steps"] = static_cast<long long>(steps);
  }
  return base;
}

// Aircraft 2's start γ_des ahead of aircraft 1, in (−360, 360].
double second_start_deg(double first_deg, double separation_deg) {
  double start = first_deg + separation_deg;
  while (start > 360.0) start -= 360.0;
  return start;
}

// The period of a direction key (its last name), or 0 for a key that is not periodic.
double period_of(const std::string& key) {
  const auto ends_with = [&](std::string_view suffix) {
    return key.size() >= suffix.size() &&
           key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  for (const std::string_view name : {"from_deg", "course_deg", "polar_angle_deg"}) {
    if (ends_with(name)) return 360.0;
  }
  if (ends_with("heading_rad")) return 2.0 * std::numbers::pi;
  return 0.0;
}

// --vary KEY=LOW:HIGH as the user typed it.
std::string vary_text(const UncertainRange& range) {
  return fmt::format("{}={}:{}", range.key, format_value(range.low), format_value(range.high));
}

// A key --vary cannot vary is refused up front: one that holds a vector or a table in the
// scenario, or whose ends do not give a valid scenario (an unknown key, a value out of range).
void check_uncertain_key(const json& base, const std::string& source_name,
                         const UncertainRange& range) {
  const json* node = &base;
  std::string path;
  for (std::size_t begin = 0; node != nullptr && begin <= range.key.size();) {
    const std::size_t dot = std::min(range.key.find('.', begin), range.key.size());
    const std::string name = range.key.substr(begin, dot - begin);
    path += (path.empty() ? "" : ".") + name;
    const auto found = node->is_object() ? node->find(name) : node->end();
    node = (node->is_object() && found != node->end()) ? &*found : nullptr;
    begin = dot + 1;
  }
  // The scenario keys that hold a vector or a table, whether or not this scenario gives them.
  const std::string last = range.key.substr(range.key.find_last_of('.') + 1);
  const bool vector_key =
      last == "position_m" || last == "velocity_mps" || last == "speed_limits_mps" ||
      last == "field_of_regard_deg" || last == "field_of_regard_rad" || last == "start";
  if (vector_key || (node != nullptr && (node->is_array() || node->is_object()))) {
    std::string hint;
    if (range.key == "target.velocity_mps") {
      hint = "; vary target.speed_mps (keeps the course) or target.course_deg";
    } else if (range.key == "wind.velocity_mps") {
      hint = "; vary wind.speed_mps or wind.from_deg";
    }
    throw InputError("--vary", vary_text(range),
                     fmt::format("{} holds {}, not a number; --vary takes a key "
                                 "holding one number (target.speed_mps, wind.from_deg, "
                                 "sensor.bearing_sigma_deg, ...){}",
                                 range.key,
                                 (node != nullptr && node->is_object()) || last == "start"
                                     ? "a table"
                                     : "an array",
                                 hint));
  }
  for (const double end : {range.low, range.high}) {
    json tree = base;
    set_key(tree, range.key, end, "--vary");
    try {
      parse_scenario_json(tree, source_name);
    } catch (const Error& error) {
      throw InputError("--vary", vary_text(range),
                       fmt::format("at {} = {} the scenario is not valid: {}", range.key,
                                   format_value(end), error.what()));
    }
  }
}

}  // namespace

UncertainRange parse_vary(const std::string& text) {
  const auto equals = text.find('=');
  const auto colon = text.find(':', equals == std::string::npos ? 0 : equals);
  const auto fail = [&]() {
    throw InputError("--vary", text,
                     "must be KEY=LOW:HIGH, e.g. target.speed_mps=0:12 or wind.from_deg=0:360");
  };
  if (equals == std::string::npos || colon == std::string::npos || equals == 0) fail();
  UncertainRange range;
  range.key = text.substr(0, equals);
  try {
    std::size_t used = 0;
    const std::string low = text.substr(equals + 1, colon - equals - 1);
    const std::string high = text.substr(colon + 1);
    range.low = std::stod(low, &used);
    if (used != low.size()) fail();
    range.high = std::stod(high, &used);
    if (used != high.size()) fail();
  } catch (const std::logic_error&) {
    fail();
  }
  return range;
}

std::vector<double> uncertain_values(const UncertainRange& range, int points) {
  if (range.low == range.high || points == 1) return {range.low};
  const double period = period_of(range.key);
  const double span = range.high - range.low;
  const bool whole_turn = period > 0.0 && std::abs(span - period) <= 1e-9 * period;
  if (period > 0.0 && span > period && !whole_turn) {
    throw InputError("--vary", vary_text(range),
                     fmt::format("{} is a direction: a range spans at most one turn ({})",
                                 range.key, format_value(period)));
  }
  std::vector<double> values;
  // A whole turn: n points without the end (0:360 with 3 points is 0, 120, 240).
  const int intervals = whole_turn ? points : points - 1;
  for (int i = 0; i < points; ++i) {
    values.push_back(i == 0 ? range.low
                     : (!whole_turn && i + 1 == points)
                         ? range.high
                         : range.low + span * double(i) / double(intervals));
  }
  return values;
}

SweepSpec recommend_spec(const nlohmann::json& scenario_tree, const std::string& source_name,
                         const RecommendRequest& request) {
  const RecommendBase base = recommend_base(scenario_tree, source_name, request);
  for (const UncertainRange& range : request.vary) {
    check_uncertain_key(base.tree, source_name, range);
  }
  json spec = json::object();
  spec["base"] = base.tree;
  json metrics = {"final_rho_max_m", "final_eta_hat:" + format_value(base.minimum_m),
                  "min_range_m", "measured_fraction"};
  if (request.criterion == RecommendCriterion::time_to_m) {
    metrics.push_back("time_to_rho_max_s:" + format_value(*request.target_m));
  }
  // The cost of flying, when the aircraft have power models (else the sweep is as before).
  if (base.has_power) {
    metrics.push_back("energy_j");
    metrics.push_back("mean_power_w");
  }
  spec["metrics"] = metrics;
  json standoffs = json::array();
  for (const double factor : request.standoff_factors) {
    // 410 m, not 409.99999999999994 m (400 × 1.025): rounded to the micrometre.
    standoffs.push_back(std::round(base.minimum_m * factor * 1e6) / 1e6);
  }
  // (policy, γ_des, start) together: every γ_des for a policy that keeps one, a single 90°
  // start for one that finds its own (info), so that it is flown and ranked once.
  json names = json::array(), separations = json::array(), starts = json::array();
  for (const std::string& policy : request.policies) {
    const bool keeps = find_policy(policy).uses_separation;
    for (const double separation : keeps ? request.separations_deg : std::vector<double>{90.0}) {
      names.push_back(policy);
      separations.push_back(separation);
      starts.push_back(second_start_deg(base.first_deg, separation));
    }
  }
  json axes = json::array({{{"key", "policy.standoff_m"}, {"values", standoffs}}});
  for (const UncertainRange& range : request.vary) {
    axes.push_back({{"key", range.key}, {"values", uncertain_values(range, request.vary_points)}});
  }
  spec["axis"] = axes;
  const json candidates = json::array({{{"key", "policy.name"}, {"values", names}},
                                       {{"key", "policy.separation_deg"}, {"values", separations}},
                                       {{"key", "aircraft[2].start.polar_angle_deg"},
                                        {"values", starts}}});
  if (names.size() == 1) {
    // A zip group needs two values or more; one candidate is three plain axes.
    for (const json& axis : candidates) spec["axis"].push_back(axis);
  } else {
    spec["zip"] = json::array({{{"axis", candidates}}});
  }
  return parse_sweep_spec_json(spec, source_name, std::nullopt);
}

nlohmann::json candidate_scenario_tree(const nlohmann::json& scenario_tree,
                                       const std::string& source_name,
                                       const RecommendRequest& request, const Candidate& candidate) {
  const RecommendBase base = recommend_base(scenario_tree, source_name, request);
  json tree = base.tree;
  set_key(tree, "policy.standoff_m", candidate.standoff_m, "recommend");
  set_key(tree, "policy.name", candidate.policy, "recommend");
  set_key(tree, "policy.separation_deg", candidate.separation_deg, "recommend");
  set_key(tree, "aircraft[2].start.polar_angle_deg",
          second_start_deg(base.first_deg, candidate.separation_deg), "recommend");
  if (!candidate.uses_separation) tree["policy"].erase("separation_deg");  // it finds its own
  if (!(candidate.standoff_m > base.minimum_m)) tree["policy"].erase("minimum_standoff_m");
  return tree;
}

RecommendRun run_recommend(const nlohmann::json& scenario_tree, const std::string& source_name,
                           const RecommendRequest& request, int threads) {
  RecommendRun run;
  run.plan = plan_sweep(recommend_spec(scenario_tree, source_name, request));
  std::vector<std::size_t> pending(run.plan.cases.size());
  for (std::size_t i = 0; i < pending.size(); ++i) pending[i] = i;
  SweepOptions options;
  options.threads = threads;
  options.on_results = [&](std::vector<CaseResult>&& batch) {
    for (CaseResult& result : batch) run.results.push_back(std::move(result));
  };
  execute_sweep(run.plan, pending, options);
  std::sort(run.results.begin(), run.results.end(),
            [](const CaseResult& a, const CaseResult& b) { return a.index < b.index; });
  const double minimum_m = parse_scenario_json(scenario_tree, source_name).policy.minimum_range_m();
  run.recommendation = recommend(run.plan, run.results, minimum_m, request);
  return run;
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
  const std::size_t seen1 = metric_index("measured_fraction1");
  const std::size_t seen2 = metric_index("measured_fraction2");
  const bool lower_is_better = minimise(request.criterion);
  // The cost of flying: present when recommend_spec found power models on both aircraft.
  const auto has_column = [&](const std::string& name) {
    return std::find(plan.metric_columns.begin(), plan.metric_columns.end(), name) !=
           plan.metric_columns.end();
  };
  const bool has_power = has_column("energy1_j") && has_column("energy2_j");
  const std::size_t energy1 = has_power ? metric_index("energy1_j") : 0;
  const std::size_t energy2 = has_power ? metric_index("energy2_j") : 0;
  const std::size_t power1 = has_power ? metric_index("mean_power1_w") : 0;
  const std::size_t power2 = has_power ? metric_index("mean_power2_w") : 0;
  const double horizon_s =
      plan.cases.front().scenario
          ? plan.cases.front().scenario->time.steps * plan.cases.front().scenario->time.step_s
          : 0.0;

  // Aggregate over the uncertain samples: worst (or mean) of the criterion, closest range.
  using Key = std::tuple<std::string, double, double>;  // policy, separation, standoff
  std::map<Key, Candidate> candidates;
  std::map<Key, int> samples;
  std::size_t failed_cases = 0;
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
      candidate.uses_separation = find_policy(candidate.policy).uses_separation;
      candidate.value = request.use_mean ? 0.0 : (lower_is_better ? -kInf : kInf);
      candidate.closest_range_m = kInf;
      if (has_power) {
        candidate.energy_j = request.use_mean ? 0.0 : -kInf;
        candidate.max_mean_power_w = -kInf;
      }
    }
    if (result.status != CaseStatus::ok) {
      ++failed_cases;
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
    if (has_power) {
      // The team's energy: worst case = the most, or the mean, over the uncertainty.
      const double energy = result.metrics[energy1] + result.metrics[energy2];
      candidate.energy_j = request.use_mean ? candidate.energy_j + energy
                                            : std::max(candidate.energy_j, energy);
      candidate.max_mean_power_w = std::max(
          {candidate.max_mean_power_w, result.metrics[power1], result.metrics[power2]});
    }
    candidate.closest_range_m =
        std::min({candidate.closest_range_m, result.metrics[range1], result.metrics[range2]});
    candidate.measured_fraction =
        std::min({candidate.measured_fraction, result.metrics[seen1], result.metrics[seen2]});
  }
  std::vector<Candidate> all;
  for (auto& [key, candidate] : candidates) {
    if (request.use_mean && samples[key] > 0) {
      candidate.value /= samples[key];
      if (has_power) candidate.energy_j /= samples[key];
    }
    candidate.within_power = !(request.max_mean_power_w && has_power && candidate.ok &&
                               candidate.max_mean_power_w > *request.max_mean_power_w);
    candidate.respects_minimum =
        candidate.ok && !comes_inside_standoff(candidate.closest_range_m, minimum_standoff_m);
    candidate.sees_target =
        candidate.ok && candidate.measured_fraction >= request.min_measured_fraction;
    all.push_back(candidate);
  }
  const auto better = [&](double a, double b) { return lower_is_better ? a < b : a > b; };
  const auto admissible = [](const Candidate& c) {
    return c.flyable && c.ok && c.respects_minimum && c.sees_target && c.within_power;
  };
  const std::string visibility_limit =
      fmt::format("--min-measured-fraction {}", format_value(request.min_measured_fraction));
  std::stable_sort(all.begin(), all.end(), [&](const Candidate& a, const Candidate& b) {
    if (admissible(a) != admissible(b)) return admissible(a);
    if (a.ok != b.ok) return a.ok;
    if (a.value != b.value) return better(a.value, b.value);
    return a.standoff_m < b.standoff_m;
  });
  Recommendation recommendation;
  recommendation.cases = results.size();
  recommendation.failed_cases = failed_cases;
  if (!all.empty() && admissible(all.front())) {
    // Within the tolerance of the best: |value − best| ≤ tolerance·|best| (an infinite best, a
    // time never reached, ties only with infinity).
    const double best_value = all.front().value;
    for (Candidate& candidate : all) {
      if (!admissible(candidate)) continue;
      candidate.within_tolerance =
          std::isinf(best_value)
              ? candidate.value == best_value
              : std::abs(candidate.value - best_value) <= request.tolerance * std::abs(best_value);
    }
    recommendation.best = all.front();
  }
  // The trade-off: among the admissible candidates, those no other admissible candidate matches
  // or beats in both the criterion and the team's energy while beating it in one.
  if (has_power) {
    for (Candidate& candidate : all) {
      if (!admissible(candidate)) continue;
      candidate.pareto = std::none_of(all.begin(), all.end(), [&](const Candidate& other) {
        if (&other == &candidate || !admissible(other)) return false;
        const bool no_worse = !better(candidate.value, other.value) &&
                              other.energy_j <= candidate.energy_j;
        return no_worse && (better(other.value, candidate.value) ||
                            other.energy_j < candidate.energy_j);
      });
    }
    if (recommendation.best) recommendation.best->pareto = all.front().pareto;
  }
  recommendation.has_power = has_power;
  recommendation.ranked = all;

  // The best of each other policy (references for those that place aircraft).
  std::map<std::string, const Candidate*> best_of;
  for (const Candidate& candidate : all) {
    if (!candidate.ok) continue;
    if (candidate.flyable &&
        !(candidate.respects_minimum && candidate.sees_target && candidate.within_power))
      continue;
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
    others += fmt::format("; {}{}: {} ({}{} m)", policy,
                          candidate->flyable ? "" : " (reference, not flyable)",
                          short_value(request.criterion, candidate->value),
                          candidate->uses_separation
                              ? fmt::format("gamma_des = {} deg, ",
                                            format_value(candidate->separation_deg))
                              : std::string(),
                          format_value(candidate->standoff_m));
  }
  if (recommendation.best) {
    const Candidate& best = *recommendation.best;
    recommendation.answer = fmt::format(
        "Fly {}{} at {} m: {}{}, never inside {} m (closest {:.1f} m){}.", best.policy,
        best.uses_separation
            ? fmt::format(" with gamma_des = {} deg", format_value(best.separation_deg))
            : std::string(" (it finds its own separation; both aircraft start 90 deg apart)"),
        format_value(best.standoff_m),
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
    // Visibility binds when a flyable candidate outside the minimum would be better but an
    // aircraft of it loses the target too often: the best of those, named.
    const Candidate* hidden = nullptr;
    for (const Candidate& candidate : all) {
      if (!(candidate.flyable && candidate.ok && candidate.respects_minimum) ||
          candidate.sees_target || !better(candidate.value, best.value))
        continue;
      if (hidden == nullptr || better(candidate.value, hidden->value)) hidden = &candidate;
    }
    // The power cap binds when a candidate that meets every other constraint would be better
    // but an aircraft of it draws more than --max-mean-power-w on average.
    const Candidate* hungry = nullptr;
    for (const Candidate& candidate : all) {
      if (!(candidate.flyable && candidate.ok && candidate.respects_minimum &&
            candidate.sees_target) ||
          candidate.within_power || !better(candidate.value, best.value))
        continue;
      if (hungry == nullptr || better(candidate.value, hungry->value)) hungry = &candidate;
    }
    if (hidden == nullptr && hungry != nullptr) {
      recommendation.binding = fmt::format(
          "The power cap binds: {}{} at {} m would give {}, but an aircraft of it draws {:.4g} W "
          "on average (above --max-mean-power-w {} W), so it is not recommended.",
          hungry->policy,
          with_separation(*hungry),
          format_value(hungry->standoff_m), short_value(request.criterion, hungry->value),
          hungry->max_mean_power_w, format_value(*request.max_mean_power_w));
    } else if (hidden != nullptr) {
      recommendation.binding = fmt::format(
          "Visibility binds: {}{} at {} m would give {}, but an aircraft has the target in view "
          "at only {:.3g} % of the epochs (below {}: the sensor's max range or field of regard "
          "hides it), so it is not recommended.",
          hidden->policy,
          with_separation(*hidden),
          format_value(hidden->standoff_m), short_value(request.criterion, hidden->value),
          100.0 * hidden->measured_fraction, visibility_limit);
    } else if (blocked != nullptr && !blocked->ok) {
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
          "The standoff minimum binds: the smallest standoff tried ({} m) is the best; a larger "
          "one collects less bearing information.",
          format_value(smallest));
    } else {
      recommendation.binding =
          "No constraint binds: a standoff above the minimum is better for this scenario.";
    }
    // How flat the ranking is: the candidates within the tolerance, by policy and standoff.
    std::map<std::pair<std::string, double>, std::vector<double>> flat;
    std::size_t within = 0;
    for (const Candidate& candidate : all) {
      if (!candidate.within_tolerance) continue;
      ++within;
      flat[{candidate.policy, candidate.standoff_m}].push_back(candidate.separation_deg);
    }
    std::string groups;
    for (auto& [where, separations] : flat) {
      std::sort(separations.begin(), separations.end());
      const bool keeps = find_policy(where.first).uses_separation;
      std::string angles;
      if (keeps && separations.size() == 1) {
        angles = fmt::format(" at gamma_des {} deg", format_value(separations.front()));
      } else if (keeps) {
        angles = fmt::format(" at gamma_des {}-{} deg ({} values)",
                             format_value(separations.front()), format_value(separations.back()),
                             separations.size());
      }
      groups += fmt::format("{}{} {} m{}", groups.empty() ? "" : "; ", where.first,
                            format_value(where.second), angles);
    }
    const std::string percent = format_value(request.tolerance * 100.0);
    recommendation.flatness =
        within <= 1
            ? fmt::format("No other candidate is within {} % of the best.", percent)
            : fmt::format("{} candidates are within {} % of the best ({}): the ranking is flat "
                          "there, so pick among them by other concerns (--tolerance sets the "
                          "band).",
                          within, percent, groups);
  } else if (const bool any_ran = std::any_of(all.begin(), all.end(),
                                               [](const Candidate& c) { return c.ok; });
             any_ran && std::none_of(all.begin(), all.end(), [](const Candidate& c) {
               return c.ok && c.sees_target;  // references too: they fly the same sensor
             })) {
    // A blind sensor: nothing else about the ranking matters, one line says so.
    double best_seen = 0.0;
    for (const Candidate& candidate : all) {
      if (candidate.ok) best_seen = std::max(best_seen, candidate.measured_fraction);
    }
    recommendation.nothing_sees_target = true;
    // Over terrain the ground may be what hides it (occluded{i} of a simulate run says when).
    const bool terrain = plan.spec.base.is_object() && plan.spec.base.contains("terrain");
    recommendation.answer = fmt::format(
        "No candidate sees the target: in the best of them an aircraft has it in view at only "
        "{:.3g} % of the epochs (below {}); check sensor.max_range_m (slant range) and "
        "sensor.field_of_regard_deg against the standoffs tried{}, or lower {}.",
        100.0 * best_seen, visibility_limit,
        terrain ? ", and the terrain between the orbits and the target (occluded{i} in a "
                  "simulate run's trajectory.csv)"
                : "",
        "--min-measured-fraction");
    recommendation.binding = "Visibility binds for every candidate tried.";
  } else if (const Candidate* least = [&]() -> const Candidate* {
               // Everything else fits but the power cap: the least hungry of those.
               const Candidate* found = nullptr;
               for (const Candidate& c : all) {
                 if (!(c.flyable && c.ok && c.respects_minimum && c.sees_target) || c.within_power)
                   continue;
                 if (found == nullptr || c.max_mean_power_w < found->max_mean_power_w) found = &c;
               }
               return found;
             }();
             least != nullptr) {
    recommendation.answer = fmt::format(
        "No candidate stays under --max-mean-power-w {} W: the least hungry one that meets the "
        "other constraints, {}{} at {} m, draws {:.4g} W on average in an aircraft; raise the "
        "cap or try other policies or standoffs.",
        format_value(*request.max_mean_power_w), least->policy,
        with_separation(*least),
        format_value(least->standoff_m), least->max_mean_power_w);
    recommendation.binding = "The power cap binds for every candidate that meets the others.";
  } else if (failed_cases == results.size() && !results.empty()) {
    // Nothing ran: the reason, not advice about standoffs.
    const Candidate* first = nullptr;
    for (const Candidate& candidate : all) {
      if (!candidate.ok) {
        first = &candidate;
        break;
      }
    }
    recommendation.answer =
        fmt::format("No case ran: all {} cases failed; the first: {}", results.size(),
                    first != nullptr ? first->error : std::string("(no message)"));
    recommendation.binding = "No constraint can be judged: nothing ran.";
  } else {
    // Those that stay outside may all lose the target: then both constraints bind, and the
    // answer must not send the designer to larger standoffs alone.
    const auto hidden = std::count_if(all.begin(), all.end(), [](const Candidate& c) {
      return c.flyable && c.ok && c.respects_minimum && !c.sees_target;
    });
    recommendation.answer = fmt::format(
        "No flyable candidate stays outside {} m in every case{}{}; try larger standoffs "
        "(--standoff-factors) or another policy{}{}.",
        format_value(minimum_standoff_m),
        hidden > 0 ? fmt::format(" and sees the target ({} that stay outside have it in view at "
                                 "fewer than {})",
                                 hidden, visibility_limit)
                   : std::string(),
        uncertainty, others,
        failed_cases > 0 ? fmt::format(" ({} of {} cases failed; see the error column of "
                                       "recommendation.csv)",
                                       failed_cases, results.size())
                         : std::string());
    recommendation.binding = hidden > 0
                                 ? "The standoff minimum and visibility bind for every candidate "
                                   "tried."
                                 : "The standoff minimum binds for every candidate tried.";
  }

  Table::TextColumn policy, flyable, status, error;
  Table::NumberColumn rank, separation, standoff, value, closest, respects, within, seen, sees;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Candidate& c = all[i];
    rank.push_back(static_cast<double>(i + 1));
    policy.push_back(c.policy);
    // A policy that finds its own separation has none to report (its start is 90° apart).
    separation.push_back(c.uses_separation ? c.separation_deg
                                           : std::numeric_limits<double>::quiet_NaN());
    standoff.push_back(c.standoff_m);
    flyable.emplace_back(c.flyable ? "yes" : "no (places aircraft)");
    status.emplace_back(c.ok ? "ok" : "failed");
    value.push_back(c.ok ? c.value : std::numeric_limits<double>::quiet_NaN());
    closest.push_back(c.ok ? c.closest_range_m : std::numeric_limits<double>::quiet_NaN());
    respects.push_back(c.respects_minimum ? 1.0 : 0.0);
    seen.push_back(c.ok ? c.measured_fraction : std::numeric_limits<double>::quiet_NaN());
    sees.push_back(c.sees_target ? 1.0 : 0.0);
    within.push_back(c.within_tolerance ? 1.0 : 0.0);
    error.push_back(c.error);
  }
  // The trade-off's columns, only with power models (a table without them is as before).
  Table::NumberColumn energy, power, within_power, pareto;
  for (const Candidate& c : all) {
    energy.push_back(c.ok ? c.energy_j : std::numeric_limits<double>::quiet_NaN());
    power.push_back(c.ok ? c.max_mean_power_w : std::numeric_limits<double>::quiet_NaN());
    within_power.push_back(c.within_power ? 1.0 : 0.0);
    pareto.push_back(c.pareto ? 1.0 : 0.0);
  }
  if (has_power) {
    std::vector<const Candidate*> front;
    for (const Candidate& c : all) {
      if (c.pareto) front.push_back(&c);
    }
    std::sort(front.begin(), front.end(),
              [](const Candidate* a, const Candidate* b) { return a->energy_j < b->energy_j; });
    recommendation.tradeoff = fmt::format(
        "Trade-off, {} against the team's energy ({} over the uncertainty): {} of {} admissible "
        "candidates are not dominated (no other is as good in both and better in one), from the "
        "least energy up:",
        column, request.use_mean ? "mean" : "worst case", front.size(),
        std::count_if(all.begin(), all.end(), admissible));
    for (const Candidate* c : front) {
      recommendation.tradeoff += fmt::format(
          "\n  {}{} at {} m: {}, energy {:.4g} kJ, mean power up to {:.4g} W per aircraft{}",
          c->policy,
          c->uses_separation ? fmt::format(" gamma_des = {} deg", format_value(c->separation_deg))
                             : std::string(),
          format_value(c->standoff_m), short_value(request.criterion, c->value),
          c->energy_j / 1000.0, c->max_mean_power_w,
          recommendation.best && c->policy == recommendation.best->policy &&
                  c->separation_deg == recommendation.best->separation_deg &&
                  c->standoff_m == recommendation.best->standoff_m
              ? " (recommended)"
              : "");
    }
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
      .add("min_measured_fraction", seen)
      .add("sees_target", sees)
      .add("within_tolerance", within);
  if (has_power) {
    recommendation.table.add(request.use_mean ? "mean_energy_j" : "worst_energy_j", energy)
        .add("max_mean_power_w", power)
        .add("within_power", within_power)
        .add("pareto", pareto);
  }
  recommendation.table.add("error", error);

  json record;
  record["answer"] = recommendation.answer;
  record["binding"] = recommendation.binding;
  record["flatness"] = recommendation.flatness;
  record["tolerance"] = request.tolerance;
  record["min_measured_fraction"] = request.min_measured_fraction;
  record["cases"] = recommendation.cases;
  record["failed_cases"] = recommendation.failed_cases;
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
  if (request.max_mean_power_w) record["max_mean_power_w"] = *request.max_mean_power_w;
  if (has_power) record["tradeoff"] = recommendation.tradeoff;
  const auto candidate_json = [&](const Candidate& c) {
    json entry{{"policy", c.policy},
               {"separation_deg", c.uses_separation ? json(c.separation_deg) : json()},
               {"standoff_m", c.standoff_m},
               {"flyable", c.flyable},
               {"value", std::isfinite(c.value) ? json(c.value) : json(format_value(c.value))},
               {"closest_range_m", c.closest_range_m},
               {"measured_fraction", c.measured_fraction}};
    if (has_power) {
      entry["energy_j"] = c.energy_j;
      entry["max_mean_power_w"] = c.max_mean_power_w;
      entry["pareto"] = c.pareto;
    }
    return entry;
  };
  record["recommended"] = recommendation.best ? candidate_json(*recommendation.best) : json();
  record["best_per_policy"] = json::object();
  for (const auto& [name, candidate] : best_of)
    record["best_per_policy"][name] = candidate_json(*candidate);
  recommendation.record = record;
  return recommendation;
}

}  // namespace standoff::studies
