#include "standoff/information/basis.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <string>

#include "recursion.hpp"
#include "spd.hpp"
#include "standoff/error.hpp"

namespace standoff {
namespace {

bool same_limits(const SensorLimits& a, const SensorLimits& b) {
  return a.max_range_m == b.max_range_m && a.field_of_regard_rad == b.field_of_regard_rad &&
         a.detection_probability == b.detection_probability &&
         a.range_sigma_exponent == b.range_sigma_exponent &&
         (a.range_sigma_exponent == 0.0 || a.range_sigma_reference_m == b.range_sigma_reference_m);
}

bool has_process_noise(const InformationOptions& options) {
  return options.process_noise && options.process_noise->cwiseAbs().maxCoeff() > 0.0;
}

// Without process noise the recursion is linear: J_k = Φ⁻ᵀ J_{k-1} Φ⁻¹ + Σ_c w_c U_{c,k}, so
//   C_k = Φ⁻ᵀ C_{k-1} Φ⁻¹,                C_0 = J_0   (the propagated prior)
//   A_{c,k} = Φ⁻ᵀ A_{c,k-1} Φ⁻¹ + Σ_i U_c,  A_{c,0} = 0  (channel c, per 1/σ_c²)
//   D_k = Φ⁻ᵀ D_{k-1} Φ⁻¹ + (N/2) I₂ (pos), D_0 = 0   (the ideal team of N aircraft, per w)
// and J_k = C_k + Σ_c A_{c,k}/σ_c², J_k^ideal = C_k + w D_k.
// The basis holds the channels on the target position (range, bearing, elevation: Channel 0..2);
// a sensor that measures a channel on the velocity (range rate) is refused (NotYetError).
constexpr int kBasisChannels = 3;
constexpr int kParts = 2 + kBasisChannels;  // C, A_range, A_bearing, A_elevation, D

template <int N>
void build(const SensingGeometry& geometry, const InformationOptions& options,
           const SensorLimits& limits, std::vector<double>& packed) {
  using Matrix = detail::Square<N>;
  const int epochs = geometry.epochs();
  const bool planar = detail::is_planar_unlimited(geometry, limits);
  Matrix c = Matrix(options.prior_information());
  std::array<Matrix, kBasisChannels> a;
  for (Matrix& part : a) part.setZero();
  Matrix d = Matrix::Zero();
  const std::size_t count = static_cast<std::size_t>(epochs);
  packed.resize(count * kParts * N * N);
  double* out = packed.data();
  for (int row = 0; row < epochs; ++row) {
    const detail::EpochChannels epoch = detail::epoch_channels(geometry, limits, planar, row);
    c = detail::propagate_information<N>(c, options.step_s);
    for (Matrix& part : a) part = detail::propagate_information<N>(part, options.step_s);
    d = detail::propagate_information<N>(d, options.step_s);
    detail::add_to_position<N>(a[0], epoch.range);
    detail::add_to_position<N>(a[1], epoch.bearing);
    detail::add_to_position<N>(a[2], epoch.elevation);
    detail::add_to_position<N>(
        d, detail::ideal_team_scale(geometry.aircraft()) * Eigen::Matrix2d::Identity());
    for (const Matrix* part : {&c, &a[0], &a[1], &a[2], &d}) {
      Eigen::Map<Matrix> destination(out);
      destination = *part;
      out += N * N;
    }
  }
}

// η̂ for every σ̂ at one epoch. Dividing J and J^ideal by the weight
// w = 1/σ_R² + 1/(r_min²σ_θ²) = (1 + σ̂²)/(r_min²σ_θ²) leaves their determinant ratio unchanged
// and keeps every coefficient bounded for any σ̂ ∈ [0, ∞):
//   J/w = C/w + α A_R + β A_B + (ε/w) A_E,  J^ideal/w = C/w + ι D,
//   α = σ̂²/(1 + σ̂²) ∈ [0, 1],  β = r_min²/(1 + σ̂²),  1/w = r_min²σ_θ²/(1 + σ̂²),
//   ε = 1/σ_ε², ι = P_d (f_R α + 1 − α) (exactly 1 for the paper's unlimited sensor).
// log η̂ = log det(J/w) − log det(J^ideal/w), each from a fixed-size pivoted LDLᵀ (spd.hpp).
template <int N>
void eta_hat_fixed(const double* epoch, bool prior_is_zero, const SensorLimits& limits,
                   const Eigen::VectorXd& sigma_hat, double standoff_m, double bearing_sigma_rad,
                   double elevation_weight, Eigen::VectorXd& eta) {
  using Matrix = detail::Square<N>;
  const Eigen::Map<const Matrix> c(epoch), a(epoch + N * N), b(epoch + 2 * N * N),
      e(epoch + 3 * N * N), d(epoch + 4 * N * N);
  const double r2 = standoff_m * standoff_m;
  const double base = r2 * bearing_sigma_rad * bearing_sigma_rad;  // r_min² σ_θ²
  const bool unlimited = limits.unlimited();
  double range_factor = 1.0;  // f_R of the ideal at r_min
  if (limits.range_sigma_exponent != 0.0) {
    range_factor =
        std::pow(standoff_m / limits.range_sigma_reference_m, -2.0 * limits.range_sigma_exponent);
  }
  // Without a prior (and for the unlimited sensor) the ideal does not depend on σ̂: factor once.
  const bool ideal_constant = prior_is_zero && unlimited;
  const double ideal_without_prior =
      ideal_constant ? detail::factor_spd<N>(Matrix(d)).log_det : 0.0;
  for (Eigen::Index j = 0; j < sigma_hat.size(); ++j) {
    const double s = sigma_hat(j);
    double alpha, h;  // α = σ̂²/(1 + σ̂²), h = 1/(1 + σ̂²), without overflow for huge σ̂
    if (s <= 1.0) {
      const double s2 = s * s;
      h = 1.0 / (1.0 + s2);
      alpha = s2 * h;
    } else {
      const double t = 1.0 / s;
      const double t2 = t * t;
      alpha = 1.0 / (1.0 + t2);
      h = t2 * alpha;
    }
    Matrix scaled = alpha * a + (r2 * h) * b;
    if (elevation_weight != 0.0) scaled += (base * h * elevation_weight) * e;
    if (!prior_is_zero) scaled += (base * h) * c;
    const detail::SpdFactor<N> factor = detail::factor_spd<N>(scaled);
    if (factor.singular) {
      eta(j) = 0.0;
      continue;
    }
    double ideal_log_det = ideal_without_prior;
    if (!ideal_constant) {
      const double ideal_scale =
          unlimited ? 1.0 : limits.detection_probability * (range_factor * alpha + h);
      Matrix ideal = ideal_scale * d;
      if (!prior_is_zero) ideal = (base * h) * c + ideal;
      ideal_log_det = detail::factor_spd<N>(ideal).log_det;
    }
    eta(j) = std::exp(factor.log_det - ideal_log_det);
  }
}

}  // namespace

InformationBasis::InformationBasis(const SensingGeometry& geometry,
                                   const InformationOptions& options, const SensorLimits& limits)
    : limits_(limits) {
  limits.validate();
  if (limits.field_of_regard_rad && !geometry.has_headings()) {
    throw InputError("geometry.heading_rad", "empty",
                     "the sensor has a field of regard, which needs the aircraft headings");
  }
  geometry.validate();
  options.validate();
  if (has_process_noise(options)) {
    throw InputError("options.process_noise", "a non-zero matrix",
                     "must be unset or zero for the information basis (with process noise the "
                     "information is not linear in the sensor weights; use fisher_information)");
  }
  dimension_ = state_dimension(options.model);
  epochs_ = geometry.epochs();
  prior_is_zero_ = options.prior_information().cwiseAbs().maxCoeff() == 0.0;
  if (dimension_ == 2) {
    build<2>(geometry, options, limits_, packed_);
  } else {
    build<4>(geometry, options, limits_, packed_);
  }
}

int InformationBasis::epochs() const { return epochs_; }

Eigen::MatrixXd InformationBasis::part(int k, int index) const {
  check_epoch(k);
  const int n = dimension_;
  const double* start = packed_.data() + (static_cast<std::size_t>(k - 1) * kParts +
                                          static_cast<std::size_t>(index)) *
                                             static_cast<std::size_t>(n * n);
  return Eigen::Map<const Eigen::MatrixXd>(start, n, n);
}

int InformationBasis::dimension() const { return dimension_; }

void InformationBasis::check_epoch(int k) const {
  if (k < 1 || k > epochs()) {
    throw InputError("k", std::to_string(k),
                     fmt::format("must be in 1..{} (the epochs)", epochs()));
  }
}

Eigen::MatrixXd InformationBasis::information(int k, const SensorModel& sensor) const {
  check_epoch(k);
  sensor.validate();
  if (!same_limits(sensor.limits, limits_)) {
    throw InputError("sensor.limits", "limits other than the basis's",
                     "must equal the limits the basis was built with (they are part of its "
                     "channel parts); build a basis for these limits");
  }
  if (sensor.measures_velocity()) {
    throw NotYetError(
        "sensor.range_rate_sigma_mps: the information basis (sweeps over the sensor noise, the "
        "explorer) holds the position channels only; the range rate's bound is computed by "
        "fisher_information() and standoff simulate");
  }
  Eigen::MatrixXd information = part(k, 0);
  const std::array<double, channel_count> weights = sensor.weights();
  for (int c = 0; c < kBasisChannels; ++c) {
    if (weights[static_cast<std::size_t>(c)] != 0.0) {
      information += weights[static_cast<std::size_t>(c)] * part(k, 1 + c);
    }
  }
  return information;
}

Eigen::MatrixXd InformationBasis::prior_part(int k) const { return part(k, 0); }

Eigen::MatrixXd InformationBasis::channel_part(Channel channel, int k) const {
  if (static_cast<int>(channel) >= kBasisChannels) {
    throw NotYetError(
        fmt::format("InformationBasis::channel_part({}): the basis holds the "
                    "position channels only (range, bearing, elevation)",
                    channel_name(channel)));
  }
  return part(k, 1 + static_cast<int>(channel));
}

Eigen::MatrixXd InformationBasis::ideal_part(int k) const { return part(k, kParts - 1); }
Eigen::VectorXd InformationBasis::eta_hat(int k, const Eigen::VectorXd& sigma_hat,
                                          double standoff_m, double bearing_sigma_rad,
                                          double elevation_sigma_rad) const {
  check_epoch(k);
  if (!(standoff_m > 0.0) || !std::isfinite(standoff_m)) {
    throw InputError("standoff_m", format_value(standoff_m), "must be finite and > 0");
  }
  if (!(bearing_sigma_rad > 0.0) || !std::isfinite(bearing_sigma_rad)) {
    throw InputError("bearing_sigma_rad", format_value(bearing_sigma_rad),
                     "must be finite and > 0");
  }
  for (Eigen::Index j = 0; j < sigma_hat.size(); ++j) {
    if (!(sigma_hat(j) >= 0.0) || !std::isfinite(sigma_hat(j))) {
      throw InputError(fmt::format("sigma_hat[{}]", j), format_value(sigma_hat(j)),
                       "must be finite and >= 0");
    }
  }
  if (!(elevation_sigma_rad > 0.0)) {
    throw InputError("elevation_sigma_rad", format_value(elevation_sigma_rad),
                     "must be > 0 (inf: the elevation is not measured)");
  }
  const double elevation_weight = 1.0 / (elevation_sigma_rad * elevation_sigma_rad);
  Eigen::VectorXd eta(sigma_hat.size());
  const int n = dimension_;
  const double* epoch = packed_.data() + static_cast<std::size_t>(k - 1) * kParts * n * n;
  if (n == 2) {
    eta_hat_fixed<2>(epoch, prior_is_zero_, limits_, sigma_hat, standoff_m, bearing_sigma_rad,
                     elevation_weight, eta);
  } else {
    eta_hat_fixed<4>(epoch, prior_is_zero_, limits_, sigma_hat, standoff_m, bearing_sigma_rad,
                     elevation_weight, eta);
  }
  return eta;
}

}  // namespace standoff
