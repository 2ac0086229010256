#include "standoff/sensing/sensor_model.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string_view>

#include "standoff/error.hpp"
#include "standoff/kinematics.hpp"
#include "standoff/sensing/channels.hpp"

namespace standoff {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

void check_sigma(std::string_view field, double sigma) {
  // σ > 0 (inf allowed) with a representable weight 1/σ².
  if (!(sigma > 0.0) || !std::isfinite(1.0 / (sigma * sigma))) {
    throw InputError(field, format_value(sigma),
                     "must be > 0 with 1/sigma^2 finite (inf allowed: that channel is absent)");
  }
}

void check_range(double range_m) {
  if (!(range_m > 0.0) || !std::isfinite(range_m)) {
    throw InputError("range_m", format_value(range_m), "must be finite and > 0");
  }
}

void check_angle(double theta_rad) {
  if (!std::isfinite(theta_rad)) {
    throw InputError("theta_rad", format_value(theta_rad), "must be finite");
  }
}

void check_pose(const SensingPose& pose) {
  check_range(pose.range_m);
  check_angle(pose.bearing_rad);
  if (!std::isfinite(pose.height_m)) {
    throw InputError("height_m", format_value(pose.height_m), "must be finite");
  }
  if (!std::isfinite(pose.heading_rad)) {
    throw InputError("heading_rad", format_value(pose.heading_rad), "must be finite");
  }
  if (!pose.relative_velocity_mps.allFinite()) {
    throw InputError("relative_velocity_mps", "a non-finite entry", "must be finite");
  }
}

// Angle reduced to [0, 2π).
double positive_angle(double angle_rad) {
  double reduced = std::fmod(angle_rad, kTwoPi);
  if (reduced < 0.0) reduced += kTwoPi;
  return reduced;
}

}  // namespace

std::string_view channel_name(Channel channel) { return measurement_channel(channel).name(); }

bool SensorLimits::unlimited() const {
  return std::isinf(max_range_m) && !field_of_regard_rad && detection_probability == 1.0 &&
         range_sigma_exponent == 0.0;
}

void SensorLimits::validate() const {
  if (!(max_range_m > 0.0)) {  // also false for nan; +inf allowed
    throw InputError("sensor.max_range_m", format_value(max_range_m),
                     "must be > 0 (slant range in metres beyond which nothing is measured; "
                     "leave it out for no limit)");
  }
  if (field_of_regard_rad) {
    const double from = (*field_of_regard_rad)[0], to = (*field_of_regard_rad)[1];
    if (!std::isfinite(from) || !std::isfinite(to) || std::abs(from) > kTwoPi ||
        std::abs(to) > kTwoPi) {
      throw InputError("sensor.field_of_regard_rad",
                       fmt::format("[{}, {}]", format_value(from), format_value(to)),
                       "must be two finite angles in [-2 pi, 2 pi] (azimuth from the heading, "
                       "counter-clockwise positive)");
    }
    const double width = to - from;
    if (!(width > 0.0) || width > kTwoPi * (1.0 + 1e-15)) {
      throw InputError("sensor.field_of_regard_rad",
                       fmt::format("[{}, {}]", format_value(from), format_value(to)),
                       "must be [from, to] with from < to and to - from <= 2 pi (the sector "
                       "runs counter-clockwise from `from` to `to`; an empty sector sees nothing)");
    }
  }
  if (!(detection_probability > 0.0 && detection_probability <= 1.0)) {
    throw InputError("sensor.detection_probability", format_value(detection_probability),
                     "must be in (0, 1] (the probability that a measurement in view arrives)");
  }
  if (!std::isfinite(range_sigma_exponent) || std::abs(range_sigma_exponent) > 10.0) {
    throw InputError("sensor.range_sigma_exponent", format_value(range_sigma_exponent),
                     "must be finite, in [-10, 10] (p of sigma_R(r) = sigma_R (r/r_ref)^p)");
  }
  if (!(std::isfinite(range_sigma_reference_m) && range_sigma_reference_m > 0.0)) {
    throw InputError("sensor.range_sigma_reference_m", format_value(range_sigma_reference_m),
                     "must be finite and > 0 (r_ref of sigma_R(r) = sigma_R (r/r_ref)^p, m)");
  }
  // The magnitude bounds of every length (docs/scenario-files.md; found by fuzz/: r_ref = 1e306
  // made (s/r_ref)^(-2p) overflow to inf).
  if (!(range_sigma_reference_m >= 1e-9 && range_sigma_reference_m <= 1e9)) {
    throw InputError("sensor.range_sigma_reference_m", format_value(range_sigma_reference_m),
                     "must be in [1e-9, 1e9] (r_ref of sigma_R(r) = sigma_R (r/r_ref)^p, m)");
  }
}

