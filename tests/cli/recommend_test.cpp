// `standoff recommend`: the recommendation is the best admissible case of the sweep it ran
// (checked against that sweep's results.csv directly), respects the minimum standoff, never
// recommends a policy that places aircraft, and takes the worst case over --vary.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdlib.h>

#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_cli.hpp"

namespace standoff::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kExample =
    std::string(STANDOFF_SOURCE_DIR) + "/examples/recommend_survey_pair.toml";
const std::string kSmallGrid =
    " --horizon-s 120 --separations-deg 60 90 120 --standoff-factors 1 1.0125 1.05 --threads 2";

TEST(RecommendCli, RecommendsTheBestAdmissibleCaseOfItsSweep) {
  const auto dir = scratch_directory("recommend");
  // The figure needs the Python package, which the sanitizer build does not build.
  const bool with_python = std::filesystem::is_directory(
      std::filesystem::path(STANDOFF_BINARY_DIR) / "python" / "standoff");
  const CliResult run = run_cli("recommend " + kExample + " --out " + dir.string() + kSmallGrid +
                                (with_python ? "" : " --no-plot"));
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("Fly "));  // info or gvf: the scan below decides
  EXPECT_THAT(run.output, HasSubstr("never inside 400 m"));
  EXPECT_THAT(run.output, HasSubstr("(reference, not flyable)"));
  EXPECT_THAT(run.output, HasSubstr("binds"));
  const auto record = nlohmann::json::parse(read_text_file(dir / "recommendation.json"));
  const auto& best = record.at("recommended");
  EXPECT_TRUE(best.at("flyable").get<bool>());
  EXPECT_GE(best.at("closest_range_m").get<double>(), 400.0);
  EXPECT_EQ(std::filesystem::exists(dir / "recommendation.png"), with_python);

  // Independent check: scan the sweep's own table for the smallest final ρ_max among the cases
  // of flyable policies that stay outside 400 m.
  const auto cases = read_csv(read_text_file(dir / "sweep" / "results.csv"));
  // Four policies over 3 gamma_des x 3 standoffs, and info once per standoff.
  ASSERT_EQ(cases.at("status").size(), 4u * 3u * 3u + 3u);
  double smallest = std::numeric_limits<double>::infinity();
  std::string policy;
  double separation = 0.0, standoff = 0.0;
  for (std::size_t r = 0; r < cases.at("status").size(); ++r) {
    const std::string& name = cases.at("policy.name")[r];
    if (name == "rad" || name == "ideal") continue;
    const double closest =
        std::min(std::stod(cases.at("min_range1_m")[r]), std::stod(cases.at("min_range2_m")[r]));
    if (closest < 400.0) continue;
    const double rho = std::stod(cases.at("final_rho_max_m")[r]);
    if (rho < smallest) {
      smallest = rho;
      policy = name;
      separation = std::stod(cases.at("policy.separation_deg")[r]);
      standoff = std::stod(cases.at("policy.standoff_m")[r]);
    }
  }
  EXPECT_EQ(best.at("value").get<double>(), smallest);
  EXPECT_EQ(best.at("policy").get<std::string>(), policy);
  if (policy == "info") {
    // info finds its own separation: none is reported (its aircraft start 90° apart).
    EXPECT_TRUE(best.at("separation_deg").is_null());
    EXPECT_EQ(separation, 90.0);
  } else {
    EXPECT_EQ(best.at("separation_deg").get<double>(), separation);
  }
  EXPECT_EQ(best.at("standoff_m").get<double>(), standoff);
  std::filesystem::remove_all(dir);
}

TEST(RecommendCli, NeverRecommendsPlacingPoliciesAndTakesTheWorstCase) {
  const auto dir = scratch_directory("recommend-refs");
  const CliResult references = run_cli("recommend " + kExample + " --out " + (dir / "a").string() +
                                       kSmallGrid + " --policies rad ideal --no-plot");
  ASSERT_EQ(references.status, 0) << references.output;
  EXPECT_THAT(references.output, HasSubstr("No flyable candidate"));
  EXPECT_TRUE(
      nlohmann::json::parse(read_text_file(dir / "a" / "recommendation.json"))["recommended"]
          .is_null());

  const CliResult robust =
      run_cli("recommend " + kExample + " --out " + (dir / "b").string() + kSmallGrid +
              " --policies gvf --vary target.speed_mps=0:8 --vary-points 2 --no-plot");
  ASSERT_EQ(robust.status, 0) << robust.output;
  EXPECT_THAT(robust.output, HasSubstr("worst case over target.speed_mps in [0, 8]"));
  const auto record = nlohmann::json::parse(read_text_file(dir / "b" / "recommendation.json"));
  const auto& best = record.at("recommended");
  // The worst case is the larger ρ_max of the two target speeds of that candidate.
  const auto cases = read_csv(read_text_file(dir / "b" / "sweep" / "results.csv"));
  double worst = 0.0;
  int samples = 0;
  for (std::size_t r = 0; r < cases.at("status").size(); ++r) {
    if (std::stod(cases.at("policy.separation_deg")[r]) !=
            best.at("separation_deg").get<double>() ||
        std::stod(cases.at("policy.standoff_m")[r]) != best.at("standoff_m").get<double>()) {
      continue;
    }
    worst = std::max(worst, std::stod(cases.at("final_rho_max_m")[r]));
    ++samples;
  }
  EXPECT_EQ(samples, 2);
  EXPECT_EQ(best.at("value").get<double>(), worst);

  const CliResult bad = run_cli("recommend " + kExample + " --out " + (dir / "c").string() +
                                " --vary target.speed_mps=8");
  EXPECT_EQ(bad.status, 2);
  EXPECT_THAT(bad.output, HasSubstr("--vary = target.speed_mps=8: must be KEY=LOW:HIGH"));
  std::filesystem::remove_all(dir);
}

TEST(RecommendCli, APlotThatCannotBeDrawnSaysHowToDoWithoutIt) {
  // No interpreter (or, in the sanitizer build, no Python package): exit 4, the tables complete,
  // and the message names recommend's own flag (it once said --no-render, reproduce's).
  const auto dir = scratch_directory("recommend-no-python");
  const std::string command =
      "recommend " + kExample + " --out " + dir.string() +
      " --horizon-s 60 --separations-deg 90 --standoff-factors 1 --threads 1";
  ::setenv("STANDOFF_PYTHON", "/nonexistent/python3", 1);  // inherited by the CLI
  const CliResult run = run_cli(command);
  ::unsetenv("STANDOFF_PYTHON");
  EXPECT_EQ(run.status, 4) << run.output;
  EXPECT_THAT(run.output, HasSubstr("plotting failed"));
  EXPECT_THAT(run.output, HasSubstr("pass --no-plot"));
  EXPECT_THAT(run.output, Not(HasSubstr("--no-render")));
  EXPECT_TRUE(std::filesystem::exists(dir / "recommendation.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "recommendation.csv"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace standoff::testing
