// `recommend` in the library (studies/recommend.hpp): what --vary samples, which keys it refuses
// up front, that info is flown once per standoff, the tolerance band, and that the recommended
// scenario flies the recommended number.
#include "standoff/studies/recommend.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "standoff/error.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/simulation.hpp"

namespace standoff::studies {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

nlohmann::json example_tree(const std::string& name) {
  const std::string path = std::string(STANDOFF_SOURCE_DIR) + "/examples/" + name;
  return parse_toml_tree(read_text_file(path, "scenario file"), path).tree;
}

std::string refusal(const nlohmann::json& tree, const RecommendRequest& request) {
  try {
    recommend_spec(tree, "camera_pair.toml", request);
  } catch (const InputError& error) {
    return error.what();
  }
  return "not refused";
}

// Reference: the sample points written out by hand.
TEST(RecommendVary, ADirectionOverAWholeTurnDoesNotRepeatItsEnd) {
  EXPECT_THAT(uncertain_values({"wind.from_deg", 0.0, 360.0}, 3), ElementsAre(0.0, 120.0, 240.0));
  EXPECT_THAT(uncertain_values({"target.course_deg", -180.0, 180.0}, 4),
              ElementsAre(-180.0, -90.0, 0.0, 90.0));
  // Less than a turn: both ends are distinct directions and are kept.
  EXPECT_THAT(uncertain_values({"wind.from_deg", 0.0, 270.0}, 3), ElementsAre(0.0, 135.0, 270.0));
  // Not a direction: ends included, as before.
  EXPECT_THAT(uncertain_values({"target.speed_mps", 0.0, 8.0}, 3), ElementsAre(0.0, 4.0, 8.0));
  EXPECT_THAT(uncertain_values({"wind.from_deg", 90.0, 90.0}, 3), ElementsAre(90.0));
  EXPECT_THROW(uncertain_values({"wind.from_deg", 0.0, 400.0}, 3), InputError);
}

TEST(RecommendVary, AKeyItCannotVaryIsRefusedUpFrontWithTheReason) {
  const nlohmann::json tree = example_tree("camera_pair.toml");
  RecommendRequest request;
  request.vary = {{"target.velocity_mps", 0.0, 5.0}};
  const std::string vector = refusal(tree, request);
  EXPECT_THAT(vector, HasSubstr("--vary = target.velocity_mps=0:5"));
  EXPECT_THAT(vector, HasSubstr("not a number"));
  EXPECT_THAT(vector, HasSubstr("target.speed_mps"));
  EXPECT_EQ(vector.find('\n'), std::string::npos);  // one line

  request.vary = {{"target.speeed_mps", 0.0, 5.0}};  // a typo: the reader's "did you mean"
  EXPECT_THAT(refusal(tree, request), HasSubstr("did you mean \"speed_mps\""));
  request.vary = {{"sensor.bearing_sigma_deg", -1.0, 1.0}};  // an end out of range
  EXPECT_THAT(refusal(tree, request), HasSubstr("at sensor.bearing_sigma_deg = -1"));
  request.vary = {{"target.speed_mps", 0.0, 8.0}, {"wind.from_deg", 0.0, 360.0}};
  EXPECT_EQ(refusal(tree, request), "not refused");
}

TEST(RecommendSpec, FliesAPolicyThatFindsItsOwnSeparationOncePerStandoff) {
  RecommendRequest request;  // the default grid: info is in it
  ASSERT_NE(std::find(request.policies.begin(), request.policies.end(), "info"),
            request.policies.end());
  const SweepSpec spec = recommend_spec(example_tree("camera_pair.toml"), "camera_pair", request);
  const SweepPlan plan = plan_sweep(spec);
  const auto column = [&](const std::string& key) {
    return static_cast<std::size_t>(
        std::find(plan.axis_columns.begin(), plan.axis_columns.end(), key) -
        plan.axis_columns.begin());
  };
  std::size_t info = 0, gvf = 0;
  for (const SweepCase& sweep_case : plan.cases) {
    const std::string policy = sweep_case.values[column("policy.name")].get<std::string>();
    info += policy == "info";
    gvf += policy == "gvf";
    EXPECT_TRUE(sweep_case.scenario.has_value()) << sweep_case.error;
  }
  EXPECT_EQ(info, request.standoff_factors.size());
  EXPECT_EQ(gvf, request.standoff_factors.size() * request.separations_deg.size());
}

// The recommended scenario, flown by simulate() and scenario_information() (what `standoff
// simulate` runs), gives the recommended value to the bit: it is the same case.
TEST(Recommend, TheRecommendedScenarioFliesTheRecommendedNumberAndTheBandIsTheTolerance) {
  const nlohmann::json tree = example_tree("camera_pair.toml");
  RecommendRequest request;
  request.horizon_s = 120.0;
  request.separations_deg = {45, 90, 135};
  request.standoff_factors = {1.0, 1.0125};
  request.tolerance = 0.05;
  const RecommendRun run = run_recommend(tree, "camera_pair", request, 2);
  ASSERT_TRUE(run.recommendation.best.has_value()) << run.recommendation.answer;
  const Candidate& best = *run.recommendation.best;
  EXPECT_GE(best.closest_range_m, 400.0);
  const nlohmann::json chosen = candidate_scenario_tree(tree, "camera_pair", request, best);
  // Through the TOML text, as recommended.toml is read back.
  const Scenario scenario = parse_scenario_toml(scenario_tree_to_toml(chosen), "recommended");
  EXPECT_EQ(scenario.policy.name, best.policy);
  EXPECT_EQ(scenario.policy.standoff_m, best.standoff_m);
  EXPECT_EQ(scenario.policy.minimum_range_m(), 400.0);
  EXPECT_EQ(scenario.time.steps, 120);
  const Trajectory trajectory = simulate(scenario);
  const InformationHistory history = scenario_information(scenario, trajectory);
  EXPECT_EQ(history.rho_max_m(history.epochs() - 1), best.value);

  // The band, scanned independently from the ranked list: admissible and within 5 % of the best.
  std::size_t within = 0;
  for (const Candidate& candidate : run.recommendation.ranked) {
    const bool admissible = candidate.ok && candidate.flyable && candidate.respects_minimum;
    const bool expected =
        admissible && std::abs(candidate.value - best.value) <= 0.05 * std::abs(best.value);
    EXPECT_EQ(candidate.within_tolerance, expected) << candidate.policy << " "
                                                    << candidate.separation_deg;
    within += expected;
  }
  EXPECT_GE(within, 1u);
  EXPECT_THAT(run.recommendation.flatness, HasSubstr("5 %"));
  // info once per standoff, and never with a gamma_des in the answer or the table.
  std::size_t info = 0;
  for (const Candidate& candidate : run.recommendation.ranked) info += candidate.policy == "info";
  EXPECT_EQ(info, 2u);
  if (best.policy == "info") {
    EXPECT_THAT(run.recommendation.answer, Not(HasSubstr("with gamma_des =")));
  }
}

}  // namespace
}  // namespace standoff::studies

