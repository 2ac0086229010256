// The elevation grid: bilinear heights and the line of sight (terrain/elevation.hpp). GDAL's
// part, load_elevation(), is gdal_loader.cpp (outside the folders the web explorer compiles).
#include "standoff/terrain/elevation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "standoff/error.hpp"

namespace standoff {

namespace {

constexpr int kCoarse = 16, kFine = 4;  // cells a side of the two levels of blocks

int blocks_along(int nodes, int cells) { return (nodes - 1 + cells - 1) / cells; }

// Block maxima over the cells of each block (their nodes, the far edges' included), then
// dilated by one block in every direction; row-major.
std::vector<float> block_maxima(const std::vector<float>& heights, int columns, int rows,
                                int cells) {
  const int block_columns = blocks_along(columns, cells), block_rows = blocks_along(rows, cells);
  std::vector<float> block(static_cast<std::size_t>(block_columns) * block_rows,
                           -std::numeric_limits<float>::infinity());
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      const float h = heights[static_cast<std::size_t>(r) * columns + c];
      // A node on a block boundary belongs to the cells of both blocks.
      for (int br = std::max(0, (r - 1) / cells); br <= std::min(block_rows - 1, r / cells); ++br) {
        for (int bc = std::max(0, (c - 1) / cells); bc <= std::min(block_columns - 1, c / cells);
             ++bc) {
          float& top = block[static_cast<std::size_t>(br) * block_columns + bc];
          top = std::max(top, h);
        }
      }
    }
  }
  std::vector<float> dilated(block.size(), -std::numeric_limits<float>::infinity());
  for (int br = 0; br < block_rows; ++br) {
    for (int bc = 0; bc < block_columns; ++bc) {
      float top = -std::numeric_limits<float>::infinity();
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const int r = br + dr, c = bc + dc;
          if (r < 0 || c < 0 || r >= block_rows || c >= block_columns) continue;
          top = std::max(top, block[static_cast<std::size_t>(r) * block_columns + c]);
        }
      }
      dilated[static_cast<std::size_t>(br) * block_columns + bc] = top;
    }
  }
  return dilated;
}

// The dilated maximum of the block holding grid coordinates (u, v) (cells from the origin).
double block_lookup(const float* maxima, int block_columns, int block_rows, int cells, double u,
                    double v) {
  const int bc = std::clamp(static_cast<int>(u / cells), 0, block_columns - 1);
  const int br = std::clamp(static_cast<int>(v / cells), 0, block_rows - 1);
  return maxima[static_cast<std::size_t>(br) * block_columns + bc];
}

}  // namespace

ElevationGrid::ElevationGrid(double x0_m, double y0_m, double cell_m, int columns, int rows,
                             std::vector<float> heights_m)
    : x0_m_(x0_m),
      y0_m_(y0_m),
      cell_m_(cell_m),
      columns_(columns),
      rows_(rows),
      heights_m_(std::move(heights_m)) {
  if (!(std::isfinite(cell_m) && cell_m > 0.0)) {
    throw InputError("terrain.cell_m", format_value(cell_m), "must be finite and > 0");
  }
  if (columns < 2 || rows < 2) {
    throw InputError("terrain.grid", fmt::format("{} x {}", columns, rows),
                     "must have at least 2 x 2 nodes");
  }
  if (heights_m_.size() != static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows)) {
    throw InputError("terrain.heights_m", std::to_string(heights_m_.size()),
                     fmt::format("must have columns x rows = {} entries",
                                 static_cast<std::size_t>(columns) * rows));
  }
  if (!(std::isfinite(x0_m) && std::isfinite(y0_m))) {
    throw InputError("terrain.origin_m", fmt::format("[{}, {}]", x0_m, y0_m), "must be finite");
  }
  highest_m_ = -std::numeric_limits<double>::infinity();
  for (const float h : heights_m_) {
    if (!std::isfinite(h)) {
      throw InputError("terrain.heights_m", "a non-finite height", "every node needs a height");
    }
    highest_m_ = std::max(highest_m_, double(h));
  }
  // The two levels of block maxima, stored one after the other.
  std::vector<float> coarse = block_maxima(heights_m_, columns_, rows_, kCoarse);
  const std::vector<float> fine = block_maxima(heights_m_, columns_, rows_, kFine);
  block_columns_ = blocks_along(columns_, kCoarse);
  block_rows_ = blocks_along(rows_, kCoarse);
  coarse.insert(coarse.end(), fine.begin(), fine.end());
  dilated_block_max_m_ = std::move(coarse);
}

double ElevationGrid::block_max(double x_m, double y_m) const {
  return block_lookup(dilated_block_max_m_.data(), block_columns_, block_rows_, kCoarse,
                      (x_m - x0_m_) / cell_m_, (y_m - y0_m_) / cell_m_);
}

