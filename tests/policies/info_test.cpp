// μ_info (docs/info-policy.md): the hard constraints on random scenarios, determinism, the two
// prediction paths agreeing, option checks, and dominance over the best μ_gvf / μ_gvf_rad
// separation on the Table 1 scenario at σ̂ = 0.1, 1 and 10.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>

#include "../simulation/fig3_scenario.hpp"
#include "policy_checks.hpp"
#include "random_info_scenario.hpp"
#include "run_cli.hpp"
#include "standoff/error.hpp"
#include "standoff/guidance/vector_field.hpp"
#include "standoff/information/basis.hpp"
#include "standoff/policies/registry.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double degree = pi / 180.0;

double final_eta_hat(const Scenario& scenario, const Trajectory& trajectory) {
  const InformationHistory history = scenario_information(scenario, trajectory);
  return history.eta_hat[history.eta_hat.size() - 1];
}

TEST(InfoPolicy, RandomScenariosKeepTheConstraints) {
  // Reference: the constraints themselves. Range: ≥ standoff_m − 1 m at every row (the hard
  // constraint; the rollout is exact, so there is no slack to allow). Limits: exact (saturation
  // copies a bound). Rows: the exact zero-order-hold step of the commands (policy_checks.hpp).
  // With a limited sensor: the target in view at every sensed row (k ≥ 1).
  std::mt19937 generator(20261215);
  for (int index = 0; index < 12; ++index) {
    SCOPED_TRACE(::testing::Message() << "random scenario " << index);
    const Scenario scenario =
        testing::random_info_scenario(generator, 1 + index % 3, index % 2 == 1, index % 4 == 3);
    const Trajectory trajectory = simulate(scenario);
    EXPECT_FALSE(trajectory.placed.any());
    testing::expect_rows_follow_commands(scenario, trajectory);
    testing::expect_commands_within_limits(scenario, trajectory);
    EXPECT_GE(trajectory.range_m.minCoeff(), scenario.policy.standoff_m - 1.0);
    if (!scenario.sensor.limits.unlimited()) {
      const auto seen = trajectory.measured(scenario.sensor.limits);
      EXPECT_EQ(seen.bottomRows(trajectory.rows() - 1).count(),
                (trajectory.rows() - 1) * trajectory.aircraft());
    }
  }
}

TEST(InfoPolicy, IsDeterministic) {
  // Reference: a second run of the same scenario; the policy has no random element and breaks
  // ties by candidate order, so the trajectories agree to the bit.
  Scenario scenario = testing::fig3_scenario("info");
  scenario.time.steps = 150;
  const Trajectory first = simulate(scenario);
  const Trajectory second = simulate(scenario);
  EXPECT_EQ(first.x_m, second.x_m);
  EXPECT_EQ(first.y_m, second.y_m);
  EXPECT_EQ(first.speed_mps, second.speed_mps);
  EXPECT_EQ(first.turn_rate_radps, second.turn_rate_radps);
}

