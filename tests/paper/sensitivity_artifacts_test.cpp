// Sec. IV artifacts (Figs. 5–7 and the statements) against the closed forms they sample.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "standoff/analysis/sensitivity.hpp"
#include "standoff/paper/artifacts.hpp"

namespace standoff::paper {
namespace {

TEST(Fig5, GridSizeAndOptimumValue) {
  ReproduceOptions options;
  options.surface_points = 11;
  const Artifact artifact = fig5_surfaces(options);
  ASSERT_EQ(artifact.table.rows(), 3u * 11u * 11u);
  const auto& r = artifact.table.numbers("r_hat");
  const auto& g = artifact.table.numbers("gamma_hat_rad");
  const auto& eta = artifact.table.numbers("eta_hat");
  // Reference: Eq. 28 is exactly 1 at the optimum r̂ = γ̂ = 0 (normalisation by Eq. 23).
  EXPECT_EQ(r[0], 0.0);
  EXPECT_EQ(g[0], 0.0);
  EXPECT_NEAR(eta[0], 1.0, 1e-15);
  // Grid ends are exact: 2 and π.
  EXPECT_EQ(r[11 * 11 - 1], 2.0);
  EXPECT_EQ(g[11 * 11 - 1], std::numbers::pi);
}

TEST(Fig7, MatchesEquations31And32AtCircularSensor) {
  const Artifact artifact = fig7_minima(ReproduceOptions{});
  const auto& s = artifact.table.numbers("sigma_hat");
  ASSERT_EQ(s.size(), 201u);
  EXPECT_EQ(s.front(), 1e-2);
  EXPECT_EQ(s.back(), 1e2);
  // The middle sample of a symmetric log grid is σ̂ = 1: min Ĵ_r = 1/2, min Ĵ_γ = 1.
  EXPECT_NEAR(s[100], 1.0, 1e-14);
  EXPECT_NEAR(artifact.table.numbers("J_r_min")[100], 0.5, 1e-14);
  EXPECT_NEAR(artifact.table.numbers("J_gamma_min")[100], 1.0, 1e-14);
}

TEST(Sec4, StatementsAreTheLibraryValues) {
  const Artifact artifact = sec4_statements();
  const auto& quantity = artifact.table.text("quantity");
  const auto& value = artifact.table.numbers("value");
  // Two crossings for each of σ̂ = 0.01 and 0.1 (Sec. IV), then the threshold.
  ASSERT_EQ(quantity.size(), 5u);
  EXPECT_EQ(quantity.back(), "phase_range_threshold");
  EXPECT_NEAR(value.back(), std::sqrt(3.0), 1e-12);
  for (std::size_t i = 0; i + 1 < quantity.size(); ++i) {
    EXPECT_EQ(quantity[i], "crossing");
    const double s = artifact.table.numbers("sigma_hat")[i];
    // Each crossing satisfies Ĵ_γ(x) = Ĵ_r(x) to round-off.
    EXPECT_NEAR(j_gamma(value[i], s), j_r(value[i], s), 1e-12);
  }
}

}  // namespace
}  // namespace standoff::paper
