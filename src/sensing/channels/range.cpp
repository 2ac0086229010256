// The slant range s = √(ρ² + Δh²) (Sec. III, Eq. 17 generalised to altitudes), with the
// range-dependent noise σ_R(s) = σ_R (s/r_ref)^p. ∂s/∂p_t = −(ρ/s) uᵀ (u = d/ρ), no velocity.
#include <cmath>

#include "standoff/sensing/channels.hpp"

namespace standoff {
namespace {

class RangeChannel final : public MeasurementChannel {
 public:
  Channel channel() const override { return Channel::range; }
  std::string_view name() const override { return "range"; }
  std::string_view unit() const override { return "m"; }
  std::string_view sigma_key() const override { return "range_sigma_m"; }
  std::string_view description() const override {
    return "slant range s = sqrt(rho^2 + dh^2) to the target, noise sigma_R (s/r_ref)^p";
  }
  bool angular() const override { return false; }
  double SensorModel::*sigma_field() const override { return &SensorModel::range_sigma_m; }
  std::string_view noise_name() const override { return "range noise σ_R"; }
  double sigma_at(double sigma, const SensorLimits& limits, double slant_m) const override {
    if (limits.range_sigma_exponent == 0.0) return sigma;
    return sigma * std::pow(slant_m / limits.range_sigma_reference_m, limits.range_sigma_exponent);
  }
  bool noise_depends_on_slant(const SensorLimits& limits) const override {
    return limits.range_sigma_exponent != 0.0;
  }
  double value(const ChannelGeometry& geometry) const override { return geometry.slant_m; }
  double height_derivative(const ChannelGeometry& geometry) const override {
    // ∂s/∂Δh = Δh/s.
    return geometry.height_m / geometry.slant_m;
  }
  ChannelPrediction predict(const ChannelGeometry& geometry) const override {
    ChannelPrediction out;
    out.value = value(geometry);
    const double cosine = geometry.horizontal_m / geometry.slant_m;  // ∂s/∂ρ = ρ/s
    out.jacobian.head<2>() << -cosine * geometry.direction.x(), -cosine * geometry.direction.y();
    return out;
  }
};

}  // namespace

const MeasurementChannel& range_channel() {
  static const RangeChannel channel;
  return channel;
}

}  // namespace standoff
