// Property: relabelling the aircraft does not change the information.
//
// The information of a given geometry is a sum over aircraft (Eqs. 15-16), so permuting the
// columns of a SensingGeometry must leave J_k — and η̂_k, ρ_max,k — unchanged, for every policy
// (the geometry here comes from a simulation of each policy). Tolerance: J_k entries to 1e-12 of
// √(J_ii J_jj) (the scale of a PSD matrix's entry): the permuted sum is the same N ≤ 4 terms per
// epoch in another order, a reassociation of ≤ 40 · 4 additions, ≲ 160 ε ≈ 2e-14; η̂ and ρ_max
// to 1e-12 relative, which the scaled criteria (criteria.hpp) keep within a few ulps of J's.
//
// Through the simulation, order matters for some policies (the phase chain of μ_gvf pairs
// aircraft i and i+1; μ_ideal places aircraft i at θ_1 + (i−1)γ_des), and what holds instead is:
//  * μ_gvf with k_p = 0 (no phase coupling): any permutation — each aircraft flies its own
//    field, so the trajectories are permuted and the information is unchanged;
//  * μ_gvf with k_p > 0: reversing the order and negating γ_des — e_i = wrap(θ_{i+1} − θ_i −
//    γ_des) becomes −e_{N−i}, and Eq. 9 gives every aircraft the same speed as before;
//  * μ_rad: swapping the pair (Eqs. 10-12 rank the two by speed, not by label; γ_des unused);
//  * μ_gvf_rad: swapping the pair and negating γ_des (its Eq. 9 term is μ_gvf's);
//  * μ_ideal with every aircraft at the lead's nominal speed (its angular rate is the lead's
//    u_nom / r_des, so that is the symmetric setup): any permutation — the lead changes, so the
//    whole formation is rotated rigidly about the target, which leaves η̂ and ρ_max unchanged
//    (isotropic prior, see invariance_test.cpp).
// Tolerance: the rigid-motion bound of invariance_test.cpp, 1e-9 relative + 1e-13 κ(S_k) (the
// relabelled run differs from the original by rounding only: not at all in most steps, ~1e-16
// in θ when μ_ideal's formation is rotated).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "random_scenario.hpp"
#include "standoff/standoff.hpp"

