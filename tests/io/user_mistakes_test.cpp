// The mistakes a user makes in a first own scenario (issue "Your own scenario, as a user meets
// it"): each is fed through the file parser and the message is checked for the location, the key,
// and the likely slip. Also the on-orbit start and the meteorological wind.
// References: docs/scenario-files.md ("Plausible values", "Starting on the orbit", "[wind]");
// the tightest-circle bound (u + |v_m|)²/(u ω_max) of scenario.hpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "scenario_errors.hpp"
#include "standoff/error.hpp"
#include "standoff/guidance/vector_field.hpp"
#include "standoff/io/run_tables.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// Fig. 3's set-up with a placeholder for each aircraft's start and for extra keys.
std::string scenario_text(const std::string& aircraft1, const std::string& aircraft2,
                          const std::string& policy_extra = "separation_deg = 90",
                          const std::string& target = "velocity_mps = [10, 0]",
                          const std::string& wind = "velocity_mps = [0, 0]") {
  return "[time]\nstep_s = 1.0\nsteps = 450\n"
         "[target]\nposition_m = [0, 0]\n" +
         target + "\n[wind]\n" + wind + "\n[[aircraft]]\n" + aircraft1 + "\n[[aircraft]]\n" +
         aircraft2 + "\n[policy]\nname = \"gvf\"\nstandoff_m = 300\n" + policy_extra + "\n";
}

const std::string kFirst = "position_m = [300, 0]\nheading_rad = 1.05";
const std::string kSecond = "position_m = [0, 300]\nheading_rad = 3.14";

using testing::error_of;
using testing::warnings_of;

TEST(UserMistakes, TurnRateInDegreesPerSecond) {
  const std::string message =
      error_of(scenario_text(kFirst + "\nturn_rate_limit_radps = 11.5", kSecond));
  EXPECT_THAT(message,
              AllOf(StartsWith("user.toml:"), HasSubstr("aircraft[1].turn_rate_limit_radps = 11.5"),
                    HasSubstr("looks like deg/s"), HasSubstr("turn_rate_limit_radps = 0.200713")));
  // At the bound it is accepted (π rad/s is plausible for a small aircraft).
  EXPECT_EQ(error_of(scenario_text(kFirst + "\nturn_rate_limit_radps = 3.14159", kSecond)),
            "(no error)");
}

TEST(UserMistakes, HeadingInDegrees) {
  const std::string message =
      error_of(scenario_text("position_m = [300, 0]\nheading_rad = 60", kSecond));
  EXPECT_THAT(message, AllOf(StartsWith("user.toml:"), HasSubstr("aircraft[1].heading_rad = 60"),
                             HasSubstr("looks like degrees"), HasSubstr("heading_rad = 1.0472")));
  EXPECT_EQ(error_of(scenario_text("position_m = [300, 0]\nheading_rad = -6.0", kSecond)),
            "(no error)");
}

TEST(UserMistakes, SeparationInRadiansWrittenAsDegreesWarns) {
  const std::string text = scenario_text(kFirst, kSecond, "separation_deg = 1.5708");
  const std::vector<std::string> warnings = warnings_of(text);
  ASSERT_EQ(warnings.size(), 1U);
  EXPECT_THAT(warnings[0],
              AllOf(StartsWith("user.toml:"), HasSubstr("policy.separation_deg = 1.5708"),
                    HasSubstr("if you meant radians"), HasSubstr("separation_rad = 1.5708"),
                    HasSubstr("90")));
  EXPECT_TRUE(warnings_of(scenario_text(kFirst, kSecond, "separation_deg = 90")).empty());
  // The other way round is refused: 90 is not a radian separation.
  EXPECT_THAT(error_of(scenario_text(kFirst, kSecond, "separation_rad = 90")),
              AllOf(HasSubstr("policy.separation_rad = 90"), HasSubstr("separation_deg = 90")));
}

