// Terrain through the closed loop (docs/terrain.md), on a ridge grid made here (no GDAL): the
// occluded epochs the trajectory records are those an independent line-of-sight count finds
// from the positions alone; the bound equals the sum of the measurement information of the
// epochs in view only (static target, no prior: J_K = Σ M_k), both the stored and the streamed
// run's; a target on the ground takes the ground's height; and the visibility counts partition
// the epochs.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "standoff/error.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

// A ridge of 250 m over a 600 m plain, along y at x = -1000 (a tent 500 m wide), on 10 m cells.
double ridge_m(double x, double) { return 600.0 + 250.0 * std::max(0.0, 1.0 - std::abs(x + 1000.0) / 250.0); }

Scenario ridge_scenario() {
  const int n = 801;
  const double cell = 10.0, x0 = -4000.0;
  std::vector<float> heights(static_cast<std::size_t>(n) * n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c)
      heights[static_cast<std::size_t>(r) * n + c] = static_cast<float>(ridge_m(x0 + c * cell, x0 + r * cell));
  Scenario scenario;
  scenario.time = {1.0, 300};
  scenario.target.velocity_mps = {0.0, 0.0};
  scenario.target.on_ground = true;
  scenario.site = Site{35.0, -117.0, 600.0};
  TerrainOptions terrain;
  terrain.elevation_file = "ridge (made by the test)";
  terrain.grid = std::make_shared<const ElevationGrid>(x0, x0, cell, n, n, std::move(heights));
  scenario.terrain = terrain;
  scenario.policy.name = "gvf";
  scenario.policy.standoff_m = 1500.0;
  scenario.estimation.target_model = TargetModel::static_position;
  for (const double angle : {2.6, 1.0}) {
    AircraftSpec spec;
    spec.altitude_m = 950.0;
    scenario.aircraft.push_back(spec);
    scenario.aircraft.back().position_m = scenario.on_orbit_start(spec, angle).position_m;
    scenario.aircraft.back().heading_rad = scenario.on_orbit_start(spec, angle).heading_rad;
  }
  return scenario;
}

TEST(Terrain, OccludedEpochsAndTheBoundFollowTheLineOfSight) {
  const Scenario scenario = ridge_scenario();
  const Trajectory trajectory = simulate(scenario);
  ASSERT_TRUE(trajectory.has_terrain());
  const ElevationGrid& grid = *scenario.elevation();
  int hidden = 0;
  Eigen::Matrix2d expected = Eigen::Matrix2d::Zero();
  for (int k = 0; k < trajectory.rows(); ++k) {
    // The target on the ground: the grid's height, 600 m at the origin.
    EXPECT_NEAR(trajectory.terrain_target_height_m(k), 600.0, 1e-3);
    for (int i = 0; i < trajectory.aircraft(); ++i) {
      const Eigen::Vector3d sensor(trajectory.x_m(k, i), trajectory.y_m(k, i), 950.0);
      const Eigen::Vector3d target(trajectory.target_x_m(k), trajectory.target_y_m(k), 600.0);
      const bool blocked = !grid.line_of_sight(sensor, target);
      EXPECT_EQ(trajectory.occluded(k, i), blocked) << k << " " << i;
      if (k == 0) continue;  // row 0 is not sensed
      hidden += blocked;
      if (!blocked) {
        SensingPose pose;
        const Eigen::Vector2d d = sensor.head<2>() - target.head<2>();
        pose.range_m = d.norm();
        pose.bearing_rad = std::atan2(d.y(), d.x());
        pose.height_m = 350.0;
        expected += measurement_information(scenario.sensor, pose);
      }
    }
  }
  // The ridge hides a part of each orbit, not all of it.
  EXPECT_GT(hidden, 40);
  EXPECT_LT(hidden, 2 * 300 - 40);
  const InformationHistory history = scenario_information(scenario, trajectory);
  const RunSummary summary = simulate_summary(scenario);
  const Eigen::Matrix2d stored = fisher_information(trajectory.sensing_geometry(), scenario.sensor,
                                                    scenario.information_options())
                                     .back();
  EXPECT_LT((stored - expected).norm(), 1e-9 * expected.norm());
  EXPECT_LT((summary.final_target_information - expected).norm(), 1e-9 * expected.norm());
  EXPECT_NEAR(history.rho_max_m(history.rho_max_m.size() - 1), summary.final_criteria.rho_max_m,
              1e-9 * summary.final_criteria.rho_max_m);
  const Visibility visibility = trajectory.visibility(scenario.sensor.limits);
  EXPECT_EQ(visibility.occluded_by_terrain.sum(), hidden);
  EXPECT_EQ(summary.visibility.occluded_by_terrain, visibility.occluded_by_terrain);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(visibility.in_view(i) + visibility.beyond_max_range(i) +
                  visibility.outside_field_of_regard(i) + visibility.occluded_by_terrain(i),
              visibility.epochs);
  }
  const std::vector<std::string> warnings = visibility_warnings(visibility, scenario.sensor.limits);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("to the terrain"), std::string::npos) << warnings[0];
}

TEST(Terrain, ATerrainFollowingAircraftFliesItsAltitudeAboveTheGround) {
  Scenario scenario = ridge_scenario();
  scenario.aircraft[0].altitude_reference = AltitudeReference::terrain;
  scenario.aircraft[0].altitude_m = 120.0;
  const Trajectory trajectory = simulate(scenario);
  for (int k = 0; k < trajectory.rows(); ++k) {
    EXPECT_NEAR(trajectory.terrain_aircraft_height_m(k, 0),
                120.0 + ridge_m(trajectory.x_m(k, 0), trajectory.y_m(k, 0)), 1e-3);
    EXPECT_EQ(trajectory.terrain_aircraft_height_m(k, 1), 950.0);
    EXPECT_NEAR(trajectory.height_m(k, 0), trajectory.terrain_aircraft_height_m(k, 0) - 600.0, 1e-3);
  }
}

TEST(Terrain, TerrainNeedsASiteAndALoadedGrid) {
  Scenario scenario = ridge_scenario();
  scenario.site.reset();
  EXPECT_THROW(scenario.validate(), InputError);
  scenario = ridge_scenario();
  scenario.terrain->grid.reset();
  EXPECT_THROW(Simulation run(scenario), InputError);
  scenario = ridge_scenario();
  scenario.terrain.reset();
  EXPECT_THROW(scenario.validate(), InputError);  // on_ground without terrain
}

}  // namespace
}  // namespace standoff