namespace standoff::studies {
namespace {

// Every case failed (here: each result marked so by hand): the answer says so with the first
// case's message, instead of advising larger standoffs.
TEST(Recommend, WhenNoCaseRanTheAnswerSaysWhy) {
  RecommendRequest request;
  request.separations_deg = {90};
  request.standoff_factors = {1.0};
  request.policies = {"gvf", "gvf_rad"};
  const SweepPlan plan = plan_sweep(recommend_spec(example_tree("camera_pair.toml"), "c", request));
  std::vector<CaseResult> results(plan.cases.size());
  for (std::size_t i = 0; i < results.size(); ++i) {
    results[i].index = i;
    results[i].status = CaseStatus::infeasible;
    results[i].error = "case " + std::to_string(i) + " broke";
  }
  const Recommendation recommendation = recommend(plan, results, 400.0, request);
  EXPECT_FALSE(recommendation.best.has_value());
  EXPECT_EQ(recommendation.failed_cases, results.size());
  EXPECT_THAT(recommendation.answer, HasSubstr("No case ran: all 2 cases failed; the first: "));
  EXPECT_THAT(recommendation.answer, Not(HasSubstr("try larger standoffs")));
}


// Visibility (--min-measured-fraction): results filled in by hand, so that which candidate is
// admissible is known. gvf at 400 m is the better value but aircraft 2 sees the target at only
// half the epochs; at 440 m both see it always.
std::vector<CaseResult> visibility_results(const SweepPlan& plan, double fraction_at_400) {
  const auto metric = [&](const std::string& name) {
    return static_cast<std::size_t>(
        std::find(plan.metric_columns.begin(), plan.metric_columns.end(), name) -
        plan.metric_columns.begin());
  };
  const auto standoff_axis = static_cast<std::size_t>(
      std::find(plan.axis_columns.begin(), plan.axis_columns.end(), "policy.standoff_m") -
      plan.axis_columns.begin());
  std::vector<CaseResult> results(plan.cases.size());
  for (std::size_t i = 0; i < results.size(); ++i) {
    const bool near = plan.cases[i].values[standoff_axis].get<double>() == 400.0;
    results[i].index = i;
    results[i].metrics.assign(plan.metric_columns.size(), 0.0);
    results[i].metrics[metric("final_rho_max_m")] = near ? 1.0 : 2.0;
    results[i].metrics[metric("min_range1_m")] = near ? 400.0 : 440.0;
    results[i].metrics[metric("min_range2_m")] = near ? 400.0 : 440.0;
    results[i].metrics[metric("measured_fraction1")] = 1.0;
    results[i].metrics[metric("measured_fraction2")] = near ? fraction_at_400 : 1.0;
  }
  return results;
}

SweepPlan visibility_plan(RecommendRequest& request) {
  request.separations_deg = {90};
  request.standoff_factors = {1.0, 1.1};
  request.policies = {"gvf"};
  return plan_sweep(recommend_spec(example_tree("camera_pair.toml"), "c", request));
}

TEST(RecommendVisibility, ACandidateThatLosesTheTargetIsNotRecommendedAndTheBindingSaysSo) {
  RecommendRequest request;
  const SweepPlan plan = visibility_plan(request);
  ASSERT_EQ(plan.cases.size(), 2U);
  const Recommendation recommendation =
      recommend(plan, visibility_results(plan, 0.5), 400.0, request);
  ASSERT_TRUE(recommendation.best.has_value());
  EXPECT_EQ(recommendation.best->standoff_m, 440.0);
  EXPECT_THAT(recommendation.binding,
              AllOf(HasSubstr("Visibility binds: gvf with gamma_des = 90 deg at 400 m would give "
                              "1 m"),
                    HasSubstr("at only 50 % of the epochs"),
                    HasSubstr("below --min-measured-fraction 0.95")));
  EXPECT_EQ(recommendation.record["min_measured_fraction"], 0.95);
  EXPECT_EQ(recommendation.record["recommended"]["measured_fraction"], 1.0);
  // recommendation.csv says which candidate sees the target.
  const auto& sees = recommendation.table.numbers("sees_target");
  const auto& standoff = recommendation.table.numbers("standoff_m");
  for (std::size_t r = 0; r < sees.size(); ++r) EXPECT_EQ(sees[r], standoff[r] == 440.0 ? 1 : 0);

  // A lower threshold admits it, and then it is the better one.
  request.min_measured_fraction = 0.5;
  const Recommendation relaxed = recommend(plan, visibility_results(plan, 0.5), 400.0, request);
  ASSERT_TRUE(relaxed.best.has_value());
  EXPECT_EQ(relaxed.best->standoff_m, 400.0);
  EXPECT_THAT(relaxed.binding, Not(HasSubstr("Visibility")));
}

TEST(RecommendVisibility, WhenNoCandidateSeesTheTargetTheAnswerIsOneLine) {
  RecommendRequest request;
  const SweepPlan plan = visibility_plan(request);
  std::vector<CaseResult> results = visibility_results(plan, 0.0);
  for (CaseResult& result : results) {
    for (double& value : result.metrics) value = value == 1.0 ? 0.0 : value;  // nobody sees
  }
  const Recommendation recommendation = recommend(plan, results, 400.0, request);
  EXPECT_FALSE(recommendation.best.has_value());
  EXPECT_TRUE(recommendation.nothing_sees_target);
  EXPECT_THAT(recommendation.answer,
              AllOf(HasSubstr("No candidate sees the target"), HasSubstr("at only 0 %"),
                    HasSubstr("sensor.max_range_m")));
  EXPECT_EQ(recommendation.answer.find('\n'), std::string::npos);
}

// The one that stays outside the minimum loses the target, the one that sees it comes inside:
// the answer names both constraints, not only the standoff.
TEST(RecommendVisibility, WhenTheMinimumAndVisibilityTogetherExcludeAllBothAreNamed) {
  RecommendRequest request;
  const SweepPlan plan = visibility_plan(request);
  std::vector<CaseResult> results = visibility_results(plan, 1.0);
  const auto metric = [&](const std::string& name) {
    return static_cast<std::size_t>(
        std::find(plan.metric_columns.begin(), plan.metric_columns.end(), name) -
        plan.metric_columns.begin());
  };
  for (CaseResult& result : results) {
    const bool near = result.metrics[metric("min_range1_m")] == 400.0;
    if (near) result.metrics[metric("min_range1_m")] = 399.0;        // inside the minimum
    if (!near) result.metrics[metric("measured_fraction2")] = 0.5;  // outside, half blind
  }
  const Recommendation recommendation = recommend(plan, results, 400.0, request);
  EXPECT_FALSE(recommendation.best.has_value());
  EXPECT_FALSE(recommendation.nothing_sees_target);
  EXPECT_THAT(recommendation.answer,
              HasSubstr("No flyable candidate stays outside 400 m in every case and sees the "
                        "target (1 that stay outside have it in view at fewer than "
                        "--min-measured-fraction 0.95)"));
  EXPECT_THAT(recommendation.binding, HasSubstr("visibility bind"));
}

TEST(RecommendVisibility, AFractionOutsideZeroToOneIsRefusedNamingTheOption) {
  for (const double bad : {-0.1, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    RecommendRequest request;
    request.min_measured_fraction = bad;
    try {
      request.validate();
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& error) {
      EXPECT_THAT(error.what(), AllOf(HasSubstr("--min-measured-fraction"),
                                      HasSubstr("must be a fraction in [0, 1]")));
    }
  }
  RecommendRequest edge;
  edge.min_measured_fraction = 0.0;
  EXPECT_NO_THROW(edge.validate());
  edge.min_measured_fraction = 1.0;
  EXPECT_NO_THROW(edge.validate());
}

}  // namespace
}  // namespace standoff::studies
