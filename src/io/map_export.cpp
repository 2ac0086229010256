#include "standoff/io/map_export.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

#include "standoff/error.hpp"
#include "standoff/information/circular_error.hpp"

namespace standoff {

MapFormat parse_map_format(std::string_view text, std::string_view field) {
  if (text == "geojson") return MapFormat::geojson;
  if (text == "kml") return MapFormat::kml;
  if (text == "czml") return MapFormat::czml;
  throw InputError(std::string(field), std::string(text),
                   "must be geojson (RFC 7946), kml (KML 2.2, Google Earth) or czml (Cesium)");
}

std::string_view map_format_name(MapFormat format) {
  switch (format) {
    case MapFormat::geojson:
      return "geojson";
    case MapFormat::kml:
      return "kml";
    case MapFormat::czml:
      return "czml";
  }
  throw InternalError("map_format_name: unknown format");
}

std::string map_file_name(MapFormat format, std::string_view stem) {
  return fmt::format("{}.{}", stem, map_format_name(format));
}

double chi2_2dof_quantile(double probability) {
  if (!(probability > 0.0 && probability < 1.0)) {
    throw InputError("probability", format_value(probability), "must lie in (0, 1)");
  }
  // The chi-square distribution of 2 degrees of freedom is the exponential of mean 2:
  // P(χ² ≤ x) = 1 − exp(−x/2).
  return -2.0 * std::log1p(-probability);
}

std::vector<Eigen::Vector2d> ellipse_ring_m(const Eigen::Vector2d& centre_m,
                                            const Eigen::Matrix2d& covariance_m2, double scale,
                                            int vertices) {
  if (vertices < 3) {
    throw InputError("vertices", std::to_string(vertices), "must be 3 or more");
  }
  if (!covariance_m2.allFinite()) {
    throw InputError("covariance_m2", "not finite", "an ellipse needs a finite covariance");
  }
  const Eigen::Matrix2d symmetric = 0.5 * (covariance_m2 + covariance_m2.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(symmetric);
  // Eigenvalues ascending: the major axis is the second eigenvector.
  const double major = scale * std::sqrt(std::max(solver.eigenvalues()(1), 0.0));
  const double minor = scale * std::sqrt(std::max(solver.eigenvalues()(0), 0.0));
  const Eigen::Vector2d e1 = solver.eigenvectors().col(1);
  const Eigen::Vector2d e2(-e1.y(), e1.x());  // e1 turned by +90°: φ increasing runs CCW
  std::vector<Eigen::Vector2d> ring;
  ring.reserve(static_cast<std::size_t>(vertices) + 1);
  for (int j = 0; j < vertices; ++j) {
    const double phi = 2.0 * std::numbers::pi * j / vertices;
    ring.push_back(centre_m + major * std::cos(phi) * e1 + minor * std::sin(phi) * e2);
  }
  ring.push_back(ring.front());
  return ring;
}

namespace {

// Days since 1970-01-01 of a proleptic Gregorian date, and back: C++20's calendar
// (std::chrono::year_month_day), which also says whether a date exists (31 April does not).
std::optional<std::int64_t> days_from_civil(int year, int month, int day) {
  const std::chrono::year_month_day date{std::chrono::year(year),
                                         std::chrono::month(static_cast<unsigned>(month)),
                                         std::chrono::day(static_cast<unsigned>(day))};
  if (!date.ok()) return std::nullopt;
  return std::chrono::sys_days(date).time_since_epoch().count();
}

std::chrono::year_month_day civil_from_days(std::int64_t days) {
  return std::chrono::year_month_day(
      std::chrono::sys_days(std::chrono::days(static_cast<std::chrono::days::rep>(days))));
}

constexpr std::int64_t kMicroseconds = 1000000;

// Microseconds since 1970-01-01T00:00:00Z of "YYYY-MM-DDTHH:MM:SS[.f...]Z".
std::int64_t parse_utc_us(std::string_view text) {
  const auto fail = [&]() -> std::int64_t {
    throw InputError("start_utc", std::string(text),
                     "must be a UTC time YYYY-MM-DDTHH:MM:SSZ (ISO 8601, e.g. "
                     "2024-06-01T09:30:00Z; fractions of a second allowed)");
  };
  const auto digits = [&](std::size_t at, std::size_t count) -> int {
    if (at + count > text.size()) return -1;
    int value = 0;
    for (std::size_t i = at; i < at + count; ++i) {
      if (text[i] < '0' || text[i] > '9') return -1;
      value = value * 10 + (text[i] - '0');
    }
    return value;
  };
  if (text.size() < 20 || text[4] != '-' || text[7] != '-' || text[10] != 'T' ||
      text[13] != ':' || text[16] != ':' || text.back() != 'Z') {
    return fail();
  }
  const int year = digits(0, 4), month = digits(5, 2), day = digits(8, 2);
  const int hour = digits(11, 2), minute = digits(14, 2), second = digits(17, 2);
  if (year < 0 || month < 1 || month > 12 || day < 1 || day > 31 || hour < 0 || hour > 23 ||
      minute < 0 || minute > 59 || second < 0 || second > 59) {
    return fail();
  }
  const std::optional<std::int64_t> day_number = days_from_civil(year, month, day);
  if (!day_number) return fail();  // 31 April, 30 February
  const std::int64_t days = *day_number;
  std::int64_t fraction_us = 0;
  const std::size_t rest = 19;
  if (text.size() > 20) {
    if (text[rest] != '.' || text.size() - 1 <= rest + 1) return fail();
    std::int64_t weight = kMicroseconds / 10;
    for (std::size_t i = rest + 1; i + 1 < text.size(); ++i) {
      if (text[i] < '0' || text[i] > '9') return fail();
      fraction_us += (text[i] - '0') * weight;
      weight /= 10;
    }
  }
  return (days * 86400 + hour * 3600 + minute * 60 + second) * kMicroseconds + fraction_us;
}

}  // namespace

std::string utc_after(std::string_view start_utc, double t_s) {
  if (!std::isfinite(t_s)) {
    throw InputError("t_s", format_value(t_s), "a map time must be finite");
  }
  const std::int64_t total = parse_utc_us(start_utc) + std::llround(t_s * 1e6);
  std::int64_t days = total / (86400 * kMicroseconds);
  std::int64_t within = total % (86400 * kMicroseconds);
  if (within < 0) {
    within += 86400 * kMicroseconds;
    days -= 1;
  }
  const std::chrono::year_month_day date = civil_from_days(days);
  const std::int64_t seconds = within / kMicroseconds;
  const std::int64_t micro = within % kMicroseconds;
  std::string text = fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}", int(date.year()),
                                 unsigned(date.month()), unsigned(date.day()), seconds / 3600,
                                 (seconds / 60) % 60, seconds % 60);
  if (micro != 0) {
    std::string fraction = fmt::format("{:06}", micro);
    while (fraction.back() == '0') fraction.pop_back();
    text += "." + fraction;
  }
  return text + "Z";
}