LocalArea ElevationGrid::area() const {
  return {x0_m_, x0_m_ + cell_m_ * (columns_ - 1), y0_m_, y0_m_ + cell_m_ * (rows_ - 1)};
}

bool ElevationGrid::contains(double x_m, double y_m) const { return area().contains(x_m, y_m); }

double ElevationGrid::height_m(double x_m, double y_m) const {
  const double u = (x_m - x0_m_) / cell_m_, v = (y_m - y0_m_) / cell_m_;
  if (!(u >= 0.0 && v >= 0.0 && u <= columns_ - 1 && v <= rows_ - 1)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const int c = std::min(static_cast<int>(u), columns_ - 2);
  const int r = std::min(static_cast<int>(v), rows_ - 2);
  const double fu = u - c, fv = v - r;
  const double south = node(c, r) + fu * (node(c + 1, r) - node(c, r));
  const double north = node(c, r + 1) + fu * (node(c + 1, r + 1) - node(c, r + 1));
  return south + fv * (north - south);
}

bool ElevationGrid::line_of_sight(const Eigen::Vector3d& sensor_m,
                                  const Eigen::Vector3d& target_m) const {
  const Eigen::Vector2d delta = target_m.head<2>() - sensor_m.head<2>();
  const double length_m = delta.norm();
  const double rise_m = target_m.z() - sensor_m.z();
  // The segment's height at fraction t, lowered by the curvature of the Earth.
  const double bulge_m = length_m * length_m / (2.0 * mean_earth_radius_m);
  const double lowest_end_m = std::min(sensor_m.z(), target_m.z()) - 0.25 * bulge_m;
  if (lowest_end_m > highest_m_) return true;  // above every node of the grid
  const double step_m = 0.5 * cell_m_;
  const int samples = static_cast<int>(std::ceil(length_m / step_m));
  if (samples < 2) return true;
  const double dt = 1.0 / samples;
  // Samples within one cell of either end are not tested (see the header).
  const int skip = static_cast<int>(std::ceil(cell_m_ / step_m));
  const int first = skip, last = samples - skip;
  // In grid coordinates (cells from the origin): sample j at (u0 + j du, v0 + j dv).
  const double u0 = (sensor_m.x() - x0_m_) / cell_m_, v0 = (sensor_m.y() - y0_m_) / cell_m_;
  const double du = delta.x() / cell_m_ * dt, dv = delta.y() / cell_m_ * dt;
  const double z0 = sensor_m.z(), dz = rise_m * dt;
  const double sample_cells = std::max(std::hypot(du, dv), 1e-300);
  // From a point of a block, the next `jump` samples stay within one block side of it, so under
  // the dilated maximum of its block.
  const int coarse_jump = std::max(1, static_cast<int>(kCoarse / sample_cells));
  const int fine_jump = std::max(1, static_cast<int>(kFine / sample_cells));
  const float* coarse = dilated_block_max_m_.data();
  const float* fine = coarse + static_cast<std::size_t>(block_columns_) * block_rows_;
  const int fine_columns = blocks_along(columns_, kFine), fine_rows = blocks_along(rows_, kFine);
  const double margin_m = 0.25 * bulge_m;  // the largest curvature drop of any stretch
  const int last_column = columns_ - 2, last_row = rows_ - 2;
  int j = first;
  while (j < last) {
    const double u = u0 + j * du, v = v0 + j * dv;
    const double z = z0 + j * dz;
    const int coarse_end = std::min(last, j + coarse_jump);
    if (std::min(z, z0 + coarse_end * dz) - margin_m >
        block_lookup(coarse, block_columns_, block_rows_, kCoarse, u, v)) {
      j = coarse_end;
      continue;
    }
    const int fine_end = std::min(last, j + fine_jump);
    if (std::min(z, z0 + fine_end * dz) - margin_m >
        block_lookup(fine, fine_columns, fine_rows, kFine, u, v)) {
      j = fine_end;
      continue;
    }
    for (; j < fine_end; ++j) {
      const double s = j * dt;
      const double line_m = z0 + j * dz - s * (1.0 - s) * bulge_m;
      const double su = u0 + j * du, sv = v0 + j * dv;
      const int c = std::clamp(static_cast<int>(su), 0, last_column);
      const int r = std::clamp(static_cast<int>(sv), 0, last_row);
      const double fu = su - c, fv = sv - r;
      const float* south = &heights_m_[static_cast<std::size_t>(r) * columns_ + c];
      const float* north = south + columns_;
      const double low = south[0] + fu * (south[1] - south[0]);
      const double high = north[0] + fu * (north[1] - north[0]);
      if (low + fv * (high - low) > line_m) return false;
    }
  }
  return true;
}

}  // namespace standoff
