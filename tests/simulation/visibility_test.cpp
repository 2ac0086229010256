// Visibility (docs/tables.md, "Visibility"): the epochs each aircraft had the target in view and
// why not at the others, against a count made here from the aircraft and target positions
// (not through range_m, theta_rad or view_loss()), and the streamed run's count against the
// stored run's.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "standoff/io/run_tables.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;

Scenario example(const std::string& name) {
  const std::string path = std::string(STANDOFF_SOURCE_DIR) + "/examples/" + name;
  std::ifstream stream(path);
  std::stringstream text;
  text << stream.rdbuf();
  return parse_scenario_toml(text.str(), path);
}

Scenario side_looking_narrow() {
  Scenario scenario = example("side_looking_gvf.toml");
  scenario.sensor.limits.max_range_m = 781.0;
  scenario.sensor.limits.field_of_regard_rad =
      std::array<double, 2>{80.0 * std::numbers::pi / 180.0, 100.0 * std::numbers::pi / 180.0};
  return scenario;
}

// The count from first principles: slant range from the positions and altitudes, and the
// target's azimuth seen from the aircraft (atan2 of target − aircraft) minus the heading,
// reduced into [from, from + 2π) before comparing with the sector's width.
struct Reference {
  Eigen::VectorXi in_view, beyond_max_range, outside_field_of_regard;
};

Reference reference_count(const Scenario& scenario, const Trajectory& trajectory) {
  const SensorLimits& limits = scenario.sensor.limits;
  const int n = trajectory.aircraft();
  Reference reference{Eigen::VectorXi::Zero(n), Eigen::VectorXi::Zero(n),
                      Eigen::VectorXi::Zero(n)};
  for (int i = 0; i < n; ++i) {
    const double height = scenario.aircraft[static_cast<std::size_t>(i)].altitude_m -
                          scenario.target.altitude_m;
    for (int k = 1; k < trajectory.rows(); ++k) {
      const double dx = trajectory.target_x_m(k) - trajectory.x_m(k, i);
      const double dy = trajectory.target_y_m(k) - trajectory.y_m(k, i);
      const double slant = std::sqrt(dx * dx + dy * dy + height * height);
      if (slant > limits.max_range_m) {
        ++reference.beyond_max_range(i);
        continue;
      }
      if (limits.field_of_regard_rad) {
        const auto [from, to] = *limits.field_of_regard_rad;
        double offset = std::atan2(dy, dx) - trajectory.heading_rad(k, i) - from;
        offset = std::fmod(offset, 2.0 * std::numbers::pi);
        if (offset < 0.0) offset += 2.0 * std::numbers::pi;
        if (offset > to - from) {
          ++reference.outside_field_of_regard(i);
          continue;
        }
      }
      ++reference.in_view(i);
    }
  }
  return reference;
}

TEST(Visibility, SideLookingRunMatchesAnIndependentCountAndLosesEpochsToBothLimits) {
  // The orbit's slant range is about 781 m (600 m ground, 500 m up) and varies by a few metres;
  // a narrower sector [80°, 100°] loses the target when the heading swings off the tangent.
  Scenario scenario = side_looking_narrow();
  const Trajectory trajectory = simulate(scenario);
  const Visibility visibility = trajectory.visibility(scenario.sensor.limits);
  const Reference reference = reference_count(scenario, trajectory);
  ASSERT_EQ(visibility.epochs, scenario.time.steps);
  EXPECT_EQ(visibility.in_view, reference.in_view);
  EXPECT_EQ(visibility.beyond_max_range, reference.beyond_max_range);
  EXPECT_EQ(visibility.outside_field_of_regard, reference.outside_field_of_regard);
  for (int i = 0; i < visibility.aircraft(); ++i) {
    EXPECT_EQ(visibility.in_view(i) + visibility.beyond_max_range(i) +
                  visibility.outside_field_of_regard(i),
              visibility.epochs);
    EXPECT_DOUBLE_EQ(visibility.measured_fraction(i),
                     double(reference.in_view(i)) / scenario.time.steps);
    EXPECT_DOUBLE_EQ(visibility.expected_measured_epochs(i), 0.9 * reference.in_view(i));
  }
  // Both causes occur in this run, so the test exercises the split.
  EXPECT_GT(reference.beyond_max_range.sum(), 0);
  EXPECT_GT(reference.outside_field_of_regard.sum(), 0);
  EXPECT_GT(reference.in_view.sum(), 0);
  EXPECT_DOUBLE_EQ(visibility.team_measured_fraction(),
                   std::min(visibility.measured_fraction(0), visibility.measured_fraction(1)));
  // The same epochs as trajectory.csv's measured{i}.
  const auto measured = trajectory.measured(scenario.sensor.limits);
  for (int i = 0; i < visibility.aircraft(); ++i) {
    EXPECT_EQ(measured.col(i).count(), visibility.in_view(i));
  }
}

