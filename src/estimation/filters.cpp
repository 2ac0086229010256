// The EKF and the UKF (docs/estimation.md). Both share the linear prediction (the target models
// are linear: x ← Φx, P ← ΦPΦᵀ + Q, exact) and the initialisation; they differ in the update.
#include <Eigen/Cholesky>
#include <cmath>

#include "common.hpp"

namespace standoff::detail {
namespace {

template <int D>
class KalmanFilterBase : public Estimator {
 public:
  using Vector = Eigen::Matrix<double, D, 1>;
  using Matrix = Eigen::Matrix<double, D, D>;

  KalmanFilterBase(const EstimationProblem& problem, const EstimatorSettings& settings)
      : problem_(problem),
        settings_(settings),
        channels_(problem.sensor),
        phi_(transition<D>(problem)),
        q_(process_noise<D>(problem)) {}

  void reset(const Eigen::Vector4d& prior_mean) override {
    if (problem_.has_prior) {
      x_ = prior_mean.head<D>();
      p_ = problem_.prior_covariance.topLeftCorner<D, D>();
      phase_ = settings_.init == Initialisation::prior ? Phase::tracking : Phase::prior_only;
    } else {
      // No prior (static model without one): the first fix starts the filter.
      x_.setZero();
      p_.setZero();
      phase_ = Phase::none;
    }
  }

  void process(int k, std::span<const Observation> observations) override {
    if (phase_ != Phase::none) {
      x_ = phi_ * x_;
      p_ = phi_ * p_ * phi_.transpose() + q_;
    }
    if (phase_ == Phase::tracking) {
      update(observations);
      return;
    }
    // Measurement initialisation (docs/estimation.md): the first fix replaces the position
    // (and, for constant velocity, keeps the prior's velocity); the second fix gives the
    // velocity by two-point differencing.
    const std::optional<PositionFix> fix = position_fix(problem_, observations);
    if (!fix) return;
    if constexpr (D == 2) {
      x_ = fix->position_m;
      p_ = fix->covariance;
      phase_ = Phase::tracking;
    } else {
      if (phase_ == Phase::one_fix) {
        const int steps = k - fix_epoch_;
        const double dt = steps * problem_.step_s;
        x_.template head<2>() = fix->position_m;
        x_.template tail<2>() = (fix->position_m - fix_position_) / dt;
        p_.template topLeftCorner<2, 2>() = fix->covariance;
        p_.template topRightCorner<2, 2>() = fix->covariance / dt;
        p_.template bottomLeftCorner<2, 2>() = fix->covariance / dt;
        // Position errors of both fixes, plus the velocity change the white acceleration makes
        // over the gap (exact for one step: (p_b − p_a)/T − v_b = −T a/2; n steps: n times it).
        const double sigma_a = problem_.process_noise_sigma;
        p_.template bottomRightCorner<2, 2>() =
            (fix->covariance + fix_covariance_) / (dt * dt) +
            Eigen::Matrix2d::Identity() *
                (steps * 0.25 * sigma_a * sigma_a * problem_.step_s * problem_.step_s);
        phase_ = Phase::tracking;
      } else {
        x_.template head<2>() = fix->position_m;
        p_.template topLeftCorner<2, 2>() = fix->covariance;
        p_.template topRightCorner<2, 2>().setZero();
        p_.template bottomLeftCorner<2, 2>().setZero();
        fix_position_ = fix->position_m;
        fix_covariance_ = fix->covariance;
        fix_epoch_ = k;
        phase_ = Phase::one_fix;
      }
    }
  }

  Estimate estimate() const override {
    Estimate out;
    out.available = phase_ != Phase::none;
    out.covariance_valid = out.available;
    out.state.head<D>() = x_;
    out.covariance.topLeftCorner<D, D>() = settings_.covariance_scale * p_;
    return out;
  }

 protected:
  virtual void update(std::span<const Observation> observations) = 0;

  enum class Phase { none, prior_only, one_fix, tracking };
  const EstimationProblem& problem_;
  EstimatorSettings settings_;
  MeasuredChannels channels_;
  Matrix phi_, q_;
  Vector x_ = Vector::Zero();
  Matrix p_ = Matrix::Zero();
  Phase phase_ = Phase::none;
  Eigen::Vector2d fix_position_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2d fix_covariance_ = Eigen::Matrix2d::Zero();
  int fix_epoch_ = 0;
};

// EKF in covariance form with the Joseph update, one scalar channel at a time, every channel
// linearised at the predicted state x⁻ (so the sequence equals the joint update: the innovation
// of each scalar is z − h(x⁻) − H (x − x⁻)). Why Joseph and not the information form: the
// estimate itself is wanted at every epoch (for the errors and the NEES), which the information
// form gives only after a solve; and the first update shrinks P₀ = 1000² m² to a few m² — five
// decades — where the short form P − K H P loses symmetry and definiteness to cancellation,
// while (I − KH) P (I − KH)ᵀ + K R Kᵀ is a sum of PSD terms. Scalar updates need no matrix
// inverse (R is diagonal: channels and aircraft are independent).
template <int D>
class ExtendedKalmanFilter final : public KalmanFilterBase<D> {
  using Base = KalmanFilterBase<D>;
  using typename Base::Matrix;
  using typename Base::Vector;

