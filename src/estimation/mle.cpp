// The batch maximum-likelihood estimator (docs/estimation.md, "Batch MLE").
//
// At epoch k it maximises the likelihood of every measurement of epochs 1..k over the state at
// epoch k (2 parameters static, 4 for the deterministic constant-velocity model: the state at
// epoch j is Φ^{j−k} θ). When the scenario has a prior P₀ it enters as one more Gaussian term
// (x₀(θ) − x̂₀)ᵀ P₀⁻¹ (x₀(θ) − x̂₀) with x̂₀ the drawn initial estimate, so that the estimator
// uses exactly the information of the bound J_k (strictly it is then a MAP estimate; with
// Eq. 36's P₀ this term is 1e-4 of one epoch's information). Solver: Gauss–Newton with step
// halving, in Eigen. With d <= 4 parameters the normal matrix N = Σ aᵀa is 4×4, so each
// iteration is one pass over the stored measurements plus a 4×4 Cholesky; a general
// least-squares library (Ceres) would add a dependency and buy nothing here: no robust loss is
// wanted (the noise is Gaussian by construction) and there is no sparsity to exploit.
// Warm start: the previous epoch's solution propagated by Φ (exact for this model). The
// iteration stops when the Newton decrement gᵀN⁻¹g falls below mle_decrement_tolerance (after
// taking that last step): Gauss–Newton's error after a step from Mahalanobis distance δ is of
// order κδ², with κ ~ σ/ρ the measurement's curvature relative to its noise (≈ 0.02 for the
// Table 1 geometry), so a decrement of 1e-2 (δ = 0.1) leaves an error far below 1e-3 of the
// estimate's standard deviation.
#include <Eigen/Cholesky>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "common.hpp"

namespace standoff::detail {
namespace {

template <int D>
class BatchMle final : public Estimator {
  using Vector = Eigen::Matrix<double, D, 1>;
  using Matrix = Eigen::Matrix<double, D, D>;

 public:
  BatchMle(const EstimationProblem& problem, const EstimatorSettings& settings)
      : problem_(problem),
        settings_(settings),
        channels_(problem.sensor),
        phi_(transition<D>(problem)),
        prior_information_(problem.prior_information.topLeftCorner<D, D>()) {
    observations_.reserve(static_cast<std::size_t>(problem.epochs) * problem.aircraft);
    epochs_.reserve(observations_.capacity());
  }

  void reset(const Eigen::Vector4d& prior_mean) override {
    observations_.clear();
    epochs_.clear();
    prior_mean_ = prior_mean.head<D>();
    theta_ = prior_mean_;
    prior_covariance_ = problem_.prior_covariance.topLeftCorner<D, D>();
    started_ = problem_.has_prior && settings_.init == Initialisation::prior;
    covariance_valid_ = false;
    solved_ = true;  // nothing to solve before the first epoch
    epoch_ = 0;
  }

  void process(int k, std::span<const Observation> observations) override {
    epoch_ = k;
    for (const Observation& o : observations) {
      observations_.push_back(o);
      epochs_.push_back(k);
    }
    theta_ = phi_ * theta_;  // warm start (or the prior mean, predicted)
    if (!started_) {
      prior_covariance_ = phi_ * prior_covariance_ * phi_.transpose();
      const std::optional<PositionFix> fix = position_fix(problem_, observations);
      if (!fix) return;
      theta_.template head<2>() = fix->position_m;  // velocity: the prior mean's, predicted
      started_ = true;
    }
    solved_ = false;  // solved when the estimate is asked for (a study may skip epochs)
  }

  Estimate estimate() const override {
    if (started_ && !solved_) solve();
    Estimate out;
    out.state.head<D>() = theta_;
    if (started_) {
      out.available = true;
      out.covariance_valid = covariance_valid_;
      out.covariance.topLeftCorner<D, D>() = settings_.covariance_scale * covariance_;
    } else if (problem_.has_prior) {  // not started yet: the prior, predicted
      out.available = true;
      out.covariance_valid = true;
      out.covariance.topLeftCorner<D, D>() = settings_.covariance_scale * prior_covariance_;
    }
    return out;
  }

