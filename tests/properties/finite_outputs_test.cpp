// Property: for every valid scenario, every output of simulate() and of the information engine
// is finite — except the values criteria.hpp documents for a singular J (log det = −inf,
// ρ_max = A = inf, η̂ = 0), which appear only with the singular flag set.
// 1000 random valid scenarios (random_scenario.hpp: all four policies, 1-4 aircraft, both
// target models, with and without process noise, bearings-only and range-only sensors,
// altitudes, elevation and sensor limits).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "random_scenario.hpp"
#include "standoff/standoff.hpp"

namespace standoff {
namespace {

using testing::Random;

constexpr int kScenarios = 1000;
constexpr double kInf = std::numeric_limits<double>::infinity();

::testing::AssertionResult TrajectoryFinite(const Trajectory& t) {
  const struct {
    const char* name;
    bool finite;
  } columns[] = {{"time_s", t.time_s.allFinite()},
                 {"x_m", t.x_m.allFinite()},
                 {"y_m", t.y_m.allFinite()},
                 {"heading_rad", t.heading_rad.allFinite()},
                 {"speed_mps", t.speed_mps.allFinite()},
                 {"turn_rate_radps", t.turn_rate_radps.allFinite()},
                 {"target_x_m", t.target_x_m.allFinite()},
                 {"target_y_m", t.target_y_m.allFinite()},
                 {"range_m", t.range_m.allFinite()},
                 {"theta_rad", t.theta_rad.allFinite()},
                 {"gamma_rad", t.gamma_rad.allFinite()},
                 {"aircraft_altitude_m", t.aircraft_altitude_m.allFinite()}};
  for (const auto& column : columns) {
    if (!column.finite) return ::testing::AssertionFailure() << column.name << " is not finite";
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult HistoryFinite(const InformationHistory& h) {
  for (int j = 0; j < h.epochs(); ++j) {
    const double values[] = {h.log_det[j],       h.eta_hat[j],          h.rho_max_m[j],
                             h.a_position_m2[j], h.a_velocity_m2ps2[j], h.e_velocity_mps[j]};
    for (const double value : values) {
      if (std::isnan(value)) return ::testing::AssertionFailure() << "NaN at epoch " << j + 1;
    }
    if (!(std::isfinite(h.eta_hat[j]) && h.eta_hat[j] >= 0.0)) {
      return ::testing::AssertionFailure() << "eta_hat " << h.eta_hat[j] << " at epoch " << j + 1;
    }
    const bool documented_singular = h.singular[j] && h.log_det[j] == -kInf &&
                                     h.rho_max_m[j] == kInf && h.a_position_m2[j] == kInf &&
                                     h.eta_hat[j] == 0.0;
    const bool finite =
        !h.singular[j] && std::isfinite(h.log_det[j]) && std::isfinite(h.rho_max_m[j]) &&
        std::isfinite(h.a_position_m2[j]) && std::isfinite(h.a_velocity_m2ps2[j]) &&
        std::isfinite(h.e_velocity_mps[j]) && h.position_covariance_m2.row(j).allFinite();
    if (!documented_singular && !finite) {
      return ::testing::AssertionFailure()
             << "epoch " << j + 1 << (h.singular[j] ? " (singular)" : "") << ": log det "
             << h.log_det[j] << ", rho_max " << h.rho_max_m[j] << ", A " << h.a_position_m2[j];
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(PropertyFiniteOutputs, EveryOutputOfRandomValidScenariosIsFinite) {
  Random random(0x5eed'0001);
  int singular_epochs = 0;
  for (int n = 0; n < kScenarios; ++n) {
    const Scenario scenario = testing::random_scenario(random);
    SCOPED_TRACE("scenario " + std::to_string(n) + ": " + scenario_to_json(scenario).dump());
    const Trajectory trajectory = simulate(scenario);
    ASSERT_TRUE(TrajectoryFinite(trajectory));
    const InformationHistory history = scenario_information(scenario, trajectory);
    ASSERT_EQ(history.epochs(), scenario.time.steps);
    ASSERT_TRUE(HistoryFinite(history));
    singular_epochs += static_cast<int>(history.singular.count());
    // The matrices themselves, and the criteria of the last one.
    const std::vector<Eigen::MatrixXd> information =
        fisher_information(trajectory.sensing_geometry(), scenario.sensor,
                           scenario.estimation.information_options(scenario.time.step_s));
    for (const Eigen::MatrixXd& j : information) ASSERT_TRUE(j.allFinite());
    const Criteria last = evaluate_criteria(information.back());
    ASSERT_FALSE(std::isnan(last.det) || std::isnan(last.rho_max_m) || std::isnan(last.log_det));
    ASSERT_EQ(last.rho_max_m, history.rho_max_m[history.epochs() - 1]);
  }
  // The generator reaches singular epochs too (static model, one aircraft, no prior), so the
  // documented-singular branch above is exercised, not only the finite one.
  EXPECT_GT(singular_epochs, 0);
  RecordProperty("singular_epochs", singular_epochs);
}

}  // namespace
}  // namespace standoff
