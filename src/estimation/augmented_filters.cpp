// EKFs of a scenario with sensor biases and navigation errors (docs/estimation.md, "Estimators
// with nuisance parameters"; docs/error-budget.md):
//  - ekf_augmented: the state is the hybrid bound's augmented parameter ξ = [x, then per aircraft
//    its biases (measured channels with σ_b > 0) and navigation axes with σ > 0 (east, north,
//    up)], the layout of HybridInformationFilter; prior blockdiag(P₀, diag(σ²)); dynamics
//    F = blockdiag(Φ, I, a I), Q = blockdiag(Q_target, 0, σ²(1 − a²) I) (a = exp(−T/τ) for a
//    Gauss–Markov navigation error, 1 for a constant one).
//  - ekf_schmidt: the same covariance, but the nuisance states are "considered", never updated
//    (their gain rows are zero; the Joseph form keeps P the true error covariance of that
//    suboptimal gain).
// The update is the EKF's (filters.cpp): covariance form, Joseph update, one scalar channel at a
// time, every channel linearised at the predicted state ξ⁻ — iterated (IEKF) while the position
// moves by more than 1 m from the linearisation point (update()). With e = p̂ − p the sensor sees
// from p = p̂ − ê and Δh = ĥ − ê_up, and adds b̂:
//   ∂h/∂e_east,north = ∂h/∂p_t,   ∂h/∂e_up = −∂h/∂Δh (channel height_derivative),   ∂h/∂b = 1.
// Initialisation: prior, or (measurements) the first epoch with a position fix replaces the prior
// mean's position by the fix as the linearisation point, keeps the (predicted) prior covariance,
// and then updates with that epoch's measurements (the fix ignores the nuisance: it is only where
// the filter linearises, not information).
#include <fmt/format.h>

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

#include "common.hpp"

namespace standoff::detail {
namespace {

class AugmentedExtendedKalmanFilter final : public Estimator {
 public:
  AugmentedExtendedKalmanFilter(const EstimationProblem& problem, const EstimatorSettings& settings,
                                bool schmidt)
      : problem_(problem), settings_(settings), channels_(problem.sensor), schmidt_(schmidt) {
    d_ = problem.dimension;
    std::vector<double> sigma, decay;
    slots_.resize(static_cast<std::size_t>(problem.aircraft));
    int next = d_;
    for (int i = 0; i < problem.aircraft; ++i) {
      Slot& slot = slots_[static_cast<std::size_t>(i)];
      slot.bias.fill(-1);
      slot.navigation.fill(-1);
      for (const MeasuredChannels::Entry& entry : channels_.entries()) {
        const double bias = problem.nuisance.bias_sigma[static_cast<std::size_t>(entry.index)];
        if (!(bias > 0.0)) continue;
        slot.bias[static_cast<std::size_t>(entry.index)] = next++;
        sigma.push_back(bias);
        decay.push_back(1.0);
      }
      if (problem.nuisance.navigation.empty()) continue;
      const NavigationError& error = problem.nuisance.navigation[static_cast<std::size_t>(i)];
      const double a = std::isfinite(error.correlation_time_s)
                           ? std::exp(-problem.step_s / error.correlation_time_s)
                           : 1.0;
      for (int axis = 0; axis < 3; ++axis) {
        const double s = axis < 2 ? error.horizontal_sigma_m : error.vertical_sigma_m;
        if (!(s > 0.0)) continue;
        slot.navigation[static_cast<std::size_t>(axis)] = next++;
        sigma.push_back(s);
        decay.push_back(a);
      }
    }
    n_ = next;
    f_ = Eigen::MatrixXd::Identity(n_, n_);
    if (d_ == 4) f_(0, 2) = f_(1, 3) = problem.step_s;
    q_ = Eigen::MatrixXd::Zero(n_, n_);
    if (problem.information.process_noise)
      q_.topLeftCorner(d_, d_) = *problem.information.process_noise;
    prior_ = Eigen::MatrixXd::Zero(n_, n_);
    if (problem.has_prior) {
      prior_.topLeftCorner(d_, d_) = problem.prior_covariance.topLeftCorner(d_, d_);
    } else {
      // No target prior (static model without one): a vague position prior around the first
      // fix (only the measurement initialisation applies).
      prior_.topLeftCorner(d_, d_) = kVaguePositionVariance * Eigen::MatrixXd::Identity(d_, d_);
    }
    for (int p = d_; p < n_; ++p) {
      const std::size_t s = static_cast<std::size_t>(p - d_);
      prior_(p, p) = sigma[s] * sigma[s];
      f_(p, p) = decay[s];
      // Var w = σ²(1 − a²), as the hybrid bound's Q.
      q_(p, p) = sigma[s] * sigma[s] * (1.0 - decay[s] * decay[s]);
    }
    x_ = Eigen::VectorXd::Zero(n_);
    p_ = prior_;
    row_ = Eigen::VectorXd::Zero(n_);
  }

