// The range rate (Doppler) ṙ = ds/dt = (p_t − p_a)·(v_t − v_a)/‖p_t − p_a‖, in 3-D with constant
// altitudes, what a radar measures: with d = p_a − p_t (horizontal), Δh and w = v_a − v_t (the
// aircraft's ground velocity, its airspeed along its heading plus the wind, minus the target's;
// no vertical rates), ṙ = dᵀw / s with s = √(ρ² + Δh²). It depends on the target velocity, so it
// informs the constant-velocity state directly:
//   ∂ṙ/∂p_t = −(w − ṙ d/s)ᵀ / s   (d and w horizontal; ∂d/∂p_t = −I, ∂s/∂p_t = −dᵀ/s),
//   ∂ṙ/∂v_t = −dᵀ / s             (∂w/∂v_t = −I).
// With Δh → 0 these are the planar forms ṙ = uᵀw, ∂ṙ/∂v_t = −uᵀ, ∂ṙ/∂p_t = −(vᵀw) vᵀ/ρ
// (v = [u_y, −u_x]): only the tangential part of the relative velocity moves the line of sight.
// Not an angle. Needs the constant-velocity target model (Scenario::validate()).
#include "standoff/sensing/channels.hpp"

namespace standoff {
namespace {

class RangeRateChannel final : public MeasurementChannel {
 public:
  Channel channel() const override { return Channel::range_rate; }
  std::string_view name() const override { return "range_rate"; }
  std::string_view unit() const override { return "m/s"; }
  std::string_view sigma_key() const override { return "range_rate_sigma_mps"; }
  std::string_view description() const override {
    return "range rate (Doppler) d.w/s with w the aircraft's ground velocity minus the target's, "
           "noise sigma_rdot";
  }
  bool angular() const override { return false; }
  bool uses_velocity() const override { return true; }
  double SensorModel::*sigma_field() const override { return &SensorModel::range_rate_sigma_mps; }
  std::string_view noise_name() const override { return "range-rate noise σ_ṙ"; }
  double value(const ChannelGeometry& geometry) const override {
    return geometry.offset_m.dot(geometry.relative_velocity_mps) / geometry.slant_m;
  }
  double height_derivative(const ChannelGeometry& geometry) const override {
    // ṙ = dᵀw/s with ∂s/∂Δh = Δh/s: ∂ṙ/∂Δh = −ṙ Δh/s².
    const double slant = geometry.slant_m;
    return -value(geometry) * geometry.height_m / (slant * slant);
  }
  ChannelPrediction predict(const ChannelGeometry& geometry) const override {
    const double slant = geometry.slant_m;
    const Eigen::Vector2d& d = geometry.offset_m;
    ChannelPrediction out;
    out.value = value(geometry);
    out.jacobian.head<2>() =
        -(geometry.relative_velocity_mps - (out.value / slant) * d).transpose() / slant;
    out.jacobian.tail<2>() = -d.transpose() / slant;
    return out;
  }
};

}  // namespace

const MeasurementChannel& range_rate_channel() {
  static const RangeRateChannel channel;
  return channel;
}

}  // namespace standoff
