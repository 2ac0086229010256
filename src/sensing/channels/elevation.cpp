// The elevation ε = atan2(Δh, ρ) of the aircraft seen from the target. With ∂ε/∂ρ = −Δh/s² and
// ∂ρ/∂p_t = −uᵀ: ∂ε/∂p_t = (Δh/s²) uᵀ, no velocity.
#include <cmath>

#include "standoff/sensing/channels.hpp"

namespace standoff {
namespace {

class ElevationChannel final : public MeasurementChannel {
 public:
  Channel channel() const override { return Channel::elevation; }
  std::string_view name() const override { return "elevation"; }
  std::string_view unit() const override { return "rad"; }
  std::string_view sigma_key() const override { return "elevation_sigma_deg"; }
  std::string_view description() const override {
    return "elevation atan2(dh, rho) of the aircraft seen from the target, noise sigma_epsilon";
  }
  bool angular() const override { return false; }
  double SensorModel::*sigma_field() const override { return &SensorModel::elevation_sigma_rad; }
  std::string_view noise_name() const override { return "elevation noise"; }
  double value(const ChannelGeometry& geometry) const override {
    return geometry.height_m == 0.0 ? 0.0 : std::atan2(geometry.height_m, geometry.horizontal_m);
  }
  double height_derivative(const ChannelGeometry& geometry) const override {
    // ∂ atan2(Δh, ρ)/∂Δh = ρ/s².
    return geometry.horizontal_m / (geometry.slant_m * geometry.slant_m);
  }
  ChannelPrediction predict(const ChannelGeometry& geometry) const override {
    const double dh = geometry.height_m;
    const double slant = geometry.slant_m;
    ChannelPrediction out;
    out.value = value(geometry);
    const double elevation_rate = dh / (slant * slant);
    out.jacobian.head<2>() << elevation_rate * geometry.direction.x(),
        elevation_rate * geometry.direction.y();
    return out;
  }
};

}  // namespace

const MeasurementChannel& elevation_channel() {
  static const ElevationChannel channel;
  return channel;
}

}  // namespace standoff
