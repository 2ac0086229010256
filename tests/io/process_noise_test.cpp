// Process noise in scenario files (beyond the paper): parsing, validation, the Q it builds, and
// its effect on the information of a simulated run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "compare.hpp"
#include "standoff/error.hpp"
#include "standoff/information/history.hpp"
#include "standoff/io/run_tables.hpp"
#include "standoff/io/scenario_file.hpp"

namespace standoff {
namespace {

using ::testing::HasSubstr;
using testing::MatricesNear;

const std::filesystem::path kExamples = std::filesystem::path(STANDOFF_SOURCE_DIR) / "examples";

nlohmann::json fig3_tree() { return scenario_to_json(load_scenario(kExamples / "fig3_gvf.toml")); }

TEST(ProcessNoise, AccelerationNoiseBuildsTheDiscreteWhiteNoiseModel) {
  // Reference: the DWNA model written out by hand for T = 0.5 s, σ_a = 0.5 m/s² (T chosen so
  // that T⁴/4, T³/2 and T² all differ): Q = σ_a² [T⁴/4 I, T³/2 I; T³/2 I, T² I].
  nlohmann::json tree = fig3_tree();
  tree["time"]["step_s"] = 0.5;
  tree["estimation"]["process_noise_acceleration_sigma_mps2"] = 0.5;
  const Scenario scenario = parse_scenario_json(tree);
  const InformationOptions options = scenario.estimation.information_options(0.5);
  ASSERT_TRUE(options.process_noise.has_value());
  Eigen::Matrix4d expected = Eigen::Matrix4d::Zero();
  const double q = 0.25;
  expected.topLeftCorner<2, 2>() = q * 0.015625 * Eigen::Matrix2d::Identity();
  expected.topRightCorner<2, 2>() = q * 0.0625 * Eigen::Matrix2d::Identity();
  expected.bottomLeftCorner<2, 2>() = q * 0.0625 * Eigen::Matrix2d::Identity();
  expected.bottomRightCorner<2, 2>() = q * 0.25 * Eigen::Matrix2d::Identity();
  EXPECT_TRUE(MatricesNear(*options.process_noise, expected, 1e-15));
  // And it survives the JSON round trip.
  const Scenario again = parse_scenario_json(scenario_to_json(scenario));
  EXPECT_EQ(again.estimation.process_noise_acceleration_sigma_mps2, 0.5);
}

TEST(ProcessNoise, ReducesTheInformationAndZeroChangesNothing) {
  // Reference: Q ⪰ 0 can only remove information (Loewner order), so log det J_k^Q ≤ log det J_k
  // at every epoch, strictly once Q > 0 has acted; Q = 0 is the paper's recursion exactly.
  nlohmann::json tree = fig3_tree();
  const Scenario plain = parse_scenario_json(tree);
  tree["estimation"]["process_noise_acceleration_sigma_mps2"] = 0.0;
  const Scenario zero = parse_scenario_json(tree);
  tree["estimation"]["process_noise_acceleration_sigma_mps2"] = 0.2;
  const Scenario noisy = parse_scenario_json(tree);
  const Trajectory trajectory = simulate(plain);
  const InformationHistory reference = scenario_information(plain, trajectory);
  const InformationHistory with_zero = scenario_information(zero, trajectory);
  const InformationHistory with_noise = scenario_information(noisy, trajectory);
  for (int k = 0; k < reference.epochs(); ++k) {
    ASSERT_EQ(with_zero.log_det[k], reference.log_det[k]);
    ASSERT_LE(with_noise.log_det[k], reference.log_det[k] + 1e-9 * std::abs(reference.log_det[k]));
  }
  EXPECT_LT(with_noise.log_det[449], reference.log_det[449] - 1.0);
  EXPECT_GT(with_noise.rho_max_m[449], reference.rho_max_m[449]);
  for (int k = 0; k < with_noise.epochs(); ++k) ASSERT_TRUE(std::isfinite(with_noise.eta_hat[k]));
}

TEST(ProcessNoise, StaticRandomWalkIsAccepted) {
  const Scenario scenario = load_scenario(kExamples / "wind_gvf.toml");
  nlohmann::json tree = scenario_to_json(scenario);
  tree["estimation"] = {{"target_model", "static"}, {"process_noise_position_sigma_m", 0.3}};
  const Scenario noisy = parse_scenario_json(tree);
  const auto options = noisy.estimation.information_options(noisy.time.step_s);
  ASSERT_TRUE(options.process_noise.has_value());
  EXPECT_TRUE(MatricesNear(*options.process_noise, 0.09 * Eigen::Matrix2d::Identity(), 1e-15));
}

TEST(ProcessNoise, BadValuesNameTheKey) {
  auto message = [](const nlohmann::json& tree) -> std::string {
    try {
      parse_scenario_json(tree, "");
    } catch (const InputError& error) {
      return error.what();
    }
    return "no error";
  };
  nlohmann::json tree = fig3_tree();
  tree["estimation"]["process_noise_acceleration_sigma_mps2"] = -1.0;
  EXPECT_THAT(message(tree), HasSubstr("estimation.process_noise_acceleration_sigma_mps2 = -1"));
  tree["estimation"]["process_noise_acceleration_sigma_mps2"] = 0.1;
  tree["estimation"]["process_noise_position_sigma_m"] = 0.1;
  EXPECT_THAT(message(tree), HasSubstr("estimation.process_noise_position_sigma_m"));
  EXPECT_THAT(message(tree), HasSubstr("static"));
  tree = fig3_tree();
  tree["estimation"]["process_noise_acceleration_sigma"] = 0.1;  // typo
  EXPECT_THAT(message(tree), HasSubstr("did you mean"));
}

}  // namespace
}  // namespace standoff
