// Monte Carlo studies scored at chosen epochs (MonteCarloOptions::evaluated_epochs): the rows are
// the full study's rows at those epochs for an estimator whose estimate does not depend on when
// it is asked for (the EKF: bit for bit), the batch MLE solved only there lands on the same
// optimum to its Gauss–Newton tolerance, the last epoch is always scored, and bad epoch lists
// are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "standoff/error.hpp"
#include "standoff/estimation/monte_carlo.hpp"
#include "standoff/io/scenario_file.hpp"

namespace standoff {
namespace {

Scenario short_fig3(int steps) {
  Scenario scenario = load_scenario(STANDOFF_SOURCE_DIR "/examples/fig3_gvf.toml");
  scenario.time.steps = steps;
  return scenario;
}

MonteCarloResult study(const Scenario& scenario, EstimatorKind kind, std::vector<int> epochs,
                       long long runs) {
  MonteCarloOptions options;
  options.runs = runs;
  options.seed = 5;
  options.threads = 2;
  options.estimator.kind = kind;
  options.estimator.init = Initialisation::measurements;
  options.evaluated_epochs = std::move(epochs);
  return run_monte_carlo(scenario, options);
}

bool same_double(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

TEST(ScoredEpochs, EkfRowsAreTheFullStudysRowsBitForBit) {
  const Scenario scenario = short_fig3(30);
  const MonteCarloResult full = study(scenario, EstimatorKind::ekf, {}, 130);
  const MonteCarloResult some = study(scenario, EstimatorKind::ekf, {3, 10, 17}, 130);
  ASSERT_EQ(some.epoch.size(), 4);  // 3, 10, 17 and the last epoch, 30
  const int expected[] = {3, 10, 17, 30};
  for (Eigen::Index j = 0; j < some.epoch.size(); ++j) {
    const int k = expected[j];
    ASSERT_EQ(some.epoch(j), k);
    const Eigen::Index row = k - 1;
    EXPECT_TRUE(same_double(some.rmse_position_m(j), full.rmse_position_m(row))) << "k = " << k;
    EXPECT_TRUE(same_double(some.rmse_velocity_mps(j), full.rmse_velocity_mps(row)));
    EXPECT_TRUE(same_double(some.crlb_position_m(j), full.crlb_position_m(row)));
    EXPECT_TRUE(same_double(some.anees(j), full.anees(row)));
    EXPECT_EQ(some.runs_estimated(j), full.runs_estimated(row));
    EXPECT_EQ(some.time_s(j), full.time_s(row));
  }
  EXPECT_EQ(some.runs_diverged_final, full.runs_diverged_final);
}

TEST(ScoredEpochs, MleSolvedOnlyThereReachesTheSameOptimum) {
  // Gauss–Newton stops when the Newton decrement gᵀN⁻¹g < 1e-2, i.e. within about 0.1 standard
  // deviations of the optimum (in the metric of the bound) whatever the start; so the RMSE of 64
  // runs solved from a far warm start (epoch 10 to 40) and from every epoch's may differ by a
  // few per cent of the bound, not more (a start that missed the optimum would differ by the
  // whole error). Tolerance: 5 % of the CRLB.
  const Scenario scenario = short_fig3(40);
  const MonteCarloResult full = study(scenario, EstimatorKind::mle, {}, 64);
  const MonteCarloResult some = study(scenario, EstimatorKind::mle, {10}, 64);
  ASSERT_EQ(some.epoch.size(), 2);
  EXPECT_EQ(some.epoch(1), 40);
  for (const auto& [j, row] : {std::pair{0, 9}, std::pair{1, 39}}) {
    EXPECT_NEAR(some.rmse_position_m(j), full.rmse_position_m(row),
                0.05 * full.crlb_position_m(row))
        << "k = " << some.epoch(j);
    EXPECT_GT(some.rmse_position_m(j), 0.0);
  }
}

TEST(ScoredEpochs, BadEpochListsNameTheEntry) {
  const Scenario scenario = short_fig3(10);
  for (const std::vector<int>& epochs : {std::vector<int>{0}, std::vector<int>{3, 3},
                                         std::vector<int>{5, 2}, std::vector<int>{11}}) {
    try {
      study(scenario, EstimatorKind::ekf, epochs, 10);
      ADD_FAILURE() << "no throw";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("evaluated_epochs["), std::string::npos)
          << error.what();
      EXPECT_NE(std::string(error.what()).find("1..10"), std::string::npos) << error.what();
    }
  }
}

}  // namespace
}  // namespace standoff
