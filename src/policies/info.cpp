// μ_info: an information-seeking receding-horizon policy (docs/info-policy.md). At every step k
// each aircraft chooses a *guidance candidate* — a commanded airspeed u and a commanded orbit
// radius r_c flown through the vector field (Eqs. 7–8) — held over a horizon of H steps. The
// team's choice maximises the predicted criterion of the information after the horizon,
//   J_{k+H} = (Φ⁻ᵀ)^H J_k Φ^{−H} + Σ_i Σ_{j=1..H} λ^{j−1} (Φ⁻ᵀ)^{H−j} M_{i,j} Φ^{−(H−j)}
// (without process noise; with it, the exact recursion of InformationFilter), where M_{i,j} is
// aircraft i's measurement information at step k+j of its candidate's predicted motion (sensor
// limits and P_d included) and λ the discount. Constraints, per aircraft and per horizon step:
// horizontal range ≥ standoff_m − 1 m, and, when the sensor is limited, the target in view.
// Only the first step's command is applied; the plan is made again at k+1. Speeds and turn
// rates stay within each aircraft's limits (the field's turn rate is saturated by Eq. 8, the
// candidate speeds lie in [v_min, v_max]). It never places aircraft. Any team size N ≥ 1.
//
// The predicted motion is exact: with knowledge = "truth" the policy knows the target's state
// (as the paper's policies do) and the rollout calls the same field law and the same exact
// zero-order-hold step as the simulation, so a candidate found feasible over the horizon is
// feasible for the step that is flown. With knowledge = "estimate" it plans on the loop owner's
// estimate (PolicyContext::estimate): the target moves at the estimate's mean, J_k is the
// estimate's information, and the range constraint holds against the mean moved toward the
// aircraft by estimate_margin_sigmas standard deviations of the estimate along the line of
// sight.
#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "policy_helpers.hpp"
#include "standoff/error.hpp"
#include "standoff/guidance/vector_field.hpp"
#include "standoff/information/filter.hpp"
#include "standoff/policies/registry.hpp"