 public:
  using Base::Base;

 protected:
  void update(std::span<const Observation> observations) override {
    const Vector predicted_state = this->x_;
    for (const Observation& o : observations) {
      const PredictedChannels predicted = predict_channels(this->channels_, predicted_state, o);
      if (!predicted.finite) continue;
      for (const MeasuredChannels::Entry& entry : this->channels_.entries()) {
        const double measured = o.value(entry.index);
        if (!std::isfinite(measured)) continue;
        const ChannelPrediction& h = predicted.channel[static_cast<std::size_t>(entry.index)];
        const double sigma = this->channels_.sigma_at(entry, predicted.slant_m);
        const double innovation_at_prediction = innovation(entry, measured, h.value);
        // A channel that depends on the position only has h = [j, 0]: every product with h
        // uses its two position entries (the zero terms it skips add exactly 0, so the result
        // is bit-identical to the full 1×D products).
        if (entry.uses_velocity) {
          scalar_update<D>(h.jacobian.template head<D>(), innovation_at_prediction, sigma * sigma,
                           predicted_state);
        } else {
          scalar_update<2>(h.jacobian.template head<2>(), innovation_at_prediction, sigma * sigma,
                           predicted_state);
        }
      }
      this->p_ = (0.5 * (this->p_ + this->p_.transpose())).eval();
    }
  }

 private:
  // One scalar channel with Jacobian j (its first C state columns; the rest zero), linearised at
  // the predicted state: y = z − h(x⁻) − j (x − x⁻), then the Joseph update.
  template <int C>
  void scalar_update(const Eigen::Matrix<double, 1, C>& j, double innovation_at_prediction,
                     double r, const Vector& predicted_state) {
    const double y =
        innovation_at_prediction - j.dot((this->x_ - predicted_state).template head<C>());
    const Vector ph = this->p_.template leftCols<C>() * j.transpose();
    const double s = j.dot(ph.template head<C>()) + r;
    const Vector gain = ph / s;
    this->x_ += gain * y;
    // Joseph: (I − K h) P (I − K h)ᵀ + r K Kᵀ, with the congruence evaluated as two rank-one
    // corrections, B = P − K (P hᵀ)ᵀ = (I − K h) P and B (I − K h)ᵀ = B − (B hᵀ) Kᵀ (the same
    // products as forming I − K h, without the 4×4×4 multiplies).
    const Matrix b = this->p_ - gain * ph.transpose();
    this->p_ = b - (b.template leftCols<C>() * j.transpose()) * gain.transpose() +
               r * gain * gain.transpose();
  }
};

// UKF with the spherical–radial cubature rule (the "cubature Kalman filter"; in Julier's scaled
// unscented transform α = 1, β = 0, κ = 0): 2d points x ± √d · L e_j (P = L Lᵀ by Cholesky),
// all with weight 1/(2d). Every weight is positive, so the predicted covariances are PSD by
// construction (the classic κ = 3 − d gives a negative centre weight for d = 4), and the rule is
// exact for polynomials of degree 3. The prediction is linear (exact). The update is sequential
// over aircraft (their noises are independent), jointly over an aircraft's channels, with fresh
// points from the current estimate each time; bearings are averaged as the centre's bearing
// plus the mean wrapped difference, and the innovation is wrapped.
template <int D>
class UnscentedKalmanFilter final : public KalmanFilterBase<D> {
  using Base = KalmanFilterBase<D>;
  using typename Base::Matrix;
  using typename Base::Vector;
  using MeasurementVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, channel_count, 1>;
  using MeasurementMatrix =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, channel_count, channel_count>;
  using CrossMatrix = Eigen::Matrix<double, D, Eigen::Dynamic, 0, D, channel_count>;

 public:
  using Base::Base;

