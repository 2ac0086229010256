// The line of sight over terrain (terrain/elevation.hpp): time per aircraft-epoch on a grid of an
// SRTM tile's size (3601 × 3601 nodes at 30 m, synthetic hills up to ~700 m), for sensors
// 2–8 km from a target on the ground at heights that see it most of the time (the common
// case: the block maxima skip most of the segment) and for grazing lines a few tens of metres
// over the hills (the march tests nearly every sample). The budget: ≤ 2 µs. And the
// closed loop with terrain: the Fig. 3 scenario with every line of sight tested.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "standoff/paper/artifacts.hpp"
#include "standoff/simulation.hpp"
#include "standoff/terrain/elevation.hpp"

namespace {

constexpr int kNodes = 3601;
constexpr double kCellM = 30.0;

double hills_m(double x, double y) {
  return 350.0 + 200.0 * std::sin(x / 3100.0) * std::cos(y / 2300.0) +
         80.0 * std::sin(x / 610.0 + y / 870.0) + 30.0 * std::cos(x / 170.0 - y / 230.0);
}

const standoff::ElevationGrid& tile() {
  static const standoff::ElevationGrid grid = [] {
    std::vector<float> heights(static_cast<std::size_t>(kNodes) * kNodes);
    for (int r = 0; r < kNodes; ++r)
      for (int c = 0; c < kNodes; ++c)
        heights[static_cast<std::size_t>(r) * kNodes + c] =
            static_cast<float>(hills_m(c * kCellM, r * kCellM));
    return standoff::ElevationGrid(0.0, 0.0, kCellM, kNodes, kNodes, std::move(heights));
  }();
  return grid;
}

struct Segment {
  Eigen::Vector3d sensor, target;
};

std::vector<Segment> segments(double clearance_min_m, double clearance_max_m) {
  const standoff::ElevationGrid& grid = tile();
  std::mt19937 random(1);
  std::uniform_real_distribution<double> where(20000.0, 88000.0), angle(0.0, 2 * M_PI),
      distance(2000.0, 8000.0), clearance(clearance_min_m, clearance_max_m);
  std::vector<Segment> list;
  for (int n = 0; n < 4096; ++n) {
    const Eigen::Vector2d target(where(random), where(random));
    const double a = angle(random), d = distance(random);
    const Eigen::Vector2d sensor = target + d * Eigen::Vector2d(std::cos(a), std::sin(a));
    list.push_back({{sensor.x(), sensor.y(), grid.height_m(sensor.x(), sensor.y()) + clearance(random)},
                    {target.x(), target.y(), grid.height_m(target.x(), target.y())}});
  }
  return list;
}

void line_of_sight(benchmark::State& state, double clearance_min_m, double clearance_max_m) {
  const standoff::ElevationGrid& grid = tile();
  const std::vector<Segment> list = segments(clearance_min_m, clearance_max_m);
  std::size_t n = 0, visible = 0;
  for (auto _ : state) {
    const Segment& segment = list[n++ % list.size()];
    const bool clear = grid.line_of_sight(segment.sensor, segment.target);
    visible += clear;
    benchmark::DoNotOptimize(clear);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.counters["visible_fraction"] = double(visible) / double(std::max<std::size_t>(n, 1));
}

// Sensors 300–1500 m above their ground (a UAS at altitude over hills).
void BM_LineOfSightAltitude(benchmark::State& state) { line_of_sight(state, 300.0, 1500.0); }
// Sensors 20–120 m above their ground (terrain following, grazing lines).
void BM_LineOfSightGrazing(benchmark::State& state) { line_of_sight(state, 20.0, 120.0); }

// The Fig. 3 scenario (two aircraft, 450 steps, gvf) over the tile, the target on the ground.
void BM_SimulateGvfTerrain(benchmark::State& state) {
  standoff::Scenario scenario = standoff::paper::fig3_scenario("gvf");
  scenario.site = standoff::Site{35.0, -117.0, 0.0};
  scenario.target.position_m += Eigen::Vector2d(54000.0, 54000.0);
  for (standoff::AircraftSpec& spec : scenario.aircraft) {
    spec.position_m += Eigen::Vector2d(54000.0, 54000.0);
    spec.altitude_m = 900.0;
  }
  scenario.target.on_ground = true;
  standoff::TerrainOptions terrain;
  terrain.elevation_file = "synthetic";
  terrain.grid = std::shared_ptr<const standoff::ElevationGrid>(&tile(), [](const auto*) {});
  scenario.terrain = terrain;
  for (auto _ : state) {
    standoff::Trajectory trajectory = standoff::simulate(scenario);
    benchmark::DoNotOptimize(trajectory.x_m.data());
  }
  state.SetItemsProcessed(state.iterations() * scenario.time.steps *
                          static_cast<std::int64_t>(scenario.aircraft.size()));
}

BENCHMARK(BM_LineOfSightAltitude);
BENCHMARK(BM_LineOfSightGrazing);
BENCHMARK(BM_SimulateGvfTerrain)->Unit(benchmark::kMillisecond);

}  // namespace