namespace standoff {
namespace {

// At most 4×4 (the constant-velocity state), never on the heap.
using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4>;

constexpr double kStandoffToleranceM = 1.0;  // the hard constraint: r ≥ standoff_m − 1 m
// Joint search: exhaustive over the product of the aircraft's candidate sets up to this many
// combinations, otherwise coordinate ascent (one aircraft at a time, the others held). 50 000
// covers three aircraft at the default 35 candidates each (42 875): coordinate ascent there
// stopped short of the joint optimum (team of three at σ̂ = 10: η̂_450 0.9920 against the joint
// search's 0.9952, docs/info-policy.md). Sweeps over pairs of aircraft after the single moves
// (tried) made the team of four worse at σ̂ = 10 (0.9983 against 0.9990), so they are not used.
constexpr long kExhaustiveLimit = 50000;
constexpr int kCoordinateSweeps = 8;
// knowledge = "estimate": the field is solvable only for a target slower (relative to the air)
// than the commanded speed; an early estimate's velocity (the prior draw) may be far faster. The
// field's drift is then capped at this fraction of the candidate's speed (the predicted target
// still moves at the estimate's mean, so the range constraint stays honest).
constexpr double kEstimateDriftCap = 0.9;

enum class Criterion { d_optimal, a_optimal };

struct Candidate {
  AircraftCommand first_command;  // the command applied at step k if chosen
  double min_range_m = 0.0;       // over the horizon
  int hidden_epochs = 0;          // horizon steps with the target out of view
  bool standoff_ok = false;
  SmallMatrix contribution;  // Σ_j λ^{j−1} (Φ⁻ᵀ)^{H−j} M_j Φ^{−(H−j)} (no-noise path)
  std::vector<Eigen::Matrix2d> measurements;  // λ^{j−1} M_j per horizon step (noise path)
};

// log det of a symmetric positive definite J (N×N, N = 2 or 4), scaled to unit diagonal first
// (so that the prior's 1000² m² and a centimetre range sensor do not fail the factorisation);
// −inf when not PD. Fixed-size: the joint search evaluates it for every combination.
template <int N>
double scaled_log_det(const Eigen::Matrix<double, N, N>& information) {
  Eigen::Matrix<double, N, 1> scale;
  double log_det = 0.0;
  for (int i = 0; i < N; ++i) {
    const double diagonal = information(i, i);
    if (!(diagonal > 0.0)) return -std::numeric_limits<double>::infinity();
    scale(i) = 1.0 / std::sqrt(diagonal);
    log_det += std::log(diagonal);
  }
  const Eigen::Matrix<double, N, N> scaled = scale.asDiagonal() * information * scale.asDiagonal();
  const Eigen::LLT<Eigen::Matrix<double, N, N>> factor(scaled);
  if (factor.info() != Eigen::Success) return -std::numeric_limits<double>::infinity();
  const auto& lower = factor.matrixLLT();
  for (int i = 0; i < N; ++i) {
    const double pivot = lower(i, i);
    // The singularity rule of criteria.hpp (scaled pivot of LDLᵀ, here squared Cholesky pivot).
    if (!(pivot * pivot > 1e-12)) return -std::numeric_limits<double>::infinity();
    log_det += 2.0 * std::log(pivot);
  }
  return log_det;
}

// −trace (J⁻¹)_pos, −inf when J is not positive definite.
template <int N>
double negative_position_trace(const Eigen::Matrix<double, N, N>& information) {
  const Eigen::LLT<Eigen::Matrix<double, N, N>> factor(information);
  if (factor.info() != Eigen::Success) return -std::numeric_limits<double>::infinity();
  double trace = 0.0;
  for (int axis = 0; axis < 2; ++axis) {
    Eigen::Matrix<double, N, 1> unit = Eigen::Matrix<double, N, 1>::Zero();
    unit(axis) = 1.0;
    trace += unit.dot(factor.solve(unit));
  }
  return std::isfinite(trace) && trace > 0.0 ? -trace : -std::numeric_limits<double>::infinity();
}

class InfoPolicy final : public Policy {
 public:
  explicit InfoPolicy(const PolicySetup& setup)
      : parameters_(setup.parameters),
        horizon_steps_(static_cast<int>(setup.options.at("horizon_steps").get<std::int64_t>())),
        criterion_(setup.options.at("criterion").get<std::string>() == "a" ? Criterion::a_optimal
                                                                           : Criterion::d_optimal),
        discount_(setup.options.at("discount").get<double>()),
        heading_gain_per_s_(setup.options.at("heading_gain_per_s").get<double>()),
        speed_choices_(static_cast<int>(setup.options.at("speed_choices").get<std::int64_t>())),
        radius_choices_(static_cast<int>(setup.options.at("radius_choices").get<std::int64_t>())),
        max_radius_factor_(setup.options.at("max_radius_factor").get<double>()),
        inner_radius_m_(setup.options.at("inner_radius_offset_m").get<double>()),
        plans_on_estimate_(setup.options.at("knowledge").get<std::string>() == "estimate"),
        margin_sigmas_(setup.options.at("estimate_margin_sigmas").get<double>()) {}
  std::string_view name() const override { return "info"; }
  bool plans_on_estimate() const override { return plans_on_estimate_; }

  void command(const PolicyContext& context, std::span<const AircraftState> states,
               std::span<AircraftCommand> commands) override {
    if (context.information == nullptr || context.sensor == nullptr) {
      throw InputError("policy.name", "\"info\"",
                       "needs the loop's information filter and sensor (run it through "
                       "simulate(), which provides them for a sensor-dependent policy)");
    }
    prepare_transition(*context.information);
    const InformationFilter& planning = prepare_belief(context);
    const std::size_t count = states.size();
    candidates_.resize(count);
    for (std::size_t i = 0; i < count; ++i)
      build_candidates(context, static_cast<int>(i), states[i]);
    feasible_.resize(count);
    for (std::size_t i = 0; i < count; ++i) feasible_[i] = feasible_indices(candidates_[i]);
    const std::vector<int> choice = choose(planning);
    for (std::size_t i = 0; i < count; ++i) {
      commands[i] = candidates_[i][static_cast<std::size_t>(choice[i])].first_command;
    }
  }

