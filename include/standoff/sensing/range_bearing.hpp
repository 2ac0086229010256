#pragma once
// Range–bearing sensor of Sec. III (Eq. 17): z = [r, θ] + v, v ~ N(0, diag(σ_R², σ_θ²)).
// Either σ may be +inf: that channel then carries no information (σ_R = inf: bearings-only;
// σ_θ = inf: range-only, "pure trilateration").
#include <Eigen/Core>

namespace standoff {

struct RangeBearingSensor {
  double range_sigma_m = 52.35;
  double bearing_sigma_rad = 0.017453292519943295;  // 1 deg

  // Throws InputError unless both sigmas are > 0 (inf allowed) with 1/σ² finite, and not both
  // inf. Field names: "sensor.range_sigma_m", "sensor.bearing_sigma_rad".
  void validate() const;
  // 1/σ_R² and 1/σ_θ² (0 for an infinite sigma).
  double range_weight() const;
  double bearing_weight() const;
  // σ̂ = r_min σ_θ / σ_R (docs/design.md), with r_min the standoff radius: 0 when σ_R = inf,
  // inf when σ_θ = inf. Throws InputError for an invalid sensor or standoff_m not finite > 0.
  double sigma_hat(double standoff_m) const;
  // The sensor with σ_θ = bearing_sigma_rad and σ_R = r_min σ_θ / σ̂ (σ̂ = 0: σ_R = inf, bearings
  // only). Domain: σ̂ finite and >= 0, standoff_m and bearing_sigma_rad finite and > 0.
  static RangeBearingSensor from_sigma_hat(double sigma_hat, double standoff_m,
                                           double bearing_sigma_rad);
};

// Eq. 18: Jacobian of [r, θ] with respect to the target position, for an aircraft at polar
// position (range_m, theta_rad) seen from the target: [[−cos θ, −sin θ], [sin θ, −cos θ]/r].
// This is the true derivative; Eq. 18 prints the range row with the opposite sign (that row is
// the derivative with respect to the aircraft position), which leaves Hᵀ R⁻¹ H unchanged.
// Domain: range_m finite and > 0, theta_rad finite (InputError otherwise).
Eigen::Matrix2d measurement_jacobian_position(double range_m, double theta_rad);
// Eq. 35: the same for the constant-velocity state [x, y, ẋ, ẏ] (velocity columns zero).
Eigen::Matrix<double, 2, 4> measurement_jacobian_constant_velocity(double range_m,
                                                                   double theta_rad);

// Per-channel information of one measurement, per unit weight: the range channel gives u uᵀ
// (u = [cos θ, sin θ]), the bearing channel v vᵀ / r² (v = [sin θ, -cos θ]); so
// Hᵀ R⁻¹ H = range_weight · range + bearing_weight · bearing  (Eq. 19, corrected).
struct ChannelInformation {
  Eigen::Matrix2d range;
  Eigen::Matrix2d bearing;
};
ChannelInformation channel_information(double range_m, double theta_rad);

// Hᵀ R⁻¹ H on the target position for one measurement (Eq. 19 / 20 for one aircraft).
Eigen::Matrix2d measurement_information(const RangeBearingSensor& sensor, double range_m,
                                        double theta_rad);

}  // namespace standoff