  void reset(const Eigen::Vector4d& prior_mean) override {
    x_.setZero();
    p_ = prior_;
    if (problem_.has_prior) x_.head(d_) = prior_mean.head(d_);
    waiting_ = !problem_.has_prior || settings_.init == Initialisation::measurements;
  }

  void process(int /*k*/, std::span<const Observation> observations) override {
    x_ = (f_ * x_).eval();
    p_ = (f_ * p_ * f_.transpose() + q_).eval();
    if (waiting_) {
      const std::optional<PositionFix> fix = position_fix(problem_, observations);
      if (!fix) return;
      x_.head<2>() = fix->position_m;
      waiting_ = false;
      started_ = true;
    }
    update(observations);
  }

  Estimate estimate() const override {
    Estimate out;
    out.available = problem_.has_prior || started_;
    out.covariance_valid = out.available;
    out.state.head(d_) = x_.head(d_);
    out.covariance.topLeftCorner(d_, d_) = settings_.covariance_scale * p_.topLeftCorner(d_, d_);
    return out;
  }

 private:
  static constexpr double kVaguePositionVariance = 1e8;  // m² (10 km σ)
  static constexpr double kRelinearise_m = 1.0;
  static constexpr int kMaxIterations = 10;
  struct Slot {
    std::array<int, channel_count> bias{};
    std::array<int, 3> navigation{};
  };

  // The epoch's update, iterated (IEKF, Gauss–Newton on the epoch's MAP) while the position moves
  // by more than kRelinearise_m from the point it was linearised at: the early epochs predict
  // with a prior velocity σ of tens of m/s, tens of metres off, and a filter whose biases never
  // forget would keep that first linearisation error for the whole run. In steady state the step
  // is centimetres and the update runs once.
  void update(std::span<const Observation> observations) {
    const Eigen::VectorXd prior_mean = x_;
    const Eigen::MatrixXd prior_covariance = p_;
    Eigen::VectorXd point = x_;
    for (int iteration = 0;; ++iteration) {
      update_at(observations, point);
      const double step = (x_.head<2>() - point.head<2>()).norm();
      if (!(step > kRelinearise_m) || iteration + 1 >= kMaxIterations) return;
      point = x_;
      x_ = prior_mean;
      p_ = prior_covariance;
    }
  }

