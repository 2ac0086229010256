#include "standoff/sensing/range_bearing.hpp"

#include <cmath>
#include <limits>
#include <string_view>

#include "standoff/error.hpp"

namespace standoff {
namespace {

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

}  // namespace

void RangeBearingSensor::validate() const {
  check_sigma("sensor.range_sigma_m", range_sigma_m);
  check_sigma("sensor.bearing_sigma_rad", bearing_sigma_rad);
  if (std::isinf(range_sigma_m) && std::isinf(bearing_sigma_rad)) {
    throw InputError("sensor", "range_sigma_m = inf, bearing_sigma_rad = inf",
                     "at least one channel must have a finite sigma");
  }
}

double RangeBearingSensor::range_weight() const { return 1.0 / (range_sigma_m * range_sigma_m); }

double RangeBearingSensor::bearing_weight() const {
  return 1.0 / (bearing_sigma_rad * bearing_sigma_rad);
}

double RangeBearingSensor::sigma_hat(double standoff_m) const {
  validate();
  if (!(standoff_m > 0.0) || !std::isfinite(standoff_m)) {
    throw InputError("standoff_m", format_value(standoff_m), "must be finite and > 0");
  }
  if (std::isinf(range_sigma_m)) return 0.0;  // bearings only (σ_θ is finite here)
  if (std::isinf(bearing_sigma_rad)) return std::numeric_limits<double>::infinity();
  return standoff_m * bearing_sigma_rad / range_sigma_m;
}

RangeBearingSensor RangeBearingSensor::from_sigma_hat(double sigma_hat, double standoff_m,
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
  RangeBearingSensor sensor;
  sensor.bearing_sigma_rad = bearing_sigma_rad;
  sensor.range_sigma_m = sigma_hat == 0.0 ? std::numeric_limits<double>::infinity()
                                          : standoff_m * bearing_sigma_rad / sigma_hat;
  sensor.validate();
  return sensor;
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
  channels.range << c * c, c * s, c * s, s * s;      // u uᵀ, u = [cos θ, sin θ]
  channels.bearing << s * s, -c * s, -c * s, c * c;  // v vᵀ / r², v = [sin θ, −cos θ]
  channels.bearing *= inverse_range_squared;
  return channels;
}

// Corrected Eq. 19 for one aircraft: (1,1) c²a + s²b, (1,2) cs(a − b), (2,2) s²a + c²b, with
// a = 1/σ_R² and b = 1/(r²σ_θ²). A channel with σ = inf contributes exactly zero.
Eigen::Matrix2d measurement_information(const RangeBearingSensor& sensor, double range_m,
                                        double theta_rad) {
  sensor.validate();
  const ChannelInformation channels = channel_information(range_m, theta_rad);
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
  const double range_weight = sensor.range_weight();
  const double bearing_weight = sensor.bearing_weight();
  if (range_weight != 0.0) information += range_weight * channels.range;
  if (bearing_weight != 0.0) information += bearing_weight * channels.bearing;
  return information;
}

}  // namespace standoff
