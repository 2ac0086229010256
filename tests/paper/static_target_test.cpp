// Sec. V.A artifacts (Figs. 8 and 9) against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "standoff/analysis/sensitivity.hpp"
#include "standoff/error.hpp"
#include "standoff/information/history.hpp"
#include "standoff/paper/artifacts.hpp"

namespace standoff::paper {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

InformationOptions static_options() {
  InformationOptions options;
  options.model = TargetModel::static_position;
  return options;
}

InformationHistory offset_history(double r_hat, double gamma_hat, double sigma_hat, int epochs) {
  const auto geometry = fixed_offset_geometry(epochs, 300.0, 20.0, 1.0, r_hat, gamma_hat);
  const auto sensor = SensorModel::from_sigma_hat(sigma_hat, 300.0, 1.0 * kDegree);
  return information_history(geometry, sensor, static_options(), 300.0);
}

TEST(FixedOffsets, FirstEpochIsEquation28) {
  // Reference: with one epoch and no prior, Eq. 33 is det(M_1)/η_D* = Eq. 28 (closed form).
  // Tolerance 1e-12: both sides are a handful of well-conditioned products.
  for (double sigma_hat : {0.01, 0.1, 1.0, 10.0, 100.0}) {
    for (double r_hat : {0.0, 0.25, 1.0, 2.0}) {
      for (double gamma_hat : {0.0, 0.3, std::numbers::pi / 4, 1.3}) {
        const auto history = offset_history(r_hat, gamma_hat, sigma_hat, 1);
        EXPECT_NEAR(history.eta_hat[0], eta_hat_d(r_hat, gamma_hat, sigma_hat),
                    1e-12 * std::max(1.0, eta_hat_d(r_hat, gamma_hat, sigma_hat)))
            << "sigma_hat " << sigma_hat << " r_hat " << r_hat << " gamma_hat " << gamma_hat;
      }
    }
  }
}

TEST(FixedOffsets, OptimalRangeApproachesOneForEveryPhase) {
  // Paper, Sec. V.A: for r̂ = 0, η̂_k → 1 as k → ∞ whatever γ̂ and σ̂. After 450 epochs
  // (4.8 orbits) the leftover of the last partial orbit bounds the gap; 2 % is ample.
  for (double sigma_hat : {0.01, 1.0, 100.0}) {
    for (double gamma_hat :
         {0.0, std::numbers::pi / 8, std::numbers::pi / 4, std::numbers::pi / 2}) {
      const auto history = offset_history(0.0, gamma_hat, sigma_hat, 450);
      EXPECT_NEAR(history.eta_hat[449], 1.0, 0.02) << sigma_hat << " " << gamma_hat;
    }
  }
}

TEST(FixedOffsets, ExtraRangeStaysBelowOneExceptPureRanging) {
  // Paper, Sec. V.A: γ̂ = 0 with r̂ > 0 never reaches the optimum (except σ̂ → ∞).
  for (double r_hat : {0.25, 0.5, 1.0, 2.0}) {
    const auto history = offset_history(r_hat, 0.0, 0.01, 450);
    EXPECT_LT(history.eta_hat.maxCoeff(), 0.9) << r_hat;
  }
  // σ̂ = 100: range dominates, so the loss is of order 1/σ̂² only.
  const auto ranging = offset_history(2.0, 0.0, 100.0, 450);
  EXPECT_GT(ranging.eta_hat[449], 0.999);
}

TEST(FixedOffsets, OptimalConfigurationSettlesWhenIdealBoundReachesTwoMetres) {
  // Reference: at the optimal configuration J_k = k w I with w = 1/σ_R² + 1/(r² σ_θ²), so
  // ρ_max = 1/√(k w) (closed form), ≤ 2 m first at k = ceil(1/(4w)) = 7 for Fig. 9's sensor.
  const auto geometry = fixed_offset_geometry(30, 300.0, 20.0, 1.0, 0.0, 0.0);
  SensorModel sensor{52.35, 1.0 * kDegree};
  const auto history = information_history(geometry, sensor, static_options(), 300.0);
  const double w = 1.0 / (52.35 * 52.35) + 1.0 / std::pow(300.0 * kDegree, 2);
  for (int k = 1; k <= 30; ++k) {
    EXPECT_NEAR(history.rho_max_m[k - 1], 1.0 / std::sqrt(k * w), 1e-12 / std::sqrt(w));
  }
  const auto artifacts = fig9_uncertainty(ReproduceOptions{});
  ASSERT_EQ(artifacts.size(), 2u);
  const Table& settling = artifacts[1].table;
  EXPECT_EQ(artifacts[1].name, "fig9_settling");
  EXPECT_EQ(settling.text("sweep")[0], "r_hat");
  EXPECT_EQ(settling.rows(), 21u + 21u + 21u * 21u);  // two sweeps and the grid
  EXPECT_EQ(settling.numbers("r_hat")[0], 0.0);
  EXPECT_EQ(settling.numbers("gamma_hat_rad")[0], 0.0);
  EXPECT_EQ(settling.numbers("settling_time_s")[0], std::ceil(1.0 / (4.0 * w)));
}

TEST(FixedOffsets, RejectsImpossibleGeometry) {
  EXPECT_THROW(fixed_offset_geometry(10, 0.0, 20.0, 1.0, 0.0, 0.0), InputError);
  EXPECT_THROW(fixed_offset_geometry(10, 300.0, 20.0, 1.0, -1.0, 0.0), InputError);
  EXPECT_THROW(fixed_offset_geometry(0, 300.0, 20.0, 1.0, 0.0, 0.0), InputError);
}

TEST(Fig8Table, HasTheDocumentedColumnsAndOffsets) {
  const auto artifacts = fig8_static_offsets(ReproduceOptions{});
  ASSERT_EQ(artifacts.size(), 1u);
  const Table& table = artifacts[0].table;
  EXPECT_EQ(table.names(), (std::vector<std::string>{"sigma_hat", "sweep", "r_hat", "gamma_hat_rad",
                                                     "k", "t_hat", "eta_hat"}));
  EXPECT_EQ(table.rows(), 3u * 10u * 450u);  // 3 σ̂ × (5 r̂ + 5 γ̂) × 450 epochs
  // t̂ reaches beyond three orbits (6π), as the issue asks.
  double t_max = 0;
  for (double t : table.numbers("t_hat")) t_max = std::max(t_max, t);
  EXPECT_GT(t_max, 6 * std::numbers::pi);
}

}  // namespace
}  // namespace standoff::paper