void SensorModel::validate() const {
  check_sigma("sensor.range_sigma_m", range_sigma_m);
  check_sigma("sensor.bearing_sigma_rad", bearing_sigma_rad);
  check_sigma("sensor.elevation_sigma_rad", elevation_sigma_rad);
  check_sigma("sensor.range_rate_sigma_mps", range_rate_sigma_mps);
  if (std::isinf(range_sigma_m) && std::isinf(bearing_sigma_rad) &&
      std::isinf(elevation_sigma_rad) && std::isinf(range_rate_sigma_mps)) {
    throw InputError("sensor", "range_sigma_m = inf, bearing_sigma_rad = inf",
                     "at least one channel must have a finite sigma");
  }
  limits.validate();
}

bool SensorModel::measures_velocity() const {
  for (const MeasurementChannel* channel : measurement_channels()) {
    if (channel->uses_velocity() && std::isfinite(channel->sigma(*this))) return true;
  }
  return false;
}

double SensorModel::weight(Channel channel) const {
  const double sigma = measurement_channel(channel).sigma(*this);
  return 1.0 / (sigma * sigma);
}

std::array<double, channel_count> SensorModel::weights() const {
  std::array<double, channel_count> weights{};
  for (int c = 0; c < channel_count; ++c) {
    weights[static_cast<std::size_t>(c)] = weight(static_cast<Channel>(c));
  }
  return weights;
}

double SensorModel::sigma_hat(double standoff_m) const {
  validate();
  if (!(standoff_m > 0.0) || !std::isfinite(standoff_m)) {
    throw InputError("standoff_m", format_value(standoff_m), "must be finite and > 0");
  }
  if (std::isinf(range_sigma_m)) return 0.0;  // bearings only (or elevation only)
  if (std::isinf(bearing_sigma_rad)) return std::numeric_limits<double>::infinity();
  return standoff_m * bearing_sigma_rad / range_sigma_m;
}

SensorModel SensorModel::from_sigma_hat(double sigma_hat, double standoff_m,
                                        double bearing_sigma_rad) {
  if (!(sigma_hat >= 0.0) || !std::isfinite(sigma_hat)) {
    throw InputError("sigma_hat", format_value(sigma_hat),
                     "must be finite and >= 0 (0: bearings only; inf would need sigma_R = 0)");
  }
  if (!(standoff_m > 0.0) || !std::isfinite(standoff_m)) {
    throw InputError("standoff_m", format_value(standoff_m), "must be finite and > 0");
  }
  if (!(bearing_sigma_rad > 0.0) || !std::isfinite(bearing_sigma_rad)) {
    throw InputError("bearing_sigma_rad", format_value(bearing_sigma_rad),
                     "must be finite and > 0");
  }
  SensorModel sensor;
  sensor.bearing_sigma_rad = bearing_sigma_rad;
  sensor.range_sigma_m = sigma_hat == 0.0 ? std::numeric_limits<double>::infinity()
                                          : standoff_m * bearing_sigma_rad / sigma_hat;
  sensor.validate();
  return sensor;
}

double slant_range_m(const SensingPose& pose) {
  return pose.height_m == 0.0 ? pose.range_m : std::hypot(pose.range_m, pose.height_m);
}

double target_azimuth_relative_rad(const SensingPose& pose) {
  return wrap_angle_rad(pose.bearing_rad + M_PI - pose.heading_rad);
}

ViewLoss view_loss(const SensorLimits& limits, const SensingPose& pose) {
  if (slant_range_m(pose) > limits.max_range_m) return ViewLoss::max_range;
  if (limits.field_of_regard_rad) {
    const double from = (*limits.field_of_regard_rad)[0], to = (*limits.field_of_regard_rad)[1];
    const double width = to - from;
    if (width < kTwoPi) {
      const double offset = positive_angle(target_azimuth_relative_rad(pose) - from);
      if (offset > width) return ViewLoss::field_of_regard;
    }
  }
  if (pose.occluded) return ViewLoss::terrain;
  return ViewLoss::none;
}

