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
constexpr int kBlock = 16;  // cells per side of a block of the skip structure
}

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
  // Block maxima over the cells of each block (its nodes and the far edge's), then dilated by
  // one block in every direction.
  const int cells_x = columns_ - 1, cells_y = rows_ - 1;
  block_columns_ = (cells_x + kBlock - 1) / kBlock;
  block_rows_ = (cells_y + kBlock - 1) / kBlock;
  std::vector<float> block(static_cast<std::size_t>(block_columns_) * block_rows_,
                           -std::numeric_limits<float>::infinity());
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < columns_; ++c) {
      const float h = heights_m_[static_cast<std::size_t>(r) * columns_ + c];
      // A node on a block boundary belongs to the cells of both blocks.
      for (int br = std::max(0, (r - 1) / kBlock); br <= std::min(block_rows_ - 1, r / kBlock); ++br) {
        for (int bc = std::max(0, (c - 1) / kBlock); bc <= std::min(block_columns_ - 1, c / kBlock);
             ++bc) {
          float& top = block[static_cast<std::size_t>(br) * block_columns_ + bc];
          top = std::max(top, h);
        }
      }
    }
  }
  dilated_block_max_m_.assign(block.size(), -std::numeric_limits<float>::infinity());
  for (int br = 0; br < block_rows_; ++br) {
    for (int bc = 0; bc < block_columns_; ++bc) {
      float top = -std::numeric_limits<float>::infinity();
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const int r = br + dr, c = bc + dc;
          if (r < 0 || c < 0 || r >= block_rows_ || c >= block_columns_) continue;
          top = std::max(top, block[static_cast<std::size_t>(r) * block_columns_ + c]);
        }
      }
      dilated_block_max_m_[static_cast<std::size_t>(br) * block_columns_ + bc] = top;
    }
  }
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

double ElevationGrid::block_max(double x_m, double y_m) const {
  const int bc = std::clamp(static_cast<int>((x_m - x0_m_) / (cell_m_ * kBlock)), 0,
                            block_columns_ - 1);
  const int br = std::clamp(static_cast<int>((y_m - y0_m_) / (cell_m_ * kBlock)), 0,
                            block_rows_ - 1);
  return dilated_block_max_m_[static_cast<std::size_t>(br) * block_columns_ + bc];
}

bool ElevationGrid::line_of_sight(const Eigen::Vector3d& sensor_m,
                                  const Eigen::Vector3d& target_m) const {
  const Eigen::Vector2d start = sensor_m.head<2>();
  const Eigen::Vector2d delta = target_m.head<2>() - start;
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
  const double block_side_m = cell_m_ * kBlock;
  // Samples per block side: from a point in a block, the next `jump` samples stay within one
  // block side of it, so under the dilated maximum of its block.
  const int jump = std::max(1, static_cast<int>(block_side_m / (length_m * dt)));
  int j = first;
  while (j < last) {
    const double t = j * dt;
    const double x = start.x() + t * delta.x(), y = start.y() + t * delta.y();
    const int end = std::min(last, j + jump);
    const double t_end = end * dt;
    // The segment over [t, t_end] lies above min of its ends less the largest curvature drop.
    const double low_m = std::min(sensor_m.z() + t * rise_m, sensor_m.z() + t_end * rise_m) -
                         0.25 * bulge_m;
    if (low_m > block_max(x, y)) {
      j = end;
      continue;
    }
    for (; j < end; ++j) {
      const double s = j * dt;
      const double line_m = sensor_m.z() + s * rise_m - s * (1.0 - s) * bulge_m;
      const double ground_m = height_m(start.x() + s * delta.x(), start.y() + s * delta.y());
      if (ground_m > line_m) return false;
    }
  }
  return true;
}

}  // namespace standoff
