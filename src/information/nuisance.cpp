// The hybrid Cramér–Rao bound of the target with nuisance parameters (nuisance.hpp,
// docs/error-budget.md).
#include "standoff/information/nuisance.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

#include "standoff/error.hpp"
#include "standoff/sensing/channels.hpp"

namespace standoff {

namespace {

void require_sigma(double sigma, const std::string& field, std::string_view what) {
  if (!std::isfinite(sigma) || sigma < 0.0 || sigma > max_plausible_magnitude) {
    throw InputError(field, format_value(sigma),
                     fmt::format("must be finite, >= 0 and <= 1e9 ({}; 0: none)", what));
  }
}

constexpr const char* kAxisNames[3] = {"east", "north", "up"};

}  // namespace

bool NuisanceModel::empty() const {
  for (double sigma : bias_sigma) {
    if (sigma > 0.0) return false;
  }
  for (const NavigationError& error : navigation) {
    if (error.active()) return false;
  }
  return true;
}

void NuisanceModel::validate(int aircraft) const {
  for (const MeasurementChannel* channel : measurement_channels()) {
    const int c = static_cast<int>(channel->channel());
    // The deg key is the one users write; the value is held in radians for angles.
    require_sigma(bias_sigma[static_cast<std::size_t>(c)], "sensor." + bias_sigma_key(*channel),
                  fmt::format("the standard deviation of the constant {} bias, in {}",
                              channel->name(), channel->unit()));
  }
  if (!navigation.empty() && static_cast<int>(navigation.size()) != aircraft) {
    throw InputError("aircraft[].navigation_sigma_m",
                     fmt::format("{} entries", navigation.size()),
                     fmt::format("must be given for every aircraft or none ({} aircraft)",
                                 aircraft));
  }
  for (std::size_t i = 0; i < navigation.size(); ++i) {
    const NavigationError& error = navigation[i];
    const std::string prefix = fmt::format("aircraft[{}].", i + 1);
    require_sigma(error.horizontal_sigma_m, prefix + "navigation_sigma_m[1]",
                  "horizontal navigation error per axis, m");
    require_sigma(error.vertical_sigma_m, prefix + "navigation_sigma_m[2]",
                  "vertical navigation error, m");
    if (!(error.correlation_time_s > 0.0) || std::isnan(error.correlation_time_s)) {
      throw InputError(prefix + "navigation_correlation_time_s",
                       format_value(error.correlation_time_s),
                       "must be > 0 s (omit it for an error constant over the run)");
    }
  }
}

HybridInformationFilter::HybridInformationFilter(const InformationOptions& options,
                                                 const SensorModel& sensor,
                                                 const NuisanceModel& nuisance, int aircraft) {
  options.validate();
  sensor.validate();
  nuisance.validate(aircraft);
  if (aircraft < 1) throw InputError("aircraft", fmt::format("{}", aircraft), "must be >= 1");
  check_velocity_channels(sensor, options.model);
  target_dimension_ = state_dimension(options.model);
  step_s_ = options.step_s;
  const char* const target_names[4] = {"target x", "target y", "target vx", "target vy"};
  for (int s = 0; s < target_dimension_; ++s) names_.emplace_back(target_names[s]);
  // The layout: per aircraft, the biases of the measured channels, then the navigation axes.
  std::vector<double> sigma;       // prior σ of each nuisance parameter
  std::vector<double> correlation;  // its τ (inf: constant)
  slots_.resize(static_cast<std::size_t>(aircraft));
  int next = target_dimension_;
  for (int i = 0; i < aircraft; ++i) {
    Slot& slot = slots_[static_cast<std::size_t>(i)];
    slot.bias.fill(-1);
    slot.navigation.fill(-1);
    for (const MeasurementChannel* channel : measurement_channels()) {
      const int c = static_cast<int>(channel->channel());
      const double bias = nuisance.bias_sigma[static_cast<std::size_t>(c)];
      if (!(bias > 0.0) || !std::isfinite(channel->sigma(sensor))) continue;
      slot.bias[static_cast<std::size_t>(c)] = next++;
      sigma.push_back(bias);
      correlation.push_back(std::numeric_limits<double>::infinity());
      names_.push_back(fmt::format("aircraft {} {} bias", i + 1, channel->name()));
    }
    if (nuisance.navigation.empty()) continue;
    const NavigationError& error = nuisance.navigation[static_cast<std::size_t>(i)];
    for (int axis = 0; axis < 3; ++axis) {
      const double axis_sigma = axis < 2 ? error.horizontal_sigma_m : error.vertical_sigma_m;
      if (!(axis_sigma > 0.0)) continue;
      slot.navigation[static_cast<std::size_t>(axis)] = next++;
      sigma.push_back(axis_sigma);
      correlation.push_back(error.correlation_time_s);
      names_.push_back(fmt::format("aircraft {} navigation {}", i + 1, kAxisNames[axis]));
    }
  }
  const int n = next;
  information_ = Eigen::MatrixXd::Zero(n, n);
  information_.topLeftCorner(target_dimension_, target_dimension_) = options.prior_information();
  inverse_decay_ = Eigen::VectorXd::Ones(n);
  moves_ = target_dimension_ == 4;  // Φ of Eq. 34
  // Q = G Gᵀ: the target's (its eigen-factor, exact for a PSD Q up to round-off), then
  // √(σ²(1 − a²)) per Gauss–Markov parameter.
  std::vector<Eigen::VectorXd> columns;
  if (options.process_noise) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(*options.process_noise);
    for (int k = 0; k < target_dimension_; ++k) {
      const double value = eigen.eigenvalues()(k);
      if (!(value > 0.0)) continue;
      Eigen::VectorXd column = Eigen::VectorXd::Zero(n);
      column.head(target_dimension_) = std::sqrt(value) * eigen.eigenvectors().col(k);
      columns.push_back(column);
    }
  }
  for (int p = target_dimension_; p < n; ++p) {
    const std::size_t q = static_cast<std::size_t>(p - target_dimension_);
    information_(p, p) = 1.0 / (sigma[q] * sigma[q]);
    if (std::isfinite(correlation[q])) {
      const double decay = std::exp(-step_s_ / correlation[q]);
      inverse_decay_(p) = 1.0 / decay;
      moves_ = true;
      Eigen::VectorXd column = Eigen::VectorXd::Zero(n);
      column(p) = sigma[q] * std::sqrt(-std::expm1(-2.0 * step_s_ / correlation[q]));
      columns.push_back(column);
    }
  }
  noise_factor_.resize(n, static_cast<Eigen::Index>(columns.size()));
  for (std::size_t k = 0; k < columns.size(); ++k) {
    noise_factor_.col(static_cast<Eigen::Index>(k)) = columns[k];
  }
}