 private:
  // Φ⁻¹ and, for the no-noise path, (Φ⁻ᵀ)^m · Φ^{−m} applied as a congruence per horizon step.
  void prepare_transition(const InformationFilter& filter) {
    const InformationOptions& options = filter.options();
    dimension_ = filter.dimension();
    noise_ = options.process_noise.has_value() && !options.process_noise->isZero(0.0);
    const int total = total_steps();
    if (inverse_powers_.size() == static_cast<std::size_t>(total + 1) &&
        cached_dimension_ == dimension_)
      return;
    const SmallMatrix transition = options.transition();
    const SmallMatrix inverse = transition.inverse();  // Eq. 34 with T_s → −T_s (exact here)
    inverse_powers_.assign(static_cast<std::size_t>(total + 1),
                           SmallMatrix::Identity(dimension_, dimension_));
    for (int m = 1; m <= total; ++m)
      inverse_powers_[static_cast<std::size_t>(m)] =
          inverse_powers_[static_cast<std::size_t>(m - 1)] * inverse;
    cached_dimension_ = dimension_;
  }

  // What the plan predicts from: the true target and the loop's J_k (knowledge = "truth"), or the
  // estimate's mean and information, with the estimate's position covariance at the next row for
  // the range margin (knowledge = "estimate"). Returns the filter whose J is J_k (for the exact
  // recursion with process noise).
  const InformationFilter& prepare_belief(const PolicyContext& context) {
    margin_active_ = false;
    radius_margin_m_ = 0.0;
    if (!plans_on_estimate_) {
      target_position_ = context.target_position_m;
      target_velocity_ = context.target_velocity_mps;
      return *context.information;
    }
    if (context.estimate == nullptr) {
      throw InputError("policy.knowledge", "\"estimate\"",
                       "needs the loop owner's target estimate at every step "
                       "(Simulation::set_target_estimate())");
    }
    const TargetEstimate& estimate = *context.estimate;
    if (estimate.information.rows() != dimension_ || estimate.information.cols() != dimension_ ||
        !estimate.information.allFinite() || !estimate.position_m.allFinite() ||
        !estimate.velocity_mps.allFinite()) {
      throw InputError("target estimate", "a non-finite or mis-sized estimate",
                       fmt::format("must be finite, with a {0}x{0} information", dimension_));
    }
    target_position_ = estimate.position_m;
    target_velocity_ = dimension_ == 4 ? estimate.velocity_mps : Eigen::Vector2d::Zero();
    const SmallMatrix information = 0.5 * (estimate.information + estimate.information.transpose());
    planning_ = *context.information;
    planning_->set_information(information);
    // The margin's covariance: the estimate's position spread at the next row, P_1 = (Φ P Φᵀ)_pos
    // (the row the first command flies to), at every horizon step. Not Φ^j P Φ^jᵀ: that ignores
    // the measurements still to come, and a velocity uncertainty of 1 m/s would push every
    // candidate 90 m out over 30 steps; the plan is made again at every step on the newer
    // estimate. Without a positive definite information there is no finite covariance to take a
    // margin from: the plan then keeps the standoff against the mean alone.
    const Eigen::LLT<SmallMatrix> factor(information);
    if (margin_sigmas_ > 0.0 && factor.info() == Eigen::Success) {
      const SmallMatrix covariance = factor.solve(SmallMatrix::Identity(dimension_, dimension_));
      const SmallMatrix transition = planning_->options().transition();
      const SmallMatrix predicted = transition * covariance * transition.transpose();
      next_position_covariance_ = predicted.topLeftCorner(2, 2);
      margin_active_ = true;
      // The largest margin over the directions, κ √λ_max(P_1), widens the candidate radii.
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> spread(next_position_covariance_,
                                                                  Eigen::EigenvaluesOnly);
      radius_margin_m_ = margin_sigmas_ * std::sqrt(std::max(spread.eigenvalues()(1), 0.0));
    }
    return *planning_;
  }