std::string xml_escape(std::string_view text) {
  std::string escaped;
  escaped.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      case '\'':
        escaped += "&apos;";
        break;
      default:
        // XML 1.0 forbids control characters other than tab, newline and carriage return.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
          escaped += ' ';
        } else {
          escaped += c;
        }
    }
  }
  return escaped;
}

namespace {

constexpr double kOneSigmaProbability2d = 0.39346934028736658;  // 1 − exp(−1/2)

// A position on the map: longitude, latitude (degrees), height (m).
struct LonLatHeight {
  double lon_deg, lat_deg, height_m;
};

// What the three writers draw, converted once: every geometry in lon/lat/height.
struct Level {
  const char* name;  // "1 sigma", "95 %"
  const char* slug;  // "1sigma", "95"
  double probability;
  double scale;
};

struct DrawnEllipse {
  const MapEpoch* epoch;
  Level level;
  double semi_major_m, semi_minor_m, orientation_deg, cep95_m;
  std::vector<LonLatHeight> ring;
  double until_s;  // shown until the next drawn epoch (or the run's end)
};

struct DrawnCircle {
  double t_s, until_s;
  std::vector<LonLatHeight> ring;
};

struct DrawnRun {
  std::vector<std::vector<LonLatHeight>> aircraft;
  std::vector<LonLatHeight> target;
  bool target_static = true;
  std::vector<DrawnCircle> circles;
  std::vector<DrawnEllipse> ellipses;
  int singular_epochs = 0;
  double start_s = 0.0, end_s = 0.0;
};

class Converter {
 public:
  explicit Converter(const Site& site) : frame_(site) {}
  LonLatHeight operator()(const Eigen::Vector3d& point_m) const {
    const GeodeticPosition p = geodetic_of_local(frame_, point_m.x(), point_m.y(), point_m.z());
    return {p.longitude_deg, p.latitude_deg, p.height_m};
  }
  std::vector<LonLatHeight> path(const std::vector<Eigen::Vector3d>& points,
                                 const std::string& what) const {
    std::vector<LonLatHeight> converted;
    converted.reserve(points.size());
    for (const Eigen::Vector3d& point : points) {
      if (!point.allFinite()) {
        throw InputError(what, "a non-finite position", "every point of a map must be finite");
      }
      converted.push_back((*this)(point));
    }
    check_antimeridian(converted, what);
    return converted;
  }
  std::vector<LonLatHeight> ring(const std::vector<Eigen::Vector2d>& ring_m, double up_m,
                                 const std::string& what) const {
    std::vector<Eigen::Vector3d> points;
    points.reserve(ring_m.size());
    for (const Eigen::Vector2d& p : ring_m) points.emplace_back(p.x(), p.y(), up_m);
    return path(points, what);
  }