TEST(UserMistakes, StandoffBelowTheTightestCircleIsRefused) {
  // The case: 22 m/s, 0.25 rad/s, standoff 50 m, static target in calm air. The easiest
  // speed is v_min = 15 m/s: 15/0.25 = 60 m > 50 m.
  const std::string aircraft =
      "\nspeed_limits_mps = [15, 22]\nnominal_speed_mps = 20\nturn_rate_limit_radps = 0.25";
  std::string text = scenario_text("position_m = [50, 0]\nheading_rad = 1.57" + aircraft,
                                   "position_m = [0, 50]\nheading_rad = 3.14" + aircraft,
                                   "separation_deg = 90", "velocity_mps = [0, 0]");
  text.replace(text.find("standoff_m = 300"), 16, "standoff_m = 50");
  const std::string message = error_of(text);
  EXPECT_THAT(message,
              AllOf(StartsWith("user.toml:"), HasSubstr("policy.standoff_m = 50"),
                    HasSubstr("tightest circle"), HasSubstr("60.0 m"), HasSubstr("at least 60 m")));
  EXPECT_DOUBLE_EQ(tightest_orbit_radius_m(15.0, 0.0, 0.25), 60.0);
  EXPECT_DOUBLE_EQ(tightest_orbit_radius_m(25.0, 10.0, 0.2), 245.0);  // Fig. 3: 300 m is fine
}

TEST(UserMistakes, StandoffHeldOnlyAtSomeSpeedsWarns) {
  // Calm air, static target: 60 m at 15 m/s, 88 m at 22 m/s; a 70 m standoff is flyable at the
  // low speeds only.
  const std::string aircraft =
      "\nspeed_limits_mps = [15, 22]\nnominal_speed_mps = 18\nturn_rate_limit_radps = 0.25";
  std::string text = scenario_text("position_m = [70, 0]\nheading_rad = 1.57" + aircraft,
                                   "position_m = [0, 70]\nheading_rad = 3.14" + aircraft,
                                   "separation_deg = 90", "velocity_mps = [0, 0]");
  text.replace(text.find("standoff_m = 300"), 16, "standoff_m = 70");
  const std::vector<std::string> warnings = warnings_of(text);
  ASSERT_EQ(warnings.size(), 2U);  // one per aircraft
  EXPECT_THAT(warnings[0], AllOf(StartsWith("user.toml:"), HasSubstr("policy.standoff_m = 70"),
                                 HasSubstr("aircraft[1]"), HasSubstr("88.0 m")));
}

TEST(UserMistakes, TargetFasterThanTheNominalSpeedIsRefusedUpFront) {
  // |v_m| = 22 m/s: below v_max = 25 (so the old up-front check passed) but above u_nom = 20.
  const std::string message =
      error_of(scenario_text(kFirst, kSecond, "separation_deg = 90", "velocity_mps = [22, 0]"));
  EXPECT_THAT(message,
              AllOf(StartsWith("user.toml:"), HasSubstr("aircraft[1].nominal_speed_mps = 20"),
                    HasSubstr("|v_target - v_wind| = 22 m/s"),
                    HasSubstr("raise nominal_speed_mps above 22 m/s")));
  // The location is that of nominal_speed_mps when the file gives it.
  const std::string located =
      error_of(scenario_text(kFirst + "\nnominal_speed_mps = 20", kSecond, "separation_deg = 90",
                             "velocity_mps = [22, 0]"));
  EXPECT_THAT(located, StartsWith("user.toml:12:21: aircraft[1].nominal_speed_mps"));
}

TEST(UserMistakes, TargetAsFastAsTheMinimumSpeedWarns) {
  // |v_m| = 15 m/s = v_min < u_nom: legal, but the phase law may command 15 m/s. (At 15 m/s the
  // tightest circle, 4|v_m|/ω_max = 300 m, is just the standoff; at 25 m/s it needs 320 m, which
  // warns too.)
  const std::vector<std::string> warnings =
      warnings_of(scenario_text(kFirst, kSecond, "separation_deg = 90", "velocity_mps = [15, 0]"));
  ASSERT_EQ(warnings.size(), 4U);  // per aircraft: the standoff, then the speed
  EXPECT_THAT(warnings[0], AllOf(HasSubstr("policy.standoff_m = 300"), HasSubstr("320.0 m")));
  EXPECT_THAT(warnings[3], AllOf(HasSubstr("aircraft[2].speed_limits_mps = [15, 25]"),
                                 HasSubstr("may command down to 15 m/s")));
}

