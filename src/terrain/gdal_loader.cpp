// load_elevation(): any raster GDAL reads, resampled onto an east-north grid of the site's frame
// (terrain/elevation.hpp). The one file of the library that includes GDAL; the web explorer
// compiles web/src/terrain_unavailable.cpp in its place.
#include <cpl_conv.h>
#include <cpl_error.h>
#include <fmt/format.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "standoff/error.hpp"
#include "standoff/terrain/elevation.hpp"

namespace standoff {

namespace {

constexpr const char* kField = "terrain.elevation_file";
constexpr int kMaxNodesPerSide = 4096;

// GDAL's last error message, one line, or `fallback` when it has none.
std::string gdal_message(std::string_view fallback) {
  std::string message = CPLGetLastErrorMsg();
  std::replace(message.begin(), message.end(), '\n', ' ');
  return message.empty() ? std::string(fallback) : message;
}

// GDAL prints its errors on stderr by default; standoff reports them in its own located message.
struct QuietErrors {
  QuietErrors() {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~QuietErrors() { CPLPopErrorHandler(); }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;
};

struct DatasetCloser {
  void operator()(void* dataset) const { GDALClose(dataset); }
};
struct SrsDeleter {
  void operator()(void* srs) const { OSRDestroySpatialReference(srs); }
};
struct TransformDeleter {
  void operator()(void* transform) const { OCTDestroyCoordinateTransformation(transform); }
};

}  // namespace

ElevationGrid load_elevation(const std::filesystem::path& path, const LocalFrame& frame,
                             const LocalArea& needed) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  const QuietErrors quiet;
  const std::string name = path.string();
  std::error_code error;
  if (!std::filesystem::exists(path, error)) {
    throw InputError(kField, name, "does not exist (give the path of an elevation raster, "
                                   "relative to the scenario file's folder)");
  }
  std::unique_ptr<void, DatasetCloser> dataset(GDALOpen(name.c_str(), GA_ReadOnly));
  if (!dataset) {
    throw InputError(kField, name,
                     fmt::format("GDAL cannot read it as a raster ({})",
                                 gdal_message("not a raster format GDAL knows")));
  }
  if (GDALGetRasterCount(dataset.get()) < 1) {
    throw InputError(kField, name, "has no raster band (an elevation raster has one)");
  }
  std::array<double, 6> geo{};
  if (GDALGetGeoTransform(dataset.get(), geo.data()) != CE_None) {
    throw InputError(kField, name, "has no georeferencing (no geotransform)");
  }
  std::array<double, 6> inverse{};
  if (!GDALInvGeoTransform(geo.data(), inverse.data())) {
    throw InputError(kField, name, "has a geotransform that cannot be inverted");
  }
  OGRSpatialReferenceH raster_srs = GDALGetSpatialRef(dataset.get());
  if (raster_srs == nullptr) {
    throw InputError(kField, name, "has no coordinate reference system");
  }
  std::unique_ptr<void, SrsDeleter> raster_crs(OSRClone(raster_srs));
  OSRSetAxisMappingStrategy(raster_crs.get(), OAMS_TRADITIONAL_GIS_ORDER);
  std::unique_ptr<void, SrsDeleter> wgs84(OSRNewSpatialReference(nullptr));
  OSRImportFromEPSG(wgs84.get(), 4326);
  OSRSetAxisMappingStrategy(wgs84.get(), OAMS_TRADITIONAL_GIS_ORDER);  // longitude, latitude
  std::unique_ptr<void, TransformDeleter> to_raster(
      OCTNewCoordinateTransformation(wgs84.get(), raster_crs.get()));
  if (!to_raster) {
    const char* crs_name = OSRGetName(raster_crs.get());
    throw InputError(kField, name,
                     fmt::format("has a coordinate reference system GDAL cannot transform WGS-84 "
                                 "latitude and longitude to ({}: {})",
                                 crs_name != nullptr ? crs_name : "unnamed",
                                 gdal_message("no transformation")));
  }
  const int width = GDALGetRasterXSize(dataset.get());
  const int height = GDALGetRasterYSize(dataset.get());
  GDALRasterBandH band = GDALGetRasterBand(dataset.get(), 1);