  // The candidate radii: r_des − inner offset, r_des, then geometrically up to factor · r_des;
  // with an estimate, r_des is widened by the margin (so that a candidate hugs the widened
  // constraint rather than jumping to the next radius of the set).
  std::vector<double> radii() const {
    const double base_m = parameters_.standoff_m + radius_margin_m_;
    std::vector<double> values;
    if (inner_radius_m_ > 0.0) values.push_back(base_m - inner_radius_m_);
    for (int i = 0; i < radius_choices_; ++i) {
      const double fraction = radius_choices_ == 1 ? 0.0 : double(i) / (radius_choices_ - 1);
      values.push_back(base_m * std::pow(max_radius_factor_, fraction));
    }
    return values;
  }

  void build_candidates(const PolicyContext& context, int index, const AircraftState& state) {
    const AircraftSpec& spec = context.aircraft[static_cast<std::size_t>(index)];
    const AircraftLimits& limits = spec.limits;
    const SensorModel& sensor = *context.sensor;
    // The terrain hides the target like a limit: the prediction tests each step's line of sight.
    const ElevationGrid* terrain = context.terrain;
    const bool limited = !sensor.limits.unlimited() || terrain != nullptr;
    const std::array<double, channel_count> weights = sensor.weights();
    const Eigen::Vector2d drift = target_velocity_ - context.wind_velocity_mps;
    const double height_m = spec.altitude_m - context.target_altitude_m;
    const double minimum_range_m = parameters_.standoff_m - kStandoffToleranceM;
    std::vector<Candidate>& list = candidates_[static_cast<std::size_t>(index)];
    list.clear();
    const std::vector<double> radius_values = radii();
    bool any_solution = false;
    for (int s = 0; s < speed_choices_; ++s) {
      const double fraction = speed_choices_ == 1 ? 0.5 : double(s) / (speed_choices_ - 1);
      const double speed_mps =
          speed_choices_ == 1
              ? std::clamp(spec.nominal_speed_mps, limits.min_speed_mps, limits.max_speed_mps)
              : limits.min_speed_mps + fraction * (limits.max_speed_mps - limits.min_speed_mps);
      for (double radius_m : radius_values) {
        Candidate candidate;
        candidate.contribution = SmallMatrix::Zero(dimension_, dimension_);
        candidate.min_range_m = std::numeric_limits<double>::infinity();
        AircraftState predicted = state;
        bool solvable = true;
        Eigen::Vector2d field_drift = drift;
        if (plans_on_estimate_ && drift.norm() > kEstimateDriftCap * speed_mps)
          field_drift = drift * (kEstimateDriftCap * speed_mps / drift.norm());
        double weight = 1.0;
        for (int j = 1; j <= horizon_steps_; ++j) {
          const Eigen::Vector2d target_before =
              target_position_ + ((j - 1) * context.step_s) * target_velocity_;
          const std::optional<FieldCommand> field =
              field_command(predicted, target_before, field_drift, speed_mps, radius_m,
                            heading_gain_per_s_, limits);
          if (!field) {
            solvable = false;
            break;
          }
          if (j == 1) candidate.first_command = field->command;
          predicted =
              propagate(predicted, field->command, context.wind_velocity_mps, context.step_s);
          const Eigen::Vector2d target_after = target_before + context.step_s * target_velocity_;
          const Eigen::Vector2d relative = predicted.position_m - target_after;
          SensingPose pose;
          pose.range_m = relative.norm();
          pose.bearing_rad = std::atan2(relative.y(), relative.x());
          pose.height_m = height_m;
          pose.heading_rad = predicted.heading_rad;
          if (terrain != nullptr) predict_terrain(*terrain, spec, context, predicted, target_after, pose);
          candidate.min_range_m = std::min(candidate.min_range_m, clearance_m(relative));
          if (limited && !in_view(sensor.limits, pose)) ++candidate.hidden_epochs;
          // Σ_c w_c U_c (measurement_information() without re-validating the sensor each call).
          Eigen::Matrix2d measurement = Eigen::Matrix2d::Zero();
          if (pose.range_m > 0.0) {
            const ChannelInformation channels = channel_information(sensor.limits, pose);
            for (int c = 0; c < channel_count; ++c)
              if (weights[c] != 0.0) measurement += (weight * weights[c]) * channels.unit[c];
          }
          accumulate(candidate, j, measurement);
          weight *= discount_;
        }
        if (!solvable) continue;
        any_solution = true;
        candidate.standoff_ok = candidate.min_range_m >= minimum_range_m;
        list.push_back(std::move(candidate));
      }
    }
    if (!any_solution) {
      policies_detail::throw_outrun(context, index, limits.max_speed_mps, name());
    }
  }

