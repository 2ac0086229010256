#pragma once
// Internal (not installed): the fixed-size kernels of the Fisher recursion shared by
// fisher.cpp (direct recursion) and basis.cpp (information basis).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <span>

#include "spd.hpp"
#include "standoff/information/fisher.hpp"

namespace standoff::detail {

// N aircraft evenly spaced at r_min collect (N/2)(1/σ_R² + 1/(r_min²σ_θ²)) I per epoch (their
// range and bearing directions sum to an isotropic matrix); N = 2 is Eq. 22's configuration.
inline double ideal_team_scale(int aircraft) { return aircraft / 2.0; }

// Ĵ = Φ⁻ᵀ J Φ⁻¹ = (Φ J⁻¹ Φᵀ)⁻¹: the prediction step of Eq. 15 in information form, exact and
// without any inverse of J. Static model: Φ = I. Constant velocity (Eq. 34): Φ⁻¹ is Φ with
// T_s → −T_s, and with J = [[P, X], [Xᵀ, V]] (position, cross, velocity blocks)
//   Ĵ = [[P, X − T P], [Xᵀ − T P, V − T (X + Xᵀ) + T² P]],
// which is exactly symmetric when J is.
template <int N>
Square<N> propagate_information(const Square<N>& information, double step_s) {
  if constexpr (N == 2) {
    (void)step_s;
    return information;
  } else {
    static_assert(N == 4, "state dimension is 2 or 4");
    const Eigen::Matrix2d p = information.template topLeftCorner<2, 2>();
    const Eigen::Matrix2d x = information.template topRightCorner<2, 2>();
    const Eigen::Matrix2d v = information.template bottomRightCorner<2, 2>();
    const Eigen::Matrix2d cross = x - step_s * p;
    Square<N> propagated;
    propagated.template topLeftCorner<2, 2>() = p;
    propagated.template topRightCorner<2, 2>() = cross;
    propagated.template bottomLeftCorner<2, 2>() = cross.transpose();
    propagated.template bottomRightCorner<2, 2>() =
        v - step_s * (x + x.transpose()) + (step_s * step_s) * p;
    return propagated;
  }
}

// Q = G Gᵀ from the eigendecomposition of Q (handles singular Q: eigenvalues at round-off level
// relative to the largest are dropped, the matching columns of G are zero).
template <int N>
struct ProcessNoiseFactor {
  Square<N> g = Square<N>::Zero();
  bool active = false;  // false: Q = 0, the deterministic recursion
};

// Q = G Gᵀ (above); defined, for N = 2 and 4, in recursion.cpp, so that the eigensolver is
// compiled once.
template <int N>
ProcessNoiseFactor<N> factor_process_noise(const Eigen::MatrixXd& process_noise);

// (Ĵ⁻¹ + G Gᵀ)⁻¹ for an active noise factor, positive semidefinite by construction (recursion.cpp,
// N = 2 and 4: the LDLᵀ and Cholesky factorisations compiled once).
template <int N>
Square<N> add_active_process_noise(const Square<N>& predicted, const ProcessNoiseFactor<N>& noise);

// The process-noise step; the deterministic case (Q = 0, the paper's) stays inline.
template <int N>
inline Square<N> add_process_noise(const Square<N>& predicted, const ProcessNoiseFactor<N>& noise) {
  if (!noise.active) return predicted;
  return add_active_process_noise<N>(predicted, noise);
}

// One prediction step J_{k-1} → (Φ J_{k-1}⁻¹ Φᵀ + Q)⁻¹.
template <int N>
Square<N> predict(const Square<N>& information, double step_s, const ProcessNoiseFactor<N>& noise) {
  return add_process_noise<N>(propagate_information<N>(information, step_s), noise);
}

// Per-channel information of every aircraft at one epoch (row of the geometry), summed, per unit
// weight: range = Σ U_range, bearing = Σ U_bearing, elevation = Σ U_elevation (sensor_model.hpp;
// the weights are applied by the caller). The paper's case (no heights, no limits) takes the
// direct form Σ u uᵀ, Σ v vᵀ / r² (corrected Eq. 19).
struct EpochChannels {
  Eigen::Matrix2d range = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d bearing = Eigen::Matrix2d::Zero();
  Eigen::Matrix2d elevation = Eigen::Matrix2d::Zero();
};

// Σ u uᵀ and Σ v vᵀ / r² over aircraft i = 0..count−1 at (range(i), bearing(i)).
template <typename Range, typename Bearing>
EpochChannels planar_channels(int count, Range&& range_of, Bearing&& bearing_of) {
  EpochChannels sum;
  for (int i = 0; i < count; ++i) {
    const double range = range_of(i);
    const double theta = bearing_of(i);
    const double c = std::cos(theta), s = std::sin(theta);
    const double inverse_range_squared = 1.0 / (range * range);
    sum.range(0, 0) += c * c;
    sum.range(0, 1) += c * s;
    sum.range(1, 1) += s * s;
    sum.bearing(0, 0) += s * s * inverse_range_squared;
    sum.bearing(0, 1) -= c * s * inverse_range_squared;
    sum.bearing(1, 1) += c * c * inverse_range_squared;
  }
  sum.range(1, 0) = sum.range(0, 1);
  sum.bearing(1, 0) = sum.bearing(0, 1);
  return sum;
}

inline EpochChannels planar_epoch_channels(const SensingGeometry& geometry, int row) {
  return planar_channels(
      geometry.aircraft(), [&](int i) { return geometry.range_m(row, i); },
      [&](int i) { return geometry.bearing_rad(row, i); });
}

// Whether the geometry and the limits reduce to the paper's planar, unlimited case.
inline bool is_planar_unlimited(const SensingGeometry& geometry, const SensorLimits& limits) {
  return limits.unlimited() && (!geometry.has_heights() || geometry.height_m.isZero(0.0)) &&
         !geometry.has_occlusion();
}

inline EpochChannels epoch_channels(const SensingGeometry& geometry, const SensorLimits& limits,
                                    bool planar_unlimited, int row) {
  if (planar_unlimited) return planar_epoch_channels(geometry, row);
  EpochChannels sum;
  for (int i = 0; i < geometry.aircraft(); ++i) {
    const ChannelInformation channels = channel_information(limits, geometry.pose(row, i));
    sum.range += channels.range();
    sum.bearing += channels.bearing();
    sum.elevation += channels.elevation();
  }
  return sum;
}

// The same for a list of poses (one per aircraft), as InformationFilter::update() gets them;
// the same arithmetic as epoch_channels() for the same epoch.
inline EpochChannels pose_channels(const SensorLimits& limits, std::span<const SensingPose> poses) {
  bool planar = limits.unlimited();
  for (const SensingPose& pose : poses) planar = planar && pose.height_m == 0.0 && !pose.occluded;
  if (planar) {
    const int count = static_cast<int>(poses.size());
    return planar_channels(
        count, [&](int i) { return poses[static_cast<std::size_t>(i)].range_m; },
        [&](int i) { return poses[static_cast<std::size_t>(i)].bearing_rad; });
  }
  EpochChannels sum;
  for (const SensingPose& pose : poses) {
    const ChannelInformation channels = channel_information(limits, pose);
    sum.range += channels.range();
    sum.bearing += channels.bearing();
    sum.elevation += channels.elevation();
  }
  return sum;
}

// Σ_i H_iᵀ R⁻¹ H_i at one epoch: Σ_c w_c · channel_c, where a channel with zero weight
// (σ = inf) contributes exactly zero.
inline Eigen::Matrix2d epoch_information(const EpochChannels& channels,
                                         const std::array<double, channel_count>& weights) {
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
  if (weights[0] != 0.0) information += weights[0] * channels.range;
  if (weights[1] != 0.0) information += weights[1] * channels.bearing;
  if (weights[2] != 0.0) information += weights[2] * channels.elevation;
  return information;
}

// The ideal team's measurement information per epoch, w·I₂ (fisher.hpp): P_d (f_R/σ_R² +
// 1/(r_min²σ_θ²)) times (N/2); the paper's expression exactly when the sensor is unlimited.
inline double ideal_weight(const SensorModel& sensor, double standoff_m, int aircraft) {
  if (sensor.limits.unlimited()) {
    return ideal_team_scale(aircraft) *
           (sensor.range_weight() + sensor.bearing_weight() / (standoff_m * standoff_m));
  }
  const SensorLimits& limits = sensor.limits;
  double range_factor = 1.0;
  if (limits.range_sigma_exponent != 0.0) {
    range_factor =
        std::pow(standoff_m / limits.range_sigma_reference_m, -2.0 * limits.range_sigma_exponent);
  }
  return ideal_team_scale(aircraft) * limits.detection_probability *
         (range_factor * sensor.range_weight() +
          sensor.bearing_weight() / (standoff_m * standoff_m));
}

template <int N>
void add_to_position(Square<N>& information, const Eigen::Matrix2d& position) {
  information.template topLeftCorner<2, 2>() += position;
}

template <int N>
Square<N> to_fixed(const Eigen::MatrixXd& matrix) {
  return Square<N>(matrix);
}

}  // namespace standoff::detail
