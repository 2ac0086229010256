// The bearing θ = atan2(d_y, d_x) (d = p_a − p_t: the paper's polar angle of the aircraft seen
// from the target, Eq. 17). ∂θ/∂p_t = vᵀ/ρ with v = [sin θ, −cos θ] = [u_y, −u_x], no velocity. An
// angle: wrapped.
#include <cmath>

#include "standoff/sensing/channels.hpp"

namespace standoff {
namespace {

class BearingChannel final : public MeasurementChannel {
 public:
  Channel channel() const override { return Channel::bearing; }
  std::string_view name() const override { return "bearing"; }
  std::string_view unit() const override { return "rad"; }
  std::string_view sigma_key() const override { return "bearing_sigma_deg"; }
  std::string_view description() const override {
    return "azimuth of the aircraft seen from the target in the ground plane, noise sigma_theta";
  }
  bool angular() const override { return true; }
  double SensorModel::*sigma_field() const override { return &SensorModel::bearing_sigma_rad; }
  std::string_view noise_name() const override { return "bearing noise"; }
  double value(const ChannelGeometry& geometry) const override {
    return std::atan2(geometry.offset_m.y(), geometry.offset_m.x());
  }
  double height_derivative(const ChannelGeometry& geometry) const override {
    // The azimuth does not depend on the height.
    (void)geometry;
    return 0.0;
  }
  ChannelPrediction predict(const ChannelGeometry& geometry) const override {
    const Eigen::Vector2d& u = geometry.direction;
    const double rho = geometry.horizontal_m;
    ChannelPrediction out;
    out.value = value(geometry);
    out.jacobian.head<2>() << u.y() / rho, -u.x() / rho;
    return out;
  }
};

}  // namespace

const MeasurementChannel& bearing_channel() {
  static const BearingChannel channel;
  return channel;
}

}  // namespace standoff
