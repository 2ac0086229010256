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

bool has_process_noise(const InformationOptions& options) {
  return options.process_noise && options.process_noise->cwiseAbs().maxCoeff() > 0.0;
}

// Without process noise the recursion is linear: J_k = Φ⁻ᵀ J_{k-1} Φ⁻¹ + a U_k + b V_k, so
//   C_k = Φ⁻ᵀ C_{k-1} Φ⁻¹,          C_0 = J_0        (the propagated prior)
//   A_k = Φ⁻ᵀ A_{k-1} Φ⁻¹ + Σ u uᵀ,  A_0 = 0          (range channel, per 1/σ_R²)
//   B_k = Φ⁻ᵀ B_{k-1} Φ⁻¹ + Σ v vᵀ/r², B_0 = 0         (bearing channel, per 1/σ_θ²)
//   D_k = Φ⁻ᵀ D_{k-1} Φ⁻¹ + (N/2) I₂ (pos), D_0 = 0    (the ideal team of N aircraft, per w)
// and J_k = C_k + A_k/σ_R² + B_k/σ_θ², J_k^ideal = C_k + w D_k.
template <int N>
void build(const SensingGeometry& geometry, const InformationOptions& options,
           std::vector<Eigen::MatrixXd>& prior, std::vector<Eigen::MatrixXd>& range,
           std::vector<Eigen::MatrixXd>& bearing, std::vector<Eigen::MatrixXd>& ideal,
           std::vector<double>& packed) {
  using Matrix = detail::Square<N>;
  const int epochs = geometry.epochs();
  Matrix c = Matrix(options.prior_information());
  Matrix a = Matrix::Zero(), b = Matrix::Zero(), d = Matrix::Zero();
  const std::size_t count = static_cast<std::size_t>(epochs);
  prior.reserve(count);
  range.reserve(count);
  bearing.reserve(count);
  ideal.reserve(count);
  packed.resize(count * 4 * N * N);
  double* out = packed.data();
  for (int row = 0; row < epochs; ++row) {
    const detail::EpochChannels channels = detail::epoch_channels(geometry, row);
    c = detail::propagate_information<N>(c, options.step_s);
    a = detail::propagate_information<N>(a, options.step_s);
    b = detail::propagate_information<N>(b, options.step_s);
    d = detail::propagate_information<N>(d, options.step_s);
    detail::add_to_position<N>(a, channels.range);
    detail::add_to_position<N>(b, channels.bearing);
    detail::add_to_position<N>(
        d, detail::ideal_team_scale(geometry.aircraft()) * Eigen::Matrix2d::Identity());
    prior.emplace_back(c);
    range.emplace_back(a);
    bearing.emplace_back(b);
    ideal.emplace_back(d);
    for (const Matrix* part : {&c, &a, &b, &d}) {
      Eigen::Map<Matrix> destination(out);
      destination = *part;
      out += N * N;
    }
  }
}

// η̂ for every σ̂ at one epoch. Dividing J and J^ideal by the ideal weight
// w = 1/σ_R² + 1/(r_min²σ_θ²) = (1 + σ̂²)/(r_min²σ_θ²) leaves their determinant ratio unchanged
// and keeps every coefficient bounded for any σ̂ ∈ [0, ∞):
//   J/w = C/w + α A + β B,  J^ideal/w = C/w + D,
//   α = σ̂²/(1 + σ̂²) ∈ [0, 1],  β = r_min²/(1 + σ̂²),  1/w = r_min²σ_θ²/(1 + σ̂²).
// log η̂ = log det(J/w) − log det(J^ideal/w), each from a fixed-size pivoted LDLᵀ (spd.hpp).
template <int N>
void eta_hat_fixed(const double* epoch, bool prior_is_zero, const Eigen::VectorXd& sigma_hat,
                   double standoff_m, double bearing_sigma_rad, Eigen::VectorXd& eta) {
  using Matrix = detail::Square<N>;
  const Eigen::Map<const Matrix> c(epoch), a(epoch + N * N), b(epoch + 2 * N * N),
      d(epoch + 3 * N * N);
  const double r2 = standoff_m * standoff_m;
  const double base = r2 * bearing_sigma_rad * bearing_sigma_rad;  // r_min² σ_θ²
  // Without a prior the ideal does not depend on σ̂: factor it once.
  const double ideal_without_prior = prior_is_zero ? detail::factor_spd<N>(Matrix(d)).log_det : 0.0;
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
    if (!prior_is_zero) scaled += (base * h) * c;
    const detail::SpdFactor<N> factor = detail::factor_spd<N>(scaled);
    if (factor.singular) {
      eta(j) = 0.0;
      continue;
    }
    const double ideal_log_det = prior_is_zero
                                     ? ideal_without_prior
                                     : detail::factor_spd<N>(Matrix((base * h) * c + d)).log_det;
    eta(j) = std::exp(factor.log_det - ideal_log_det);
  }
}

}  // namespace

