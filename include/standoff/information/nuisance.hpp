#pragma once
// The error budget of a real team (docs/error-budget.md): nuisance parameters beside the target
// state, and the hybrid (Bayesian) Cramér–Rao bound of the augmented parameter.
//
// Two kinds of error that the noise-only bound of fisher.hpp leaves out:
//  - a sensor bias per aircraft and channel c, b_{i,c} ~ N(0, σ_b,c²), constant over the run:
//    z_c = h_c(truth) + b_{i,c} + noise, so ∂z_c/∂b_{i,c} = 1;
//  - the aircraft's own navigation error e_i = p̂_i − p_i (navigated minus true position; east,
//    north, up), prior N(0, diag(σ_h², σ_h², σ_v²)), constant over the run or first-order
//    Gauss–Markov with correlation time τ (e_{k+1} = a e_k + w_k, a = exp(−T/τ),
//    Var w = σ²(1 − a²): the same stationary σ). The sensor measures from the true position, the
//    estimator knows only p̂_i; with d = p_a − p_t and Δh = h_a − h_t:
//      ∂h/∂e_h = −∂h/∂p_a = ∂h/∂p_t (horizontal),   ∂h/∂e_v = −∂h/∂Δh.
//    Only the position error is modelled: a Gauss–Markov error's velocity is not fed to the
//    range rate.
// The augmented parameter is ξ = [x (the target state, 2 or 4), then per aircraft i: b_{i,c} for
// every measured channel with σ_b,c > 0, e_i's components with σ > 0]. Its information follows
// the posterior CRLB recursion of filter.hpp with F = blockdiag(Φ, I, a I) and
// Q = blockdiag(Q_target, 0, σ²(1 − a²) I):
//   J_0 = blockdiag(J_0,target, diag(1/σ²)),
//   J_k = (F J_{k−1}⁻¹ Fᵀ + Q)⁻¹ + Σ_i G_{k,i}ᵀ R⁻¹ G_{k,i},   G = ∂h/∂ξ,
// and the bound on the target is the target block of J_k⁻¹, whose inverse is the Schur
// complement J_eff = J_xx − J_xn J_nn⁻¹ J_nx (J_nn is positive definite: it holds the nuisance
// prior). Every criterion of criteria.hpp is then evaluated on J_eff.
#include <Eigen/Core>
#include <array>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "standoff/information/criteria.hpp"
#include "standoff/information/fisher.hpp"
#include "standoff/sensing/sensor_model.hpp"

namespace standoff {

// One aircraft's navigation error (its own position error).
struct NavigationError {
  double horizontal_sigma_m = 0.0;  // σ_h of the east and of the north component, m (0: none)
  double vertical_sigma_m = 0.0;    // σ_v of the up component, m (0: none)
  // τ of a first-order Gauss–Markov error, s; inf: constant over the run.
  double correlation_time_s = std::numeric_limits<double>::infinity();

  bool active() const { return horizontal_sigma_m > 0.0 || vertical_sigma_m > 0.0; }
};

// Every nuisance parameter of a scenario; default-constructed = none (the paper's ideal team).
struct NuisanceModel {
  // σ_b,c per channel, in the channel's unit (m, rad, rad, m/s), one bias per aircraft drawn
  // independently; 0: no bias on that channel.
  std::array<double, channel_count> bias_sigma{};
  // One entry per aircraft, or empty (no navigation error).
  std::vector<NavigationError> navigation;

  // True when no parameter has σ > 0: the bound is fisher.hpp's, computed by its own code.
  bool empty() const;
  // InputError naming the scenario key ("sensor.bearing_bias_sigma_deg",
  // "aircraft[2].navigation_sigma_m", "aircraft[1].navigation_correlation_time_s") for a σ that
  // is negative or not finite, a correlation time that is not > 0, or a navigation list whose
  // length is not the number of aircraft.
  void validate(int aircraft) const;
};

// The hybrid information filter: InformationFilter's recursion on the augmented parameter.
// Memory O(n²), n = the augmented dimension (4 + 6 per aircraft at most for the built-in channels
// and navigation). Cost per epoch O(n³) for the prediction (only when something moves: the
// target model or a Gauss–Markov error) and O(n_a²) per aircraft and channel for the update.
class HybridInformationFilter {
 public:
  // The layout is fixed here: which biases exist depends on the channels `sensor` measures.
  // Validates the options and the nuisance model (for `aircraft` aircraft).
  HybridInformationFilter(const InformationOptions& options, const SensorModel& sensor,
                          const NuisanceModel& nuisance, int aircraft);

  int dimension() const { return static_cast<int>(information_.rows()); }  // n
  int target_dimension() const { return target_dimension_; }                // 2 or 4
  int epoch() const { return epoch_; }
  // The name of each augmented parameter, in order ("target x", "aircraft 2 bearing bias",
  // "aircraft 1 navigation up", ...).
  const std::vector<std::string>& parameter_names() const { return names_; }

  // J ← (F J⁻¹ Fᵀ + Q)⁻¹ without inverting J, and k ← k + 1.
  void predict();
  // J ← J + Σ_i G_iᵀ R⁻¹ G_i, one measurement per pose (pose i is aircraft i; every channel of
  // the sensor, its limits and P_d, as InformationFilter::update()).
  void update(const SensorModel& sensor, std::span<const SensingPose> poses);
  void step(const SensorModel& sensor, std::span<const SensingPose> poses) {
    predict();
    update(sensor, poses);
  }

  const Eigen::MatrixXd& information() const { return information_; }  // J_aug
  // J_eff = J_xx − J_xn J_nn⁻¹ J_nx: the inverse of the target block of J_aug⁻¹ (2×2 or 4×4).
  Eigen::MatrixXd target_information() const;
  // The criteria of J_eff (criteria.hpp).
  Criteria criteria() const { return evaluate_criteria(target_information()); }

 private:
  struct Slot {  // where one aircraft's parameters sit in ξ (−1: not estimated)
    std::array<int, channel_count> bias{};
    std::array<int, 3> navigation{};  // east, north, up
  };
  int target_dimension_ = 2;
  int epoch_ = 0;
  double step_s_ = 1.0;
  std::vector<Slot> slots_;
  std::vector<std::string> names_;
  Eigen::MatrixXd information_;
  Eigen::VectorXd inverse_decay_;  // 1/a per parameter (1: constant; the target's entries 1)
  bool moves_ = false;             // F ≠ I (a moving target or a Gauss–Markov parameter)
  Eigen::MatrixXd noise_factor_;        // G with Q = G Gᵀ (n × r); r = 0 without noise
};

}  // namespace standoff