 private:
  static void check_antimeridian(const std::vector<LonLatHeight>& points, const std::string& what) {
    for (std::size_t j = 1; j < points.size(); ++j) {
      if (std::abs(points[j].lon_deg - points[j - 1].lon_deg) > 180.0) {
        throw NotYetError(fmt::format(
            "{} crosses the antimeridian (longitude ±180°); splitting geometries there (RFC 7946 "
            "§3.1.9) is not built yet, so a run across it cannot be exported",
            what));
      }
    }
  }
  LocalFrame frame_;
};

void check_track(const MapTrack& track) {
  if (track.t_s.size() != track.position_m.size()) {
    throw InputError(track.name, fmt::format("{} times, {} points", track.t_s.size(),
                                             track.position_m.size()),
                     "a track needs one time per point");
  }
  if (track.t_s.empty()) throw InputError(track.name, "no points", "a track needs points");
}

DrawnRun draw(const MapRun& run) {
  run.site.validate();
  if (run.aircraft.empty()) throw InputError("aircraft", "none", "a map needs a track");
  if (!(run.standoff_m >= 0.0) || !std::isfinite(run.standoff_m)) {
    throw InputError("standoff_m", format_value(run.standoff_m), "must be finite and >= 0");
  }
  if (run.vertices < 8) {
    throw InputError("vertices", std::to_string(run.vertices), "must be 8 or more");
  }
  parse_utc_us(run.start_utc);  // a malformed start fails here, before any output
  const Converter convert(run.site);
  DrawnRun drawn;
  for (const MapTrack& track : run.aircraft) {
    check_track(track);
    drawn.aircraft.push_back(convert.path(track.position_m, track.name));
    drawn.start_s = std::min(drawn.start_s, track.t_s.front());
    drawn.end_s = std::max(drawn.end_s, track.t_s.back());
  }
  check_track(run.target);
  drawn.target = convert.path(run.target.position_m, "the target's path");
  for (const Eigen::Vector3d& point : run.target.position_m) {
    if (point != run.target.position_m.front()) drawn.target_static = false;
  }
  // The target's height: its path's (the ellipses and circle lie in the target's plane).
  const Eigen::Vector3d& start = run.target.position_m.front();
  const Eigen::Matrix2d circle = run.standoff_m * run.standoff_m * Eigen::Matrix2d::Identity();
  const double chi95 = std::sqrt(chi2_2dof_quantile(0.95));
  const Level levels[] = {{"1 sigma", "1sigma", kOneSigmaProbability2d, 1.0},
                          {"95 %", "95", 0.95, chi95}};
  std::vector<const MapEpoch*> finite;
  for (const MapEpoch& epoch : run.epochs) {
    if (epoch.covariance_m2.allFinite()) {
      finite.push_back(&epoch);
    } else {
      ++drawn.singular_epochs;
    }
  }
  for (std::size_t j = 0; j < finite.size(); ++j) {
    const MapEpoch& epoch = *finite[j];
    const double until = j + 1 < finite.size() ? finite[j + 1]->t_s : drawn.end_s;
    const Eigen::Vector2d centre = epoch.target_position_m.head<2>();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(epoch.covariance_m2);
    const Eigen::Vector2d major_axis = solver.eigenvectors().col(1);
    double orientation_deg = std::atan2(major_axis.y(), major_axis.x()) * 180.0 / std::numbers::pi;
    // An axis, not a direction: report it in (−90°, 90°].
    if (orientation_deg > 90.0) orientation_deg -= 180.0;
    if (orientation_deg <= -90.0) orientation_deg += 180.0;
    const double cep95 = circular_error_radius_m(epoch.covariance_m2, 0.95);
    for (const Level& level : levels) {
      DrawnEllipse ellipse{&epoch,
                           level,
                           level.scale * std::sqrt(std::max(solver.eigenvalues()(1), 0.0)),
                           level.scale * std::sqrt(std::max(solver.eigenvalues()(0), 0.0)),
                           orientation_deg,
                           cep95,
                           convert.ring(ellipse_ring_m(centre, epoch.covariance_m2, level.scale,
                                                       run.vertices),
                                        epoch.target_position_m.z(),
                                        fmt::format("the {} ellipse at t = {} s", level.name,
                                                    format_value(epoch.t_s))),
                           until};
      drawn.ellipses.push_back(std::move(ellipse));
    }
    if (!drawn.target_static) {
      drawn.circles.push_back(
          {epoch.t_s, until,
           convert.ring(ellipse_ring_m(centre, circle, 1.0, run.vertices), epoch.target_position_m.z(),
                        fmt::format("the standoff circle at t = {} s", format_value(epoch.t_s)))});
    }
  }
  if (drawn.target_static || drawn.circles.empty()) {
    drawn.circles.insert(drawn.circles.begin(),
                         {run.target.t_s.front(), drawn.end_s,
                          convert.ring(ellipse_ring_m(start.head<2>(), circle, 1.0, run.vertices),
                                       start.z(), "the standoff circle")});
  }
  return drawn;
}

nlohmann::json number_json(double value) {
  if (std::isfinite(value)) return value;
  return format_value(value);
}

void add_numbers(nlohmann::json& properties, const std::vector<MapNumber>& numbers) {
  for (const MapNumber& number : numbers) properties[number.name] = number_json(number.value);
}

nlohmann::json position_json(const LonLatHeight& p) {
  return nlohmann::json::array({p.lon_deg, p.lat_deg, p.height_m});
}

nlohmann::json positions_json(const std::vector<LonLatHeight>& points) {
  nlohmann::json array = nlohmann::json::array();
  for (const LonLatHeight& p : points) array.push_back(position_json(p));
  return array;
}

nlohmann::json feature(nlohmann::json geometry, nlohmann::json properties) {
  return {{"type", "Feature"}, {"geometry", std::move(geometry)},
          {"properties", std::move(properties)}};
}

// The properties every writer gives an ellipse (GeoJSON properties, KML ExtendedData, CZML
// properties).
nlohmann::json ellipse_properties(const MapRun& run, const DrawnEllipse& ellipse) {
  const MapEpoch& epoch = *ellipse.epoch;
  return {{"kind", "bound_ellipse"},
          {"name", fmt::format("position bound {} at t = {} s", ellipse.level.name,
                               format_value(epoch.t_s))},
          {"level", ellipse.level.name},
          {"probability", ellipse.level.probability},
          {"scale", ellipse.level.scale},
          {"epoch_t_s", epoch.t_s},
          {"time_utc", utc_after(run.start_utc, epoch.t_s)},
          {"semi_major_m", ellipse.semi_major_m},
          {"semi_minor_m", ellipse.semi_minor_m},
          {"orientation_deg", ellipse.orientation_deg},
          {"area_m2", std::numbers::pi * ellipse.semi_major_m * ellipse.semi_minor_m},
          {"p_xx_m2", epoch.covariance_m2(0, 0)},
          {"p_xy_m2", epoch.covariance_m2(0, 1)},
          {"p_yy_m2", epoch.covariance_m2(1, 1)},
          {"eta_hat", number_json(epoch.eta_hat)},
          {"rho_max_m", number_json(epoch.rho_max_m)},
          {"cep95_m", number_json(ellipse.cep95_m)}};
}

nlohmann::json circle_properties(const MapRun& run, const DrawnCircle& circle, bool moving) {
  return {{"kind", "standoff_circle"},
          {"name", moving ? fmt::format("minimum standoff at t = {} s", format_value(circle.t_s))
                          : std::string("minimum standoff")},
          {"radius_m", run.standoff_m},
          {"epoch_t_s", circle.t_s},
          {"time_utc", utc_after(run.start_utc, circle.t_s)}};
}

nlohmann::json track_properties(const MapRun& run, const MapTrack& track, std::string_view kind,
                                int index) {
  nlohmann::json properties = {{"kind", kind}, {"name", track.name}};
  if (index > 0) properties["aircraft"] = index;
  properties["t_s"] = track.t_s;
  properties["start_utc"] = utc_after(run.start_utc, track.t_s.front());
  properties["end_utc"] = utc_after(run.start_utc, track.t_s.back());
  add_numbers(properties, track.numbers);
  return properties;
}

nlohmann::json summary_properties(const MapRun& run, const DrawnRun& drawn) {
  nlohmann::json properties = {{"kind", "run_summary"},
                               {"name", run.name},
                               {"site_latitude_deg", run.site.latitude_deg},
                               {"site_longitude_deg", run.site.longitude_deg},
                               {"site_height_m", run.site.height_m},
                               {"start_utc", run.start_utc},
                               {"standoff_m", run.standoff_m},
                               {"singular_epochs_not_drawn", drawn.singular_epochs}};
  add_numbers(properties, run.numbers);
  return properties;
}

std::string number_text(double value) { return format_value(value); }

}  // namespace