  // One pass over the epoch's scalar channels from (x_, p_), every channel linearised at `point`:
  // y = z − h(point) − h'(x − point).
  void update_at(std::span<const Observation> observations, const Eigen::VectorXd& predicted) {
    for (const Observation& o : observations) {
      const Slot& slot = slots_[static_cast<std::size_t>(o.aircraft)];
      // The geometry seen from the estimated true position p̂ − ê and height ĥ − ê_up.
      Eigen::Vector2d aircraft = o.aircraft_position_m;
      double height = o.height_m;
      for (int axis = 0; axis < 3; ++axis) {
        const int at = slot.navigation[static_cast<std::size_t>(axis)];
        if (at < 0) continue;
        if (axis < 2) {
          aircraft(axis) -= predicted(at);
        } else {
          height -= predicted(at);
        }
      }
      Eigen::Vector2d target_velocity = Eigen::Vector2d::Zero();
      if (d_ == 4) target_velocity = predicted.segment<2>(2);
      const ChannelGeometry geometry = ChannelGeometry::between(
          aircraft, predicted.head<2>(), height, o.aircraft_velocity_mps - target_velocity);
      for (const MeasuredChannels::Entry& entry : channels_.entries()) {
        const double measured = o.value(entry.index);
        if (!std::isfinite(measured)) continue;
        const ChannelPrediction h = entry.channel->predict(geometry);
        if (!std::isfinite(h.value) || !h.jacobian.allFinite()) continue;
        row_.setZero();
        row_.head(d_) = h.jacobian.head(d_).transpose();
        double value = h.value;
        const int bias = slot.bias[static_cast<std::size_t>(entry.index)];
        if (bias >= 0) {
          row_(bias) = 1.0;
          value += predicted(bias);
        }
        for (int axis = 0; axis < 3; ++axis) {
          const int at = slot.navigation[static_cast<std::size_t>(axis)];
          if (at < 0) continue;
          row_(at) = axis < 2 ? h.jacobian(axis) : -entry.channel->height_derivative(geometry);
        }
        const double sigma = channels_.sigma_at(entry, geometry.slant_m);
        const double r = sigma * sigma;
        const double y = innovation(entry, measured, value) - row_.dot(x_ - predicted);
        ph_.noalias() = p_ * row_;
        const double s = row_.dot(ph_) + r;
        gain_ = ph_ / s;
        if (schmidt_) gain_.tail(n_ - d_).setZero();  // the considered states are not updated
        x_.noalias() += gain_ * y;
        // Joseph, valid for any gain: B = (I − K h) P, P ← B (I − K h)ᵀ + r K Kᵀ.
        b_ = p_;
        b_.noalias() -= gain_ * ph_.transpose();
        bh_.noalias() = b_ * row_;
        p_ = b_;
        p_.noalias() -= bh_ * gain_.transpose();
        p_.noalias() += r * gain_ * gain_.transpose();
      }
      p_ = (0.5 * (p_ + p_.transpose())).eval();
    }
  }

  const EstimationProblem& problem_;
  EstimatorSettings settings_;
  MeasuredChannels channels_;
  bool schmidt_ = false;
  int d_ = 4, n_ = 4;
  std::vector<Slot> slots_;
  Eigen::MatrixXd f_, q_, prior_, p_, b_;
  Eigen::VectorXd x_, row_, ph_, gain_, bh_;
  bool waiting_ = false;
  bool started_ = false;
};

nlohmann::json record(bool schmidt) {
  return nlohmann::json{
      {"form",
       "covariance form, Joseph update, sequential scalar channels linearised at the predicted "
       "state"},
      {"state", schmidt ? "target, with every aircraft's biases and navigation errors considered "
                          "(carried in the covariance, never updated: Schmidt)"
                        : "target and every aircraft's biases and navigation errors (augmented)"},
      {"initialisation_measurements",
       "the first position fix replaces the prior position mean as the linearisation point; the "
       "prior covariance is kept and that epoch's measurements update it"}};
}

}  // namespace
}  // namespace standoff::detail

namespace standoff {

EstimatorDefinition ekf_augmented_estimator_definition() {
  EstimatorDefinition definition;
  definition.name = "ekf_augmented";
  definition.title = "augmented EKF";
  definition.description =
      "EKF on the target and every aircraft's sensor biases and navigation errors (the hybrid "
      "bound's augmented state); without them it is the EKF with a different initialisation";
  definition.estimates_nuisance = true;
  definition.record = [](const EstimatorSettings&, bool) { return detail::record(false); };
  definition.make = [](const EstimationProblem& problem,
                       const EstimatorSettings& settings) -> std::unique_ptr<Estimator> {
    return std::make_unique<detail::AugmentedExtendedKalmanFilter>(problem, settings, false);
  };
  return definition;
}

EstimatorDefinition ekf_schmidt_estimator_definition() {
  EstimatorDefinition definition;
  definition.name = "ekf_schmidt";
  definition.title = "Schmidt EKF";
  definition.description =
      "Schmidt (consider) EKF: the biases and navigation errors are carried in the covariance "
      "but never estimated";
  definition.estimates_nuisance = true;
  definition.record = [](const EstimatorSettings&, bool) { return detail::record(true); };
  definition.make = [](const EstimationProblem& problem,
                       const EstimatorSettings& settings) -> std::unique_ptr<Estimator> {
    return std::make_unique<detail::AugmentedExtendedKalmanFilter>(problem, settings, true);
  };
  return definition;
}

}  // namespace standoff
