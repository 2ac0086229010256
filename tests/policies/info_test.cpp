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

// A random team on its standoff circle, with the field's headings, a random target and wind
// (slower than the slowest aircraft), random limits; every fourth one with a sensor that sees
// only 2.5 r_des far and only to the left (the side a counter-clockwise orbit shows the target).
Scenario random_scenario(std::mt19937& generator, int index) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scenario scenario;
  scenario.time.steps = 120;
  scenario.policy.name = "info";
  scenario.policy.standoff_m = 200.0 + 300.0 * unit(generator);
  scenario.policy.options = {{"horizon_steps", 6}};
  scenario.estimation.target_model =
      index % 2 == 0 ? TargetModel::constant_velocity : TargetModel::static_position;
  const double min_speed = 12.0 + 4.0 * unit(generator);
  const double max_speed = min_speed + 5.0 + 7.0 * unit(generator);
  const double turn_rate = 0.15 + 0.15 * unit(generator);
  // The static model assumes a stationary target (the scenario refuses a moving one).
  const double target_speed = (index % 2 == 0 ? 0.5 : 0.0) * min_speed * unit(generator);
  const double target_direction = 2.0 * pi * unit(generator);
  scenario.target.velocity_mps =
      target_speed * Eigen::Vector2d(std::cos(target_direction), std::sin(target_direction));
  const double wind_speed = 0.25 * min_speed * unit(generator);
  const double wind_direction = 2.0 * pi * unit(generator);
  scenario.wind_velocity_mps =
      wind_speed * Eigen::Vector2d(std::cos(wind_direction), std::sin(wind_direction));
  const int count = 1 + index % 3;
  const Eigen::Vector2d drift = scenario.target.velocity_mps - scenario.wind_velocity_mps;
  for (int i = 0; i < count; ++i) {
    AircraftSpec spec;
    spec.limits = {min_speed, max_speed, turn_rate};
    spec.nominal_speed_mps = 0.5 * (min_speed + max_speed);
    const double theta = 2.0 * pi * unit(generator);
    const Eigen::Vector2d offset =
        scenario.policy.standoff_m * Eigen::Vector2d(std::cos(theta), std::sin(theta));
    spec.position_m = offset;
    spec.heading_rad =
        evaluate_field(offset, drift, spec.nominal_speed_mps, scenario.policy.standoff_m)
            ->heading_rad;
    scenario.aircraft.push_back(spec);
  }
  const double sigma_hat = std::pow(10.0, -2.0 + 4.0 * unit(generator));
  scenario.sensor =
      SensorModel::from_sigma_hat(sigma_hat, scenario.policy.standoff_m, 1.0 * degree);
  if (index % 4 == 3) {
    scenario.sensor.limits.max_range_m = 2.5 * scenario.policy.standoff_m;
    scenario.sensor.limits.field_of_regard_rad =
        std::array<double, 2>{20.0 * degree, 160.0 * degree};
  }
  return scenario;
}

TEST(InfoPolicy, RandomScenariosKeepTheConstraints) {
  // Reference: the constraints themselves. Range: ≥ standoff_m − 1 m at every row (the hard
  // constraint; the rollout is exact, so there is no slack to allow). Limits: exact (saturation
  // copies a bound). Rows: the exact zero-order-hold step of the commands (policy_checks.hpp).
  // With a limited sensor: the target in view at every sensed row (k ≥ 1).
  std::mt19937 generator(20261215);
  for (int index = 0; index < 12; ++index) {
    SCOPED_TRACE(::testing::Message() << "random scenario " << index);
    const Scenario scenario = random_scenario(generator, index);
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
                                                           {"knowledge", "guess"}}) {
    scenario.policy.options = {{key, value}};
    try {
      simulate(scenario);
      ADD_FAILURE() << key << " accepted";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("policy." + key), std::string::npos) << error.what();
    }
  }
  scenario.policy.options = {{"knowledge", "estimate"}};
  EXPECT_THROW(simulate(scenario), NotYetError);
  EXPECT_TRUE(find_policy("info").depends_on_sensor);
  EXPECT_FALSE(find_policy("info").places_aircraft);
}

TEST(InfoPolicy, TheExampleRunsFromTheCliAndTheEstimateModeSaysNotYet) {
  // The example file (knowledge = "truth") runs; the planned mode is refused with one line naming
  // the key and exit status 3 (not built yet, docs/design.md).
  const std::filesystem::path directory = testing::scratch_directory("info_cli");
  const std::filesystem::path example =
      std::filesystem::path(STANDOFF_SOURCE_DIR) / "examples" / "fig3_info.toml";
  const testing::CliResult good =
      testing::run_cli("simulate " + example.string() + " --out " + (directory / "ok").string());
  EXPECT_EQ(good.status, 0) << good.output;
  std::string text = testing::read_text_file(example);
  const std::string truth = "knowledge = \"truth\"";
  ASSERT_NE(text.find(truth), std::string::npos);
  text.replace(text.rfind(truth), truth.size(),
               "knowledge = \"estimate\"");  // the key, not the comment
  const std::filesystem::path estimate = directory / "estimate.toml";
  std::ofstream(estimate) << text;
  const testing::CliResult refused =
      testing::run_cli("simulate " + estimate.string() + " --out " + (directory / "no").string());
  EXPECT_EQ(refused.status, 3) << refused.output;
  EXPECT_EQ(testing::count_lines(refused.output), 1) << refused.output;
  EXPECT_THAT(refused.output, ::testing::HasSubstr("policy.knowledge"));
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
