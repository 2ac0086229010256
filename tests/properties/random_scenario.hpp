#pragma once
// Random valid scenarios for the property tests, built as the dict a Python user or a scenario
// file gives (parse_scenario_json), from a seeded generator whose draws do not depend on the
// standard library's distributions (so a seed means the same scenarios with any compiler).
//
// The scenarios are short (20-40 steps): every property tested here is an identity or an
// inequality of each single step (the simulation step, the information update), so a violation
// shows at the first step where it happens, and 20-40 steps already pass through everything a
// step can do — the approach to the orbit from 0.5-2 r_des, turn-rate saturation, the
// wrap of θ and ψ across ±π, μ_rad's placements and μ_ideal's rigid formation. Longer runs only
// repeat those steps (and spend the test budget on fewer scenarios).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "standoff/standoff.hpp"

namespace standoff::testing {

// splitmix64: tiny, seedable, and the same sequence everywhere.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  double log_uniform(double low, double high) {
    return std::exp(uniform(std::log(low), std::log(high)));
  }
  int integer(int low, int high) {  // [low, high]
    return low + static_cast<int>(next() % static_cast<std::uint64_t>(high - low + 1));
  }
  bool chance(double probability) { return uniform() < probability; }
  double angle() { return uniform(-std::numbers::pi, std::numbers::pi); }

 private:
  std::uint64_t state_;
};

struct ScenarioChoices {
  std::string policy;            // "" = any of gvf, rad, gvf_rad, ideal
  int aircraft = 0;              // 0 = any the policy allows (2 for rad / gvf_rad, else 1-4)
  bool process_noise = true;     // may draw process noise
  bool explicit_priors = false;  // always give the prior sigmas (no dimensional default)
  bool beyond_paper = true;      // may draw altitudes, elevation and sensor limits
};

