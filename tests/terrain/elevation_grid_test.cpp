// The elevation grid against closed forms: bilinear heights reproduce a plane exactly; the line
// of sight over a ridge, into a valley and past a cone agrees with the analytic answer wherever
// the answer is clear by more than the march's resolution; and the block-skip structure never
// changes an answer (against a brute-force march over the same samples).
#include "standoff/terrain/elevation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "standoff/error.hpp"

namespace standoff {
namespace {

// A grid of `n` × `n` nodes at `cell` m from (x0, y0) with heights f(x, y).
ElevationGrid grid_of(const std::function<double(double, double)>& f, double x0, double y0,
                      double cell, int n) {
  std::vector<float> heights(static_cast<std::size_t>(n) * n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c)
      heights[static_cast<std::size_t>(r) * n + c] = static_cast<float>(f(x0 + c * cell, y0 + r * cell));
  return ElevationGrid(x0, y0, cell, n, n, std::move(heights));
}

// The segment's height at fraction t as the header defines it (curvature included).
double line_height(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t) {
  const double d = (b - a).head<2>().norm();
  return a.z() + t * (b.z() - a.z()) - t * (1.0 - t) * d * d / (2.0 * mean_earth_radius_m);
}

TEST(ElevationGrid, BilinearHeightsReproduceAPlaneAndAreNanOutside) {
  const auto plane = [](double x, double y) { return 120.0 + 0.25 * x - 0.125 * y; };
  const ElevationGrid grid = grid_of(plane, -500.0, -300.0, 10.0, 101);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> x(-500.0, 500.0), y(-300.0, 700.0);
  for (int n = 0; n < 1000; ++n) {
    const double px = x(random), py = y(random);
    // float storage: heights of a few hundred metres carry 3e-5 m of rounding.
    EXPECT_NEAR(grid.height_m(px, py), plane(px, py), 1e-4);
  }
  EXPECT_TRUE(std::isnan(grid.height_m(-500.1, 0.0)));
  EXPECT_TRUE(std::isnan(grid.height_m(0.0, 700.1)));
  EXPECT_DOUBLE_EQ(grid.area().x_max_m, 500.0);
}

TEST(ElevationGrid, RefusesABrokenGrid) {
  EXPECT_THROW(ElevationGrid(0, 0, 0.0, 2, 2, std::vector<float>(4, 0.0f)), InputError);
  EXPECT_THROW(ElevationGrid(0, 0, 1.0, 1, 2, std::vector<float>(2, 0.0f)), InputError);
  EXPECT_THROW(ElevationGrid(0, 0, 1.0, 2, 2, std::vector<float>(3, 0.0f)), InputError);
  EXPECT_THROW(ElevationGrid(0, 0, 1.0, 2, 2, std::vector<float>{0.0f, NAN, 0.0f, 0.0f}),
               InputError);
}

// A ridge of 300 m along y at x = 1000 (a tent 400 m wide), nodes on its breakpoints, so the
// bilinear surface is the tent exactly. A segment from west of it to east of it is blocked
// exactly when its height where it crosses x = 1000 is below 300 m.
TEST(ElevationGrid, ARidgeBlocksExactlyTheLinesBelowItsCrest) {
  const auto ridge = [](double x, double) { return 300.0 * std::max(0.0, 1.0 - std::abs(x - 1000.0) / 200.0); };
  const double cell = 10.0;
  const ElevationGrid grid = grid_of(ridge, 0.0, -1000.0, cell, 301);
  // The two hand cases: 500 m → 250 m at the crest (blocked), 700 m → 350 m (clear).
  EXPECT_FALSE(grid.line_of_sight({0.0, 0.0, 500.0}, {2000.0, 0.0, 0.0}));
  EXPECT_TRUE(grid.line_of_sight({0.0, 0.0, 700.0}, {2000.0, 0.0, 0.0}));
  std::mt19937 random(11);
  std::uniform_real_distribution<double> west(0.0, 700.0), east(1300.0, 3000.0), y(-900.0, 1900.0),
      z(0.0, 900.0);
  int checked = 0, blocked = 0;
  for (int n = 0; n < 5000; ++n) {
    const Eigen::Vector3d a(west(random), y(random), z(random));
    const Eigen::Vector3d b(east(random), y(random), 0.0);
    const double t = (1000.0 - a.x()) / (b.x() - a.x());
    const double margin = line_height(a, b, t) - 300.0;
    // The march samples every half cell along the segment: it may pass the crest by up to a
    // quarter cell horizontally, where the tent is 1.5 m/m × cell/4 lower, plus float rounding.
    const double step = 0.5 * cell * (b - a).head<2>().norm() / std::abs(b.x() - a.x());
    if (std::abs(margin) <= 1.5 * step + 1e-3) continue;
    ++checked;
    blocked += margin < 0.0;
    EXPECT_EQ(grid.line_of_sight(a, b), margin > 0.0) << a.transpose() << " -> " << b.transpose();
  }
  EXPECT_GT(checked, 4000);
  EXPECT_GT(blocked, 1000);
  EXPECT_LT(blocked, checked - 1000);
}

// A V-shaped valley h = 2|x|: a target on its floor at x = 0 is seen from (x_s, z_s) exactly when
// z_s / |x_s| > 2, the slope of the valley's side (the line then stays above the side).
TEST(ElevationGrid, AValleyHidesItsFloorFromBelowTheSlopeOfItsSides) {
  const ElevationGrid grid = grid_of([](double x, double) { return 2.0 * std::abs(x); }, -2000.0,
                                     -2000.0, 20.0, 201);
  for (const double x_s : {-1500.0, -800.0, 600.0, 1500.0}) {
    const double side = 2.0 * std::abs(x_s);
    EXPECT_TRUE(grid.line_of_sight({x_s, 100.0, side * 1.05 + 20.0}, {0.0, 0.0, 0.0})) << x_s;
    EXPECT_FALSE(grid.line_of_sight({x_s, 100.0, side * 0.9}, {0.0, 0.0, 0.0})) << x_s;
  }
}

// A cone of 500 m with radius 1000 m: lines past it are blocked where, by a dense independent
// sampling of the analytic cone, they pass below its surface by more than the march resolves.
TEST(ElevationGrid, AConeBlocksTheLinesThatPassThroughIt) {
  const auto cone = [](double x, double y) {
    return std::max(0.0, 500.0 * (1.0 - std::hypot(x, y) / 1000.0));
  };
  const double cell = 10.0;
  const ElevationGrid grid = grid_of(cone, -3000.0, -3000.0, cell, 601);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> angle(0.0, 2 * M_PI), radius(1200.0, 2900.0),
      z(0.0, 2500.0), offset(-1.5, 1.5);
  int checked = 0, blocked = 0;
  for (int n = 0; n < 3000; ++n) {
    const double a_angle = angle(random);
    const double b_angle = a_angle + M_PI + offset(random);
    const double ra = radius(random), rb = radius(random);
    const Eigen::Vector3d a(ra * std::cos(a_angle), ra * std::sin(a_angle), z(random));
    // The target on a 30 m mast over the flat ground, so that a clear line is clear by more
    // than the margin near its ends too.
    const Eigen::Vector3d b(rb * std::cos(b_angle), rb * std::sin(b_angle), 30.0);
    double worst = -INFINITY;
    for (int j = 1; j < 20000; ++j) {
      const double t = j / 20000.0;
      const Eigen::Vector2d p = a.head<2>() + t * (b - a).head<2>();
      worst = std::max(worst, cone(p.x(), p.y()) - line_height(a, b, t));
    }
    // The cone's slope is 0.5; the bilinear surface differs from the cone by < 1 m near its apex.
    if (std::abs(worst) < 0.5 * 0.5 * cell + 1.5) continue;
    ++checked;
    blocked += worst > 0.0;
    EXPECT_EQ(grid.line_of_sight(a, b), worst < 0.0);
  }
  EXPECT_GT(checked, 2500);
  EXPECT_GT(blocked, 300);
  EXPECT_LT(blocked, checked - 300);
}

// The skip structure is conservative: on rough terrain the answers equal a brute-force march
// over the same samples.
TEST(ElevationGrid, BlockSkippingNeverChangesAnAnswer) {
  const auto rough = [](double x, double y) {
    return 200.0 + 150.0 * std::sin(x / 700.0) * std::cos(y / 500.0) + 40.0 * std::sin(x / 90.0 + y / 130.0);
  };
  const double cell = 30.0;
  const ElevationGrid grid = grid_of(rough, 0.0, 0.0, cell, 400);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> xy(0.0, 399.0 * cell), z(0.0, 600.0);
  int disagreements = 0, blocked = 0;
  for (int n = 0; n < 3000; ++n) {
    const Eigen::Vector3d a(xy(random), xy(random), z(random));
    const Eigen::Vector3d b(xy(random), xy(random), 0.5 * z(random));
    const double length = (b - a).head<2>().norm();
    const int samples = static_cast<int>(std::ceil(length / (0.5 * cell)));
    bool clear = true;
    for (int j = 2; j < samples - 2 && samples >= 2; ++j) {
      const double t = j * (1.0 / samples);
      const Eigen::Vector2d p = a.head<2>() + t * (b - a).head<2>();
      if (grid.height_m(p.x(), p.y()) > line_height(a, b, t)) clear = false;
    }
    blocked += !clear;
    disagreements += grid.line_of_sight(a, b) != clear;
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(blocked, 300);
}

}  // namespace
}  // namespace standoff