  // Raster coordinates of geodetic (lon, lat) points, in place; false where GDAL fails.
  const auto project = [&](std::vector<double>& x, std::vector<double>& y) {
    std::vector<int> ok(x.size(), 0);
    OCTTransformEx(to_raster.get(), static_cast<int>(x.size()), x.data(), y.data(), nullptr,
                   ok.data());
    return ok;
  };
  // The pixel size near the site, in metres of the local frame: the local positions of the
  // geodetic points one pixel apart in the raster's two directions, through the inverse
  // transformation.
  std::unique_ptr<void, TransformDeleter> to_wgs84(
      OCTNewCoordinateTransformation(raster_crs.get(), wgs84.get()));
  double cell_m = 0.0;
  {
    const Site& site = frame.site();
    std::vector<double> x{site.longitude_deg}, y{site.latitude_deg};
    if (!to_wgs84 || !project(x, y)[0]) {
      throw InputError(kField, name,
                       fmt::format("GDAL cannot transform the site (latitude {}°, longitude {}°) "
                                   "to the raster's coordinate reference system ({})",
                                   format_value(site.latitude_deg),
                                   format_value(site.longitude_deg), gdal_message("no result")));
    }
    const double pixel = inverse[0] + inverse[1] * x[0] + inverse[2] * y[0];
    const double line = inverse[3] + inverse[4] * x[0] + inverse[5] * y[0];
    std::vector<double> px, py;
    for (const auto& [dp, dl] : {std::pair{0.0, 0.0}, std::pair{1.0, 0.0}, std::pair{0.0, 1.0}}) {
      px.push_back(geo[0] + geo[1] * (pixel + dp) + geo[2] * (line + dl));
      py.push_back(geo[3] + geo[4] * (pixel + dp) + geo[5] * (line + dl));
    }
    std::vector<int> ok(3, 0);
    OCTTransformEx(to_wgs84.get(), 3, px.data(), py.data(), nullptr, ok.data());
    if (!(ok[0] && ok[1] && ok[2])) {
      throw InputError(kField, name, fmt::format("GDAL cannot transform the raster's pixels to "
                                                 "WGS-84 ({})", gdal_message("no result")));
    }
    const Eigen::Vector2d a = local_of_geodetic(frame, py[0], px[0]);
    const Eigen::Vector2d b = local_of_geodetic(frame, py[1], px[1]);
    const Eigen::Vector2d c = local_of_geodetic(frame, py[2], px[2]);
    cell_m = std::min((b - a).norm(), (c - a).norm());
    if (!(std::isfinite(cell_m) && cell_m > 0.0)) {
      throw InputError(kField, name, "has a pixel size of zero near the site");
    }
  }
  // Snap the grid to multiples of the cell so that nearby areas get the same nodes.
  const double x0 = std::floor(needed.x_min_m / cell_m) * cell_m;
  const double y0 = std::floor(needed.y_min_m / cell_m) * cell_m;
  const double columns_real = std::ceil((needed.x_max_m - x0) / cell_m) + 1.0;
  const double rows_real = std::ceil((needed.y_max_m - y0) / cell_m) + 1.0;
  if (!(columns_real <= kMaxNodesPerSide && rows_real <= kMaxNodesPerSide)) {
    throw InputError(
        kField, name,
        fmt::format("the run's area ({:.0f} m × {:.0f} m) at the raster's {:.3g} m pixels needs "
                    "{:.0f} × {:.0f} nodes, more than {} per side: use a coarser raster",
                    needed.x_max_m - needed.x_min_m, needed.y_max_m - needed.y_min_m, cell_m,
                    columns_real, rows_real, kMaxNodesPerSide));
  }
  const int columns = std::max(2, static_cast<int>(columns_real));
  const int rows = std::max(2, static_cast<int>(rows_real));
  const std::size_t count = static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows);
  std::vector<double> node_x(count), node_y(count);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      const std::size_t n = static_cast<std::size_t>(r) * columns + c;
      const GeodeticPosition g = geodetic_of_local(frame, x0 + c * cell_m, y0 + r * cell_m, 0.0);
      node_x[n] = g.longitude_deg;
      node_y[n] = g.latitude_deg;
    }
  }
  const std::vector<int> ok = project(node_x, node_y);
  // Pixel-centre coordinates (u, v): pixel (i, j) has its value at u = i, v = j.
  double u_min = INFINITY, u_max = -INFINITY, v_min = INFINITY, v_max = -INFINITY;
  for (std::size_t n = 0; n < count; ++n) {
    if (!ok[n]) {
      throw InputError(kField, name,
                       fmt::format("GDAL cannot transform the point at local ({:.1f}, {:.1f}) m "
                                   "to the raster's coordinate reference system ({})",
                                   x0 + (n % columns) * cell_m, y0 + (n / columns) * cell_m,
                                   gdal_message("no result")));
    }
    const double u = inverse[0] + inverse[1] * node_x[n] + inverse[2] * node_y[n] - 0.5;
    const double v = inverse[3] + inverse[4] * node_x[n] + inverse[5] * node_y[n] - 0.5;
    node_x[n] = u;
    node_y[n] = v;
    u_min = std::min(u_min, u), u_max = std::max(u_max, u);
    v_min = std::min(v_min, v), v_max = std::max(v_max, v);
  }
  if (!(u_min >= -1e-9 && v_min >= -1e-9 && u_max <= width - 1 + 1e-9 &&
        v_max <= height - 1 + 1e-9)) {
    const GeodeticPosition low = geodetic_of_local(frame, needed.x_min_m, needed.y_min_m, 0.0);
    const GeodeticPosition high = geodetic_of_local(frame, needed.x_max_m, needed.y_max_m, 0.0);
    throw InputError(
        kField, name,
        fmt::format("does not cover the area the run needs: local x in [{:.0f}, {:.0f}] m, y in "
                    "[{:.0f}, {:.0f}] m (latitude {:.6f}° to {:.6f}°, longitude {:.6f}° to "
                    "{:.6f}°: the target's path and the aircraft's starts, widened by the "
                    "standoff and a turn); give a raster that covers it",
                    needed.x_min_m, needed.x_max_m, needed.y_min_m, needed.y_max_m,
                    low.latitude_deg, high.latitude_deg, low.longitude_deg, high.longitude_deg));
  }
  // Read the window of pixels the nodes fall in, once.
  const int i0 = std::max(0, static_cast<int>(std::floor(u_min)));
  const int j0 = std::max(0, static_cast<int>(std::floor(v_min)));
  const int i1 = std::min(width - 1, static_cast<int>(std::ceil(u_max)));
  const int j1 = std::min(height - 1, static_cast<int>(std::ceil(v_max)));
  const int window_w = i1 - i0 + 1, window_h = j1 - j0 + 1;
  std::vector<double> pixels(static_cast<std::size_t>(window_w) * window_h);
  if (GDALRasterIO(band, GF_Read, i0, j0, window_w, window_h, pixels.data(), window_w, window_h,
                   GDT_Float64, 0, 0) != CE_None) {
    throw InputError(kField, name, fmt::format("GDAL could not read its pixels ({})",
                                               gdal_message("read error")));
  }
  int has_nodata = 0;
  const double nodata = GDALGetRasterNoDataValue(band, &has_nodata);
  const double scale = GDALGetRasterScale(band, nullptr);
  const double offset = GDALGetRasterOffset(band, nullptr);
  const auto pixel = [&](int i, int j) {
    const double value =
        pixels[static_cast<std::size_t>(j - j0) * window_w + static_cast<std::size_t>(i - i0)];
    if ((has_nodata && value == nodata) || !std::isfinite(value)) {
      throw InputError(kField, name,
                       fmt::format("has no elevation (no-data) at pixel ({}, {}), inside the area "
                                   "the run needs",
                                   i, j));
    }
    return value * scale + offset;
  };
  std::vector<float> heights(count);
  for (std::size_t n = 0; n < count; ++n) {
    const double u = std::clamp(node_x[n], 0.0, double(width - 1));
    const double v = std::clamp(node_y[n], 0.0, double(height - 1));
    const int i = std::min(static_cast<int>(u), std::max(0, width - 2));
    const int j = std::min(static_cast<int>(v), std::max(0, height - 2));
    const double fu = width > 1 ? u - i : 0.0, fv = height > 1 ? v - j : 0.0;
    const int i2 = std::min(i + 1, width - 1), j2 = std::min(j + 1, height - 1);
    const double top = pixel(i, j) + fu * (pixel(i2, j) - pixel(i, j));
    const double bottom = pixel(i, j2) + fu * (pixel(i2, j2) - pixel(i, j2));
    heights[n] = static_cast<float>(top + fv * (bottom - top));
  }
  return ElevationGrid(x0, y0, cell_m, columns, rows, std::move(heights));
}

}  // namespace standoff