  int total_steps() const { return horizon_steps_; }

  // The heights and the line of sight of a predicted step over the terrain (as
  // Simulation::pose() computes them for the flown step). A prediction off the loaded grid counts
  // as hidden: the flown run would stop there with an error.
  static void predict_terrain(const ElevationGrid& terrain, const AircraftSpec& spec,
                              const PolicyContext& context, const AircraftState& predicted,
                              const Eigen::Vector2d& target_m, SensingPose& pose) {
    const double aircraft_ground_m = terrain.height_m(predicted.position_m.x(), predicted.position_m.y());
    const double target_ground_m = terrain.height_m(target_m.x(), target_m.y());
    if (std::isnan(aircraft_ground_m) || std::isnan(target_ground_m)) {
      pose.occluded = true;
      return;
    }
    const double sensor_height_m =
        spec.altitude_m +
        (spec.altitude_reference == AltitudeReference::terrain ? aircraft_ground_m : 0.0);
    const double target_height_m =
        context.target_on_ground ? target_ground_m : context.target_altitude_m;
    pose.height_m = sensor_height_m - target_height_m;
    pose.occluded = !terrain.line_of_sight(
        {predicted.position_m.x(), predicted.position_m.y(), sensor_height_m},
        {target_m.x(), target_m.y(), target_height_m});
  }

  // The range the constraint sees: the range itself, or with an estimate the range less
  // estimate_margin_sigmas standard deviations of the estimate (at the next row) along the line
  // of sight.
  double clearance_m(const Eigen::Vector2d& relative) const {
    const double range_m = relative.norm();
    if (!margin_active_ || !(range_m > 0.0)) return range_m;
    const Eigen::Vector2d direction = relative / range_m;
    const double variance = direction.dot(next_position_covariance_ * direction);
    return range_m - margin_sigmas_ * std::sqrt(std::max(variance, 0.0));
  }

