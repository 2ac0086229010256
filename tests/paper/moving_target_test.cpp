// Sec. II / V.B artifacts (Fig. 3, Table 1, Figs. 10 and 11): their set-up against the example
// scenario files, their shape, and the information basis against the direct recursion.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>

#include "standoff/information/history.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/paper/artifacts.hpp"
#include "standoff/simulation.hpp"

namespace standoff::paper {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
const std::filesystem::path kExamples = std::filesystem::path(STANDOFF_SOURCE_DIR) / "examples";

TEST(Table1Artifact, EqualsTheExampleScenarioFiles) {
  // Second derivation of the set-up: the artifact's hard-coded Fig. 3 scenario and the TOML
  // examples written from the paper's text must give the same trajectory extremes (exactly: the
  // same doubles go through the same code).
  const auto artifacts = fig3_and_table1(ReproduceOptions{});
  ASSERT_EQ(artifacts.size(), 2u);
  const Table& table = artifacts[1].table;
  ASSERT_EQ(artifacts[1].name, "table1");
  const auto& policies = table.text("policy");
  ASSERT_EQ(policies, (std::vector<std::string>{"gvf", "gvf_rad", "rad"}));
  for (std::size_t row = 0; row < policies.size(); ++row) {
    const Scenario scenario = load_scenario(kExamples / ("fig3_" + policies[row] + ".toml"));
    const Trajectory trajectory = simulate(scenario);
    EXPECT_EQ(table.numbers("min_gamma_deg")[row], trajectory.gamma_rad.minCoeff() / kDegree);
    EXPECT_EQ(table.numbers("max_gamma_deg")[row], trajectory.gamma_rad.maxCoeff() / kDegree);
    EXPECT_EQ(table.numbers("max_r1_m")[row], trajectory.range_m.col(0).maxCoeff());
    EXPECT_EQ(table.numbers("max_r2_m")[row], trajectory.range_m.col(1).maxCoeff());
  }
  // The paper's numbers beside ours, as printed in Table 1 (paper_facts(), the one copy).
  const nlohmann::json& printed = paper_facts().at("table1").at("rows");
  for (std::size_t row = 0; row < policies.size(); ++row) {
    for (const char* column : {"min_gamma_deg", "max_gamma_deg", "max_r1_m", "max_r2_m"}) {
      EXPECT_EQ(table.numbers(std::string("paper_") + column)[row],
                printed.at(policies[row]).at(column).get<double>());
    }
  }
  EXPECT_EQ(printed.at("gvf_rad").at("max_r2_m").get<double>() * 10, 5568.0);  // not vacuous
  // Fig. 3: three trajectories of 451 rows each.
  EXPECT_EQ(artifacts[0].table.rows(), 3u * 451u);
}

TEST(Fig10Artifact, ShapeAndColumns) {
  const auto artifacts = fig10_moving_target(ReproduceOptions{});
  ASSERT_EQ(artifacts.size(), 1u);
  const Table& table = artifacts[0].table;
  EXPECT_EQ(table.names(), (std::vector<std::string>{"sigma_hat", "policy", "separation_deg", "k",
                                                     "t_hat", "eta_hat", "rho_max_m"}));
  EXPECT_EQ(table.rows(), 3u * 4u * 3u * 450u);  // policies × γ_des × σ̂ × epochs
  for (double eta : table.numbers("eta_hat")) {
    ASSERT_TRUE(std::isfinite(eta));
    ASSERT_GE(eta, 0.0);
  }
}

TEST(Fig11Artifact, BasisEqualsTheDirectRecursionOfFig10) {
  // Reference: fig11 evaluates η̂_450 through the information basis, fig10 through the direct
  // recursion (information_history); the two derivations must agree where they overlap
  // (σ̂ ∈ {0.01, 1, 100}, γ_des ∈ {0, 90}°). 1e-9 relative: both are accurate to ~1e-13 for
  // these well-scaled sensors (docs/sensitivity.md).
  ReproduceOptions options;
  options.sigma_points = 5;  // 1e-2, 1e-1, 1, 10, 1e2
  const Table fig11 = fig11_final_information(options).front().table;
  const Table fig10 = fig10_moving_target(ReproduceOptions{}).front().table;
  std::map<std::tuple<std::string, double, double>, double> final_eta;
  for (std::size_t row = 0; row < fig10.rows(); ++row) {
    if (fig10.numbers("k")[row] == 450.0) {
      final_eta[{fig10.text("policy")[row], fig10.numbers("separation_deg")[row],
                 fig10.numbers("sigma_hat")[row]}] = fig10.numbers("eta_hat")[row];
    }
  }
  int compared = 0;
  for (std::size_t row = 0; row < fig11.rows(); ++row) {
    const auto key =
        std::make_tuple(fig11.text("policy")[row], fig11.numbers("separation_deg")[row],
                        fig11.numbers("sigma_hat")[row]);
    const auto found = final_eta.find(key);
    if (found == final_eta.end()) continue;
    EXPECT_NEAR(fig11.numbers("eta_hat")[row], found->second, 1e-9 * found->second);
    ++compared;
  }
  EXPECT_EQ(compared, 3 * 2 * 3);  // policies × γ_des × shared σ̂
}

TEST(IdealPolicy, ScoresOneUnderTheIdealNormalisation) {
  // Second derivation: the ideal policy flies [r_min, r_min, 90°] (Eq. 13), whose measurement
  // information is w·I at every epoch whatever the rotation, so the Fisher recursion along its
  // simulated geometry must equal the closed-form ideal of the normalisation: η̂_k = 1 for every
  // k, model and σ̂. 1e-9: placement round-off puts the ranges within ~1e-12 m of r_min.
  const Scenario scenario = load_scenario(kExamples / "fig3_ideal.toml");
  const Trajectory trajectory = simulate(scenario);
  for (TargetModel model : {TargetModel::static_position, TargetModel::constant_velocity}) {
    InformationOptions options;
    options.model = model;
    for (double sigma_hat : {0.01, 1.0, 100.0}) {
      const auto sensor = SensorModel::from_sigma_hat(sigma_hat, 300.0, kDegree);
      const auto history =
          information_history(trajectory.sensing_geometry(), sensor, options, 300.0);
      for (int k = 0; k < history.epochs(); ++k) {
        ASSERT_NEAR(history.eta_hat[k], 1.0, 1e-9) << "k " << k + 1 << " sigma_hat " << sigma_hat;
      }
    }
  }
}

}  // namespace
}  // namespace standoff::paper
