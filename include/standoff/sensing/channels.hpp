#pragma once
// The measurement channels as plug-ins (docs/design.md, "Measurement model"): each channel
// declares its name, unit, scenario key and noise, and implements its h_c and its Jacobian with
// respect to the target state. The estimators (estimation/) evaluate h and ∂h/∂x through this
// registry only; the Fisher recursion and the information basis (information/) use the closed
// forms of the same derivatives, the per-channel unit information of sensor_model.hpp
// (U_c = ∂h_cᵀ ∂h_c, checked against these Jacobians in tests/sensing/channels_test.cpp).
//
// A channel's definition lives in its own source file (src/sensing/channels/<name>.cpp) and is
// listed once in src/sensing/channels/channel_registry.cpp, in the order of h (the order of
// Channel).
#include <Eigen/Core>
#include <cmath>
#include <span>
#include <string>
#include <string_view>

#include "standoff/sensing/sensor_model.hpp"

namespace standoff {

// The relative geometry of one aircraft and the target at one epoch, the quantities every
// channel's h and Jacobian are written in (sensor_model.hpp's notation): d = p_a − p_t
// (horizontal), ρ = ‖d‖, u = d/ρ = [cos θ, sin θ], Δh = h_a − h_t, s = √(ρ² + Δh²) (exactly ρ
// when Δh = 0), w = v_a − v_t (horizontal ground velocities: altitudes are constant). Domain of
// every channel: ρ > 0, finite.
struct ChannelGeometry {
  Eigen::Vector2d offset_m{0.0, 0.0};               // d = p_a − p_t, m
  Eigen::Vector2d direction{0.0, 0.0};              // u = d/ρ
  double height_m = 0.0;                            // Δh, m (any sign)
  double horizontal_m = 0.0;                        // ρ
  double slant_m = 0.0;                             // s
  Eigen::Vector2d relative_velocity_mps{0.0, 0.0};  // w = v_a − v_t, m/s

  static ChannelGeometry between(const Eigen::Vector2d& aircraft_position_m,
                                 const Eigen::Vector2d& target_position_m, double height_m,
                                 const Eigen::Vector2d& relative_velocity_mps = {0.0, 0.0}) {
    ChannelGeometry geometry;
    geometry.relative_velocity_mps = relative_velocity_mps;
    geometry.offset_m = aircraft_position_m - target_position_m;
    const double rho = geometry.offset_m.norm();
    geometry.horizontal_m = rho;
    geometry.direction << geometry.offset_m.x() / rho, geometry.offset_m.y() / rho;
    geometry.height_m = height_m;
    geometry.slant_m = height_m == 0.0 ? rho : std::sqrt(rho * rho + height_m * height_m);
    return geometry;
  }
};

// The geometry of a pose (sensor_model.hpp): d = ρ [cos θ, sin θ], Δh, w. Domain: ρ > 0 (not
// checked).
ChannelGeometry channel_geometry(const SensingPose& pose);

// One channel's noise-free measurement and its Jacobian with respect to the target's
// ground-plane state [x, y, ẋ, ẏ] (the static model uses the first two columns).
struct ChannelPrediction {
  double value = 0.0;
  Eigen::RowVector4d jacobian = Eigen::RowVector4d::Zero();
};

class MeasurementChannel {
 public:
  MeasurementChannel() = default;
  virtual ~MeasurementChannel() = default;
  MeasurementChannel(const MeasurementChannel&) = delete;
  MeasurementChannel& operator=(const MeasurementChannel&) = delete;

  virtual Channel channel() const = 0;        // its index in h
  virtual std::string_view name() const = 0;  // "range"
  virtual std::string_view unit() const = 0;  // unit of h_c: "m", "rad"
  // Its noise key of a scenario's [sensor] ("range_sigma_m"). A channel in radians has two
  // exclusive keys, <name>_sigma_deg (this one) and <name>_sigma_rad.
  virtual std::string_view sigma_key() const = 0;
  virtual std::string_view noise_name() const = 0;   // for messages: "range noise σ_R"
  virtual std::string_view description() const = 0;  // one line, for the docs and --help
  // True for an angle: innovations and spreads are wrapped to (−π, π].
  virtual bool angular() const = 0;
  // True when h_c depends on the target velocity (the Jacobian's last two columns non-zero).
  virtual bool uses_velocity() const { return false; }

  // The SensorModel field that holds σ_c (inf: not measured), and its value.
  virtual double SensorModel::*sigma_field() const = 0;
  double sigma(const SensorModel& sensor) const { return sensor.*sigma_field(); }
  // σ_c at slant range s (a range-dependent noise; default: σ_c).
  virtual double sigma_at(double sigma, const SensorLimits& limits, double slant_m) const {
    (void)limits;
    (void)slant_m;
    return sigma;
  }
  // Whether sigma_at() depends on the slant range with these limits (default: never).
  virtual bool noise_depends_on_slant(const SensorLimits& limits) const {
    (void)limits;
    return false;
  }
  // h_c and ∂h_c/∂[p_t, v_t] at the geometry. No checks (the estimators' inner loop): the caller
  // guarantees ρ > 0.
  virtual ChannelPrediction predict(const ChannelGeometry& geometry) const = 0;
  // h_c alone (the unscented filter's sigma points need no Jacobian); the same number as
  // predict(geometry).value. Default: that.
  virtual double value(const ChannelGeometry& geometry) const { return predict(geometry).value; }
  // ∂h_c/∂Δh at the geometry, the derivative with respect to the aircraft's height above the
  // target (altitudes are constant, so no vertical rate enters): what a vertical navigation error
  // moves (information/nuisance.hpp). Same domain as predict().
  virtual double height_derivative(const ChannelGeometry& geometry) const = 0;
};

// The scenario key of a channel's constant bias (information/nuisance.hpp): its noise key with
// "_bias" before "_sigma" ("range_bias_sigma_m", "bearing_bias_sigma_deg").
std::string bias_sigma_key(const MeasurementChannel& channel);

// The registered channels, in the order of h (index i is Channel(i)).
std::span<const MeasurementChannel* const> measurement_channels();
const MeasurementChannel& measurement_channel(Channel channel);
// The channel called `name`, or nullptr.
const MeasurementChannel* find_measurement_channel(std::string_view name);

}  // namespace standoff
