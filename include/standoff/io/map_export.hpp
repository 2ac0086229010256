#pragma once
// Files that map tools open (docs/maps.md): a run's aircraft tracks, the target's path, the
// minimum-standoff circle and the position bound's 1σ and 95 % error ellipses, on the WGS-84
// ellipsoid, as GeoJSON (RFC 7946), KML 2.2 (tracks as gx:Track for Google Earth's time slider)
// or CZML (time-dynamic, for Cesium).
//
// The writers take plain values in standoff's plane at the site (x east, y north, metres from the
// site) with heights, and convert every point, ellipse vertices included, on the site's
// LocalFrame (GeographicLib's exact local tangent plane) with the convention of the [site] key
// (docs/scenario-files.md): a point (x, y, h) is the geodetic position whose east and north at
// the site's height are x and y, at height h; a height is the height in the site's vertical
// reference (altitude_m), not the ENU up, and no geoid model is applied. Ellipses are drawn on
// the plane first (they are the bound of the ground-plane position) and then converted vertex
// by vertex.
#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "standoff/geodesy/site.hpp"
#include "standoff/io/table.hpp"

namespace standoff {

enum class MapFormat { geojson, kml, czml };

// "geojson", "kml" or "czml" (InputError naming `field` otherwise).
MapFormat parse_map_format(std::string_view text, std::string_view field);
std::string_view map_format_name(MapFormat format);
// The file name simulate --export writes: run.geojson, run.kml, run.czml.
std::string map_file_name(MapFormat format, std::string_view stem = "run");

// One named number of the run (run.json's summary): written as a number when finite, as its
// text ("inf", "nan") otherwise, as run.json does.
struct MapNumber {
  std::string name;
  double value = 0.0;
};

// A path in time: t_s[j] and the point position_m[j] (x east, y north, height; metres).
struct MapTrack {
  std::string name;  // "aircraft 1", "target"
  std::vector<double> t_s;
  std::vector<Eigen::Vector3d> position_m;
  std::vector<MapNumber> numbers;  // the track's own numbers (closest range, ...)
};

// The position bound at one epoch: the 2×2 position CRLB about the target's position there.
struct MapEpoch {
  double t_s = 0.0;
  Eigen::Vector3d target_position_m = Eigen::Vector3d::Zero();
  Eigen::Matrix2d covariance_m2 = Eigen::Matrix2d::Zero();  // [p_xx p_xy; p_xy p_yy]
  double eta_hat = 0.0;
  double rho_max_m = 0.0;
};

struct MapRun {
  std::string name = "standoff run";
  Site site;
  // The UTC time of t = 0 (ISO 8601, "YYYY-MM-DDTHH:MM:SS[.fff]Z"): KML's <when> and CZML's
  // clock need dates, which a scenario does not have (docs/maps.md).
  std::string start_utc = "2000-01-01T00:00:00Z";
  std::vector<MapTrack> aircraft;
  MapTrack target;
  double standoff_m = 0.0;  // the circle's radius about the target (the minimum standoff)
  // The epochs at which the ellipses are drawn (and, for a moving target, the circle).
  std::vector<MapEpoch> epochs;
  std::vector<MapNumber> numbers;  // the run's numbers (η̂, ρ_max, CEP95, ...)
  int vertices = 72;               // per ellipse and circle (the ring has vertices + 1 positions)
};

// The chi-square quantile of 2 degrees of freedom, -2 ln(1 - p): the 95 % ellipse is the 1σ
// ellipse scaled by √(chi2_2dof_quantile(0.95)) = √5.991.
double chi2_2dof_quantile(double probability);

// A closed ring of `vertices` + 1 points (the first repeated last), counter-clockwise in the
// (east, north) plane: centre + scale·(√λ₁ cos φ e₁ + √λ₂ sin φ e₂), φ = 2πj/vertices, with
// (λ, e) the eigenpairs of the covariance and e₂ = e₁ turned by +90°. A circle of radius r is
// the ring of r²·I with scale 1.
std::vector<Eigen::Vector2d> ellipse_ring_m(const Eigen::Vector2d& centre_m,
                                            const Eigen::Matrix2d& covariance_m2, double scale,
                                            int vertices);

// The geodetic position of a point of the plane: geodetic_of_local() (geodesy/site.hpp), the
// convention above.

// ISO 8601 UTC of start_utc + t_s (microseconds, trailing zeros dropped). InputError naming
// "start_utc" for a malformed start.
std::string utc_after(std::string_view start_utc, double t_s);

// The file's text. InputError for a run that cannot be drawn (no track, mismatched lengths);
// NotYetError for geometries crossing the antimeridian (RFC 7946 §3.1.9 splitting).
std::string map_geojson(const MapRun& run);
std::string map_kml(const MapRun& run);
std::string map_czml(const MapRun& run);
std::string map_text(const MapRun& run, MapFormat format);

// Text escaped for XML character data and attribute values (& < > " ').
std::string xml_escape(std::string_view text);

struct MapExportOptions {
  // Ellipses every this many seconds of run time (and at the last epoch); 0: the last only.
  double ellipse_every_s = 60.0;
  std::string start_utc = "2000-01-01T00:00:00Z";
  int vertices = 72;
};

// A MapRun from what `standoff simulate` writes: run.json's content (the scenario record with
// its "site", the summary), trajectory.csv's and information.csv's tables. Positions are
// converted from the local columns (x{i}_m, y{i}_m, target_x_m, target_y_m), so the lat/lon
// columns of trajectory.csv are not needed; heights are trajectory.csv's height{i}_m and
// target_height_m when it has them (terrain), else the scenario record's altitude_m.
// InputError when the run has no site ("the run has no [site]: ...") or a column is missing.
MapRun map_run_from_tables(const nlohmann::json& run, const Table& trajectory,
                           const Table& information, const MapExportOptions& options = {});
// The same from a folder written by `standoff simulate` (run.json, trajectory.csv,
// information.csv; InputError naming "run_dir" when one is missing).
MapRun map_run_from_folder(const std::filesystem::path& run_dir,
                           const MapExportOptions& options = {});

// Parses a CSV of numbers as standoff writes them (a header line, then shortest round-trip
// numbers, nan and inf allowed); InputError naming `source` and the line otherwise.
Table parse_number_csv(std::string_view text, const std::string& source);

}  // namespace standoff
