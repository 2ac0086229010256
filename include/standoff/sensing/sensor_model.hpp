#pragma once
// The measurement model (Sec. III, Eq. 17, generalised; docs/design.md, "Measurement model").
//
// Each aircraft measures the target through up to three channels, each with its own Gaussian
// noise: the slant range s, the bearing θ (the azimuth in the ground plane; the paper's polar
// angle of the aircraft seen from the target) and, optionally, the elevation ε. The estimated
// state is the target's ground-plane state, so with horizontal offset d = p_a − p_t (ρ = ‖d‖,
// u = d/ρ = [cos θ, sin θ], v = [sin θ, −cos θ]) and height Δh = h_a − h_t (s = √(ρ² + Δh²)):
//   h = [s, θ, ε = atan2(Δh, ρ)],
//   ∂s/∂p_t = −(ρ/s) uᵀ,   ∂θ/∂p_t = vᵀ/ρ,   ∂ε/∂p_t = (Δh/s²) uᵀ,
// and the information of one measurement is Σ_c w_c U_c with the per-channel unit information
//   U_range = (ρ/s)² (s/r_ref)^(−2p) uuᵀ,  U_bearing = vvᵀ/ρ²,  U_elevation = (Δh/s²)² uuᵀ,
// each multiplied by the detection probability P_d (expected information) and by the
// visibility (s ≤ max_range_m and the target inside the field of regard), w_c = 1/σ_c². With
// Δh = 0, no limits and P_d = 1 this is Eq. 19 (corrected) exactly. Units: SI, radians.
#include <Eigen/Core>
#include <array>
#include <limits>
#include <optional>
#include <string_view>

namespace standoff {

// The measurement channels, in the order of h and of every per-channel array.
enum class Channel : int { range = 0, bearing = 1, elevation = 2, range_rate = 3 };
inline constexpr int channel_count = 4;
// "range", "bearing", "elevation", "range_rate".
std::string_view channel_name(Channel channel);

// What the sensor can see. Defaults: everything, always (the paper).
struct SensorLimits {
  // Largest slant range at which the sensor measures, m (inf: no limit). > 0.
  double max_range_m = std::numeric_limits<double>::infinity();
  // Azimuth sector [from, to] in which the target must lie, measured from the aircraft's heading,
  // counter-clockwise positive, radians (e.g. [π/4, 3π/4] for a left-looking gimbal). The sector
  // runs counter-clockwise from `from` to `to`; its width is in (0, 2π]. Unset: all around.
  std::optional<std::array<double, 2>> field_of_regard_rad;
  // Probability that a measurement in view arrives, in (0, 1]. The bound uses the expected
  // information P_d·HᵀR⁻¹H.
  double detection_probability = 1.0;
  // Range-dependent range noise σ_R(s) = σ_R (s / r_ref)^p; p = 0 (default) is constant noise.
  double range_sigma_exponent = 0.0;
  double range_sigma_reference_m = 1.0;  // r_ref > 0, used only when p ≠ 0

  // True when nothing is limited (the paper's sensor).
  bool unlimited() const;
  void validate() const;  // InputError naming "sensor.<key>"
};

struct SensorModel {
  SensorModel() = default;
  // The paper's range–bearing sensor (and optionally the elevation channel and limits).
  SensorModel(double range_sigma, double bearing_sigma,
              double elevation_sigma = std::numeric_limits<double>::infinity(),
              SensorLimits sensor_limits = {})
      : range_sigma_m(range_sigma),
        bearing_sigma_rad(bearing_sigma),
        elevation_sigma_rad(elevation_sigma),
        limits(sensor_limits) {}

  double range_sigma_m = 52.35;                     // σ_R (inf: not measured)
  double bearing_sigma_rad = 0.017453292519943295;  // σ_θ = 1° (inf: not measured)
  double elevation_sigma_rad = std::numeric_limits<double>::infinity();  // σ_ε (inf: not measured)
  // σ_ṙ of the range rate (Doppler), m/s (inf: not measured); needs the constant-velocity model.
  double range_rate_sigma_mps = std::numeric_limits<double>::infinity();
  SensorLimits limits;

