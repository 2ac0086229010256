#pragma once
// Terrain ([terrain], docs/terrain.md): an elevation grid in the site's local frame, its
// bilinear heights and the line-of-sight test of the sensor to the target.
//
// The grid is loaded once, at scenario-read time, from any raster GDAL reads (load_elevation(),
// which resamples it onto a regular east-north grid over the area the run needs): every query of
// the run is then a bilinear lookup with no coordinate transformation, which is what keeps the
// line of sight within its budget (≤ 2 µs per aircraft and epoch; bench/terrain_bench.cpp).
// Heights are in the raster's vertical reference, which standoff takes to be the site's: no
// geoid model is applied (docs/scenario-files.md, [site]).
#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "standoff/geodesy/site.hpp"

namespace standoff {

// An axis-aligned rectangle of the local frame, metres.
struct LocalArea {
  double x_min_m = 0.0, x_max_m = 0.0, y_min_m = 0.0, y_max_m = 0.0;
  bool contains(double x_m, double y_m) const {
    return x_m >= x_min_m && x_m <= x_max_m && y_m >= y_min_m && y_max_m >= y_m;
  }
};

// Heights on a regular grid of the local frame: node (c, r) at x = x0 + c·cell, y = y0 + r·cell,
// row-major from the south-west corner.
class ElevationGrid {
 public:
  // InputError unless columns, rows >= 2, cell_m finite > 0, heights has columns·rows finite
  // entries.
  ElevationGrid(double x0_m, double y0_m, double cell_m, int columns, int rows,
                std::vector<float> heights_m);

  double cell_m() const { return cell_m_; }
  int columns() const { return columns_; }
  int rows() const { return rows_; }
  // The rectangle the grid covers (its outer nodes).
  LocalArea area() const;
  bool contains(double x_m, double y_m) const;
  // Bilinear height at (x, y); NaN outside area().
  double height_m(double x_m, double y_m) const;
  // Whether the straight segment from `sensor` to `target` (x, y, height) clears the terrain:
  // a ray march at half a cell, each sample's
  // bilinear height against the segment's, the segment lowered by Earth's curvature
  // t(1 − t) D² / (2 R) between its ends (0.5 m at the middle of a 5 km line). The samples within
  // one cell of either end are not tested: a target on the ground lies in its own cell's surface
  // (and a terrain-following sensor in its own), where the bilinear surface may bulge over the
  // chord. Both ends must lie in area() (the caller checks; outside, the result is unspecified).
  // Blocks of 16 × 16 and of 4 × 4 cells with their highest node skip the parts of the segment
  // that pass over all the terrain near them.
  bool line_of_sight(const Eigen::Vector3d& sensor_m, const Eigen::Vector3d& target_m) const;

 private:
  double node(int column, int row) const {
    return heights_m_[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) +
                      static_cast<std::size_t>(column)];
  }
  double block_max(double x_m, double y_m) const;
  double x0_m_, y0_m_, cell_m_;
  int columns_, rows_;
  std::vector<float> heights_m_;
  // Per block of 16 × 16, then of 4 × 4 cells: the highest node of the block and its 8 neighbours
  // (so that any point within one block side of a point of the block lies under it).
  int block_columns_ = 0, block_rows_ = 0;
  std::vector<float> dilated_block_max_m_;
  double highest_m_ = 0.0;
};

// The mean Earth radius the line of sight's curvature term uses (IUGG R₁), m.
inline constexpr double mean_earth_radius_m = 6371008.8;

// The [terrain] section of a scenario file.
struct TerrainOptions {
  std::string elevation_file;   // as the file gave it (relative to the scenario file's folder)
  std::filesystem::path path;   // resolved
  std::shared_ptr<const ElevationGrid> grid;  // loaded by load_elevation()
};

// Reads `path` with GDAL and resamples it (bilinear in the raster's pixels) onto an east-north
// grid of the site's frame covering `needed`, at the raster's own resolution near the site. A
// local point (x, y) is the geodetic position whose east and north at the site's height are x, y
// (geodesy/site.hpp, geodetic_of_local()). InputError naming "terrain.elevation_file" when the file is missing or
// GDAL cannot read it, has no coordinate reference system or one GDAL cannot transform to
// WGS-84, has no elevation at a node of the area (outside the raster, or a no-data value), or
// the area would need more than 4096² nodes. Built without GDAL (the web explorer): NotYetError.
ElevationGrid load_elevation(const std::filesystem::path& path, const LocalFrame& frame,
                             const LocalArea& needed);

}  // namespace standoff