InformationBasis::InformationBasis(const SensingGeometry& geometry,
                                   const InformationOptions& options) {
  geometry.validate();
  options.validate();
  if (has_process_noise(options)) {
    throw InputError("options.process_noise", "a non-zero matrix",
                     "must be unset or zero for the information basis (with process noise the "
                     "information is not linear in the sensor weights; use fisher_information)");
  }
  dimension_ = state_dimension(options.model);
  prior_is_zero_ = options.prior_information().cwiseAbs().maxCoeff() == 0.0;
  if (dimension_ == 2) {
    build<2>(geometry, options, prior_, range_, bearing_, ideal_, packed_);
  } else {
    build<4>(geometry, options, prior_, range_, bearing_, ideal_, packed_);
  }
}

int InformationBasis::epochs() const { return static_cast<int>(prior_.size()); }

int InformationBasis::dimension() const { return dimension_; }

void InformationBasis::check_epoch(int k) const {
  if (k < 1 || k > epochs()) {
    throw InputError("k", std::to_string(k),
                     fmt::format("must be in 1..{} (the epochs)", epochs()));
  }
}

Eigen::MatrixXd InformationBasis::information(int k, const RangeBearingSensor& sensor) const {
  check_epoch(k);
  sensor.validate();
  const auto index = static_cast<std::size_t>(k - 1);
  Eigen::MatrixXd information = prior_[index];
  const double range_weight = sensor.range_weight();
  const double bearing_weight = sensor.bearing_weight();
  if (range_weight != 0.0) information += range_weight * range_[index];
  if (bearing_weight != 0.0) information += bearing_weight * bearing_[index];
  return information;
}

const Eigen::MatrixXd& InformationBasis::prior_part(int k) const {
  check_epoch(k);
  return prior_[static_cast<std::size_t>(k - 1)];
}

const Eigen::MatrixXd& InformationBasis::range_part(int k) const {
  check_epoch(k);
  return range_[static_cast<std::size_t>(k - 1)];
}

const Eigen::MatrixXd& InformationBasis::bearing_part(int k) const {
  check_epoch(k);
  return bearing_[static_cast<std::size_t>(k - 1)];
}

const Eigen::MatrixXd& InformationBasis::ideal_part(int k) const {
  check_epoch(k);
  return ideal_[static_cast<std::size_t>(k - 1)];
}

Eigen::VectorXd InformationBasis::eta_hat(int k, const Eigen::VectorXd& sigma_hat,
                                          double standoff_m, double bearing_sigma_rad) const {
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
  Eigen::VectorXd eta(sigma_hat.size());
  const int n = dimension_;
  const double* epoch = packed_.data() + static_cast<std::size_t>(k - 1) * 4 * n * n;
  if (n == 2) {
    eta_hat_fixed<2>(epoch, prior_is_zero_, sigma_hat, standoff_m, bearing_sigma_rad, eta);
  } else {
    eta_hat_fixed<4>(epoch, prior_is_zero_, sigma_hat, standoff_m, bearing_sigma_rad, eta);
  }
  return eta;
}

}  // namespace standoff
