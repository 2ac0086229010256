// The keys and checks a designer's first question needed (issue "The design question, tried
// again as a new user would"): the target as speed and course, the slips of units that are
// accepted with a warning, what an elevation-only sensor can observe, the minimum standoff, and
// policy.separation_deg optional for a policy that finds its own. Each is fed through the file
// parser. References: the compass convention of docs/scenario-files.md ([wind], [target]) written
// out by hand; the measurement model's elevation row (docs/design.md).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "scenario_errors.hpp"
#include "standoff/error.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/studies/sweep_spec.hpp"

namespace standoff {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::Not;

// A camera pair 600 m up over a target; placeholders for the target, sensor, aircraft and policy.
std::string scenario_text(const std::string& target = "velocity_mps = [4, 3]",
                          const std::string& sensor = "bearing_sigma_deg = 0.5",
                          const std::string& aircraft = "altitude_m = 600",
                          const std::string& policy = "name = \"gvf\"\nseparation_deg = 90") {
  return "[time]\nstep_s = 1.0\nsteps = 60\n"
         "[target]\nposition_m = [0, 0]\n" +
         target + "\n[[aircraft]]\nstart = { on_orbit = true, polar_angle_deg = 0 }\n" + aircraft +
         "\n[[aircraft]]\nstart = { on_orbit = true, polar_angle_deg = 90 }\n" + aircraft +
         "\n[policy]\nstandoff_m = 400\n" + policy + "\n[sensor]\n" + sensor + "\n";
}

using testing::error_of;
using testing::warnings_of;

// Reference: v = speed [sin c, cos c] (compass c clockwise from north = +y), by hand.
TEST(TargetSpeedAndCourse, GiveTheVelocityByTheCompass) {
  const Scenario north_east =
      parse_scenario_toml(scenario_text("speed_mps = 6\ncourse_deg = 45"), "user.toml");
  EXPECT_NEAR(north_east.target.velocity_mps.x(), 6.0 * std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(north_east.target.velocity_mps.y(), 6.0 * std::sqrt(0.5), 1e-15);
  // Exact at the cardinal points: east is [6, 0] with no 1e-16 north component.
  const Scenario east =
      parse_scenario_toml(scenario_text("speed_mps = 6\ncourse_deg = 90"), "user.toml");
  EXPECT_EQ(east.target.velocity_mps, Eigen::Vector2d(6.0, 0.0));
  const Scenario south =
      parse_scenario_toml(scenario_text("speed_mps = 6\ncourse_deg = 180"), "user.toml");
  EXPECT_EQ(south.target.velocity_mps, Eigen::Vector2d(0.0, -6.0));
  const Scenario parked = parse_scenario_toml(scenario_text("speed_mps = 0"), "user.toml");
  EXPECT_EQ(parked.target.velocity_mps, Eigen::Vector2d(0.0, 0.0));

  EXPECT_THAT(error_of(scenario_text("velocity_mps = [6, 0]\nspeed_mps = 6")),
              HasSubstr("target.speed_mps = 6: give target.velocity_mps = [x, y], or"));
  EXPECT_THAT(error_of(scenario_text("speed_mps = 6")),
              HasSubstr("target.course_deg: required key is missing"));
  EXPECT_THAT(error_of(scenario_text("speed_mps = 6\ncourse_deg = 400")),
              HasSubstr("target.course_deg = 400: must be finite, in [-360, 360]"));
  EXPECT_THAT(error_of(scenario_text("speed_mps = -1\ncourse_deg = 0")),
              HasSubstr("target.speed_mps = -1"));
}

// A sweep or --vary of the course keeps the speed; of the speed keeps the course (both forms of
// the base). Reference: the compass formula by hand.
TEST(TargetSpeedAndCourse, AreSweepKeys) {
  nlohmann::json velocity_base = parse_toml_tree(scenario_text(), "user.toml").tree;  // [4, 3]
  studies::set_key(velocity_base, "target.course_deg", 90.0, "axis");
  const Scenario turned = parse_scenario_json(velocity_base);
  EXPECT_NEAR(turned.target.velocity_mps.x(), 5.0, 1e-14);  // |[4, 3]| = 5, now east
  EXPECT_NEAR(turned.target.velocity_mps.y(), 0.0, 1e-14);

  nlohmann::json course_base =
      parse_toml_tree(scenario_text("speed_mps = 6\ncourse_deg = 45"), "user.toml").tree;
  studies::set_key(course_base, "target.speed_mps", 2.0, "axis");
  const Scenario slower = parse_scenario_json(course_base);
  EXPECT_NEAR(slower.target.velocity_mps.x(), 2.0 * std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(slower.target.velocity_mps.y(), 2.0 * std::sqrt(0.5), 1e-15);
}

TEST(UnitSlips, RadiansUnderADegreeKeyWarn) {
  const std::vector<std::string> radians =
      warnings_of(scenario_text("velocity_mps = [4, 3]", "bearing_sigma_deg = 0.0087"));
  ASSERT_EQ(radians.size(), 1u);
  EXPECT_THAT(radians[0], AllOf(HasSubstr("user.toml:"),
                                HasSubstr("sensor.bearing_sigma_deg = "
                                          "0.0087"),
                                HasSubstr("bearing_sigma_rad = 0.0087"), HasSubstr("0.4985°")));
  const std::vector<std::string> degrees =
      warnings_of(scenario_text("velocity_mps = [4, 3]", "elevation_sigma_rad = 0.5"));
  ASSERT_EQ(degrees.size(), 1u);
  EXPECT_THAT(degrees[0], HasSubstr("elevation_sigma_deg = 0.5"));
  // The designer's own values warn about nothing.
  EXPECT_THAT(warnings_of(scenario_text(
                  "speed_mps = 6\ncourse_deg = 45",
                  "range_sigma_m = inf\nbearing_sigma_deg = 0.5\nelevation_sigma_deg = 0.5")),
              IsEmpty());
}

// 22 m/s, 16-28 m/s, a 6 m/s target and a 7 m/s wind, all typed in km/h.
TEST(UnitSlips, SpeedsInKilometresPerHourWarn) {
  const std::string text =
      "[time]\nstep_s = 1.0\nsteps = 60\n[target]\nposition_m = [0, 0]\nspeed_mps = 21.6\n"
      "course_deg = 45\n[wind]\nspeed_mps = 25.2\nfrom_deg = 270\n"
      "[[aircraft]]\nstart = { on_orbit = true, polar_angle_deg = 0 }\n"
      "speed_limits_mps = [57.6, 100.8]\nnominal_speed_mps = 79.2\nturn_rate_limit_radps = 0.4\n"
      "[[aircraft]]\nstart = { on_orbit = true, polar_angle_deg = 90 }\n"
      "speed_limits_mps = [57.6, 100.8]\nnominal_speed_mps = 79.2\nturn_rate_limit_radps = 0.4\n"
      "[policy]\nname = \"gvf\"\nstandoff_m = 600\nseparation_deg = 90\n";
  std::string all;
  for (const std::string& warning : warnings_of(text)) all += warning + "\n";
  EXPECT_THAT(all, AllOf(HasSubstr("aircraft[1].nominal_speed_mps = 79.2"), HasSubstr("km/h"),
                         HasSubstr("in m/s is 22")));
  EXPECT_THAT(all, HasSubstr("aircraft[2].nominal_speed_mps = 79.2"));
}

// Elevation ε = atan2(Δh, r) carries (Δh/s²)² uuᵀ: something from 600 m up, nothing at Δh = 0.
TEST(ElevationOnly, IsAcceptedFromAboveAndRefusedWithTheTrueReasonAtTheTargetsAltitude) {
  const std::string camera =
      "range_sigma_m = inf\nbearing_sigma_deg = inf\nelevation_sigma_deg = 0.5";
  EXPECT_EQ(error_of(scenario_text("velocity_mps = [4, 3]", camera)), "(no error)");
  const std::string level =
      error_of(scenario_text("velocity_mps = [4, 3]", camera, "altitude_m = 0"));
  EXPECT_THAT(level, AllOf(HasSubstr("elevation"), HasSubstr("target's altitude"),
                           Not(HasSubstr("would measure nothing"))));
  const std::string none = error_of(
      scenario_text("velocity_mps = [4, 3]", "range_sigma_m = inf\nbearing_sigma_deg = inf"));
  EXPECT_THAT(none,
              AllOf(HasSubstr("sensor.range_sigma_m = inf"), HasSubstr("would measure nothing")));
  // The reason names the channels honestly when only the bearing is given as inf in radians.
  EXPECT_THAT(error_of(scenario_text("velocity_mps = [4, 3]",
                                     "range_sigma_m = inf\nbearing_sigma_rad = inf")),
              HasSubstr("would measure nothing"));
}

TEST(MinimumStandoff, IsAtMostTheStandoffAndRoundTrips) {
  const std::string policy = "name = \"gvf\"\nseparation_deg = 90\nminimum_standoff_m = 390";
  const Scenario scenario = parse_scenario_toml(
      scenario_text("velocity_mps = [4, 3]", "bearing_sigma_deg = 0.5", "altitude_m = 600", policy),
      "user.toml");
  EXPECT_EQ(scenario.policy.minimum_range_m(), 390.0);
  EXPECT_EQ(parse_scenario_json(scenario_to_json(scenario)).policy.minimum_range_m(), 390.0);
  EXPECT_THAT(
      error_of(scenario_text("velocity_mps = [4, 3]", "bearing_sigma_deg = 0.5", "altitude_m = 600",
                             "name = \"gvf\"\nseparation_deg = 90\nminimum_standoff_m = "
                             "410")),
      HasSubstr("policy.minimum_standoff_m = 410: must be at most policy.standoff_m"));
  const Scenario plain = parse_scenario_toml(scenario_text(), "user.toml");
  EXPECT_EQ(plain.policy.minimum_range_m(), 400.0);
}

TEST(Separation, IsOptionalOnlyForAPolicyThatFindsItsOwn) {
  EXPECT_EQ(error_of(scenario_text("velocity_mps = [4, 3]", "bearing_sigma_deg = 0.5",
                                   "altitude_m = 600", "name = \"info\"\nhorizon_steps = 5")),
            "(no error)");
  EXPECT_THAT(error_of(scenario_text("velocity_mps = [4, 3]", "bearing_sigma_deg = 0.5",
                                     "altitude_m = 600", "name = \"gvf\"")),
              HasSubstr("policy.separation_deg: required key is missing"));
}

TEST(AircraftTables, TwoSingleBracketTablesGetTheHint) {
  const std::string text =
      "[time]\nstep_s = 1.0\nsteps = 60\n[target]\nposition_m = [0, 0]\nvelocity_mps = [0, 0]\n"
      "[aircraft]\nposition_m = [400, 0]\nheading_rad = 1.57\n"
      "[aircraft]\nposition_m = [0, 400]\nheading_rad = 3.14\n"
      "[policy]\nname = \"gvf\"\nstandoff_m = 400\nseparation_deg = 90\n";
  EXPECT_THAT(error_of(text), AllOf(HasSubstr("user.toml:"),
                                    HasSubstr("one [[aircraft]] (double brackets) per aircraft")));
}

}  // namespace
}  // namespace standoff
