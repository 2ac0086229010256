// The regularised particle filter (docs/estimation.md, "Particle filter").
//
// N particles x_j with log-weights ℓ_j represent the posterior of the state.
//  - Prediction: x_j ← Φ x_j + G ε_j, G Gᵀ = Q, ε_j ~ N(0, I) (the bootstrap proposal: the
//    target model itself; no noise on the deterministic target, Q = 0).
//  - Likelihood: log p(z | x_j) = Σ_c −r_c²/2 − log σ_c, r_c = innovation/σ_c, over the epoch's
//    measured channels, h from the channel registry (sensing/channels.hpp, as every estimator),
//    angle innovations wrapped to (−π, π], σ_c at the particle's own slant range (the exact
//    likelihood of range-dependent noise).
//  - Weights are kept as logarithms and normalised by log-sum-exp (the largest weight is
//    exp(0) = 1 before division, so the sum is ≥ 1: no underflow to 0/0). A particle whose
//    likelihood is not finite (on an aircraft's vertical) gets weight 0; an observation that no
//    particle of positive weight explains finitely is skipped, the weights kept (never NaN).
//  - Progressive correction (Musso, Oudjane & Le Gland 2001, "Improving regularised particle
//    filters", in Doucet, de Freitas & Gordon, Sequential Monte Carlo Methods in Practice).
//    When the full likelihood would leave an effective sample size ESS = 1/Σw_j² below N/2,
//    only the power p(z|x)^φ is applied, φ the largest exponent that keeps ESS ≥ N/2
//    (geometric bisection), then the cloud is resampled and regularised, and the rest
//    p(z|x)^(1−φ) is applied to the moved particles, in as many stages as it takes (at most
//    kMaxStages; the last stage applies whatever remains). Without it the first update from
//    the paper's 1000 m prior, with a likelihood a few metres wide, would leave an ESS of order
//    1 of 1000: the weighted covariance is then ~0, the jitter with it, and the cloud stays a
//    single point — the earlier attempt's frozen velocity error.
//  - Resampling: systematic (one uniform), only when ESS < N/2 (i.e. inside a correction
//    stage), followed by the regularisation: every resampled particle moves to
//    a x + (1 − a) x̄ + h L ε, ε ~ N(0, I_d), over the FULL state (position and velocity), with
//    x̄ and Σ = L Lᵀ (Cholesky) the weighted mean and covariance before resampling, the Gaussian
//    kernel's optimal bandwidth h = (4/(N(d + 2)))^(1/(d+4)) (Musso et al. 2001) and
//    the shrinkage a = √(1 − h²) of Liu & West (2001), so that the cloud keeps its mean and
//    covariance (a plain kernel adds h²Σ at every resampling: artificial process noise, which
//    the deterministic target does not have). Without process noise this jitter is what keeps
//    the velocities diverse.
//  - Estimate: the weighted mean; covariance: the weighted sample covariance.
//
// Initialisation. With a prior and --init prior: N draws from N(x̂₀, P₀), the EKF's prior (x̂₀
// the run's prior draw, P₀ the scenario's). With --init measurements (or without a prior): the
// prior propagates as a Gaussian until the first position fix (position_fix()), and then the
// particles are drawn from the fix's mean and covariance with the propagated prior's velocity
// block for the constant-velocity model (that epoch's measurements are not used twice).
//
// Randomness. The filter draws from its own std::mt19937_64 and std::normal_distribution,
// seeded when the particles are drawn with a splitmix64 hash (random.hpp) of the run's prior
// draw x̂₀ and (measurement initialisation) of the fix's measurements. Those are the run's own
// draws, functions of (seed, run) only, so the filter is deterministic for a fixed seed and
// independent of the thread count; the run's measurement stream (measurements.hpp) is not
// touched, so the PF sees the same measurements as every other estimator.
#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "common.hpp"
#include "standoff/error.hpp"
#include "standoff/estimation/random.hpp"

namespace standoff::detail {
namespace {

// Per particle: the cloud and its resampling scratch (2d doubles), the log-weights, the weights
// and the stage's log-likelihoods (3 doubles): 2·4 + 3 = 11 doubles, 88 bytes for d = 4.
constexpr long long kBytesPerParticle = (2 * 4 + 3) * 8;
// At most 50 correction stages per observation: a stage divides the cloud's variance along each
// measured direction by ≈ 3.4 (Gaussian case, 2 constrained directions, ESS/N = 1/2), so 50
// stages cover ~26 decades — far beyond any prior-to-likelihood ratio of a scenario.
constexpr int kMaxStages = 50;

template <int D>
class ParticleFilter final : public Estimator {
  using Vector = Eigen::Matrix<double, D, 1>;
  using Matrix = Eigen::Matrix<double, D, D>;
  using Cloud = Eigen::Matrix<double, D, Eigen::Dynamic>;

