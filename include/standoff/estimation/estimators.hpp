#pragma once
// Estimators of the target state from simulated measurements (docs/estimation.md), as plug-ins
// chosen by name from a registry: an extended Kalman filter, an unscented (cubature) Kalman filter,
// a batch maximum-likelihood estimator and a regularised particle filter, each with a prior or a
// measurement initialisation; for a scenario with sensor biases and navigation errors an
// augmented-state EKF and a Schmidt (consider) EKF (augmented_filters.cpp).
// Adding an estimator: a source file defining the Estimator subclass and a function returning its
// EstimatorDefinition, plus one line in src/estimation/estimator_registry.cpp. The CLI
// (--estimator), sweeps (montecarlo.estimator), Python and the report read the registry.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "standoff/estimation/measurements.hpp"

namespace standoff {

enum class Initialisation { prior, measurements };

std::string_view initialisation_name(Initialisation init);  // "prior", "measurements"
Initialisation parse_initialisation(std::string_view name, std::string_view field = "init");

struct EstimatorSettings {
  std::string name = "ekf";  // a registered estimator (estimator_definitions())
  Initialisation init = Initialisation::prior;
  // Batch MLE: Gauss–Newton stops when the Newton decrement gᵀN⁻¹g (the predicted reduction of
  // twice the negative log-likelihood) falls below this, or after max_iterations per epoch.
  double mle_decrement_tolerance = 1e-2;
  int mle_max_iterations = 50;
  // Particle filter (pf): the number of particles N, in [1, kMaxParticles].
  long long particles = 1000;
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

// A registered estimator: what the CLI, sweeps, Python and run.json know of it.
struct EstimatorDefinition {
  std::string name;         // "ekf": --estimator, montecarlo.estimator, Python's estimator=
  std::string title;        // "extended Kalman filter"
  std::string description;  // one line: what it is (docs, --help)
  // False: it needs a deterministic target (refused with estimation.process_noise_*).
  bool supports_process_noise = true;
  // True: it estimates the scenario's sensor biases and navigation errors (docs/error-budget.md);
  // false: it ignores them (montecarlo then warns).
  bool estimates_nuisance = false;
  // What run.json records of its form and settings (beside name and init), given the settings
  // and whether the scenario has a prior.
  std::function<nlohmann::json(const EstimatorSettings&, bool has_prior)> record;
  // Builds it for a problem it supports (make_estimator() checks the support first).
  std::function<std::unique_ptr<Estimator>(const EstimationProblem&, const EstimatorSettings&)>
      make;
};

// The largest particle count of the particle filter: its memory is N · 88 bytes per worker
// thread (0.88 GB at the cap), allocated when the estimator is built.
inline constexpr long long kMaxParticles = 10'000'000;
// InputError(field, particles, "must be an integer in [1, 10000000] ...") outside
// [1, kMaxParticles] (particle_filter.cpp).
void check_particle_count(long long particles, std::string_view field = "particles");

// The registered estimators, in the order of the registry (ekf, ukf, mle, pf, ekf_augmented,
// ekf_schmidt).
std::span<const EstimatorDefinition* const> estimator_definitions();
// "ekf, ukf, mle, pf, ekf_augmented or ekf_schmidt" (of those with supports_process_noise when
// `with_process_noise`).
std::string estimator_names_text(bool with_process_noise = false);
// The definition called `name`; InputError(field, name, "must be ekf, ukf, ...") otherwise.
const EstimatorDefinition& estimator_definition(std::string_view name,
                                                std::string_view field = "estimator");
// The registered name `name` (InputError as estimator_definition() otherwise).
std::string parse_estimator(std::string_view name, std::string_view field = "estimator");
// InputError("estimator", name, ...) when the estimator cannot run on a scenario with process
// noise `with_process_noise` (the batch MLE needs a deterministic target).
void check_estimator_supports(const EstimatorDefinition& definition, bool with_process_noise,
                              std::string_view field = "estimator");

// Throws InputError when the estimator does not fit the problem (the batch MLE with process
// noise) or its name is not registered.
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
