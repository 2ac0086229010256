#include "standoff/estimation/estimators.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "common.hpp"
#include "standoff/error.hpp"

namespace standoff {

std::string_view initialisation_name(Initialisation init) {
  return init == Initialisation::prior ? "prior" : "measurements";
}

Initialisation parse_initialisation(std::string_view name, std::string_view field) {
  if (name == "prior") return Initialisation::prior;
  if (name == "measurements") return Initialisation::measurements;
  throw InputError(field, std::string(name), "must be prior or measurements");
}

std::string estimator_names_text(bool with_process_noise) {
  std::vector<std::string_view> names;
  for (const EstimatorDefinition* definition : estimator_definitions()) {
    if (!with_process_noise || definition->supports_process_noise) {
      names.push_back(definition->name);
    }
  }
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " or " : ", ";
    text += names[i];
  }
  return text;
}

const EstimatorDefinition& estimator_definition(std::string_view name, std::string_view field) {
  for (const EstimatorDefinition* definition : estimator_definitions()) {
    if (definition->name == name) return *definition;
  }
  throw InputError(field, std::string(name), "must be " + estimator_names_text());
}

std::string parse_estimator(std::string_view name, std::string_view field) {
  return estimator_definition(name, field).name;
}

void check_estimator_supports(const EstimatorDefinition& definition, bool with_process_noise,
                              std::string_view field) {
  if (with_process_noise && !definition.supports_process_noise) {
    throw InputError(field, definition.name,
                     fmt::format("needs a deterministic target: the {} estimates a static or "
                                 "constant-velocity trajectory, so estimation.process_noise_* "
                                 "must be unset or 0 (use {} with process noise)",
                                 definition.title, estimator_names_text(true)));
  }
}

std::unique_ptr<Estimator> make_estimator(const EstimationProblem& problem,
                                          const EstimatorSettings& settings) {
  if (!(settings.covariance_scale > 0.0) || !std::isfinite(settings.covariance_scale)) {
    throw InputError("covariance_scale", format_value(settings.covariance_scale),
                     "must be finite and > 0");
  }
  if (!(settings.mle_decrement_tolerance > 0.0) || settings.mle_max_iterations < 1) {
    throw InputError("mle_decrement_tolerance", format_value(settings.mle_decrement_tolerance),
                     "must be > 0, with mle_max_iterations >= 1");
  }
  const EstimatorDefinition& definition = estimator_definition(settings.name);
  check_estimator_supports(definition, problem.has_process_noise());
  return definition.make(problem, settings);
}

namespace {

// Where the epoch's measurements put the target, algebraically: one aircraft's range (or
// elevation) and bearing inverted, else the weighted least-squares intersection of two or more
// bearing lines.
std::optional<Eigen::Vector2d> algebraic_start(std::span<const Observation> observations) {
  for (const Observation& o : observations) {
    const double bearing = o.value(1);
    if (!std::isfinite(bearing)) continue;
    double rho = std::numeric_limits<double>::quiet_NaN();
    if (std::isfinite(o.value(0))) {
      rho = std::sqrt(std::max(o.value(0) * o.value(0) - o.height_m * o.height_m, 0.0));
    } else if (std::isfinite(o.value(2)) && std::abs(std::tan(o.value(2))) > 1e-6) {
      rho = o.height_m / std::tan(o.value(2));
    }
    if (std::isfinite(rho) && rho > 0.0) {
      return Eigen::Vector2d(o.aircraft_position_m -
                             rho * Eigen::Vector2d(std::cos(bearing), std::sin(bearing)));
    }
  }
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  Eigen::Vector2d right = Eigen::Vector2d::Zero();
  int lines = 0;
  for (const Observation& o : observations) {
    if (!std::isfinite(o.value(1))) continue;
    const Eigen::Vector2d n(std::sin(o.value(1)), -std::cos(o.value(1)));
    normal += n * n.transpose();
    right += n * n.dot(o.aircraft_position_m);
    ++lines;
  }
  if (lines < 2) return std::nullopt;
  // Nearly parallel lines: no fix (relative pivot threshold of criteria.hpp).
  const double det = normal.determinant(), scale = normal.trace();
  if (!(det > 1e-12 * scale * scale)) return std::nullopt;
  return Eigen::Vector2d(normal.ldlt().solve(right));
}

}  // namespace

std::optional<PositionFix> position_fix(const EstimationProblem& problem,
                                        std::span<const Observation> observations) {
  const std::optional<Eigen::Vector2d> start = algebraic_start(observations);
  if (!start) return std::nullopt;
  const detail::MeasuredChannels channels(problem.sensor);
  Eigen::Vector2d position = *start, previous = position, step = Eigen::Vector2d::Zero();
  double previous_cost = std::numeric_limits<double>::infinity();
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  int halvings = 0;
  // Gauss–Newton with step halving on the epoch's own likelihood (2 parameters).
  for (int iteration = 0; iteration < 100; ++iteration) {
    normal.setZero();
    Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
    double cost = 0.0;
    for (const Observation& o : observations) {
      const detail::PredictedChannels predicted = detail::predict_channels(channels, position, o);
      for (const detail::MeasuredChannels::Entry& entry : channels.entries()) {
        // A fix of the position alone: a channel on the velocity (range rate) needs the
        // velocity this epoch cannot give.
        if (entry.uses_velocity) continue;
        const double measured = o.value(entry.index);
        if (!std::isfinite(measured)) continue;
        const ChannelPrediction& h = predicted.channel[static_cast<std::size_t>(entry.index)];
        const double sigma = channels.sigma_at(entry, predicted.slant_m);
        const double r = detail::innovation(entry, measured, h.value) / sigma;
        const Eigen::RowVector2d a = h.jacobian.head<2>() / sigma;
        normal += a.transpose() * a;
        gradient += a.transpose() * r;
        cost += r * r;
      }
    }
    if (!std::isfinite(cost)) return std::nullopt;
    if (cost > previous_cost) {
      if (++halvings > 40) break;
      step *= 0.5;
      position = previous + step;
      continue;
    }
    const Eigen::LLT<Eigen::Matrix2d> factor(normal);
    const double det = normal.determinant(), scale = normal.trace();
    if (factor.info() != Eigen::Success || !(det > 1e-12 * scale * scale)) return std::nullopt;
    step = factor.solve(gradient);
    const double decrement = gradient.dot(step);
    previous = position;
    previous_cost = cost;
    position += step;
    if (decrement < 1e-12) break;
  }
  const Eigen::LLT<Eigen::Matrix2d> factor(normal);
  if (factor.info() != Eigen::Success) return std::nullopt;
  return PositionFix{position, factor.solve(Eigen::Matrix2d::Identity())};
}

}  // namespace standoff