  // Adds the measurement of prediction step j (1-based, of total_steps()) to the candidate:
  // (Φ⁻ᵀ)^m E(M) Φ^{−m}, m = total − j, E embedding M in the position block; with process noise
  // the per-step matrices are kept for the exact recursion instead.
  void accumulate(Candidate& candidate, int j, const Eigen::Matrix2d& measurement) const {
    if (noise_) {
      candidate.measurements.resize(static_cast<std::size_t>(total_steps()),
                                    Eigen::Matrix2d::Zero());
      candidate.measurements[static_cast<std::size_t>(j - 1)] += measurement;
      return;
    }
    // The top rows of Φ^{−m} are [A B] (B only for the 4-state model): the congruence
    // [A B]ᵀ M [A B] in 2×2 blocks.
    const SmallMatrix& power = inverse_powers_[static_cast<std::size_t>(total_steps() - j)];
    const Eigen::Matrix2d a = power.topLeftCorner<2, 2>();
    const Eigen::Matrix2d ma = measurement * a;
    candidate.contribution.topLeftCorner<2, 2>().noalias() += a.transpose() * ma;
    if (dimension_ == 4) {
      const Eigen::Matrix2d b = power.topRightCorner<2, 2>();
      const Eigen::Matrix2d cross = a.transpose() * (measurement * b);
      candidate.contribution.topRightCorner<2, 2>() += cross;
      candidate.contribution.bottomLeftCorner<2, 2>() += cross.transpose();
      candidate.contribution.bottomRightCorner<2, 2>().noalias() +=
          b.transpose() * (measurement * b);
    }
  }

  // Constraint tiers, per aircraft (the constraints are separable): candidates meeting the
  // standoff with the target in view at every horizon step; else meeting the standoff with the
  // fewest hidden steps; else (no candidate keeps the standoff) the largest minimum range.
  static std::vector<int> feasible_indices(const std::vector<Candidate>& list) {
    std::vector<int> kept;
    int fewest_hidden = std::numeric_limits<int>::max();
    for (const Candidate& candidate : list)
      if (candidate.standoff_ok) fewest_hidden = std::min(fewest_hidden, candidate.hidden_epochs);
    for (std::size_t c = 0; c < list.size(); ++c) {
      if (list[c].standoff_ok && list[c].hidden_epochs == fewest_hidden)
        kept.push_back(static_cast<int>(c));
    }
    if (!kept.empty()) return kept;
    std::size_t safest = 0;
    for (std::size_t c = 1; c < list.size(); ++c)
      if (list[c].min_range_m > list[safest].min_range_m) safest = c;
    return {static_cast<int>(safest)};
  }

  double score(const SmallMatrix& information) const {
    if (information.rows() == 4) return score_fixed<4>(information);
    return score_fixed<2>(information);
  }
  template <int N>
  double score_fixed(const Eigen::Matrix<double, N, N>& information) const {
    return criterion_ == Criterion::a_optimal ? negative_position_trace<N>(information)
                                              : scaled_log_det<N>(information);
  }

  // Without process noise: the criterion of base + Σ_i the chosen contributions, in fixed size.
  template <int N>
  double sum_and_score(const SmallMatrix& base, const std::vector<int>& choice) const {
    Eigen::Matrix<double, N, N> total = base;
    for (std::size_t i = 0; i < choice.size(); ++i)
      total += candidates_[i][static_cast<std::size_t>(choice[i])].contribution;
    return score_fixed<N>(total);
  }

  // The predicted criterion of the team choosing candidate choice[i] for aircraft i.
  double evaluate(const InformationFilter& filter, const SmallMatrix& base,
                  const std::vector<int>& choice) {
    if (!noise_)
      return dimension_ == 4 ? sum_and_score<4>(base, choice) : sum_and_score<2>(base, choice);
    // With process noise the prediction is not linear in J: run the exact recursion.
    InformationFilter rollout = filter;
    for (int j = 0; j < total_steps(); ++j) {
      rollout.predict();
      Eigen::Matrix2d measurement = Eigen::Matrix2d::Zero();
      for (std::size_t i = 0; i < choice.size(); ++i)
        measurement += candidates_[i][static_cast<std::size_t>(choice[i])]
                           .measurements[static_cast<std::size_t>(j)];
      rollout.add_position_information(measurement);
    }
    return score(rollout.information());
  }