inline nlohmann::json vector_json(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

inline Eigen::Vector2d polar(double radius, double angle) {
  return radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
}

// A random scenario that is valid and feasible by construction: the target's speed relative to
// the air is at most 0.7 of every aircraft's minimum airspeed, aircraft start 0.5-2 r_des from
// the target, k_a T_s <= 1.8, the standoff at least twice the tightest orbit (no warning-level
// settings). With beyond_paper, a third of the scenarios put the aircraft (and the target) at an
// altitude, measure the elevation, or limit the sensor (max range, field of regard, P_d,
// range-dependent noise).
inline nlohmann::json random_scenario_json(Random& random, const ScenarioChoices& choices = {}) {
  static const char* const policies[] = {"gvf", "rad", "gvf_rad", "ideal"};
  const std::string policy =
      choices.policy.empty() ? policies[random.integer(0, 3)] : choices.policy;
  const bool pair_only = policy == "rad" || policy == "gvf_rad";
  const int count = choices.aircraft > 0 ? choices.aircraft : pair_only ? 2 : random.integer(1, 4);
  const double standoff = random.log_uniform(300.0, 1500.0);
  const double step_s = random.uniform(0.5, 2.0);
  const bool static_model = random.chance(0.3);

  std::vector<double> min_speeds;
  nlohmann::json aircraft = nlohmann::json::array();
  const Eigen::Vector2d target_position(random.uniform(-2000, 2000), random.uniform(-2000, 2000));
  const bool elevated = choices.beyond_paper && random.chance(0.3);
  for (int i = 0; i < count; ++i) {
    const double min_speed = random.uniform(12.0, 18.0);
    const double max_speed = min_speed + random.uniform(4.0, 10.0);
    min_speeds.push_back(min_speed);
    aircraft.push_back({
        {"position_m",
         vector_json(target_position + polar(standoff * random.uniform(0.5, 2.0), random.angle()))},
        {"heading_rad", random.angle()},
        {"speed_limits_mps", {min_speed, max_speed}},
        {"nominal_speed_mps", random.uniform(min_speed, max_speed)},
        {"turn_rate_limit_radps", random.uniform(0.15, 0.5)},
    });
    if (elevated) aircraft.back()["altitude_m"] = random.uniform(50.0, 1500.0);
  }
  const double slowest = *std::min_element(min_speeds.begin(), min_speeds.end());
  // v_m = v_target - v_wind with |v_m| <= 0.7 v_min.
  const Eigen::Vector2d wind =
      random.chance(0.5) ? Eigen::Vector2d(polar(random.uniform(0, 0.35 * slowest), random.angle()))
                         : Eigen::Vector2d::Zero();
  const Eigen::Vector2d target_velocity =
      static_model ? Eigen::Vector2d::Zero()
                   : Eigen::Vector2d(polar(random.uniform(0, 0.35 * slowest), random.angle()));

  nlohmann::json estimation = {{"target_model", static_model ? "static" : "constant_velocity"}};
  if (choices.explicit_priors || random.chance(0.5)) {
    estimation["prior_position_sigma_m"] = random.log_uniform(10.0, 5000.0);
    if (!static_model) estimation["prior_velocity_sigma_mps"] = random.log_uniform(1.0, 200.0);
  }
  if (choices.process_noise && random.chance(0.3)) {
    if (static_model) {
      estimation["process_noise_position_sigma_m"] = random.log_uniform(0.01, 10.0);
    } else {
      estimation["process_noise_acceleration_sigma_mps2"] = random.log_uniform(0.001, 1.0);
    }
  }

  nlohmann::json sensor = {{"range_sigma_m", random.log_uniform(1.0, 200.0)},
                           {"bearing_sigma_deg", random.log_uniform(0.05, 5.0)}};
  const double channel = random.uniform();
  if (channel < 0.1)
    sensor["range_sigma_m"] = "inf";  // bearings only
  else if (channel < 0.2)
    sensor["bearing_sigma_deg"] = "inf";  // range only
  if (elevated && random.chance(0.5)) sensor["elevation_sigma_deg"] = random.log_uniform(0.05, 5.0);
  if (choices.beyond_paper && random.chance(0.2)) {
    sensor["max_range_m"] = standoff * random.uniform(1.5, 4.0);
    if (random.chance(0.5)) {
      const double from = random.uniform(-180.0, 90.0);
      sensor["field_of_regard_deg"] = {from, from + random.uniform(60.0, 270.0)};
    }
    sensor["detection_probability"] = random.uniform(0.5, 1.0);
    if (random.chance(0.5)) {
      sensor["range_sigma_exponent"] = random.uniform(-1.0, 2.0);
      sensor["range_sigma_reference_m"] = standoff * random.uniform(0.5, 2.0);
    }
  }

  nlohmann::json tree = {
      {"time", {{"step_s", step_s}, {"steps", random.integer(20, 40)}}},
      {"target",
       {{"position_m", vector_json(target_position)},
        {"velocity_mps", vector_json(target_velocity)},
        {"altitude_m", elevated && random.chance(0.5) ? random.uniform(0.0, 40.0) : 0.0}}},
      {"wind", {{"velocity_mps", vector_json(wind)}}},
      {"aircraft", aircraft},
      {"policy",
       {{"name", policy},
        {"standoff_m", standoff},
        {"separation_deg", random.uniform(-180.0, 180.0)},
        {"heading_gain_per_s", random.uniform(0.1, 1.8) / step_s},
        {"phase_gain", random.chance(0.2) ? 0.0 : random.log_uniform(1e-3, 5e-2)}}},
      {"sensor", sensor},
      {"estimation", estimation},
  };
  // Each policy takes only its own keys (docs/scenario-files.md): μ_rad no phase gain, μ_ideal
  // neither gain. (Both are drawn for every policy, so a seed means the same draws.)
  if (policy == "rad" || policy == "ideal") tree["policy"].erase("phase_gain");
  if (policy == "ideal") tree["policy"].erase("heading_gain_per_s");
  return tree;
}

// A policy option of the scenario (0 when the policy has no such key).
inline double policy_option(const Scenario& scenario, const char* key) {
  return scenario.policy.options.contains(key) ? scenario.policy.options.at(key).get<double>()
                                               : 0.0;
}

inline Scenario random_scenario(Random& random, const ScenarioChoices& choices = {}) {
  return parse_scenario_json(random_scenario_json(random, choices), "random scenario");
}

// |a − b| <= tolerance |b|, with equal infinities (ρ_max of a singular J) and exact zeros
// (η̂ of a singular J) equal.
inline bool relatively_near(double a, double b, double tolerance) {
  if (a == b) return true;
  return std::isfinite(a) && std::isfinite(b) && std::abs(a - b) <= tolerance * std::abs(b);
}

inline double relative_difference(double a, double b) {
  if (a == b) return 0.0;
  if (!std::isfinite(a) || !std::isfinite(b) || b == 0.0) {
    return std::numeric_limits<double>::infinity();
  }
  return std::abs(a - b) / std::abs(b);
}

// κ(S) of S = D^{-1/2} J D^{-1/2}, D = diag J: the condition number that matters for the
// criteria of J (criteria.hpp factors S; rounding perturbs each J_ij relative to √(J_ii J_jj)).
// inf for a singular J.
inline double scaled_condition(const Eigen::MatrixXd& information) {
  const Eigen::VectorXd d = information.diagonal().cwiseSqrt().cwiseInverse();
  if (!d.allFinite()) return std::numeric_limits<double>::infinity();
  const Eigen::MatrixXd scaled = d.asDiagonal() * information * d.asDiagonal();
  const Eigen::VectorXd eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(scaled, Eigen::EigenvaluesOnly).eigenvalues();
  return eigenvalues(0) > 0.0 ? eigenvalues(eigenvalues.size() - 1) / eigenvalues(0)
                              : std::numeric_limits<double>::infinity();
}

// The comparison of two histories' η̂ and ρ_max epoch by epoch. An invariance holds in exact
// arithmetic; in floating point the transformed run differs by rounding, δ ≈ 1e-16 relative in
// every input of J (positions, angles, sums), and a relative perturbation δ of the entries of S
// changes log det J and λ((J⁻¹)_pos) by up to ~d δ κ(S) (first-order perturbation of the
// eigenvalues of S, d <= 4). So the tolerance at epoch k is
//     relative_tolerance + condition_factor · κ(S_k),
// the first term for well-conditioned J, the second for nearly singular ones (bearings-only
// single aircraft, tiny priors), where no computation can do better.
struct Tolerance {
  double relative = 1e-9;
  double per_condition = 1e-13;  // d δ κ with δ ~ 40 steps x a few roundings x ε ≈ 2.5e-14
  double at(double condition) const { return relative + per_condition * condition; }
};

struct HistoryDifference {
  double eta_hat = 0.0;  // largest relative difference over the epochs
  double rho_max = 0.0;
  double worst_share = 0.0;  // largest difference / tolerance over both (<= 1 passes)
  int worst_epoch = 0;
  double condition_at_worst = 1.0;  // κ(S) at that epoch (1 when not computed)
  int ill_conditioned = 0;          // comparisons that needed the κ term
  void merge(const HistoryDifference& other) {
    eta_hat = std::max(eta_hat, other.eta_hat);
    rho_max = std::max(rho_max, other.rho_max);
    ill_conditioned += other.ill_conditioned;
    if (other.worst_share > worst_share) {
      worst_share = other.worst_share;
      worst_epoch = other.worst_epoch;
      condition_at_worst = other.condition_at_worst;
    }
  }
};

// condition[k]: κ(S) of the expected run's J at epoch k + 1 (empty: all 1).
inline HistoryDifference history_difference(const InformationHistory& actual,
                                            const InformationHistory& expected,
                                            const std::vector<double>& condition = {},
                                            const Tolerance& tolerance = {}) {
  HistoryDifference worst;
  if (actual.epochs() != expected.epochs()) {
    worst.eta_hat = worst.rho_max = worst.worst_share = std::numeric_limits<double>::infinity();
    return worst;
  }
  for (int j = 0; j < expected.epochs(); ++j) {
    const double eta = relative_difference(actual.eta_hat[j], expected.eta_hat[j]);
    const double rho = relative_difference(actual.rho_max_m[j], expected.rho_max_m[j]);
    worst.eta_hat = std::max(worst.eta_hat, eta);
    worst.rho_max = std::max(worst.rho_max, rho);
    const double kappa = condition.empty() ? 1.0 : condition[static_cast<std::size_t>(j)];
    const double share = std::max(eta, rho) / tolerance.at(kappa);
    if (share > worst.worst_share) {
      worst.worst_share = share;
      worst.worst_epoch = j + 1;
      worst.condition_at_worst = kappa;
    }
  }
  return worst;
}

// Passes when the difference is within its tolerance; the message names the epoch, both
// relative changes and κ(S) there.
inline ::testing::AssertionResult WithinTolerance(const HistoryDifference& difference) {
  if (difference.worst_share <= 1.0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "epoch " << difference.worst_epoch << ": eta_hat changed by " << difference.eta_hat
         << ", rho_max by " << difference.rho_max << " (relative), kappa(S) "
         << difference.condition_at_worst << ", " << difference.worst_share
         << " times the tolerance";
}

// The worst case seen over all scenarios of one property, in the test output.
inline void print_worst(const char* property, const HistoryDifference& worst) {
  std::printf(
      "%s: worst relative change eta_hat %.3g, rho_max %.3g; worst share of the "
      "tolerance %.3g (kappa(S) %.3g there); %d scenarios needed the kappa term\n",
      property, worst.eta_hat, worst.rho_max, worst.worst_share, worst.condition_at_worst,
      worst.ill_conditioned);
}

// history_difference, computing κ(S_k) (as expensive as the run itself) only when the
// relative tolerance alone is exceeded somewhere: most scenarios are well conditioned.
template <typename Conditions>
HistoryDifference compare_histories(const InformationHistory& actual,
                                    const InformationHistory& expected, Conditions&& conditions,
                                    const Tolerance& tolerance = {}) {
  const HistoryDifference plain = history_difference(actual, expected, {}, tolerance);
  if (plain.worst_share <= 1.0) return plain;
  HistoryDifference widened = history_difference(actual, expected, conditions(), tolerance);
  widened.ill_conditioned = 1;
  return widened;
}

// κ(S_k) for every epoch of a scenario's run.
inline std::vector<double> condition_numbers(const Scenario& scenario,
                                             const Trajectory& trajectory) {
  std::vector<double> condition;
  for (const Eigen::MatrixXd& information :
       fisher_information(trajectory.sensing_geometry(), scenario.sensor,
                          scenario.estimation.information_options(scenario.time.step_s))) {
    condition.push_back(scaled_condition(information));
  }
  return condition;
}

}  // namespace standoff::testing