 public:
  ParticleFilter(const EstimationProblem& problem, const EstimatorSettings& settings)
      : problem_(problem),
        settings_(settings),
        channels_(problem.sensor),
        phi_(transition<D>(problem)),
        q_(process_noise<D>(problem)),
        count_(static_cast<int>(settings.particles)),
        noise_factor_(root(q_)),
        particles_(D, count_),
        scratch_(D, count_),
        log_weights_(count_),
        weights_(count_),
        log_likelihood_(count_) {
    const double d = D;
    bandwidth_ = std::pow(4.0 / (count_ * (d + 2.0)), 1.0 / (d + 4.0));
    shrink_ = std::sqrt(1.0 - bandwidth_ * bandwidth_);
    process_noise_active_ = q_.cwiseAbs().maxCoeff() > 0.0;
    for (const MeasuredChannels::Entry& entry : channels_.entries()) {
      log_sigma_[static_cast<std::size_t>(entry.index)] = std::log(entry.sigma);
    }
  }

  void reset(const Eigen::Vector4d& prior_mean) override {
    prior_mean_ = prior_mean;
    mean_ = prior_mean.head<D>();
    covariance_ = problem_.prior_covariance.topLeftCorner<D, D>();
    gaussian_ = problem_.has_prior;
    sampled_ = false;
    if (problem_.has_prior && settings_.init == Initialisation::prior) {
      sample(mean_, covariance_, {});
      summarise();
    }
  }

  void process(int, std::span<const Observation> observations) override {
    if (sampled_) {
      predict_particles();
      for (const Observation& o : observations) update(o);
      summarise();
      return;
    }
    // Before the particles exist (measurement initialisation): the Gaussian prior propagates
    // exactly until the first fix.
    if (gaussian_) {
      mean_ = phi_ * mean_;
      covariance_ = phi_ * covariance_ * phi_.transpose() + q_;
    }
    const std::optional<PositionFix> fix = position_fix(problem_, observations);
    if (!fix) return;
    Vector mean = mean_;
    Matrix covariance = covariance_;
    mean.template head<2>() = fix->position_m;
    covariance.template topLeftCorner<2, 2>() = fix->covariance;
    if constexpr (D == 4) {
      covariance.template topRightCorner<2, 2>().setZero();
      covariance.template bottomLeftCorner<2, 2>().setZero();
    }
    sample(mean, covariance, observations);
    summarise();
  }

  Estimate estimate() const override {
    Estimate out;
    out.available = sampled_ || gaussian_;
    out.covariance_valid = out.available && covariance_.allFinite() &&
                           Eigen::LLT<Matrix>(covariance_).info() == Eigen::Success;
    out.state.head<D>() = mean_;
    out.covariance.topLeftCorner<D, D>() = settings_.covariance_scale * covariance_;
    return out;
  }

 private:
  // A factor G with G Gᵀ = A for a symmetric positive semidefinite A: Cholesky when A is
  // positive definite, else from the eigen-decomposition with negative round-off eigenvalues
  // clamped to 0 (a singular A: Q of the constant-velocity model has rank 2; a cloud that is
  // degenerate in some direction).
  static Matrix root(const Matrix& a) {
    const Matrix symmetric = 0.5 * (a + a.transpose());
    const Eigen::LLT<Matrix> cholesky(symmetric);
    if (cholesky.info() == Eigen::Success) return cholesky.matrixL();
    const Eigen::SelfAdjointEigenSolver<Matrix> solver(symmetric);
    Vector roots = solver.eigenvalues();
    for (int i = 0; i < D; ++i) roots(i) = roots(i) > 0.0 ? std::sqrt(roots(i)) : 0.0;
    return solver.eigenvectors() * roots.asDiagonal();
  }

  Vector normals() {
    Vector n;
    for (int i = 0; i < D; ++i) n(i) = normal_(engine_);
    return n;
  }

  void sample(const Vector& mean, const Matrix& covariance,
              std::span<const Observation> observations) {
    std::uint64_t seed = 0x5DEECE66DULL;
    const auto mix = [&seed](double value) {
      seed = splitmix64_mix(seed ^ std::bit_cast<std::uint64_t>(value));
    };
    for (int i = 0; i < 4; ++i) mix(prior_mean_(i));
    for (const Observation& o : observations) {
      for (int c = 0; c < o.value.size(); ++c) {
        if (std::isfinite(o.value(c))) mix(o.value(c));
      }
    }
    engine_.seed(seed);
    normal_.reset();
    const Matrix factor = root(covariance);
    for (int j = 0; j < count_; ++j) particles_.col(j) = mean + factor * normals();
    log_weights_.setConstant(-std::log(static_cast<double>(count_)));
    weights_.setConstant(1.0 / count_);
    sampled_ = true;
    gaussian_ = false;
  }