bool in_view(const SensorLimits& limits, const SensingPose& pose) {
  return view_loss(limits, pose) == ViewLoss::none;
}

// The pose as the channels see it: d = ρ [cos θ, sin θ], Δh, v_a − v_t.
ChannelGeometry channel_geometry(const SensingPose& pose) {
  const Eigen::Vector2d offset =
      pose.range_m * Eigen::Vector2d(std::cos(pose.bearing_rad), std::sin(pose.bearing_rad));
  return ChannelGeometry::between(offset, Eigen::Vector2d::Zero(), pose.height_m,
                                  pose.relative_velocity_mps);
}

// h and ∂h/∂p_t are the channels' own (channels.hpp; src/sensing/channels/), evaluated at the
// pose: the estimators evaluate the same functions.
ChannelVector measure(const SensingPose& pose) {
  check_pose(pose);
  const ChannelGeometry geometry = channel_geometry(pose);
  ChannelVector value;
  for (const MeasurementChannel* channel : measurement_channels()) {
    value(static_cast<int>(channel->channel())) = channel->predict(geometry).value;
  }
  return value;
}

Eigen::Matrix<double, channel_count, 4> measurement_jacobian(const SensingPose& pose) {
  check_pose(pose);
  const ChannelGeometry geometry = channel_geometry(pose);
  Eigen::Matrix<double, channel_count, 4> jacobian;
  for (const MeasurementChannel* channel : measurement_channels()) {
    jacobian.row(static_cast<int>(channel->channel())) = channel->predict(geometry).jacobian;
  }
  return jacobian;
}

ChannelInformation channel_information(const SensorLimits& limits, const SensingPose& pose) {
  check_pose(pose);
  ChannelInformation channels;
  if (!in_view(limits, pose)) {
    for (Eigen::Matrix2d& unit : channels.unit) unit.setZero();
    return channels;
  }
  const double c = std::cos(pose.bearing_rad), s = std::sin(pose.bearing_rad);
  Eigen::Matrix2d radial, tangential;
  radial << c * c, c * s, c * s, s * s;        // u uᵀ, u = [cos θ, sin θ]
  tangential << s * s, -c * s, -c * s, c * c;  // v vᵀ, v = [sin θ, −cos θ]
  const double rho = pose.range_m;
  const double probability = limits.detection_probability;
  double range_factor = probability;
  double elevation_factor = 0.0;
  if (pose.height_m != 0.0) {
    const double slant = slant_range_m(pose);
    const double cosine = rho / slant;  // ∂s/∂ρ
    range_factor *= cosine * cosine;
    const double elevation_rate = pose.height_m / (slant * slant);
    elevation_factor = probability * elevation_rate * elevation_rate;
  }
  if (limits.range_sigma_exponent != 0.0) {
    // σ_R(s)² = σ_R² (s/r_ref)^(2p): the unit range information scales by (s/r_ref)^(−2p).
    range_factor *= std::pow(slant_range_m(pose) / limits.range_sigma_reference_m,
                             -2.0 * limits.range_sigma_exponent);
    if (!std::isfinite(range_factor)) {  // a range noise of 0 (or inf) in double precision
      throw InfeasibleError(fmt::format(
          "sensor.range_sigma_exponent = {}: the range noise sigma_R (s/r_ref)^p leaves the "
          "range of a double at slant range s = {} m (range_sigma_reference_m = {})",
          format_value(limits.range_sigma_exponent), format_value(slant_range_m(pose)),
          format_value(limits.range_sigma_reference_m)));
    }
  }
  channels.unit[0] = range_factor * radial;
  channels.unit[1] = (probability / (rho * rho)) * tangential;
  channels.unit[2] = elevation_factor * radial;
  channels.unit[3].setZero();  // the range rate: velocity_channel_information()
  return channels;
}