 protected:
  void update(std::span<const Observation> observations) override {
    constexpr int points = 2 * D;
    const double spread = std::sqrt(static_cast<double>(D));
    const double weight = 1.0 / points;
    for (const Observation& o : observations) {
      std::array<const MeasuredChannels::Entry*, channel_count> channels{};
      int m = 0;
      for (const MeasuredChannels::Entry& entry : this->channels_.entries()) {
        if (std::isfinite(o.value(entry.index))) channels[static_cast<std::size_t>(m++)] = &entry;
      }
      if (m == 0) continue;
      const Eigen::LLT<Matrix> factor(this->p_);
      if (factor.info() != Eigen::Success) continue;
      const Matrix l = factor.matrixL();
      // Only h (no Jacobian) at the centre and the sigma points, and only of the channels this
      // observation carries.
      const ChannelGeometry centre = observation_geometry(o, this->x_);
      std::array<double, channel_count> centre_value{};
      for (int row = 0; row < m; ++row) {
        centre_value[static_cast<std::size_t>(row)] =
            channels[static_cast<std::size_t>(row)]->channel->value(centre);
      }
      Eigen::Matrix<double, D, points> sigma_points;
      Eigen::Matrix<double, Eigen::Dynamic, points, 0, channel_count, points> z(m, points);
      for (int j = 0; j < D; ++j) {
        sigma_points.col(j) = this->x_ + spread * l.col(j);
        sigma_points.col(j + D) = this->x_ - spread * l.col(j);
      }
      for (int i = 0; i < points; ++i) {
        const ChannelGeometry geometry = observation_geometry(o, Vector(sigma_points.col(i)));
        for (int row = 0; row < m; ++row) {
          const MeasuredChannels::Entry& entry = *channels[static_cast<std::size_t>(row)];
          const double value = entry.channel->value(geometry);
          const double at_centre = centre_value[static_cast<std::size_t>(row)];
          z(row, i) = entry.angular ? at_centre + wrap_angle_rad(value - at_centre) : value;
        }
      }
      if (!z.allFinite()) continue;
      const MeasurementVector mean = z.rowwise().mean();
      MeasurementMatrix pzz = MeasurementMatrix::Zero(m, m);
      CrossMatrix pxz = CrossMatrix::Zero(D, m);
      for (int i = 0; i < points; ++i) {
        const MeasurementVector dz = z.col(i) - mean;
        pzz += weight * dz * dz.transpose();
        pxz += weight * (sigma_points.col(i) - this->x_) * dz.transpose();
      }
      MeasurementVector nu(m);
      for (int row = 0; row < m; ++row) {
        const MeasuredChannels::Entry& entry = *channels[static_cast<std::size_t>(row)];
        const double sigma = this->channels_.sigma_at(entry, centre.slant_m);
        pzz(row, row) += sigma * sigma;
        nu(row) = innovation(entry, o.value(entry.index), mean(row));
      }
      const Eigen::LLT<MeasurementMatrix> pzz_factor(pzz);
      if (pzz_factor.info() != Eigen::Success) continue;
      const CrossMatrix gain = pzz_factor.solve(pxz.transpose()).transpose();
      this->x_ += gain * nu;
      this->p_ -= gain * pzz * gain.transpose();
      this->p_ = 0.5 * (this->p_ + this->p_.transpose()).eval();
    }
  }
};

}  // namespace

}  // namespace standoff::detail

namespace standoff {

EstimatorDefinition ekf_estimator_definition() {
  EstimatorDefinition definition;
  definition.name = "ekf";
  definition.title = "EKF";
  definition.description =
      "extended Kalman filter: covariance form, Joseph update, sequential scalar channels "
      "linearised at the predicted state";
  definition.record = [](const EstimatorSettings&, bool) {
    return nlohmann::json{{"form",
                           "covariance form, Joseph update, sequential scalar channels "
                           "linearised at the predicted state"}};
  };
  definition.make = [](const EstimationProblem& problem,
                       const EstimatorSettings& settings) -> std::unique_ptr<Estimator> {
    if (problem.dimension == 2) {
      return std::make_unique<detail::ExtendedKalmanFilter<2>>(problem, settings);
    }
    return std::make_unique<detail::ExtendedKalmanFilter<4>>(problem, settings);
  };
  return definition;
}

EstimatorDefinition ukf_estimator_definition() {
  EstimatorDefinition definition;
  definition.name = "ukf";
  definition.title = "UKF";
  definition.description =
      "unscented (spherical-radial cubature) Kalman filter, sequential over aircraft";
  definition.record = [](const EstimatorSettings&, bool) {
    return nlohmann::json{{"sigma_points",
                           "spherical-radial cubature: 2d points, weights 1/(2d) "
                           "(alpha = 1, beta = 0, kappa = 0); sequential over aircraft"}};
  };
  definition.make = [](const EstimationProblem& problem,
                       const EstimatorSettings& settings) -> std::unique_ptr<Estimator> {
    if (problem.dimension == 2) {
      return std::make_unique<detail::UnscentedKalmanFilter<2>>(problem, settings);
    }
    return std::make_unique<detail::UnscentedKalmanFilter<4>>(problem, settings);
  };
  return definition;
}

}  // namespace standoff