  void predict_particles() {
    for (int j = 0; j < count_; ++j) {
      particles_.col(j) = phi_ * particles_.col(j);
      if (process_noise_active_) particles_.col(j) += noise_factor_ * normals();
    }
  }

  // log p(z | x_j) of one observation for every particle; false when no particle of positive
  // weight has a finite one (then the observation is skipped: nothing finite to learn from it).
  bool evaluate(const Observation& o) {
    bool any = false;
    for (int j = 0; j < count_; ++j) {
      const ChannelGeometry geometry = observation_geometry(o, Vector(particles_.col(j)));
      double sum = 0.0;
      for (const MeasuredChannels::Entry& entry : channels_.entries()) {
        const double measured = o.value(entry.index);
        if (!std::isfinite(measured)) continue;
        const double sigma = channels_.sigma_at(entry, geometry.slant_m);
        const double r = innovation(entry, measured, entry.channel->value(geometry)) / sigma;
        sum -= 0.5 * r * r + (entry.slant_dependent_noise
                                  ? std::log(sigma)
                                  : log_sigma_[static_cast<std::size_t>(entry.index)]);
      }
      const bool finite = std::isfinite(sum);
      log_likelihood_(j) = finite ? sum : -std::numeric_limits<double>::infinity();
      // A particle counts when it keeps a positive weight (ℓ_j finite) and explains z.
      any = any || (finite && std::isfinite(log_weights_(j)));
    }
    return any;
  }

  // Trial weights w_j ∝ exp(ℓ_j + φ λ_j) (ℓ: current log-weights, λ: log-likelihoods) into
  // weights_, unnormalised, by log-sum-exp: the largest is exp(0) = 1, so their sum is in
  // [1, N] (no underflow to 0/0). Returns their ESS = (Σw)²/Σw².
  double trial(double exponent) {
    double largest = -std::numeric_limits<double>::infinity();
    for (int j = 0; j < count_; ++j) {
      largest = std::max(largest, log_weights_(j) + exponent * log_likelihood_(j));
    }
    double sum = 0.0, squares = 0.0;
    for (int j = 0; j < count_; ++j) {
      const double w = std::exp(log_weights_(j) + exponent * log_likelihood_(j) - largest);
      weights_(j) = w;
      sum += w;
      squares += w * w;
    }
    trial_exponent_ = exponent;
    trial_log_sum_ = largest + std::log(sum);
    trial_sum_ = sum;
    return sum * sum / squares;
  }

  // Makes the last trial the weights: ℓ_j ← ℓ_j + φ λ_j − log Σ, w_j ← w_j / Σ.
  void commit() {
    for (int j = 0; j < count_; ++j) {
      log_weights_(j) += trial_exponent_ * log_likelihood_(j) - trial_log_sum_;
      weights_(j) /= trial_sum_;
    }
  }

  // One observation, by progressive correction (see the file's comment).
  void update(const Observation& o) {
    const double threshold = 0.5 * count_;
    double remaining = 1.0;
    for (int stage = 0; remaining > 0.0; ++stage) {
      if (!evaluate(o)) return;
      const double size = trial(remaining);
      if (stage + 1 >= kMaxStages || size >= threshold) {
        commit();
        if (size < threshold) resample();  // the last stage allowed
        return;
      }
      // The largest φ in (0, remaining) with ESS(φ) ≥ N/2: bisection on log φ over
      // [remaining·1e-16, remaining] (ESS decreases with φ), 16 halvings of the 36.8-wide log
      // interval: φ to a relative 6·10⁻⁴, ample (the stage's ESS need only be ≈ N/2). When even
      // the smallest step leaves ESS < N/2 it is taken anyway (and resampled).
      double low = std::log(remaining) + std::log(1e-16), high = std::log(remaining);
      if (trial(std::exp(low)) >= threshold) {
        for (int i = 0; i < 16; ++i) {
          const double middle = 0.5 * (low + high);
          (trial(std::exp(middle)) >= threshold ? low : high) = middle;
        }
      }
      const double exponent = std::exp(low);
      trial(exponent);
      commit();
      remaining -= exponent;
      resample();
    }
  }