std::string map_geojson(const MapRun& run) {
  const DrawnRun drawn = draw(run);
  nlohmann::json features = nlohmann::json::array();
  for (std::size_t i = 0; i < run.aircraft.size(); ++i) {
    features.push_back(feature(
        {{"type", "LineString"}, {"coordinates", positions_json(drawn.aircraft[i])}},
        track_properties(run, run.aircraft[i], "aircraft_track", static_cast<int>(i) + 1)));
  }
  features.push_back(feature(
      drawn.target_static
          ? nlohmann::json{{"type", "Point"}, {"coordinates", position_json(drawn.target.front())}}
          : nlohmann::json{{"type", "LineString"}, {"coordinates", positions_json(drawn.target)}},
      track_properties(run, run.target, "target_path", 0)));
  for (const DrawnCircle& circle : drawn.circles) {
    features.push_back(feature({{"type", "Polygon"},
                                {"coordinates", nlohmann::json::array({positions_json(circle.ring)})}},
                               circle_properties(run, circle, !drawn.target_static)));
  }
  for (const DrawnEllipse& ellipse : drawn.ellipses) {
    features.push_back(feature({{"type", "Polygon"},
                                {"coordinates", nlohmann::json::array({positions_json(ellipse.ring)})}},
                               ellipse_properties(run, ellipse)));
  }
  features.push_back(feature(
      {{"type", "Point"}, {"coordinates", position_json(drawn.target.back())}},
      summary_properties(run, drawn)));
  const nlohmann::json collection = {
      {"type", "FeatureCollection"}, {"name", run.name}, {"features", std::move(features)}};
  return collection.dump(1) + "\n";
}

namespace {

// KML: one small writer; every text goes through xml_escape.
void kml_data(std::string& out, const nlohmann::json& properties) {
  out += "<ExtendedData>\n";
  for (const auto& [key, value] : properties.items()) {
    if (key == "name" || value.is_array()) continue;  // the name is <name>; times are <when>
    out += fmt::format("<Data name=\"{}\"><value>{}</value></Data>\n", xml_escape(key),
                       xml_escape(value.is_string() ? value.get<std::string>()
                                  : value.is_number_float() ? number_text(value.get<double>())
                                                            : value.dump()));
  }
  out += "</ExtendedData>\n";
}

std::string kml_coordinates(const std::vector<LonLatHeight>& points) {
  std::string text;
  for (const LonLatHeight& p : points) {
    text += fmt::format("{}{},{},{}", text.empty() ? "" : " ", number_text(p.lon_deg),
                        number_text(p.lat_deg), number_text(p.height_m));
  }
  return text;
}

void kml_polygon(std::string& out, const MapRun& run, const std::string& style,
                 const nlohmann::json& properties, double from_s, double until_s,
                 const std::vector<LonLatHeight>& ring, bool timed) {
  out += fmt::format("<Placemark>\n<name>{}</name>\n",
                     xml_escape(properties["name"].get<std::string>()));
  if (timed) {
    out += fmt::format("<TimeSpan><begin>{}</begin><end>{}</end></TimeSpan>\n",
                       utc_after(run.start_utc, from_s), utc_after(run.start_utc, until_s));
  }
  out += fmt::format("<styleUrl>#{}</styleUrl>\n", style);
  kml_data(out, properties);
  out += fmt::format(
      "<Polygon><altitudeMode>clampToGround</altitudeMode><outerBoundaryIs><LinearRing>"
      "<coordinates>{}</coordinates></LinearRing></outerBoundaryIs></Polygon>\n</Placemark>\n",
      kml_coordinates(ring));
}

void kml_track(std::string& out, const MapRun& run, const MapTrack& track,
               const std::vector<LonLatHeight>& points, const nlohmann::json& properties,
               const std::string& style, const char* altitude_mode) {
  out += fmt::format("<Placemark>\n<name>{}</name>\n<styleUrl>#{}</styleUrl>\n",
                     xml_escape(track.name), style);
  kml_data(out, properties);
  out += fmt::format("<gx:Track>\n<altitudeMode>{}</altitudeMode>\n", altitude_mode);
  for (const double t : track.t_s) out += fmt::format("<when>{}</when>\n", utc_after(run.start_utc, t));
  for (const LonLatHeight& p : points) {
    out += fmt::format("<gx:coord>{} {} {}</gx:coord>\n", number_text(p.lon_deg),
                       number_text(p.lat_deg), number_text(p.height_m));
  }
  out += "</gx:Track>\n</Placemark>\n";
}

}  // namespace