  // Throws InputError unless every sigma is > 0 (inf allowed) with 1/σ² finite and at least one
  // channel is measured; and the limits are valid. Field names "sensor.range_sigma_m", ...
  void validate() const;
  // w_c = 1/σ_c² (0 for an infinite sigma).
  double weight(Channel channel) const;
  // Whether a measured channel (finite σ) depends on the target velocity (range rate).
  bool measures_velocity() const;
  double range_weight() const { return weight(Channel::range); }
  double bearing_weight() const { return weight(Channel::bearing); }
  double elevation_weight() const { return weight(Channel::elevation); }
  std::array<double, channel_count> weights() const;
  // σ̂ = r_min σ_θ / σ_R (docs/design.md), with r_min the standoff radius: 0 when σ_R = inf,
  // inf when σ_θ = inf. Throws InputError for an invalid sensor or standoff_m not finite > 0.
  double sigma_hat(double standoff_m) const;
  // The sensor with σ_θ = bearing_sigma_rad and σ_R = r_min σ_θ / σ̂ (σ̂ = 0: σ_R = inf, bearings
  // only); elevation not measured, no limits. Domain: σ̂ finite and >= 0, standoff_m and
  // bearing_sigma_rad finite and > 0.
  static SensorModel from_sigma_hat(double sigma_hat, double standoff_m, double bearing_sigma_rad);
};

// Where one aircraft is relative to the target at one epoch.
struct SensingPose {
  double range_m = 0.0;      // horizontal distance ρ > 0 (the paper's r)
  double bearing_rad = 0.0;  // θ = atan2(y_a − y_t, x_a − x_t)
  double height_m = 0.0;     // Δh = h_aircraft − h_target (any sign)
  double heading_rad = 0.0;  // aircraft heading ψ (used only by the field of regard)
  // v_a − v_t: the aircraft's ground velocity at the epoch minus the target's, horizontal
  // (altitudes are constant), m/s. Used only by the channels that depend on the velocity.
  Eigen::Vector2d relative_velocity_mps{0.0, 0.0};
  // The terrain blocks the line of sight from the sensor to the target ([terrain]; the caller
  // tests it, terrain/elevation.hpp): the target is not measured, like outside the field of
  // regard.
  bool occluded = false;
};

// s = √(ρ² + Δh²) (exactly ρ when Δh = 0).
double slant_range_m(const SensingPose& pose);
// The azimuth of the target seen from the aircraft, relative to its heading, wrap(θ + π − ψ), in
// (−π, π]: what the field of regard is compared with.
double target_azimuth_relative_rad(const SensingPose& pose);
// Whether the sensor sees the target from this pose (max range and field of regard; P_d aside).
bool in_view(const SensorLimits& limits, const SensingPose& pose);
// Why the sensor does not see the target from this pose: the first limit it fails, max range
// before field of regard (a target beyond the range is not seen however the sensor points),
// then the terrain (pose.occluded), or none when in view. in_view() is view_loss() ==
// ViewLoss::none.
enum class ViewLoss { none, max_range, field_of_regard, terrain };
ViewLoss view_loss(const SensorLimits& limits, const SensingPose& pose);

// h: the noise-free measurement [s, θ, ε, ṙ] of one aircraft (one entry per channel, in order).
using ChannelVector = Eigen::Matrix<double, channel_count, 1>;
ChannelVector measure(const SensingPose& pose);
// ∂h/∂[p_t, v_t] (rows: the channels in order; columns: target x, y, ẋ, ẏ). Domain: ρ > 0,
// finite. The position channels' velocity columns are zero.
Eigen::Matrix<double, channel_count, 4> measurement_jacobian(const SensingPose& pose);

// Per-channel information of one measurement per unit weight (see the header comment): visibility,
// P_d and the range-dependent factor included; zero matrices when out of view. Only the channels
// on the target position: a channel that depends on the velocity (range rate) has a zero entry
// here, its information is velocity_channel_information()'s.
struct ChannelInformation {
  std::array<Eigen::Matrix2d, channel_count> unit;
  const Eigen::Matrix2d& range() const { return unit[0]; }
  const Eigen::Matrix2d& bearing() const { return unit[1]; }
  const Eigen::Matrix2d& elevation() const { return unit[2]; }
};
ChannelInformation channel_information(const SensorLimits& limits, const SensingPose& pose);
// Σ_c w_c U_c: Hᵀ R⁻¹ H on the target position for one measurement, with R the noise of the
// measured channels at this pose (and P_d).
Eigen::Matrix2d measurement_information(const SensorModel& sensor, const SensingPose& pose);
// Σ_c w_c P_d ∂h_cᵀ ∂h_c on the full state [x, y, ẋ, ẏ] over the measured channels that depend on
// the velocity (zero when none is measured or the target is out of view): the constant-velocity
// bound adds it to the position information above.
Eigen::Matrix4d velocity_channel_information(const SensorModel& sensor, const SensingPose& pose);

// ---- the paper's 2-D range–bearing forms (Δh = 0, no limits) ---------------------------------

// Eq. 18: Jacobian of [r, θ] with respect to the target position, for an aircraft at polar
// position (range_m, theta_rad) seen from the target: [[−cos θ, −sin θ], [sin θ, −cos θ]/r].
// This is the true derivative; Eq. 18 prints the range row with the opposite sign (that row is
// the derivative with respect to the aircraft position), which leaves Hᵀ R⁻¹ H unchanged.
// Domain: range_m finite and > 0, theta_rad finite (InputError otherwise).
Eigen::Matrix2d measurement_jacobian_position(double range_m, double theta_rad);
// Eq. 35: the same for the constant-velocity state [x, y, ẋ, ẏ] (velocity columns zero).
Eigen::Matrix<double, 2, 4> measurement_jacobian_constant_velocity(double range_m,
                                                                   double theta_rad);
// The range and bearing unit information u uᵀ and v vᵀ / r² (Eq. 19, corrected).
ChannelInformation channel_information(double range_m, double theta_rad);
// Hᵀ R⁻¹ H on the target position for one range–bearing measurement (Eq. 19 / 20, one aircraft),
// as for a pose with Δh = 0. A field of regard needs the heading: InputError (use the pose form).
Eigen::Matrix2d measurement_information(const SensorModel& sensor, double range_m,
                                        double theta_rad);

}  // namespace standoff