  std::vector<int> choose(const InformationFilter& filter) {
    const std::size_t count = feasible_.size();
    SmallMatrix base = SmallMatrix::Zero(dimension_, dimension_);
    if (!noise_) {
      const SmallMatrix current = filter.information();
      const SmallMatrix& power = inverse_powers_[static_cast<std::size_t>(total_steps())];
      base = power.transpose() * current * power;
    }
    long combinations = 1;
    for (const auto& kept : feasible_) {
      combinations *= static_cast<long>(kept.size());
      if (combinations > kExhaustiveLimit) break;
    }
    std::vector<int> choice(count);
    for (std::size_t i = 0; i < count; ++i) choice[i] = feasible_[i].front();
    double best = -std::numeric_limits<double>::infinity();
    if (combinations <= kExhaustiveLimit) {
      // Odometer over the product; ties keep the first (lowest index) combination.
      std::vector<std::size_t> digit(count, 0);
      std::vector<int> trial = choice;
      std::vector<int> best_choice = choice;
      while (true) {
        for (std::size_t i = 0; i < count; ++i) trial[i] = feasible_[i][digit[i]];
        const double value = evaluate(filter, base, trial);
        if (value > best) {
          best = value;
          best_choice = trial;
        }
        std::size_t position = 0;
        while (position < count && ++digit[position] == feasible_[position].size()) {
          digit[position] = 0;
          ++position;
        }
        if (position == count) break;
      }
      return best_choice;
    }
    // Coordinate ascent from the first feasible candidate of each aircraft.
    best = evaluate(filter, base, choice);
    for (int sweep = 0; sweep < kCoordinateSweeps; ++sweep) {
      bool improved = false;
      for (std::size_t i = 0; i < count; ++i) {
        std::vector<int> trial = choice;
        for (int option : feasible_[i]) {
          trial[i] = option;
          const double value = evaluate(filter, base, trial);
          if (value > best) {
            best = value;
            choice[i] = option;
            improved = true;
          }
        }
      }
      if (!improved) break;
    }
    return choice;
  }