TEST(UserMistakes, TwoAircraftAtTheSamePointWarn) {
  // A warning, not an error: Sec. V.B's γ_des = 0 runs start both aircraft at θ = 0 on purpose.
  const std::vector<std::string> warnings = warnings_of(scenario_text(kFirst, kFirst));
  ASSERT_EQ(warnings.size(), 1U);
  EXPECT_THAT(warnings[0],
              AllOf(StartsWith("user.toml:"), HasSubstr("aircraft[2].position_m = [300, 0]"),
                    HasSubstr("aircraft[1].position_m = [300, 0]"), HasSubstr("one point")));
  // Stacked at different altitudes they are two sensors, not one point.
  EXPECT_TRUE(warnings_of(scenario_text(kFirst, kFirst + "\naltitude_m = 100")).empty());
}

TEST(OnOrbitStart, PlacesOnTheCircleWithTheFieldHeading) {
  const std::string text = scenario_text("start = { on_orbit = true, polar_angle_deg = 0 }",
                                         "start = { on_orbit = true, polar_angle_deg = 90 }");
  const Scenario scenario = parse_scenario_toml(text, "user.toml");
  ASSERT_EQ(scenario.aircraft.size(), 2U);
  EXPECT_NEAR(scenario.aircraft[0].position_m.x(), 300.0, 1e-12);
  EXPECT_NEAR(scenario.aircraft[0].position_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(scenario.aircraft[1].position_m.x(), 0.0, 1e-12);
  EXPECT_NEAR(scenario.aircraft[1].position_m.y(), 300.0, 1e-12);
  // The field's headings of Table 1: π/3 at [300, 0] and π at [0, 300] (docs/design.md).
  EXPECT_NEAR(scenario.aircraft[0].heading_rad, M_PI / 3.0, 1e-12);
  EXPECT_NEAR(std::abs(scenario.aircraft[1].heading_rad), M_PI, 1e-12);
  const auto field =
      evaluate_field(Eigen::Vector2d(300.0, 0.0), Eigen::Vector2d(10.0, 0.0), 20.0, 300.0);
  ASSERT_TRUE(field.has_value());
  EXPECT_DOUBLE_EQ(scenario.aircraft[0].heading_rad, field->heading_rad);
  // run.json reproduces the run: the resolved position and heading are written, no "start".
  const nlohmann::json written = scenario_to_json(scenario);
  EXPECT_FALSE(written["aircraft"][0].contains("start"));
  const Scenario again = parse_scenario_json(written, "");
  EXPECT_EQ(again.aircraft[1].position_m, scenario.aircraft[1].position_m);
  EXPECT_EQ(again.aircraft[1].heading_rad, scenario.aircraft[1].heading_rad);
}

TEST(OnOrbitStart, ExclusiveWithPositionAndHeading) {
  EXPECT_THAT(error_of(scenario_text(
                  "start = { on_orbit = true, polar_angle_deg = 0 }\nheading_rad = 1.0", kSecond)),
              AllOf(HasSubstr("aircraft[1].heading_rad = 1"), HasSubstr("not allowed with")));
  EXPECT_THAT(error_of(scenario_text("start = { on_orbit = false, polar_angle_deg = 0 }", kSecond)),
              HasSubstr("aircraft[1].start.on_orbit = false: must be true"));
  EXPECT_THAT(error_of(scenario_text("start = { on_orbit = true }", kSecond)),
              HasSubstr("aircraft[1].start.polar_angle_deg: required key is missing"));
  EXPECT_THAT(error_of(scenario_text("start = { on_orbit = true, polar_angle = 0 }", kSecond)),
              HasSubstr("did you mean \"polar_angle_deg\""));
}

TEST(MeteorologicalWind, FromTheNorthBlowsSouth) {
  const std::string text = scenario_text(kFirst, kSecond, "separation_deg = 90",
                                         "velocity_mps = [0, 0]", "speed_mps = 5\nfrom_deg = 0");
  const Scenario scenario = parse_scenario_toml(text, "user.toml");
  EXPECT_EQ(scenario.wind_velocity_mps, Eigen::Vector2d(0.0, -5.0));  // exact at 0°
  const auto wind_from = [&](const char* degrees) {
    return parse_scenario_toml(
               scenario_text(kFirst, kSecond, "separation_deg = 90", "velocity_mps = [0, 0]",
                             std::string("speed_mps = 5\nfrom_deg = ") + degrees),
               "user.toml")
        .wind_velocity_mps;
  };
  EXPECT_EQ(wind_from("270"), Eigen::Vector2d(5.0, 0.0));  // from the west: blows east
  EXPECT_EQ(wind_from("90"), Eigen::Vector2d(-5.0, 0.0));  // from the east: blows west
  EXPECT_EQ(wind_from("180"), Eigen::Vector2d(0.0, 5.0));  // from the south: blows north
  const Eigen::Vector2d north_east = wind_from("45");      // from the north-east
  EXPECT_NEAR(north_east.x(), -5.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(north_east.y(), -5.0 / std::sqrt(2.0), 1e-12);
  // run.json writes the resolved velocity.
  EXPECT_EQ(scenario_to_json(scenario)["wind"]["velocity_mps"], nlohmann::json::array({0.0, -5.0}));
}

TEST(MeteorologicalWind, BadForms) {
  const auto wind_error = [&](const char* wind) {
    return error_of(
        scenario_text(kFirst, kSecond, "separation_deg = 90", "velocity_mps = [0, 0]", wind));
  };
  EXPECT_THAT(wind_error("velocity_mps = [1, 0]\nspeed_mps = 5"), HasSubstr("not both"));
  EXPECT_THAT(wind_error("speed_mps = 5"), HasSubstr("wind.from_deg: required key is missing"));
  EXPECT_THAT(wind_error("speed_mps = -5\nfrom_deg = 0"), HasSubstr("wind.speed_mps = -5"));
  EXPECT_THAT(wind_error("speed_mps = 5\nfrom_deg = 400"), HasSubstr("wind.from_deg = 400"));
}

TEST(RangeWarnings, SayByHowMuchAndWhen) {
  Scenario scenario = parse_scenario_toml(scenario_text(kFirst, kSecond), "user.toml");
  scenario.time.steps = 50;
  Trajectory trajectory = simulate(scenario);
  // Inside by any amount is inside (comes_inside_standoff): a 0.3 m dip warns, exactly 300 m
  // does not. The ranges are set by hand so that the reference is the test's own numbers.
  trajectory.range_m.setConstant(300.0);
  EXPECT_TRUE(range_warnings(trajectory, 300.0).empty());
  trajectory.range_m(4, 0) = 299.7;  // aircraft 1 dips 0.3 m at k = 4
  trajectory.range_m(7, 1) = 290.0;  // aircraft 2 dips 10 m at k = 7
  const std::vector<std::string> warnings = range_warnings(trajectory, 300.0);
  ASSERT_EQ(warnings.size(), 2U);
  EXPECT_THAT(warnings[0], AllOf(HasSubstr("aircraft[1] came 0.3 m inside the minimum standoff "
                                           "300 m"),
                                 HasSubstr("min range 299.70 m at t = 4 s (k = 4)")));
  EXPECT_THAT(warnings[1], AllOf(HasSubstr("aircraft[2] came 10 m inside the minimum standoff "
                                           "300 m"),
                                 HasSubstr("min range 290.00 m at t = 7 s (k = 7)")));
  // A tolerance, when a caller asks for one, allows that much.
  EXPECT_EQ(range_warnings(trajectory, 300.0, 0.5).size(), 1U);
}

}  // namespace
}  // namespace standoff
