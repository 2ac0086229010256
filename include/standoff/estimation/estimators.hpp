#pragma once
// Estimators of the target state from simulated measurements (docs/estimation.md): an extended
// Kalman filter, an unscented (cubature) Kalman filter and a batch maximum-likelihood estimator,
// each with a prior or a measurement initialisation.
#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "standoff/estimation/measurements.hpp"

namespace standoff {

enum class EstimatorKind { ekf, ukf, mle };
enum class Initialisation { prior, measurements };

std::string_view estimator_name(EstimatorKind kind);        // "ekf", "ukf", "mle"
std::string_view initialisation_name(Initialisation init);  // "prior", "measurements"
// InputError(field, value, "ekf, ukf or mle") for anything else.
EstimatorKind parse_estimator(std::string_view name, std::string_view field = "estimator");
Initialisation parse_initialisation(std::string_view name, std::string_view field = "init");

struct EstimatorSettings {
  EstimatorKind kind = EstimatorKind::ekf;
  Initialisation init = Initialisation::prior;
  // Batch MLE: Gauss–Newton stops when the Newton decrement gᵀN⁻¹g (the predicted reduction of
  // twice the negative log-likelihood) falls below this, or after max_iterations per epoch.
  double mle_decrement_tolerance = 1e-2;
  int mle_max_iterations = 50;
  // Scales every covariance the estimator reports (1: as computed). Only for tests of the
  // consistency check: 0.1 makes a deliberately over-confident filter.
  double covariance_scale = 1.0;
};

// The estimate of one run at one epoch.
struct Estimate {
  bool available = false;         // false before the state can be estimated at all
  bool covariance_valid = false;  // P positive definite (NEES defined)
  Eigen::Vector4d state = Eigen::Vector4d::Zero();       // top d entries used
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();  // top-left d×d used
};

class Estimator {
 public:
  virtual ~Estimator() = default;
  // Starts a run. prior_mean is the initial estimate drawn from N(x₀, P₀) (ignored without a
  // prior).
  virtual void reset(const Eigen::Vector4d& prior_mean) = 0;
  // Epoch k (1, 2, ... in order): predicts to k and processes its arrived measurements.
  virtual void process(int k, std::span<const Observation> observations) = 0;
  virtual Estimate estimate() const = 0;
};

// Throws InputError when the estimator does not fit the problem (the batch MLE with process
// noise).
std::unique_ptr<Estimator> make_estimator(const EstimationProblem& problem,
                                          const EstimatorSettings& settings);

// The position fix of one epoch: the maximum-likelihood position from that epoch's measurements
// alone (Gauss–Newton from an algebraic start), with its covariance (the inverse of the
// Gauss–Newton normal matrix at the solution). Empty when the epoch's measurements do not fix a
// position (no measurement, a single bearing, ...). See docs/estimation.md, "Initialisation".
struct PositionFix {
  Eigen::Vector2d position_m;
  Eigen::Matrix2d covariance;
};
std::optional<PositionFix> position_fix(const EstimationProblem& problem,
                                        std::span<const Observation> observations);

}  // namespace standoff