 private:
  // Cost (twice the negative log-likelihood up to a constant), normal matrix and gradient at θ.
  double evaluate(const Vector& theta, Matrix& normal, Vector& gradient) const {
    normal.setZero();
    gradient.setZero();
    double cost = 0.0;
    const double step = problem_.step_s;
    for (std::size_t n = 0; n < observations_.size(); ++n) {
      const Observation& o = observations_[n];
      const double tau = (epochs_[n] - epoch_) * step;  // x_j = Φ^{j−k} θ
      Eigen::Vector2d position = theta.template head<2>();
      if constexpr (D == 4) position += tau * theta.template tail<2>();
      // A fast path: h and ∂h/∂p_t of the three built-in channels in this loop's own operation
      // order (this loop is the MLE's whole cost), the functions of sensing/channels/ equal to
      // round-off, with d = a − p_t: ∂s/∂p_t = −dᵀ/s, ∂θ/∂p_t = [d_y, −d_x]/ρ²,
      // ∂ε/∂p_t = Δh dᵀ/(s² ρ). Kept so that the batch MLE's outputs stay bit-identical (the
      // channels' order, −(ρ/s)uᵀ, vᵀ/ρ, (Δh/s²)uᵀ, differs in the last bits). Every other
      // channel goes through its plug-in.
      const Eigen::Vector2d d = o.aircraft_position_m - position;
      const double rho2 = d.squaredNorm();
      const double dh = o.height_m;
      const double slant2 = rho2 + dh * dh, slant = std::sqrt(slant2);
      for (const MeasuredChannels::Entry& entry : channels_.entries()) {
        double predicted = 0.0;
        Eigen::Matrix<double, 1, 4> jacobian = Eigen::Matrix<double, 1, 4>::Zero();
        if (entry.id == Channel::range) {
          predicted = slant;
          jacobian.head<2>() = -d.transpose() / slant;
        } else if (entry.id == Channel::bearing) {
          predicted = std::atan2(d.y(), d.x());
          jacobian.head<2>() << d.y() / rho2, -d.x() / rho2;
        } else if (entry.id == Channel::elevation) {
          const double rho = std::sqrt(rho2);
          predicted = std::atan2(dh, rho);
          jacobian.head<2>() = (dh / (slant2 * rho)) * d.transpose();
        } else {
          Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
          if constexpr (D == 4) velocity = theta.template tail<2>();
          const ChannelPrediction h = entry.channel->predict(ChannelGeometry::between(
              o.aircraft_position_m, position, o.height_m, o.aircraft_velocity_mps - velocity));
          predicted = h.value;
          jacobian = h.jacobian;
        }
        const double sigma = channels_.sigma_at(entry, slant);
        const double r = innovation(entry, o.value(entry.index), predicted) / sigma;
        Eigen::Matrix<double, 1, D> a;
        a.template head<2>() = jacobian.head<2>() / sigma;
        if constexpr (D == 4) {
          // ∂h/∂θ_v = τ ∂h/∂p + ∂h/∂v (the channel's own velocity columns, if any).
          a.template tail<2>() = tau * a.template head<2>();
          if (entry.uses_velocity) a.template tail<2>() += jacobian.tail<2>() / sigma;
        }
        normal.noalias() += a.transpose() * a;
        gradient.noalias() += a.transpose() * r;
        cost += r * r;
      }
    }
    if (problem_.has_prior) {
      // x₀(θ) = Φ^{−k} θ = B θ; residual x̂₀ − Bθ.
      Matrix b = Matrix::Identity();
      if constexpr (D == 4) {
        b.template topRightCorner<2, 2>().diagonal().setConstant(-epoch_ * step);
      }
      const Vector e = prior_mean_ - b * theta;
      const Matrix bj = b.transpose() * prior_information_;
      normal.noalias() += bj * b;
      gradient.noalias() += bj * e;
      cost += e.dot(prior_information_ * e);
    }
    return cost;
  }

  // Gauss–Newton over epochs 1..k from the warm start θ (the last solution, predicted to k).
  void solve() const {
    solved_ = true;
    Matrix normal;
    Vector gradient;
    Vector previous = theta_, step = Vector::Zero();
    double previous_cost = std::numeric_limits<double>::infinity();
    int halvings = 0;
    covariance_valid_ = false;
    for (int iteration = 0; iteration < settings_.mle_max_iterations; ++iteration) {
      const double cost = evaluate(theta_, normal, gradient);
      if (!(cost <= previous_cost)) {  // no decrease (or nan): halve the last step
        if (++halvings > 40) {
          theta_ = previous;
          evaluate(theta_, normal, gradient);
          break;
        }
        step *= 0.5;
        theta_ = previous + step;
        continue;
      }
      const Eigen::LLT<Matrix> factor(normal);
      if (factor.info() != Eigen::Success) return;
      step = factor.solve(gradient);
      const double decrement = gradient.dot(step);
      previous = theta_;
      previous_cost = cost;
      theta_ += step;
      if (decrement < settings_.mle_decrement_tolerance) break;
    }
    const Eigen::LLT<Matrix> factor(normal);
    if (factor.info() != Eigen::Success) return;
    covariance_ = factor.solve(Matrix::Identity());
    covariance_valid_ = covariance_.allFinite();
  }

  const EstimationProblem& problem_;
  EstimatorSettings settings_;
  MeasuredChannels channels_;  // the measured channels (every arrived value of them is set)
  Matrix phi_;
  Matrix prior_information_;
  std::vector<Observation> observations_;
  std::vector<int> epochs_;
  Vector prior_mean_ = Vector::Zero();
  // The solution and its covariance are computed lazily by estimate() (the MLE is O(k) per
  // epoch, so a Monte Carlo study that evaluates few epochs solves only at those).
  mutable Vector theta_ = Vector::Zero();
  Matrix prior_covariance_ = Matrix::Zero();
  mutable Matrix covariance_ = Matrix::Zero();
  bool started_ = false;
  mutable bool solved_ = true;
  mutable bool covariance_valid_ = false;
  int epoch_ = 0;
};

}  // namespace

}  // namespace standoff::detail

namespace standoff {

EstimatorDefinition mle_estimator_definition() {
  EstimatorDefinition definition;
  definition.name = "mle";
  definition.title = "batch MLE";
  definition.description =
      "batch maximum-likelihood estimate over epochs 1..k (Gauss-Newton, warm-started); needs a "
      "deterministic target";
  definition.supports_process_noise = false;
  definition.record = [](const EstimatorSettings& settings, bool has_prior) {
    return nlohmann::json{
        {"solver", "Gauss-Newton with step halving over epochs 1..k, warm-started"},
        {"decrement_tolerance", settings.mle_decrement_tolerance},
        {"max_iterations", settings.mle_max_iterations},
        {"prior_term", has_prior},
    };
  };
  definition.make = [](const EstimationProblem& problem,
                       const EstimatorSettings& settings) -> std::unique_ptr<Estimator> {
    if (problem.dimension == 2) return std::make_unique<detail::BatchMle<2>>(problem, settings);
    return std::make_unique<detail::BatchMle<4>>(problem, settings);
  };
  return definition;
}

}  // namespace standoff