std::string map_kml(const MapRun& run) {
  const DrawnRun drawn = draw(run);
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<kml xmlns=\"http://www.opengis.net/kml/2.2\" xmlns:gx=\"http://www.google.com/kml/ext/2.2\">\n"
      "<Document>\n";
  out += fmt::format("<name>{}</name>\n", xml_escape(run.name));
  // Colours are aabbggrr. Aircraft: one colour each from a short cycle.
  static constexpr const char* kAircraftColours[] = {"ff0000ff", "ffff0000", "ff00aa00",
                                                     "ff00aaff", "ffaa00aa", "ffaaaa00"};
  for (std::size_t i = 0; i < run.aircraft.size(); ++i) {
    out += fmt::format(
        "<Style id=\"aircraft{}\"><LineStyle><color>{}</color><width>2</width></LineStyle>"
        "<IconStyle><color>{}</color></IconStyle></Style>\n",
        i + 1, kAircraftColours[i % std::size(kAircraftColours)],
        kAircraftColours[i % std::size(kAircraftColours)]);
  }
  out +=
      "<Style id=\"target\"><LineStyle><color>ff000000</color><width>2</width></LineStyle>"
      "</Style>\n"
      "<Style id=\"standoff\"><LineStyle><color>ff808080</color><width>1</width></LineStyle>"
      "<PolyStyle><fill>0</fill></PolyStyle></Style>\n"
      "<Style id=\"ellipse1sigma\"><LineStyle><color>ff00ffff</color><width>2</width></LineStyle>"
      "<PolyStyle><color>4000ffff</color></PolyStyle></Style>\n"
      "<Style id=\"ellipse95\"><LineStyle><color>ff0080ff</color><width>1</width></LineStyle>"
      "<PolyStyle><color>200080ff</color></PolyStyle></Style>\n"
      "<Style id=\"summary\"><IconStyle><scale>0.8</scale></IconStyle></Style>\n";
  for (std::size_t i = 0; i < run.aircraft.size(); ++i) {
    kml_track(out, run, run.aircraft[i], drawn.aircraft[i],
              track_properties(run, run.aircraft[i], "aircraft_track", static_cast<int>(i) + 1),
              fmt::format("aircraft{}", i + 1), "absolute");
  }
  const nlohmann::json target = track_properties(run, run.target, "target_path", 0);
  if (drawn.target_static) {
    out += fmt::format("<Placemark>\n<name>{}</name>\n<styleUrl>#target</styleUrl>\n",
                       xml_escape(run.target.name));
    kml_data(out, target);
    out += fmt::format(
        "<Point><altitudeMode>clampToGround</altitudeMode><coordinates>{}</coordinates></Point>\n"
        "</Placemark>\n",
        kml_coordinates({drawn.target.front()}));
  } else {
    kml_track(out, run, run.target, drawn.target, target, "target", "clampToGround");
  }
  for (const DrawnCircle& circle : drawn.circles) {
    kml_polygon(out, run, "standoff", circle_properties(run, circle, !drawn.target_static),
                circle.t_s, circle.until_s, circle.ring, !drawn.target_static);
  }
  for (const DrawnEllipse& ellipse : drawn.ellipses) {
    kml_polygon(out, run, fmt::format("ellipse{}", ellipse.level.slug),
                ellipse_properties(run, ellipse), ellipse.epoch->t_s, ellipse.until_s,
                ellipse.ring, true);
  }
  out += fmt::format("<Placemark>\n<name>{}</name>\n<styleUrl>#summary</styleUrl>\n",
                     xml_escape(run.name + ": the run's numbers"));
  kml_data(out, summary_properties(run, drawn));
  out += fmt::format(
      "<Point><altitudeMode>clampToGround</altitudeMode><coordinates>{}</coordinates></Point>\n"
      "</Placemark>\n</Document>\n</kml>\n",
      kml_coordinates({drawn.target.back()}));
  return out;
}

namespace {

nlohmann::json rgba(int r, int g, int b, int a) {
  return {{"rgba", nlohmann::json::array({r, g, b, a})}};
}

nlohmann::json czml_time_positions(const MapTrack& track, const std::vector<LonLatHeight>& points) {
  nlohmann::json values = nlohmann::json::array();
  for (std::size_t j = 0; j < points.size(); ++j) {
    values.push_back(track.t_s[j]);
    values.push_back(points[j].lon_deg);
    values.push_back(points[j].lat_deg);
    values.push_back(points[j].height_m);
  }
  return values;
}

// A CZML polygon's positions: the ring without its closing point (Cesium closes it).
nlohmann::json czml_ring(const std::vector<LonLatHeight>& ring) {
  nlohmann::json values = nlohmann::json::array();
  for (std::size_t j = 0; j + 1 < ring.size(); ++j) {
    values.push_back(ring[j].lon_deg);
    values.push_back(ring[j].lat_deg);
    values.push_back(ring[j].height_m);
  }
  return values;
}

std::string czml_description(const nlohmann::json& properties) {
  std::string html = "<table>";
  for (const auto& [key, value] : properties.items()) {
    if (value.is_array()) continue;
    html += fmt::format("<tr><th>{}</th><td>{}</td></tr>", xml_escape(key),
                        xml_escape(value.is_string() ? value.get<std::string>() : value.dump()));
  }
  return html + "</table>";
}

nlohmann::json scalar_properties(nlohmann::json properties) {
  nlohmann::json scalars = nlohmann::json::object();
  for (const auto& [key, value] : properties.items()) {
    if (!value.is_array()) scalars[key] = value;
  }
  return scalars;
}

}  // namespace