  // The weighted mean and covariance of the cloud.
  void weighted_moments(Vector& mean, Matrix& covariance) const {
    mean.setZero();
    for (int j = 0; j < count_; ++j) mean += weights_(j) * particles_.col(j);
    covariance.setZero();
    for (int j = 0; j < count_; ++j) {
      const Vector centred = particles_.col(j) - mean;
      covariance.noalias() += weights_(j) * centred * centred.transpose();
    }
  }

  // Systematic resampling, then the regularisation a x + (1 − a) x̄ + h L ε over the full state.
  void resample() {
    Vector mean;
    Matrix covariance;
    weighted_moments(mean, covariance);
    const Matrix jitter = bandwidth_ * root(covariance);
    const Vector centre = (1.0 - shrink_) * mean;
    const double step = 1.0 / count_;
    double position = step * (static_cast<double>(engine_() >> 11) * 0x1.0p-53);
    double cumulative = weights_(0);
    int source = 0;
    for (int j = 0; j < count_; ++j) {
      while (position > cumulative && source + 1 < count_) cumulative += weights_(++source);
      scratch_.col(j) = shrink_ * particles_.col(source) + centre + jitter * normals();
      position += step;
    }
    particles_.swap(scratch_);
    log_weights_.setConstant(-std::log(static_cast<double>(count_)));
    weights_.setConstant(step);
  }

  void summarise() {
    Vector mean;
    Matrix covariance;
    weighted_moments(mean, covariance);
    mean_ = mean;
    covariance_ = 0.5 * (covariance + covariance.transpose());
  }

  const EstimationProblem& problem_;
  EstimatorSettings settings_;
  MeasuredChannels channels_;
  Matrix phi_, q_;
  int count_;
  Matrix noise_factor_;
  bool process_noise_active_ = false;
  double bandwidth_ = 0.0, shrink_ = 1.0;
  Cloud particles_, scratch_;
  Eigen::VectorXd log_weights_, weights_, log_likelihood_;
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_;
  Eigen::Vector4d prior_mean_ = Eigen::Vector4d::Zero();
  Vector mean_ = Vector::Zero();
  Matrix covariance_ = Matrix::Zero();
  bool gaussian_ = false;  // the Gaussian prior is the estimate (no particles yet)
  bool sampled_ = false;   // the particles exist
  std::array<double, channel_count> log_sigma_{};  // log σ_c of the constant-noise channels
  double trial_exponent_ = 0.0, trial_log_sum_ = 0.0, trial_sum_ = 1.0;  // of the last trial()
};

}  // namespace
}  // namespace standoff::detail

namespace standoff {

void check_particle_count(long long particles, std::string_view field) {
  if (particles < 1 || particles > kMaxParticles) {
    throw InputError(
        field, std::to_string(particles),
        fmt::format("must be an integer in [1, {}] (each particle costs {} bytes "
                    "per worker thread: {:.2g} GB at the cap)",
                    kMaxParticles, detail::kBytesPerParticle,
                    static_cast<double>(kMaxParticles) * detail::kBytesPerParticle / 1e9));
  }
}

EstimatorDefinition pf_estimator_definition() {
  EstimatorDefinition definition;
  definition.name = "pf";
  definition.title = "PF";
  definition.description =
      "regularised particle filter: progressive correction, systematic resampling at "
      "ESS < N/2, Gaussian kernel jitter on the full state (--particles N, default 1000)";
  definition.record = [](const EstimatorSettings& settings, bool) {
    return nlohmann::json{
        {"particles", settings.particles},
        {"resampling", "systematic, only when the effective sample size falls below N/2"},
        {"progressive_correction",
         "likelihood applied in powers that keep ESS >= N/2, resampled and regularised between "
         "stages (at most 50 per observation)"},
        {"regularisation",
         "Gaussian kernel on the full state, bandwidth (4/(N(d+2)))^(1/(d+4)) times the "
         "Cholesky factor of the weighted covariance, Liu-West shrinkage (mean and covariance "
         "kept)"},
        {"random",
         "own mt19937_64 seeded by splitmix64 of the run's prior draw (and the first fix's "
         "measurements)"},
    };
  };
  definition.make = [](const EstimationProblem& problem,
                       const EstimatorSettings& settings) -> std::unique_ptr<Estimator> {
    check_particle_count(settings.particles, "particles");
    if (problem.dimension == 2) {
      return std::make_unique<detail::ParticleFilter<2>>(problem, settings);
    }
    return std::make_unique<detail::ParticleFilter<4>>(problem, settings);
  };
  return definition;
}

}  // namespace standoff