TEST(InfoPolicy, LinearPredictionAgreesWithTheRecursion) {
  // Without process noise the policy predicts J_{k+H} in closed form,
  // (Φ⁻ᵀ)^H J_k Φ^{−H} + Σ_j (Φ⁻ᵀ)^{H−j} M_j Φ^{−(H−j)}; with any Q it runs the filter's
  // recursion step by step. Reference: the recursion, with a Q (1e-16 m²/s⁴ white acceleration)
  // far too small to change a choice: the two paths must fly the same trajectory (to 1e-9 m:
  // a tie broken differently would move an aircraft by metres).
  Scenario scenario = testing::fig3_scenario("info");
  scenario.time.steps = 120;
  const Trajectory linear = simulate(scenario);
  scenario.estimation.process_noise_acceleration_sigma_mps2 = 1e-8;
  const Trajectory recursion = simulate(scenario);
  EXPECT_LT((linear.x_m - recursion.x_m).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((linear.y_m - recursion.y_m).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(InfoPolicy, OptionsAreChecked) {
  Scenario scenario = testing::fig3_scenario("info");
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, nlohmann::json>>{{"horizon_steps", 0},
                                                           {"criterion", "e"},
                                                           {"discount", 1.5},
                                                           {"max_radius_factor", 0.5},
                                                           {"inner_radius_offset_m", 1.0},
                                                           {"knowledge", "guess"},
                                                           {"estimate_margin_sigmas", -1.0}}) {
    scenario.policy.options = {{key, value}};
    try {
      simulate(scenario);
      ADD_FAILURE() << key << " accepted";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("policy." + key), std::string::npos) << error.what();
    }
  }
  // The estimate mode needs an estimator in the loop (simulate_estimated(), estimation/):
  // simulate() refuses it with one message naming the key.
  scenario.policy.options = {{"knowledge", "estimate"}};
  EXPECT_THROW(simulate(scenario), InputError);
  EXPECT_TRUE(find_policy("info").depends_on_sensor);
  EXPECT_FALSE(find_policy("info").places_aircraft);
}

TEST(InfoPolicy, BothExamplesRunFromTheCli) {
  // The truth example runs; the estimate example flies one realisation seeded by --seed (the
  // same seed, the same trajectory.csv; the seed in run.json), and --summary-only, which would
  // stream it, is refused with one line naming the flag and exit status 2.
  const std::filesystem::path directory = testing::scratch_directory("info_cli");
  const std::filesystem::path examples = std::filesystem::path(STANDOFF_SOURCE_DIR) / "examples";
  const testing::CliResult good =
      testing::run_cli("simulate " + (examples / "fig3_info.toml").string() + " --out " +
                       (directory / "ok").string());
  EXPECT_EQ(good.status, 0) << good.output;
  const std::string estimate = (examples / "fig3_info_estimate.toml").string();
  for (const char* folder : {"a", "b"}) {
    const testing::CliResult run = testing::run_cli("simulate " + estimate + " --seed 7 --out " +
                                                    (directory / folder).string());
    EXPECT_EQ(run.status, 0) << run.output;
  }
  EXPECT_EQ(testing::read_text_file(directory / "a" / "trajectory.csv"),
            testing::read_text_file(directory / "b" / "trajectory.csv"));
  const auto record = nlohmann::json::parse(testing::read_text_file(directory / "a" / "run.json"));
  EXPECT_EQ(record["closed_loop"]["seed"], 7);
  EXPECT_EQ(record["closed_loop"]["estimator"], "ekf");
  EXPECT_GE(record["summary"]["min_range_m"][0].get<double>(), 299.0);
  const testing::CliResult refused = testing::run_cli(
      "simulate " + estimate + " --summary-only --out " + (directory / "no").string());
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_EQ(testing::count_lines(refused.output), 1) << refused.output;
  EXPECT_THAT(refused.output, ::testing::HasSubstr("--summary-only"));
}

TEST(InfoPolicy, CriterionAFliesWithinTheConstraints) {
  // The A criterion (−trace of the position bound) takes the same candidates and constraints.
  // Reference: the constraints, as above.
  Scenario scenario = testing::fig3_scenario("info");
  scenario.time.steps = 150;
  scenario.policy.options = {{"criterion", "a"}, {"discount", 0.9}};
  const Trajectory trajectory = simulate(scenario);
  testing::expect_commands_within_limits(scenario, trajectory);
  EXPECT_GE(trajectory.range_m.minCoeff(), scenario.policy.standoff_m - 1.0);
}

TEST(InfoPolicy, DominatesTheBestPaperSeparationOnTable1) {
  // The bar on the Table 1 scenario: η̂_450 of info ≥ the best of μ_gvf and μ_gvf_rad
  // over γ_des ∈ {0°, 5°, …, 180°}, each evaluated with the same normalisation (Eq. 37, the
  // ideal team). Reference: the paper's policies through the information basis. No tolerance:
  // the claim is ≥.
  const Eigen::Vector3d sigma_hats(0.1, 1.0, 10.0);
  Eigen::Vector3d best = Eigen::Vector3d::Constant(-1.0);
  for (const char* policy : {"gvf", "gvf_rad"}) {
    for (int separation_deg = 0; separation_deg <= 180; separation_deg += 5) {
      Scenario scenario = testing::fig3_scenario(policy);
      scenario.policy.separation_rad = separation_deg * degree;
      const Trajectory trajectory = simulate(scenario);
      const InformationBasis basis(trajectory.sensing_geometry(), scenario.information_options());
      best = best.cwiseMax(
          Eigen::Vector3d(basis.eta_hat(basis.epochs(), sigma_hats, 300.0, 1.0 * degree)));
    }
  }
  for (int i = 0; i < 3; ++i) {
    Scenario scenario = testing::fig3_scenario("info");
    scenario.sensor = SensorModel::from_sigma_hat(sigma_hats[i], 300.0, 1.0 * degree);
    const Trajectory trajectory = simulate(scenario);
    EXPECT_GE(final_eta_hat(scenario, trajectory), best[i]) << "sigma_hat " << sigma_hats[i];
    EXPECT_GE(trajectory.range_m.minCoeff(), 299.0);
  }
}

}  // namespace
}  // namespace standoff