std::string map_czml(const MapRun& run) {
  const DrawnRun drawn = draw(run);
  const std::string start = utc_after(run.start_utc, drawn.start_s);
  const std::string end = utc_after(run.start_utc, drawn.end_s);
  const std::string interval = start + "/" + end;
  const auto between = [&](double from_s, double until_s) {
    return utc_after(run.start_utc, from_s) + "/" + utc_after(run.start_utc, until_s);
  };
  nlohmann::json packets = nlohmann::json::array();
  packets.push_back({{"id", "document"},
                     {"name", run.name},
                     {"version", "1.0"},
                     {"clock",
                      {{"interval", interval},
                       {"currentTime", start},
                       {"multiplier", 10},
                       {"range", "LOOP_STOP"},
                       {"step", "SYSTEM_CLOCK_MULTIPLIER"}}}});
  static constexpr int kColours[][3] = {{255, 0, 0}, {0, 0, 255}, {0, 170, 0},
                                        {255, 170, 0}, {170, 0, 170}, {0, 170, 170}};
  for (std::size_t i = 0; i < run.aircraft.size(); ++i) {
    const MapTrack& track = run.aircraft[i];
    const auto& colour = kColours[i % std::size(kColours)];
    const nlohmann::json properties =
        track_properties(run, track, "aircraft_track", static_cast<int>(i) + 1);
    packets.push_back(
        {{"id", fmt::format("aircraft{}", i + 1)},
         {"name", track.name},
         {"availability", between(track.t_s.front(), track.t_s.back())},
         {"description", czml_description(properties)},
         {"properties", scalar_properties(properties)},
         {"position",
          {{"epoch", run.start_utc}, {"cartographicDegrees", czml_time_positions(track, drawn.aircraft[i])}}},
         {"point", {{"pixelSize", 8}, {"color", rgba(colour[0], colour[1], colour[2], 255)}}},
         {"path",
          {{"width", 2},
           {"leadTime", 0},
           {"resolution", 1},
           {"material", {{"solidColor", {{"color", rgba(colour[0], colour[1], colour[2], 255)}}}}}}}});
  }
  {
    const nlohmann::json properties = track_properties(run, run.target, "target_path", 0);
    nlohmann::json target = {{"id", "target"},
                             {"name", run.target.name},
                             {"availability", between(run.target.t_s.front(), run.target.t_s.back())},
                             {"description", czml_description(properties)},
                             {"properties", scalar_properties(properties)},
                             {"point", {{"pixelSize", 10}, {"color", rgba(0, 0, 0, 255)},
                                        {"heightReference", "CLAMP_TO_GROUND"}}}};
    if (drawn.target_static) {
      target["position"] = {{"cartographicDegrees", position_json(drawn.target.front())}};
    } else {
      target["position"] = {{"epoch", run.start_utc},
                            {"cartographicDegrees", czml_time_positions(run.target, drawn.target)}};
      target["path"] = {{"width", 2}, {"leadTime", 0}, {"resolution", 1},
                        {"material", {{"solidColor", {{"color", rgba(0, 0, 0, 255)}}}}}};
    }
    packets.push_back(std::move(target));
  }
  for (std::size_t c = 0; c < drawn.circles.size(); ++c) {
    const DrawnCircle& circle = drawn.circles[c];
    const nlohmann::json properties = circle_properties(run, circle, !drawn.target_static);
    packets.push_back(
        {{"id", fmt::format("standoff{}", c + 1)},
         {"name", properties["name"]},
         {"availability", between(circle.t_s, circle.until_s)},
         {"description", czml_description(properties)},
         {"properties", properties},
         {"polygon",
          {{"positions", {{"cartographicDegrees", czml_ring(circle.ring)}}},
           {"fill", false},
           {"outline", true},
           {"outlineColor", rgba(128, 128, 128, 255)}}}});
  }
  for (const DrawnEllipse& ellipse : drawn.ellipses) {
    const nlohmann::json properties = ellipse_properties(run, ellipse);
    const bool one_sigma = ellipse.level.scale == 1.0;
    packets.push_back(
        {{"id", fmt::format("ellipse{}-t{}", ellipse.level.slug, format_value(ellipse.epoch->t_s))},
         {"name", properties["name"]},
         {"availability", between(ellipse.epoch->t_s, ellipse.until_s)},
         {"description", czml_description(properties)},
         {"properties", properties},
         {"polygon",
          {{"positions", {{"cartographicDegrees", czml_ring(ellipse.ring)}}},
           {"material",
            {{"solidColor", {{"color", one_sigma ? rgba(255, 255, 0, 96) : rgba(255, 128, 0, 48)}}}}},
           {"outline", true},
           {"outlineColor", one_sigma ? rgba(255, 255, 0, 255) : rgba(255, 128, 0, 255)}}}});
  }
  const nlohmann::json summary = summary_properties(run, drawn);
  packets.push_back({{"id", "summary"},
                     {"name", run.name + ": the run's numbers"},
                     {"availability", interval},
                     {"description", czml_description(summary)},
                     {"properties", summary},
                     {"position", {{"cartographicDegrees", position_json(drawn.target.back())}}}});
  return packets.dump(1) + "\n";
}

