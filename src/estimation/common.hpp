#pragma once
// Internal helpers shared by the estimators (not installed).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <memory>
#include <span>

#include "standoff/estimation/estimators.hpp"
#include "standoff/kinematics.hpp"
#include "standoff/sensing/channels.hpp"

namespace standoff::detail {

// The channels the sensor measures (finite σ), in the order of h, as every estimator iterates
// them: each with its plug-in (sensing/channels.hpp: h, ∂h/∂x, noise) and its σ. The noise is
// modelled at the *estimated* geometry (σ_R(ŝ) = σ_R (ŝ/r_ref)^p at the estimated slant range
// ŝ: the truth is not known to an estimator).
class MeasuredChannels {
 public:
  struct Entry {
    const MeasurementChannel* channel = nullptr;
    int index = 0;  // Channel index: the entry of Observation::value
    double sigma = 0.0;
    // The channel's declarations, read once (the estimators' inner loops test them).
    Channel id = Channel::range;
    bool angular = false;
    bool uses_velocity = false;
    bool slant_dependent_noise = false;
  };
  explicit MeasuredChannels(const SensorModel& sensor) : limits_(sensor.limits) {
    for (const MeasurementChannel* channel : measurement_channels()) {
      const double sigma = channel->sigma(sensor);
      if (!std::isfinite(sigma)) continue;
      entries_[static_cast<std::size_t>(count_++)] =
          Entry{channel,
                static_cast<int>(channel->channel()),
                sigma,
                channel->channel(),
                channel->angular(),
                channel->uses_velocity(),
                channel->noise_depends_on_slant(sensor.limits)};
    }
  }
  std::span<const Entry> entries() const {
    return {entries_.data(), static_cast<std::size_t>(count_)};
  }
  // σ of the entry at the (estimated) slant range.
  double sigma_at(const Entry& entry, double slant_m) const {
    if (!entry.slant_dependent_noise) return entry.sigma;
    return entry.channel->sigma_at(entry.sigma, limits_, slant_m);
  }

 private:
  std::array<Entry, channel_count> entries_{};
  int count_ = 0;
  SensorLimits limits_;
};

// Innovation z_c − h_c, with an angle's difference wrapped to (−π, π].
inline double innovation(const MeasuredChannels::Entry& entry, double measured, double predicted) {
  const double difference = measured - predicted;
  return entry.angular ? wrap_angle_rad(difference) : difference;
}

// h_c and ∂h_c/∂x of every measured channel of one observation at the target state (the
// channels' own implementation; sensing/channels.hpp). `finite` is false when one of them is
// not (the target on the aircraft's vertical).
struct PredictedChannels {
  std::array<ChannelPrediction, channel_count> channel;  // entries of the measured channels
  double slant_m = 0.0;
  bool finite = true;
};
// The geometry of one observation at a target state x = [p_t] or [p_t, v_t] (the static model:
// v_t = 0).
template <typename State>
ChannelGeometry observation_geometry(const Observation& observation, const State& state) {
  Eigen::Vector2d target_velocity = Eigen::Vector2d::Zero();
  if constexpr (State::RowsAtCompileTime == 4) target_velocity = state.template tail<2>();
  return ChannelGeometry::between(observation.aircraft_position_m, state.template head<2>(),
                                  observation.height_m,
                                  observation.aircraft_velocity_mps - target_velocity);
}

template <typename State>
PredictedChannels predict_channels(const MeasuredChannels& channels, const State& state,
                                   const Observation& observation) {
  const ChannelGeometry geometry = observation_geometry(observation, state);
  PredictedChannels out;
  out.slant_m = geometry.slant_m;
  for (const MeasuredChannels::Entry& entry : channels.entries()) {
    ChannelPrediction& prediction = out.channel[static_cast<std::size_t>(entry.index)];
    prediction = entry.channel->predict(geometry);
    out.finite = out.finite && std::isfinite(prediction.value) && prediction.jacobian.allFinite();
  }
  return out;
}

// Φ and Q of the problem as fixed-size matrices.
template <int D>
Eigen::Matrix<double, D, D> transition(const EstimationProblem& problem) {
  Eigen::Matrix<double, D, D> phi = Eigen::Matrix<double, D, D>::Identity();
  if constexpr (D == 4) phi.template topRightCorner<2, 2>().diagonal().setConstant(problem.step_s);
  return phi;
}
template <int D>
Eigen::Matrix<double, D, D> process_noise(const EstimationProblem& problem) {
  if (problem.information.process_noise) {
    return Eigen::Matrix<double, D, D>(*problem.information.process_noise);
  }
  return Eigen::Matrix<double, D, D>::Zero();
}

}  // namespace standoff::detail