void HybridInformationFilter::predict() {
  ++epoch_;
  if (moves_) {
    // Ĵ = F⁻ᵀ J F⁻¹ (F invertible: Φ and a = exp(−T/τ) > 0), by its structure in O(n²) instead
    // of two dense products: F⁻¹ = I − T E on the target (E: ones at (x, ẋ) and (y, ẏ)), so
    // J F⁻¹ subtracts T × the position columns from the velocity columns and F⁻ᵀ(·) does the
    // same on the rows; a Gauss–Markov parameter's row and column scale by 1/a.
    if (target_dimension_ == 4) {
      const double t = step_s_;
      information_.col(2) -= t * information_.col(0);
      information_.col(3) -= t * information_.col(1);
      information_.row(2) -= t * information_.row(0);
      information_.row(3) -= t * information_.row(1);
    }
    for (int p = target_dimension_; p < dimension(); ++p) {
      const double scale = inverse_decay_(p);
      if (scale == 1.0) continue;
      information_.row(p) *= scale;
      information_.col(p) *= scale;
    }
  }
  if (noise_factor_.cols() > 0) {
    // (Ĵ⁻¹ + G Gᵀ)⁻¹ = Ĵ − Ĵ G (I + Gᵀ Ĵ G)⁻¹ Gᵀ Ĵ (Woodbury), valid for a singular Ĵ; the
    // inner matrix is ≥ I, so its Cholesky factor always exists.
    const Eigen::MatrixXd jg = information_ * noise_factor_;
    Eigen::MatrixXd inner = noise_factor_.transpose() * jg;
    inner.diagonal().array() += 1.0;
    const Eigen::LLT<Eigen::MatrixXd> factor(inner);
    const Eigen::MatrixXd half = factor.matrixL().solve(jg.transpose());  // L⁻¹ Gᵀ Ĵ
    information_.noalias() -= half.transpose() * half;
  }
  information_ = 0.5 * (information_ + information_.transpose()).eval();
}