std::string map_text(const MapRun& run, MapFormat format) {
  switch (format) {
    case MapFormat::geojson:
      return map_geojson(run);
    case MapFormat::kml:
      return map_kml(run);
    case MapFormat::czml:
      return map_czml(run);
  }
  throw InternalError("map_text: unknown format");
}

Table parse_number_csv(std::string_view text, const std::string& source) {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  std::size_t line_number = 0;
  std::size_t at = 0;
  while (at < text.size()) {
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(at, end - at);
    at = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    std::vector<std::string_view> cells;
    std::size_t from = 0;
    while (true) {
      const std::size_t comma = line.find(',', from);
      cells.push_back(line.substr(from, comma == std::string_view::npos ? line.size() - from
                                                                         : comma - from));
      if (comma == std::string_view::npos) break;
      from = comma + 1;
    }
    if (names.empty()) {
      for (std::string_view cell : cells) names.emplace_back(cell);
      columns.resize(names.size());
      continue;
    }
    if (cells.size() != names.size()) {
      throw InputError(fmt::format("{}:{}", source, line_number),
                       fmt::format("{} cells", cells.size()),
                       fmt::format("every row needs the header's {} cells", names.size()));
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string cell(cells[c]);
      double value = 0.0;
      if (cell == "nan") {
        value = std::nan("");
      } else if (cell == "inf") {
        value = std::numeric_limits<double>::infinity();
      } else if (cell == "-inf") {
        value = -std::numeric_limits<double>::infinity();
      } else {
        const auto [end_of_number, error] =
            std::from_chars(cell.data(), cell.data() + cell.size(), value);
        if (error != std::errc() || end_of_number != cell.data() + cell.size()) {
          throw InputError(fmt::format("{}:{}", source, line_number), cell,
                           fmt::format("column {} must hold numbers", names[c]));
        }
      }
      columns[c].push_back(value);
    }
  }
  Table table;
  for (std::size_t c = 0; c < names.size(); ++c) table.add(names[c], std::move(columns[c]));
  return table;
}