namespace standoff {
namespace {

using testing::HistoryDifference;
using testing::Random;

constexpr int kScenarios = 1000;

std::vector<int> random_permutation(Random& random, int size) {
  std::vector<int> order(static_cast<std::size_t>(size));
  std::iota(order.begin(), order.end(), 0);
  do {  // Fisher–Yates with the portable generator; never the identity
    for (int i = size - 1; i > 0; --i) std::swap(order[i], order[random.integer(0, i)]);
  } while (std::is_sorted(order.begin(), order.end()));
  return order;
}

SensingGeometry permuted_columns(const SensingGeometry& geometry, const std::vector<int>& order) {
  SensingGeometry permuted = geometry;
  for (int i = 0; i < geometry.aircraft(); ++i) {
    permuted.range_m.col(i) = geometry.range_m.col(order[i]);
    permuted.bearing_rad.col(i) = geometry.bearing_rad.col(order[i]);
    if (geometry.has_heights()) permuted.height_m.col(i) = geometry.height_m.col(order[i]);
    if (geometry.heading_rad.size() != 0) {
      permuted.heading_rad.col(i) = geometry.heading_rad.col(order[i]);
    }
  }
  return permuted;
}

// max over entries of |A_ij − B_ij| / √(B_ii B_jj).
double scaled_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  double worst = 0.0;
  for (int i = 0; i < b.rows(); ++i) {
    for (int j = 0; j < b.cols(); ++j) {
      const double scale = std::sqrt(b(i, i) * b(j, j));
      worst = std::max(worst, std::abs(a(i, j) - b(i, j)) / scale);
    }
  }
  return worst;
}

TEST(PropertyPermutation, PermutingTheGeometryColumnsLeavesTheInformationUnchanged) {
  Random random(0x5eed'0004);
  double worst_matrix = 0.0;
  HistoryDifference worst;
  for (int n = 0; n < kScenarios; ++n) {
    testing::ScenarioChoices choices;
    choices.aircraft = random.integer(2, 4);  // rad / gvf_rad: 2 (the generator's rule wins)
    choices.policy = std::vector<std::string>{"gvf", "rad", "gvf_rad", "ideal"}[n % 4];
    if (choices.policy == "rad" || choices.policy == "gvf_rad") choices.aircraft = 2;
    const Scenario scenario = testing::random_scenario(random, choices);
    SCOPED_TRACE("scenario " + std::to_string(n) + ": " + scenario_to_json(scenario).dump());
    const SensingGeometry geometry = simulate(scenario).sensing_geometry();
    const std::vector<int> order = random_permutation(random, geometry.aircraft());
    const SensingGeometry permuted = permuted_columns(geometry, order);
    const InformationOptions options =
        scenario.estimation.information_options(scenario.time.step_s);

    const auto expected = fisher_information(geometry, scenario.sensor, options);
    const auto actual = fisher_information(permuted, scenario.sensor, options);
    ASSERT_EQ(actual.size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
      const double difference = scaled_difference(actual[k], expected[k]);
      ASSERT_LE(difference, 1e-12) << "epoch " << k + 1;
      worst_matrix = std::max(worst_matrix, difference);
    }
    const double standoff = scenario.policy.standoff_m;
    const HistoryDifference difference = testing::compare_histories(
        information_history(permuted, scenario.sensor, options, standoff),
        information_history(geometry, scenario.sensor, options, standoff),
        [&] {
          std::vector<double> condition;
          for (const Eigen::MatrixXd& j : expected) {
            condition.push_back(testing::scaled_condition(j));
          }
          return condition;
        },
        testing::Tolerance{1e-12, 1e-13});
    ASSERT_TRUE(testing::WithinTolerance(difference));
    worst.merge(difference);
  }
  std::printf(
      "geometry columns: worst scaled J change %.3g; eta_hat %.3g, rho_max %.3g; worst "
      "share of the tolerance %.3g (kappa(S) %.3g there); %d scenarios needed the kappa "
      "term\n",
      worst_matrix, worst.eta_hat, worst.rho_max, worst.worst_share, worst.condition_at_worst,
      worst.ill_conditioned);
}

// The relabelling of each policy under which its closed loop is symmetric (see the top).
Scenario relabelled(const Scenario& scenario, Random& random) {
  Scenario result = scenario;
  const int count = static_cast<int>(scenario.aircraft.size());
  std::vector<int> order(static_cast<std::size_t>(count));
  const std::string& name = scenario.policy.name;
  const bool coupled_chain = name == "gvf_rad" || (name == "gvf" && testing::policy_option(scenario, "phase_gain") > 0);
  if (coupled_chain) {
    for (int i = 0; i < count; ++i) order[i] = count - 1 - i;  // reversed
    result.policy.separation_rad = -scenario.policy.separation_rad;
  } else {
    order = random_permutation(random, count);  // rad: the swap; gvf (k_p = 0), ideal: any
  }
  for (int i = 0; i < count; ++i) result.aircraft[i] = scenario.aircraft[order[i]];
  return result;
}

TEST(PropertyPermutation, RelabellingTheAircraftOfEachPolicyLeavesTheInformationUnchanged) {
  Random random(0x5eed'0005);
  HistoryDifference worst;
  int uncoupled_gvf = 0;
  for (int n = 0; n < kScenarios; ++n) {
    testing::ScenarioChoices choices;
    choices.policy = std::vector<std::string>{"gvf", "rad", "gvf_rad", "ideal"}[n % 4];
    choices.aircraft =
        choices.policy == "rad" || choices.policy == "gvf_rad" ? 2 : random.integer(2, 4);
    Scenario scenario = testing::random_scenario(random, choices);
    // Visibility (max range, field of regard) is a step function of the geometry: the
    // relabelled closed loop differs from the original by rounding (another order of the same
    // sums), which can flip an aircraft in or out of view at a boundary and change η̂ by
    // O(1) (seen with Clang at one scenario in 1000). The relabelling is checked without them;
    // the geometry-permutation test above keeps them.
    scenario.sensor.limits.max_range_m = std::numeric_limits<double>::infinity();
    scenario.sensor.limits.field_of_regard_rad.reset();
    if (choices.policy == "gvf" && n % 8 == 0) scenario.policy.options["phase_gain"] = 0.0;
    if (choices.policy == "ideal") {
      // μ_ideal's angular rate is the lead's u_nom / r_des: the symmetric setup gives every
      // aircraft the lead's speeds (positions and headings stay distinct).
      // Its formation is placed by label (aircraft i at θ₁ + (i − 1) γ_des), so every aircraft
      // also flies at the lead's altitude.
      for (AircraftSpec& aircraft : scenario.aircraft) {
        aircraft.limits = scenario.aircraft.front().limits;
        aircraft.nominal_speed_mps = scenario.aircraft.front().nominal_speed_mps;
        aircraft.altitude_m = scenario.aircraft.front().altitude_m;
      }
    }
    uncoupled_gvf += choices.policy == "gvf" && testing::policy_option(scenario, "phase_gain") == 0.0;
    SCOPED_TRACE("scenario " + std::to_string(n) + ": " + scenario_to_json(scenario).dump());
    const Trajectory trajectory = simulate(scenario);
    const InformationHistory expected = scenario_information(scenario, trajectory);
    const Scenario other = relabelled(scenario, random);
    const InformationHistory actual = scenario_information(other, simulate(other));
    const HistoryDifference difference = testing::compare_histories(
        actual, expected, [&] { return testing::condition_numbers(scenario, trajectory); });
    ASSERT_TRUE(testing::WithinTolerance(difference));
    worst.merge(difference);
  }
  EXPECT_GE(uncoupled_gvf, 100);
  testing::print_worst("relabelled runs", worst);
}

}  // namespace
}  // namespace standoff