void HybridInformationFilter::update(const SensorModel& sensor,
                                     std::span<const SensingPose> poses) {
  if (poses.size() != slots_.size()) {
    throw InputError("poses", fmt::format("{}", poses.size()),
                     fmt::format("must be one per aircraft ({})", slots_.size()));
  }
  // One measured channel's row of G = ∂h_c/∂ξ is non-zero only on the target and on this
  // aircraft's own parameters: at most target_dimension + 4 entries.
  std::array<int, 8> index{};
  std::array<double, 8> row{};
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const SensingPose& pose = poses[i];
    if (!in_view(sensor.limits, pose)) continue;
    const ChannelGeometry geometry = channel_geometry(pose);
    const Slot& slot = slots_[i];
    for (const MeasurementChannel* channel : measurement_channels()) {
      const double sigma = channel->sigma(sensor);
      if (!std::isfinite(sigma)) continue;
      const double noise = channel->sigma_at(sigma, sensor.limits, geometry.slant_m);
      const double weight = sensor.limits.detection_probability / (noise * noise);
      const ChannelPrediction prediction = channel->predict(geometry);
      int count = 0;
      for (int s = 0; s < target_dimension_; ++s) {
        index[static_cast<std::size_t>(count)] = s;
        row[static_cast<std::size_t>(count++)] = prediction.jacobian(s);
      }
      const int bias = slot.bias[static_cast<std::size_t>(channel->channel())];
      if (bias >= 0) {
        index[static_cast<std::size_t>(count)] = bias;
        row[static_cast<std::size_t>(count++)] = 1.0;
      }
      for (int axis = 0; axis < 3; ++axis) {
        const int at = slot.navigation[static_cast<std::size_t>(axis)];
        if (at < 0) continue;
        index[static_cast<std::size_t>(count)] = at;
        // e = p̂ − p: ∂h/∂e_h = ∂h/∂p_t, ∂h/∂e_v = −∂h/∂Δh.
        row[static_cast<std::size_t>(count++)] =
            axis < 2 ? prediction.jacobian(axis) : -channel->height_derivative(geometry);
      }
      for (int a = 0; a < count; ++a) {
        const double scaled = weight * row[static_cast<std::size_t>(a)];
        for (int b = 0; b < count; ++b) {
          information_(index[static_cast<std::size_t>(a)], index[static_cast<std::size_t>(b)]) +=
              scaled * row[static_cast<std::size_t>(b)];
        }
      }
    }
  }
}

Eigen::MatrixXd HybridInformationFilter::target_information() const {
  const int t = target_dimension_;
  const int m = dimension() - t;
  Eigen::MatrixXd target = information_.topLeftCorner(t, t);
  if (m == 0) return target;
  // J_nn = L Lᵀ (positive definite: the nuisance prior is on its diagonal); X = L⁻¹ J_nx;
  // J_eff = J_xx − Xᵀ X.
  const Eigen::LLT<Eigen::MatrixXd> factor(information_.bottomRightCorner(m, m));
  if (factor.info() != Eigen::Success) {
    throw InternalError("the nuisance block of the hybrid information is not positive definite");
  }
  const Eigen::MatrixXd x = factor.matrixL().solve(information_.bottomLeftCorner(m, t));
  target.noalias() -= x.transpose() * x;
  return 0.5 * (target + target.transpose());
}

}  // namespace standoff
