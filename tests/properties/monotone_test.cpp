// Property: without process noise, information only accumulates (Eqs. 15-16). For the static
// model (Φ = I) J_{k+1} − J_k = M_{k+1} = Σ_i H_iᵀ R⁻¹ H_i is positive semidefinite. For the
// constant-velocity model J_{k+1} − J_k is NOT semidefinite in general — propagation spreads the
// velocity uncertainty into the position (P_{k+1} = Φ P_k Φᵀ; a counterexample is the last
// test) — and the monotone quantity is J_{k+1} − Φ⁻ᵀ J_k Φ⁻¹ = M_{k+1}: the information about
// the state at one fixed epoch never decreases. 1000 random valid scenarios, no process noise.
//
// Tolerance: λ_min(S) >= −1e-10 with S = D^{-1/2} Δ D^{-1/2}, D = diag(J_{k+1}). Δ is computed
// as a difference of two accumulated matrices whose entries carry rounding errors of at most
// ~(k + 4) ε |J_ij| ≤ (k + 4) ε √(J_ii J_jj) (k ≤ 40 sums, Φ⁻ᵀ J Φ⁻¹ adds four roundings with
// T_s ≤ 2), i.e. ~1e-14 in S; a 4×4 S then moves its eigenvalues by at most 4 of that. 1e-10
// leaves four orders of margin; a lost or mis-propagated measurement shows as a negative
// eigenvalue of order 1 in S.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "random_scenario.hpp"
#include "standoff/standoff.hpp"

namespace standoff {
namespace {

using testing::Random;

constexpr int kScenarios = 1000;
constexpr double kTolerance = 1e-10;

Eigen::MatrixXd scaled_by_diagonal(const Eigen::MatrixXd& matrix, const Eigen::MatrixXd& scale) {
  // A zero diagonal entry (nothing known yet about that component: a static target without
  // prior before the first measurement in view) keeps its entries unscaled.
  const Eigen::VectorXd d = scale.diagonal().unaryExpr(
      [](double entry) { return entry > 0.0 ? 1.0 / std::sqrt(entry) : 1.0; });
  return d.asDiagonal() * matrix * d.asDiagonal();
}

double smallest_eigenvalue(const Eigen::MatrixXd& symmetric) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(symmetric, Eigen::EigenvaluesOnly)
      .eigenvalues()(0);
}

// Φ⁻¹ = 2I − Φ exactly: Φ = I + N with N² = 0 (Eq. 34; N = 0 for the static model).
Eigen::MatrixXd inverse_transition(const InformationOptions& options) {
  const Eigen::MatrixXd phi = transition_matrix(options.model, options.step_s);
  return 2.0 * Eigen::MatrixXd::Identity(phi.rows(), phi.cols()) - phi;
}

TEST(PropertyMonotone, InformationNeverDecreasesWithoutProcessNoise) {
  Random random(0x5eed'0006);
  testing::ScenarioChoices choices;
  choices.process_noise = false;
  double worst = std::numeric_limits<double>::infinity();  // smallest scaled eigenvalue seen
  int steps_checked = 0;
  int measured_epochs = 0;
  for (int n = 0; n < kScenarios; ++n) {
    const Scenario scenario = testing::random_scenario(random, choices);
    SCOPED_TRACE("scenario " + std::to_string(n) + ": " + scenario_to_json(scenario).dump());
    const InformationOptions options =
        scenario.estimation.information_options(scenario.time.step_s);
    ASSERT_FALSE(options.process_noise.has_value());
    const Eigen::MatrixXd back = inverse_transition(options);
    const SensingGeometry geometry = simulate(scenario).sensing_geometry();
    const auto information = fisher_information(geometry, scenario.sensor, options);
    Eigen::MatrixXd previous = options.prior_information();  // J_0
    for (std::size_t k = 0; k < information.size(); ++k) {
      const Eigen::MatrixXd& next = information[k];
      const Eigen::MatrixXd gain = next - back.transpose() * previous * back;
      const double lowest = smallest_eigenvalue(scaled_by_diagonal(gain, next));
      ASSERT_GE(lowest, -kTolerance) << "epoch " << k + 1;
      // ... and it does accumulate whenever the team sees the target (a limited sensor may
      // see nothing at an epoch; then the gain is exactly zero).
      // (Zero up to the rounding of the difference, relative to J_{k+1}, as above.)
      ASSERT_GE(gain.trace(), -kTolerance * next.trace()) << "epoch " << k + 1;
      measured_epochs += gain.trace() > kTolerance * next.trace();
      worst = std::min(worst, lowest);
      previous = next;
      ++steps_checked;
    }
  }
  EXPECT_GE(steps_checked, 20 * kScenarios);
  EXPECT_GE(measured_epochs, steps_checked / 2);  // the check above is not vacuous
  std::printf("monotone: smallest scaled eigenvalue of J_k+1 - Phi^-T J_k Phi^-1: %.3g\n", worst);
}

TEST(PropertyMonotone, ConstantVelocityInformationItselfCanDecrease) {
  // Why the property above carries Φ: prior only (no measurement information at all: σ_θ = inf
  // and σ_R huge), J_1 = Φ⁻ᵀ J_0 Φ⁻¹ has less position information than J_0.
  Random random(0x5eed'0007);
  testing::ScenarioChoices choices;
  choices.process_noise = false;
  choices.explicit_priors = true;
  Scenario scenario;
  do {
    scenario = testing::random_scenario(random, choices);
  } while (scenario.estimation.target_model != TargetModel::constant_velocity);
  const InformationOptions options = scenario.estimation.information_options(scenario.time.step_s);
  SensorModel nearly_blind;
  nearly_blind.range_sigma_m = 1e12;
  nearly_blind.bearing_sigma_rad = std::numeric_limits<double>::infinity();
  const auto information =
      fisher_information(simulate(scenario).sensing_geometry(), nearly_blind, options);
  const Eigen::MatrixXd change = information[0] - options.prior_information();
  EXPECT_LT(smallest_eigenvalue(scaled_by_diagonal(change, information[0])), -1e-3);
}

}  // namespace
}  // namespace standoff