namespace {

const Table::NumberColumn& column(const Table& table, const std::string& name,
                                  const std::string& file) {
  if (!table.has(name)) {
    throw InputError(file, fmt::format("no column {}", name),
                     "give the tables `standoff simulate` writes (docs/tables.md)");
  }
  return table.numbers(name);
}

double json_number(const nlohmann::json& value) {
  if (value.is_number()) return value.get<double>();
  if (value.is_string()) {
    const std::string text = value.get<std::string>();
    if (text == "inf") return std::numeric_limits<double>::infinity();
    if (text == "-inf") return -std::numeric_limits<double>::infinity();
    if (text == "nan") return std::nan("");
  }
  throw InputError("run.json", value.dump(), "expected a number");
}

std::optional<double> number_at(const nlohmann::json& object, const char* key) {
  if (!object.is_object() || !object.contains(key)) return std::nullopt;
  const nlohmann::json& value = object.at(key);
  if (value.is_number() || value.is_string()) {
    try {
      return json_number(value);
    } catch (const InputError&) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

}  // namespace

MapRun map_run_from_tables(const nlohmann::json& run, const Table& trajectory,
                           const Table& information, const MapExportOptions& options) {
  if (!(options.ellipse_every_s >= 0.0) || !std::isfinite(options.ellipse_every_s)) {
    throw InputError("--ellipse-every-s", format_value(options.ellipse_every_s),
                     "must be a finite number of seconds >= 0 (0: the last epoch only)");
  }
  const nlohmann::json scenario = run.value("scenario", nlohmann::json::object());
  if (!scenario.is_object() || !scenario.contains("site")) {
    throw InputError(
        "the run has no [site]: add [site] latitude_deg, longitude_deg (and height_m) to the "
        "scenario and simulate it again, so that its local x/y can be placed on the map "
        "(docs/scenario-files.md, docs/maps.md)");
  }
  const nlohmann::json& site_json = scenario.at("site");
  MapRun map;
  const auto site_number = [&](const char* key, bool required) {
    const std::optional<double> value = number_at(site_json, key);
    if (!value && required) {
      throw InputError(fmt::format("run.json scenario.site.{}", key), site_json.dump(),
                       "the site needs latitude_deg and longitude_deg");
    }
    return value.value_or(0.0);
  };
  map.site.latitude_deg = site_number("latitude_deg", true);
  map.site.longitude_deg = site_number("longitude_deg", true);
  map.site.height_m = site_number("height_m", false);
  map.site.validate();
  map.start_utc = options.start_utc;
  map.vertices = options.vertices;
  if (run.contains("scenario_file") && run["scenario_file"].is_string()) {
    map.name = fmt::format("standoff run of {}", run["scenario_file"].get<std::string>());
  }

  // Heights: trajectory.csv's per-row heights when the run has them (terrain: height{i}_m,
  // target_height_m), else the scenario record's altitudes, constant over the run.
  const nlohmann::json aircraft = scenario.value("aircraft", nlohmann::json::array());
  const nlohmann::json target = scenario.value("target", nlohmann::json::object());
  const double target_altitude_m = number_at(target, "altitude_m").value_or(0.0);
  const auto heights = [&](const std::string& name, double constant) {
    return trajectory.has(name) ? trajectory.numbers(name)
                                : Table::NumberColumn(trajectory.rows(), constant);
  };
  const auto& t_s = column(trajectory, "t_s", "trajectory.csv");
  const auto& target_x = column(trajectory, "target_x_m", "trajectory.csv");
  const auto& target_y = column(trajectory, "target_y_m", "trajectory.csv");
  const nlohmann::json summary = run.value("summary", nlohmann::json::object());
  int count = 0;
  while (trajectory.has(fmt::format("x{}_m", count + 1))) ++count;
  if (count == 0) throw InputError("trajectory.csv", "no column x1_m", "a run needs aircraft");
  for (int i = 1; i <= count; ++i) {
    MapTrack track;
    track.name = fmt::format("aircraft {}", i);
    const auto& x = column(trajectory, fmt::format("x{}_m", i), "trajectory.csv");
    const auto& y = column(trajectory, fmt::format("y{}_m", i), "trajectory.csv");
    const double altitude =
        static_cast<std::size_t>(i - 1) < aircraft.size()
            ? number_at(aircraft[static_cast<std::size_t>(i - 1)], "altitude_m").value_or(0.0)
            : 0.0;
    const Table::NumberColumn height = heights(fmt::format("height{}_m", i), altitude);
    track.t_s = t_s;
    for (std::size_t r = 0; r < x.size(); ++r) track.position_m.emplace_back(x[r], y[r], height[r]);
    track.numbers.push_back({"altitude_m", altitude});
    for (const char* key : {"min_range_m", "max_range_m", "measured_fraction"}) {
      if (summary.contains(key) && summary[key].is_array() &&
          static_cast<std::size_t>(i - 1) < summary[key].size()) {
        track.numbers.push_back({key, json_number(summary[key][static_cast<std::size_t>(i - 1)])});
      }
    }
    map.aircraft.push_back(std::move(track));
  }
  map.target.name = "target";
  map.target.t_s = t_s;
  const Table::NumberColumn target_height = heights("target_height_m", target_altitude_m);
  for (std::size_t r = 0; r < target_x.size(); ++r) {
    map.target.position_m.emplace_back(target_x[r], target_y[r], target_height[r]);
  }
  map.target.numbers.push_back({"altitude_m", target_altitude_m});

  // The circle: the minimum standoff (summary.minimum_standoff_m; else the policy's).
  const nlohmann::json policy = scenario.value("policy", nlohmann::json::object());
  map.standoff_m = number_at(summary, "minimum_standoff_m")
                       .value_or(number_at(policy, "minimum_standoff_m")
                                     .value_or(number_at(policy, "standoff_m").value_or(0.0)));

  // Ellipses: every ellipse_every_s of run time (the first epoch at or after each multiple), and
  // the last epoch.
  const auto& k = column(information, "k", "information.csv");
  const auto& epoch_t = column(information, "t_s", "information.csv");
  const auto& p_xx = column(information, "p_xx_m2", "information.csv");
  const auto& p_xy = column(information, "p_xy_m2", "information.csv");
  const auto& p_yy = column(information, "p_yy_m2", "information.csv");
  const auto& eta = column(information, "eta_hat", "information.csv");
  const auto& rho = column(information, "rho_max_m", "information.csv");
  std::vector<std::size_t> chosen;
  double mark = options.ellipse_every_s;
  for (std::size_t e = 0; e < epoch_t.size() && options.ellipse_every_s > 0.0; ++e) {
    // A relative 1e-9 absorbs round-off of k·T_s against the multiple.
    if (epoch_t[e] >= mark * (1.0 - 1e-9)) {
      chosen.push_back(e);
      while (mark <= epoch_t[e] * (1.0 + 1e-9)) mark += options.ellipse_every_s;
    }
  }
  if (!epoch_t.empty() && (chosen.empty() || chosen.back() != epoch_t.size() - 1)) {
    chosen.push_back(epoch_t.size() - 1);
  }
  for (const std::size_t e : chosen) {
    const double row = k[e];
    if (!(row >= 0.0) || row >= static_cast<double>(target_x.size()) || row != std::floor(row)) {
      throw InputError("information.csv", fmt::format("k = {}", format_value(row)),
                       "every epoch k must be a row of trajectory.csv");
    }
    const std::size_t r = static_cast<std::size_t>(row);
    MapEpoch epoch;
    epoch.t_s = epoch_t[e];
    epoch.target_position_m = Eigen::Vector3d(target_x[r], target_y[r], target_height[r]);
    epoch.covariance_m2 << p_xx[e], p_xy[e], p_xy[e], p_yy[e];
    epoch.eta_hat = eta[e];
    epoch.rho_max_m = rho[e];
    map.epochs.push_back(epoch);
  }

  // The run's numbers: summary's scalars, then sigma_hat.
  for (const auto& [key, value] : summary.items()) {
    if (value.is_number() || (value.is_string() && key.rfind("final_", 0) == 0)) {
      try {
        map.numbers.push_back({key, json_number(value)});
      } catch (const InputError&) {
      }
    }
  }
  if (const std::optional<double> sigma_hat = number_at(run, "sigma_hat")) {
    map.numbers.push_back({"sigma_hat", *sigma_hat});
  }
  return map;
}

namespace {

std::string read_run_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError("run_dir", path.parent_path().string(),
                     fmt::format("has no readable {}; give a folder written by standoff simulate "
                                 "(without --summary-only)",
                                 path.filename().string()));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

MapRun map_run_from_folder(const std::filesystem::path& run_dir, const MapExportOptions& options) {
  const std::string run_text = read_run_file(run_dir / "run.json");
  const std::string trajectory_text = read_run_file(run_dir / "trajectory.csv");
  const std::string information_text = read_run_file(run_dir / "information.csv");
  nlohmann::json run;
  try {
    run = nlohmann::json::parse(run_text);
  } catch (const nlohmann::json::parse_error& error) {
    throw InputError((run_dir / "run.json").string(), "not JSON", error.what());
  }
  return map_run_from_tables(run, parse_number_csv(trajectory_text, (run_dir / "trajectory.csv").string()),
                             parse_number_csv(information_text, (run_dir / "information.csv").string()),
                             options);
}

}  // namespace standoff