TEST(Visibility, StreamedRunCountsTheSameEpochsAsTheStoredRun) {
  Scenario scenario = side_looking_narrow();
  const Visibility stored = simulate(scenario).visibility(scenario.sensor.limits);
  const RunSummary summary = simulate_summary(scenario);
  EXPECT_EQ(summary.visibility.epochs, stored.epochs);
  EXPECT_EQ(summary.visibility.in_view, stored.in_view);
  EXPECT_EQ(summary.visibility.beyond_max_range, stored.beyond_max_range);
  EXPECT_EQ(summary.visibility.outside_field_of_regard, stored.outside_field_of_regard);
  EXPECT_EQ(summary.visibility.detection_probability, 0.9);
}

Visibility two_aircraft(int epochs, Eigen::Vector2i in_view, Eigen::Vector2i range,
                        Eigen::Vector2i field, double detection) {
  Visibility visibility = Visibility::empty(2, detection);
  visibility.epochs = epochs;
  visibility.in_view = in_view;
  visibility.beyond_max_range = range;
  visibility.outside_field_of_regard = field;
  return visibility;
}

TEST(VisibilityWarnings, NameHowManyEpochsAndEachCause) {
  SensorLimits limits;
  limits.max_range_m = 400.0;
  limits.field_of_regard_rad = std::array<double, 2>{std::numbers::pi / 4, 3 * std::numbers::pi / 4};
  limits.detection_probability = 0.5;
  const auto warnings = visibility_warnings(
      two_aircraft(100, {60, 100}, {30, 0}, {10, 0}, 0.5), limits);
  // Aircraft 2 sees the target at every epoch: P_d alone does not warn.
  ASSERT_EQ(warnings.size(), 1U);
  // 60 in view × P_d 0.5 = 30 expected of 100.
  EXPECT_THAT(warnings[0],
              AllOf(HasSubstr("aircraft[1] is expected to measure the target at 30 % of the 100 "
                              "epochs (30 of 100)"),
                    HasSubstr("30 to the max range (slant range > sensor.max_range_m = 400 m)"),
                    HasSubstr("10 to the field of regard (sensor.field_of_regard_deg = [45, 135])"),
                    HasSubstr("an expected 30 of the 60 in view to the detection probability")));
  // Out of view by one cause only: only that cause is named.
  const auto one = visibility_warnings(two_aircraft(100, {100, 90}, {0, 0}, {0, 10}, 1.0), limits);
  ASSERT_EQ(one.size(), 1U);
  EXPECT_THAT(one[0], AllOf(HasSubstr("aircraft[2] measured the target at 90 % of the 100 epochs"),
                            HasSubstr("10 to the field of regard"), Not(HasSubstr("max range")),
                            Not(HasSubstr("detection"))));
}

TEST(VisibilityWarnings, NoneWhenEveryEpochIsMeasured) {
  EXPECT_TRUE(visibility_warnings(two_aircraft(50, {50, 50}, {0, 0}, {0, 0}, 1.0), {}).empty());
}

TEST(VisibilityWarnings, BlindTeamSaysTheBoundIsThePriorAlone) {
  SensorLimits limits;
  limits.max_range_m = 400.0;
  const auto warnings =
      visibility_warnings(two_aircraft(300, {0, 0}, {300, 300}, {0, 0}, 1.0), limits);
  ASSERT_EQ(warnings.size(), 3U);
  EXPECT_THAT(warnings[0], HasSubstr("aircraft[1] measured the target at 0 % of the 300 epochs"));
  EXPECT_THAT(warnings[2], AllOf(HasSubstr("no aircraft had the target in view"),
                                 HasSubstr("the bound is the prior alone")));
}

}  // namespace
}  // namespace standoff