  PolicyParameters parameters_;
  int horizon_steps_;
  Criterion criterion_;
  double discount_;
  double heading_gain_per_s_;
  int speed_choices_;
  int radius_choices_;
  double max_radius_factor_;
  double inner_radius_m_;
  bool plans_on_estimate_;
  double margin_sigmas_;
  int dimension_ = 2;
  int cached_dimension_ = 0;
  Eigen::Vector2d target_position_ = Eigen::Vector2d::Zero();  // of the current plan
  Eigen::Vector2d target_velocity_ = Eigen::Vector2d::Zero();
  std::optional<InformationFilter> planning_;  // J_k = the estimate's information
  bool margin_active_ = false;                 // estimate with a finite covariance
  double radius_margin_m_ = 0.0;               // added to the candidate radii (estimate only)
  Eigen::Matrix2d next_position_covariance_ = Eigen::Matrix2d::Zero();  // P_1 of the margin
  bool noise_ = false;
  std::vector<SmallMatrix> inverse_powers_;
  std::vector<std::vector<Candidate>> candidates_;
  std::vector<std::vector<int>> feasible_;
};

void check_integer(const PolicySetup& setup, const char* key, std::int64_t low, std::int64_t high,
                   const char* meaning) {
  const std::int64_t value = setup.options.at(key).get<std::int64_t>();
  if (value < low || value > high) {
    throw InputError(fmt::format("policy.{}", key), std::to_string(value),
                     fmt::format("must be an integer from {} to {} ({})", low, high, meaning));
  }
}

}  // namespace

PolicyDefinition info_policy_definition() {
  PolicyDefinition definition;
  definition.name = "info";
  definition.summary =
      "mu_info: receding-horizon information seeking; each step every aircraft picks a speed and "
      "a commanded radius for the vector field maximising the predicted information criterion "
      "after horizon_steps, with range >= standoff_m - 1 m (and the target in view) as hard "
      "constraints; flyable, any team size";
  definition.keys = {
      {"horizon_steps", 30, "steps",
       "prediction horizon H in steps (integer 1 to 200); each candidate is held over it"},
      {"criterion", "d", "",
       "\"d\": maximise log det J_{k+H}; \"a\": minimise the trace of the position block of "
       "J_{k+H}^-1"},
      {"discount", 1.0, "",
       "weight lambda^(j-1) of the measurements j steps ahead, in (0, 1] (1: no discount)"},
      {"knowledge", "truth", "",
       "what the policy predicts from: \"truth\" (the true target state and the loop's J_k, as "
       "the paper's policies); \"estimate\" (the loop's estimator: its mean and information, "
       "closed loop; flown by standoff simulate --seed and standoff montecarlo)"},
      {"estimate_margin_sigmas", 3.0, "",
       "knowledge = \"estimate\": the range constraint holds against the estimated target moved "
       "toward the aircraft by this many standard deviations of the estimate along the line of "
       "sight, in [0, 10] (0: against the mean)"},
      policies_detail::heading_gain_key(),
      {"speed_choices", 7, "",
       "airspeeds per aircraft, evenly spaced over its speed limits (integer 1 to 21; 1: the "
       "nominal speed)"},
      {"radius_choices", 4, "",
       "commanded radii from standoff_m up to max_radius_factor * standoff_m, geometrically "
       "spaced (integer 1 to 21)"},
      {"max_radius_factor", 1.5, "",
       "largest commanded radius over standoff_m, in [1, 10] (used when radius_choices > 1)"},
      {"inner_radius_offset_m", 0.5, "m",
       "one more commanded radius standoff_m - offset (0: none), in [0, 1); the range constraint "
       "standoff_m - 1 m still holds at every step"},
  };
  definition.depends_on_sensor = true;
  definition.uses_separation = false;
  definition.validate = [](const PolicySetup& setup) {
    policies_detail::require_any_aircraft(setup.aircraft_count, "info");
    policies_detail::check_heading_gain(setup);
    check_integer(setup, "horizon_steps", 1, 200, "prediction horizon H in steps");
    check_integer(setup, "speed_choices", 1, 21, "airspeeds per aircraft");
    check_integer(setup, "radius_choices", 1, 21, "commanded radii per aircraft");
    const std::string criterion = setup.options.at("criterion").get<std::string>();
    if (criterion != "d" && criterion != "a") {
      throw InputError("policy.criterion", fmt::format("\"{}\"", criterion),
                       "must be \"d\" (log det J) or \"a\" (trace of the position bound)");
    }
    const double discount = setup.options.at("discount").get<double>();
    if (!(discount > 0.0 && discount <= 1.0)) {
      throw InputError("policy.discount", format_value(discount), "must be in (0, 1]");
    }
    const double factor = setup.options.at("max_radius_factor").get<double>();
    if (!(factor >= 1.0 && factor <= 10.0)) {
      throw InputError("policy.max_radius_factor", format_value(factor), "must be in [1, 10]");
    }
    const double offset = setup.options.at("inner_radius_offset_m").get<double>();
    if (!(offset >= 0.0 && offset < 1.0)) {
      throw InputError("policy.inner_radius_offset_m", format_value(offset),
                       "must be in [0, 1) m (the range constraint is standoff_m - 1 m)");
    }
    const std::string knowledge = setup.options.at("knowledge").get<std::string>();
    if (knowledge != "truth" && knowledge != "estimate") {
      throw InputError("policy.knowledge", fmt::format("\"{}\"", knowledge),
                       "must be \"truth\" or \"estimate\"");
    }
    const double margin = setup.options.at("estimate_margin_sigmas").get<double>();
    if (!(margin >= 0.0 && margin <= 10.0)) {
      throw InputError("policy.estimate_margin_sigmas", format_value(margin),
                       "must be in [0, 10] (standard deviations of the estimate)");
    }
  };
  definition.make = [](const PolicySetup& setup) -> std::unique_ptr<Policy> {
    return std::make_unique<InfoPolicy>(setup);
  };
  return definition;
}

}  // namespace standoff
