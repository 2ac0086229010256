// η̂ for teams of other than two aircraft: the ideal team of N aircraft evenly spaced at r_min
// collects (N/2)(1/σ_R² + 1/(r_min²σ_θ²)) I per epoch.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "standoff/error.hpp"
#include "standoff/information/basis.hpp"
#include "standoff/information/history.hpp"

namespace standoff {
namespace {

constexpr double kStandoffM = 300.0;
constexpr double kBearingSigmaRad = std::numbers::pi / 180.0;

SensingGeometry evenly_spaced(int aircraft, int epochs) {
  SensingGeometry geometry;
  geometry.range_m = Eigen::MatrixXd::Constant(epochs, aircraft, kStandoffM);
  geometry.bearing_rad.resize(epochs, aircraft);
  for (int k = 0; k < epochs; ++k)
    for (int i = 0; i < aircraft; ++i)
      geometry.bearing_rad(k, i) = 0.07 * (k + 1) + 2.0 * std::numbers::pi * i / aircraft;
  return geometry;
}

TEST(TeamSize, EvenlySpacedTeamsAreIdeal) {
  // Reference: Σ_i u_i u_iᵀ = Σ_i v_i v_iᵀ = (N/2) I for N ≥ 3 evenly spaced directions (closed
  // form), so η̂ = 1 exactly; 1e-12 covers the round-off of the trigonometric sums.
  InformationOptions options;  // static, no prior
  for (int aircraft : {3, 4, 7}) {
    for (double sigma_hat : {0.01, 1.0, 100.0}) {
      const auto sensor = SensorModel::from_sigma_hat(sigma_hat, kStandoffM, kBearingSigmaRad);
      const auto geometry = evenly_spaced(aircraft, 20);
      const auto history = information_history(geometry, sensor, options, kStandoffM);
      for (int k = 0; k < 20; ++k) EXPECT_NEAR(history.eta_hat[k], 1.0, 1e-12) << aircraft;
      const InformationBasis basis(geometry, options);
      const Eigen::VectorXd eta =
          basis.eta_hat(20, Eigen::VectorXd::Constant(1, sigma_hat), kStandoffM, kBearingSigmaRad);
      EXPECT_NEAR(eta[0], 1.0, 1e-12) << aircraft;
    }
  }
}

TEST(TeamSize, SingleAircraftMatchesClosedForm) {
  // Reference: one measurement has det = a b/r² and the ideal single aircraft ((a + b/r²)/2)²,
  // so η̂_1 = 4σ̂²/(1 + σ̂²)² (closed form, equal to Eq. 32).
  InformationOptions options;
  for (double sigma_hat : {0.01, 0.5, 1.0, 3.0, 100.0}) {
    const auto sensor = SensorModel::from_sigma_hat(sigma_hat, kStandoffM, kBearingSigmaRad);
    const auto history = information_history(evenly_spaced(1, 1), sensor, options, kStandoffM);
    const double s2 = sigma_hat * sigma_hat;
    EXPECT_NEAR(history.eta_hat[0], 4.0 * s2 / ((1.0 + s2) * (1.0 + s2)), 1e-12);
  }
}

TEST(TeamSize, IdealInformationScalesWithTeam) {
  // Reference: linearity of the recursion in the measurement term (static model, no prior).
  InformationOptions options;
  const SensorModel sensor{50.0, 0.01};
  const auto two = ideal_fisher_information(5, kStandoffM, sensor, options, 2);
  const auto six = ideal_fisher_information(5, kStandoffM, sensor, options, 6);
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR((six[static_cast<std::size_t>(k)] - 3.0 * two[static_cast<std::size_t>(k)]).norm(),
                0.0, 1e-12 * six[static_cast<std::size_t>(k)].norm());
  }
  EXPECT_THROW(ideal_fisher_information(5, kStandoffM, sensor, options, 0), Error);
}

}  // namespace
}  // namespace standoff
