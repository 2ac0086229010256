#pragma once
// `standoff recommend` (docs/recommend.md): which policy, phase separation γ_des and standoff
// should a pair of aircraft fly for the user's scenario? A sweep over policy × γ_des × standoff
// (≥ the scenario's standoff_m, which is the user's minimum) × the uncertain parameters, ranked
// by a criterion at a horizon, worst case (or mean) over the uncertainty.
#include <nlohmann/json.hpp>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "standoff/io/table.hpp"
#include "standoff/studies/sweep.hpp"

namespace standoff::studies {

enum class RecommendCriterion {
  eta_hat,   // largest final η̂ against the ideal pair at the user's minimum standoff
  rho_max,   // smallest final ρ_max (m)
  time_to_m  // shortest time until ρ_max ≤ target_m (s)
};

// An uncertain parameter: a sweep key (target.speed_mps, wind.from_deg, ...) over [low, high].
struct UncertainRange {
  std::string key;
  double low = 0.0, high = 0.0;
};

struct RecommendRequest {
  std::optional<double> horizon_s;  // default: the scenario's duration
  RecommendCriterion criterion = RecommendCriterion::rho_max;
  std::optional<double> target_m;  // time_to_m: the ρ_max to reach (m)
  std::vector<UncertainRange> vary;
  // Samples per uncertain range, ends included; a direction over a whole turn
  // (wind.from_deg=0:360) is sampled without repeating its end (0, 120, 240).
  int vary_points = 3;
  bool use_mean = false;  // rank by the mean over the uncertainty instead of the worst case
  // Candidates whose value is within this fraction of the best admissible one are reported as
  // equally good (the ranking is flat there; a designer picks among them by other concerns).
  double tolerance = 0.02;
  // A candidate is admissible only when, in every uncertain case, every aircraft had the target
  // in view at this fraction of the epochs or more (Visibility::team_measured_fraction(): the
  // aircraft that saw the least, so a team with one blind aircraft is never recommended).
  double min_measured_fraction = 0.95;
  // A candidate is admissible only when no aircraft's mean electrical power exceeds this in any
  // uncertain case (flight_cost.hpp). Needs a power model on every aircraft; below what level
  // flight needs within the speed limits, nothing could meet it: InputError naming
  // --max-mean-power-w either way.
  std::optional<double> max_mean_power_w;
  // A policy that does not keep a separation (info) is tried once per standoff, its aircraft
  // starting 90° apart.
  std::vector<std::string> policies{"gvf", "gvf_rad", "rad", "ideal", "info"};
  std::vector<double> separations_deg{0, 15, 30, 45, 60, 75, 90, 105, 120, 135, 150, 165, 180};
  // Standoffs tried: the minimum times these factors.
  std::vector<double> standoff_factors{1.0, 1.0125, 1.025, 1.05, 1.1, 1.2};

  void validate() const;  // InputError naming --horizon-s, --criterion, --vary, ...
};

// The sweep the request needs: the scenario tree (a scenario file's TOML as JSON) with both
// aircraft started on the orbit (aircraft 1 at its own polar angle, aircraft 2 γ_des ahead), the
// horizon applied, and the axes policy.name × (policy.separation_deg with aircraft 2's start) ×
// policy.standoff_m × the uncertain ranges. Throws InputError for a team that is not a pair.
SweepSpec recommend_spec(const nlohmann::json& scenario_tree, const std::string& source_name,
                         const RecommendRequest& request);

// The values a --vary range takes: n points with both ends, or, for a direction over a whole
// turn (a key ending in from_deg, course_deg, polar_angle_deg: 360°; heading_rad: 2π), n points
// without the end, which is the start again. InputError for a direction spanning more than a turn.
std::vector<double> uncertain_values(const UncertainRange& range, int points);

// "KEY=LOW:HIGH" (the CLI's --vary, Python's vary=[...]) as a range; InputError naming --vary.
UncertainRange parse_vary(const std::string& text);

// One candidate (policy, γ_des, standoff) aggregated over the uncertainty.
struct Candidate {
  std::string policy;
  double separation_deg = 0.0;  // γ_des; for a policy that finds its own, the start's 90°
  double standoff_m = 0.0;
  bool uses_separation = true;   // false for info: separation_deg is then only its start
  bool flyable = true;           // false for a policy that places aircraft (rad, ideal)
  bool ok = true;                // every uncertain case ran
  double value = 0.0;            // the criterion, worst or mean over the uncertainty
  double closest_range_m = 0.0;  // smallest range of any aircraft in any case
  bool respects_minimum = true;  // never comes_inside_standoff() the user's minimum
  // The smallest measured fraction of any aircraft in any case (measured_fraction{i}), and
  // whether it reaches request.min_measured_fraction.
  double measured_fraction = 1.0;
  bool sees_target = true;
  bool within_tolerance = false; // admissible and within request.tolerance of the best
  // With power models on both aircraft (else NaN): the team's electrical energy (sum over the
  // aircraft; worst = largest, or mean, over the uncertainty) and the largest mean power of any
  // aircraft in any case; whether that is within request.max_mean_power_w (true without a cap),
  // and whether no other admissible candidate is at least as good in both the criterion and the
  // energy and better in one (the trade-off's Pareto front).
  double energy_j = std::numeric_limits<double>::quiet_NaN();
  double max_mean_power_w = std::numeric_limits<double>::quiet_NaN();
  bool within_power = true;
  bool pareto = false;
  std::string error;             // of the first failed case
};

struct Recommendation {
  std::vector<Candidate> ranked;  // flyable and respecting the minimum first, best first
  std::optional<Candidate> best;  // the recommendation (flyable, respects the minimum)
  std::string answer;             // the plain sentence
  std::string binding;            // which constraint binds, one sentence
  std::string flatness;           // which candidates are within the tolerance of the best
  // With power models: the criterion against the team's energy, the Pareto candidates named
  // (one line per candidate of the front); empty without power models.
  std::string tradeoff;
  bool has_power = false;         // every aircraft has a power model: energy columns present
  // No candidate that ran reaches request.min_measured_fraction: the CLI exits 2 with `answer`.
  bool nothing_sees_target = false;
  std::size_t failed_cases = 0;   // cases that did not run (their messages are in the table)
  std::size_t cases = 0;
  nlohmann::json record;          // recommendation.json
  Table table;                    // recommendation.csv: every candidate
};

Recommendation recommend(const SweepPlan& plan, std::span<const CaseResult> results,
                         double minimum_standoff_m, const RecommendRequest& request);

// The scenario tree of a candidate at the user's nominal values (no --vary applied): the user's
// scenario with the candidate's policy, standoff and γ_des, both aircraft started on the orbit
// as recommend flew them, the horizon as time.steps, and policy.minimum_standoff_m the user's
// minimum when the candidate's standoff is larger. `standoff simulate` of it (recommended.toml)
// flies the candidate's case; without --vary its final criterion is the candidate's value.
nlohmann::json candidate_scenario_tree(const nlohmann::json& scenario_tree,
                                       const std::string& source_name,
                                       const RecommendRequest& request, const Candidate& candidate);

// Everything `standoff recommend` and standoff.recommend() do, in memory: the sweep
// (recommend_spec), its cases on `threads` worker threads, the ranking. The files are the CLI's.
struct RecommendRun {
  SweepPlan plan;
  std::vector<CaseResult> results;
  Recommendation recommendation;
};
RecommendRun run_recommend(const nlohmann::json& scenario_tree, const std::string& source_name,
                           const RecommendRequest& request, int threads);

}  // namespace standoff::studies