Eigen::Matrix2d measurement_information(const SensorModel& sensor, const SensingPose& pose) {
  sensor.validate();
  const ChannelInformation channels = channel_information(sensor.limits, pose);
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
  const std::array<double, channel_count> weights = sensor.weights();
  for (int c = 0; c < channel_count; ++c) {
    if (weights[c] != 0.0) information += weights[c] * channels.unit[c];
  }
  return information;
}

Eigen::Matrix4d velocity_channel_information(const SensorModel& sensor, const SensingPose& pose) {
  check_pose(pose);
  Eigen::Matrix4d information = Eigen::Matrix4d::Zero();
  if (!in_view(sensor.limits, pose)) return information;
  const ChannelGeometry geometry = channel_geometry(pose);
  for (const MeasurementChannel* channel : measurement_channels()) {
    if (!channel->uses_velocity()) continue;
    const double sigma = channel->sigma(sensor);
    if (!std::isfinite(sigma)) continue;
    const double noise = channel->sigma_at(sigma, sensor.limits, geometry.slant_m);
    const Eigen::RowVector4d jacobian = channel->predict(geometry).jacobian;
    information.noalias() +=
        (sensor.limits.detection_probability / (noise * noise)) * jacobian.transpose() * jacobian;
  }
  return information;
}

// Eq. 18, as the true derivative of h = [r, θ] with respect to the target position p_t, where
// r = ‖p_a − p_t‖ and θ = atan2(y_a − y_t, x_a − x_t):
//   ∂r/∂p_t = −[cos θ, sin θ],   ∂θ/∂p_t = [sin θ, −cos θ] / r.
// Eq. 18 prints the first row with the opposite sign (the derivative with respect to the
// aircraft position); the sign of a row does not change Hᵀ R⁻¹ H. Domain: range_m > 0.
Eigen::Matrix2d measurement_jacobian_position(double range_m, double theta_rad) {
  check_range(range_m);
  check_angle(theta_rad);
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  Eigen::Matrix2d jacobian;
  jacobian << -c, -s, s / range_m, -c / range_m;
  return jacobian;
}

// Eq. 35: the constant-velocity state [x, y, ẋ, ẏ]; a measurement does not see the velocity.
Eigen::Matrix<double, 2, 4> measurement_jacobian_constant_velocity(double range_m,
                                                                   double theta_rad) {
  Eigen::Matrix<double, 2, 4> jacobian = Eigen::Matrix<double, 2, 4>::Zero();
  jacobian.leftCols<2>() = measurement_jacobian_position(range_m, theta_rad);
  return jacobian;
}

ChannelInformation channel_information(double range_m, double theta_rad) {
  check_range(range_m);
  check_angle(theta_rad);
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  const double inverse_range_squared = 1.0 / (range_m * range_m);
  ChannelInformation channels;
  channels.unit[0] << c * c, c * s, c * s, s * s;    // u uᵀ, u = [cos θ, sin θ]
  channels.unit[1] << s * s, -c * s, -c * s, c * c;  // v vᵀ / r², v = [sin θ, −cos θ]
  channels.unit[1] *= inverse_range_squared;
  channels.unit[2].setZero();  // Δh = 0: the elevation carries no information
  channels.unit[3].setZero();  // the range rate: velocity_channel_information()
  return channels;
}

// Corrected Eq. 19 for one aircraft: (1,1) c²a + s²b, (1,2) cs(a − b), (2,2) s²a + c²b, with
// a = 1/σ_R² and b = 1/(r²σ_θ²). A channel with σ = inf contributes exactly zero.
Eigen::Matrix2d measurement_information(const SensorModel& sensor, double range_m,
                                        double theta_rad) {
  sensor.validate();
  if (sensor.limits.field_of_regard_rad) {
    throw InputError("sensor.field_of_regard_rad", "set",
                     "needs the aircraft heading: use measurement_information(sensor, pose)");
  }
  if (sensor.limits.unlimited()) {
    const ChannelInformation channels = channel_information(range_m, theta_rad);
    Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
    const double range_weight = sensor.range_weight();
    const double bearing_weight = sensor.bearing_weight();
    if (range_weight != 0.0) information += range_weight * channels.range();
    if (bearing_weight != 0.0) information += bearing_weight * channels.bearing();
    return information;
  }
  return measurement_information(sensor, SensingPose{range_m, theta_rad, 0.0, 0.0});
}

}  // namespace standoff
