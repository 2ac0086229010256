// Scenario files: TOML → nlohmann::json (node by node, keeping inf/nan and each node's line and
// column) → one validating reader → Scenario. The reader checks structure and types (unknown
// keys, missing keys, wrong types, array lengths) and the degree-valued keys; the ranges of
// everything else are Scenario::validate()'s, so messages match those C++ and Python users get.
// The format is documented in docs/scenario-files.md.
// clang-format off
#include "toml_shim.hpp"  // first: it compiles toml++ into this file (header-only)
#include "standoff/io/scenario_file.hpp"
// clang-format on
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "standoff/error.hpp"
#include "standoff/geodesy/site.hpp"
#include "standoff/terrain/elevation.hpp"
#include "standoff/policies/registry.hpp"
#include "standoff/sensing/channels.hpp"

namespace standoff {
namespace {

// Loading resamples the raster onto the run's grid (a tenth of a second for the example, more
// for a large raster), and a sweep parses its base scenario once per case, mostly with the same
// terrain over the same area: the grids of the last few (file, its size and modification time,
// site, area) are kept and shared. Only an exact match is reused, so a case's heights never
// depend on which cases ran before it.
std::shared_ptr<const ElevationGrid> cached_elevation(const std::filesystem::path& path,
                                                      const LocalFrame& frame,
                                                      const LocalArea& area) {
  struct Entry {
    std::string key;
    std::shared_ptr<const ElevationGrid> grid;
  };
  static std::mutex mutex;
  static std::list<Entry> entries;  // most recent first
  constexpr std::size_t kKept = 8;
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  const auto modified = std::filesystem::last_write_time(path, error);
  if (error) return std::make_shared<const ElevationGrid>(load_elevation(path, frame, area));
  const Site& site = frame.site();
  const std::string key = fmt::format(
      "{}|{}|{}|{:a}|{:a}|{:a}|{:a}|{:a}|{:a}|{:a}", std::filesystem::absolute(path, error).string(),
      size, modified.time_since_epoch().count(), site.latitude_deg, site.longitude_deg,
      site.height_m, area.x_min_m, area.x_max_m, area.y_min_m, area.y_max_m);
  const std::lock_guard<std::mutex> lock(mutex);
  for (auto entry = entries.begin(); entry != entries.end(); ++entry) {
    if (entry->key == key) {
      entries.splice(entries.begin(), entries, entry);
      return entries.front().grid;
    }
  }
  auto grid = std::make_shared<const ElevationGrid>(load_elevation(path, frame, area));
  entries.push_front({key, grid});
  if (entries.size() > kKept) entries.pop_back();
  return grid;
}

using json = nlohmann::json;

constexpr double radians_per_degree = M_PI / 180.0;
constexpr double degrees_per_radian = 180.0 / M_PI;

// Where each node of a TOML document starts, keyed by its key path ("aircraft[2].position_m").
struct SourceLocation {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};
using LocationMap = std::unordered_map<std::string, SourceLocation>;

std::string join(std::string_view parent, std::string_view key) {
  return parent.empty() ? std::string(key) : fmt::format("{}.{}", parent, key);
}

std::string element(std::string_view parent, std::size_t zero_based_index) {
  return fmt::format("{}[{}]", parent, zero_based_index + 1);  // 1-based, as users count
}

// "source:line:column: ", or "line:column: " without a source name.
std::string location_prefix(std::string_view source_name, std::uint32_t line,
                            std::uint32_t column) {
  return source_name.empty() ? fmt::format("{}:{}: ", line, column)
                             : fmt::format("{}:{}:{}: ", source_name, line, column);
}

// ---- TOML → JSON ------------------------------------------------------------------------------

json toml_to_json(const toml::node& node, const std::string& path, LocationMap& locations) {
  if (!path.empty()) {
    const toml::source_region& source = node.source();
    locations[path] = SourceLocation{source.begin.line, source.begin.column};
  }
  switch (node.type()) {
    case toml::node_type::table: {
      json object = json::object();
      for (const auto& [key, child] : *node.as_table()) {
        object[std::string(key.str())] = toml_to_json(child, join(path, key.str()), locations);
      }
      return object;
    }
    case toml::node_type::array: {
      json array = json::array();
      const toml::array& items = *node.as_array();
      for (std::size_t index = 0; index < items.size(); ++index) {
        array.push_back(toml_to_json(*items.get(index), element(path, index), locations));
      }
      return array;
    }
    case toml::node_type::string:
      return node.as_string()->get();
    case toml::node_type::integer:
      return node.as_integer()->get();
    case toml::node_type::floating_point:
      return node.as_floating_point()->get();  // inf and nan survive in memory
    case toml::node_type::boolean:
      return node.as_boolean()->get();
    default: {
      // Dates and times: kept as their TOML text; every scenario key rejects them as a string.
      std::ostringstream text;
      if (const auto* date = node.as_date()) text << date->get();
      if (const auto* time = node.as_time()) text << time->get();
      if (const auto* date_time = node.as_date_time()) text << date_time->get();
      return text.str();
    }
  }
}

// ---- describing values in messages -----------------------------------------------------------

// At most `depth` levels of nested arrays are shown ("[...]" below): a message stays short, and
// a deeply nested tree (parse_scenario_json accepts any) cannot overflow the stack (found by
// fuzz/: 100 000 nested arrays).
std::string describe(const json& value, int depth = 3) {
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    case json::value_t::number_integer:
      return std::to_string(value.get<std::int64_t>());
    case json::value_t::number_unsigned:
      return std::to_string(value.get<std::uint64_t>());
    case json::value_t::number_float:
      return format_value(value.get<double>());
    case json::value_t::string:
      return fmt::format("\"{}\"", printable(value.get<std::string>()));
    case json::value_t::array: {
      if (depth <= 0 && !value.empty()) return "[...]";
      constexpr std::size_t shown = 6;
      std::string text = "[";
      for (std::size_t index = 0; index < value.size() && index < shown; ++index) {
        if (index > 0) text += ", ";
        text += describe(value[index], depth - 1);
      }
      if (value.size() > shown) text += fmt::format(", ... ({} elements)", value.size());
      return text + "]";
    }
    case json::value_t::object: {
      if (value.empty()) return "an empty table";
      std::string keys;
      for (const auto& item : value.items()) {
        keys += (keys.empty() ? "" : ", ") + printable(item.key());
      }
      return fmt::format("a table (keys: {})", keys);
    }
    default:
      return "an unsupported value";
  }
}

std::string type_name(const json& value) {
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return "an integer";
    case json::value_t::number_float:
      return "a float";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "a table";
    default:
      return "an unsupported value";
  }
}

std::string key_list(std::span<const std::string_view> keys) {
  std::string list;
  for (const auto key : keys) list += fmt::format("{}{}", list.empty() ? "" : ", ", key);
  return list;
}

// ---- the reader -------------------------------------------------------------------------------

constexpr std::array<std::string_view, 9> section_keys{
    "time", "target", "wind", "aircraft", "policy", "sensor", "estimation", "site", "terrain"};
constexpr std::array<std::string_view, 3> site_keys{"latitude_deg", "longitude_deg", "height_m"};
constexpr std::array<std::string_view, 2> geodetic_keys{"latitude_deg", "longitude_deg"};
constexpr std::array<std::string_view, 1> terrain_keys{"elevation_file"};
constexpr std::array<std::string_view, 2> altitude_reference_names{"site", "terrain"};
constexpr std::array<std::string_view, 2> time_keys{"step_s", "steps"};
constexpr std::array<std::string_view, 6> target_keys{"position_m", "velocity_mps", "speed_mps",
                                                      "course_deg", "altitude_m", "on_ground"};
constexpr std::array<std::string_view, 3> wind_keys{"velocity_mps", "speed_mps", "from_deg"};
constexpr std::array<std::string_view, 11> aircraft_keys{
    "position_m",   "heading_rad", "speed_limits_mps",   "nominal_speed_mps",
    "turn_rate_limit_radps", "altitude_m", "start", "navigation_sigma_m",
    "navigation_correlation_time_s", "altitude_reference", "power"};
// [[aircraft]] power = { ... } (flight_cost.hpp): every key required.
constexpr std::array<std::string_view, 7> power_keys{
    "mass_kg", "wing_area_m2", "cd0", "oswald_efficiency", "aspect_ratio", "air_density_kgpm3",
    "propulsive_efficiency"};
constexpr std::array<std::string_view, 2> start_keys{"on_orbit", "polar_angle_deg"};
// The keys every policy shares; a policy's own keys are its definition's (policies/registry.hpp).
constexpr std::array<std::string_view, 5> shared_policy_keys{
    "name", "standoff_m", "minimum_standoff_m", "separation_deg", "separation_rad"};
// The keys of [sensor]: each measurement channel's noise key(s) (sensing/channels.hpp; a channel
// in radians has <name>_sigma_deg and <name>_sigma_rad), then the limits'.
constexpr std::array<std::string_view, 6> sensor_limit_keys{
    "max_range_m",           "field_of_regard_deg",  "field_of_regard_rad",
    "detection_probability", "range_sigma_exponent", "range_sigma_reference_m"};

bool in_radians(const MeasurementChannel& channel) { return channel.unit() == "rad"; }

std::string radians_key(const MeasurementChannel& channel) {
  return fmt::format("{}_sigma_rad", channel.name());
}

// The _rad key of an angle channel's constant bias (information/nuisance.hpp), beside
// bias_sigma_key()'s ("bearing_bias_sigma_deg").
std::string bias_radians_key(const MeasurementChannel& channel) {
  return fmt::format("{}_bias_sigma_rad", channel.name());
}

const std::vector<std::string_view>& sensor_keys() {
  static const std::vector<std::string> channel_keys = [] {
    std::vector<std::string> keys;
    for (const MeasurementChannel* channel : measurement_channels()) {
      keys.emplace_back(channel->sigma_key());
      if (in_radians(*channel)) keys.push_back(radians_key(*channel));
    }
    for (const MeasurementChannel* channel : measurement_channels()) {
      keys.push_back(bias_sigma_key(*channel));
      if (in_radians(*channel)) keys.push_back(bias_radians_key(*channel));
    }
    return keys;
  }();
  static const std::vector<std::string_view> keys = [] {
    std::vector<std::string_view> all(channel_keys.begin(), channel_keys.end());
    all.insert(all.end(), sensor_limit_keys.begin(), sensor_limit_keys.end());
    return all;
  }();
  return keys;
}
constexpr std::array<std::string_view, 5> estimation_keys{
    "target_model", "prior_position_sigma_m", "prior_velocity_sigma_mps",
    "process_noise_acceleration_sigma_mps2", "process_noise_position_sigma_m"};
constexpr std::array<std::string_view, 2> target_model_names{"constant_velocity", "static"};

const char* const sigma_allowed = "must be > 0, or inf for a channel that carries no information";
// An angle noise below 0.05° (180 arcseconds) under a _deg key, or above 0.3 rad
// (17°) under a _rad key, is legal but most likely the other unit: 0.0087 is 0.5° in radians,
// and no gimballed sensor we know of is specified finer than 0.05° or coarser than 17°.
constexpr double kSmallestLikelySigmaDeg = 0.05;
constexpr double kLargestLikelySigmaRad = 0.3;
// A constant bias above 10° (a boresight misalignment) or a navigation error above 1 km is legal
// but most likely a unit slip (degrees under _rad, kilometres under _m): warned, not refused.
constexpr double kLargestLikelyBiasRad = 10.0 * 3.14159265358979323846 / 180.0;
constexpr double kLargestLikelyNavigationSigmaM = 1000.0;

class Reader {
 public:
  Reader(std::string_view source_name, const LocationMap* locations)
      : source_name_(source_name), locations_(locations) {}

  // Legal but probably unintended settings found by the last read(), located like errors.
  const std::vector<std::string>& warnings() const { return warnings_; }

  Scenario read(const json& root) {
    warnings_.clear();
    on_orbit_.clear();
    if (!root.is_object()) {
      fail("scenario", describe(root),
           "must be a table of sections (time, target, aircraft, policy; optional wind, "
           "sensor, estimation)");
    }
    check_keys(root, "", section_keys);

    Scenario scenario;
    // The site first: positions given as latitude and longitude need its frame.
    frame_.reset();
    if (const json* site = optional_section(root, "site")) {
      scenario.site = read_site(*site);
      try {
        frame_.emplace(*scenario.site);
      } catch (const InputError& error) {
        throw InputError(locate(error.what()));
      }
    }
    if (const json* terrain = optional_section(root, "terrain")) {
      scenario.terrain = read_terrain(*terrain);
    }
    read_time(require_section(root, "time", "step_s, steps"), scenario.time);
    read_target(require_section(root, "target", "position_m, velocity_mps"), scenario.target);
    if (const json* wind = optional_section(root, "wind")) {
      scenario.wind_velocity_mps = read_wind(*wind);
    }
    read_aircraft(root, scenario.aircraft, scenario.nuisance.navigation);
    read_policy(require_section(root, "policy", "name, standoff_m, separation_deg"),
                scenario.policy);
    if (const json* sensor = optional_section(root, "sensor"))
      read_sensor(*sensor, scenario.sensor, scenario.nuisance);
    if (const json* estimation = optional_section(root, "estimation")) {
      read_estimation(*estimation, scenario.estimation);
    }

    // Range checks: the struct-level ones, with this source's location in front.
    try {
      resolve_on_orbit_starts(scenario);
      scenario.validate();
      // The elevation grid over the area the run needs, once (terrain/elevation.hpp).
      if (scenario.terrain) {
        scenario.terrain->grid =
            cached_elevation(scenario.terrain->path, *frame_, scenario.terrain_area());
      }
    } catch (const InputError& error) {
      throw InputError(locate(error.what()));
    } catch (const InfeasibleError& error) {
      throw InfeasibleError(locate(error.what()));
    }
    for (const std::string& warning : scenario.warnings()) warnings_.push_back(locate(warning));
    return scenario;
  }

 private:
  // ---- messages
  std::string prefix(std::string_view field) const {
    if (locations_ != nullptr) {
      std::string path(field);
      while (!path.empty()) {
        if (const auto found = locations_->find(path); found != locations_->end()) {
          return location_prefix(source_name_, found->second.line, found->second.column);
        }
        const auto cut = path.find_last_of(".[");
        path.resize(cut == std::string::npos ? 0 : cut);
      }
    }
    return source_name_.empty() ? std::string() : fmt::format("{}: ", source_name_);
  }

  // A message "field = value: allowed" (from validate()) with the field's location in front.
  std::string locate(std::string_view message) const {
    const auto end = message.find(" = ");
    return prefix(end == std::string_view::npos ? std::string_view() : message.substr(0, end)) +
           std::string(message);
  }

  [[noreturn]] void fail(std::string_view field, std::string_view value,
                         std::string_view allowed) const {
    throw InputError(prefix(field) + InputError(field, value, allowed).what());
  }

  [[noreturn]] void missing(std::string_view field, std::string_view what) const {
    throw InputError(prefix(field) + fmt::format("{}: required key is missing ({})", field, what));
  }

  void check_keys(const json& table, std::string_view path,
                  std::span<const std::string_view> allowed,
                  std::string_view policy_name = {}) const {
    for (const auto& item : table.items()) {
      const std::string& key = item.key();
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      const std::string suggestion = closest_name(key, allowed);
      const std::string hint =
          suggestion.empty() ? std::string() : fmt::format("did you mean \"{}\"? ", suggestion);
      if (path.empty()) {
        fail(printable(key), describe(item.value()),
             fmt::format("unknown section; {}allowed sections: {}", hint, key_list(allowed)));
      }
      const std::string where = policy_name.empty()
                                    ? std::string(path)
                                    : fmt::format("[{}] for policy \"{}\"", path, policy_name);
      fail(join(path, printable(key)), describe(item.value()),
           fmt::format("unknown key in {}; {}allowed keys: {}", where, hint, key_list(allowed)));
    }
  }

  // ---- structure
  static const json* find(const json& table, std::string_view key) {
    const auto found = table.find(key);
    if (found == table.end() || found->is_null()) return nullptr;  // null (Python None) = absent
    return &*found;
  }

  const json* optional_section(const json& root, std::string_view key) const {
    const json* section = find(root, key);
    if (section != nullptr && !section->is_object()) {
      fail(key, describe(*section),
           fmt::format("must be a table (a [{}] section), not {}", key, type_name(*section)));
    }
    return section;
  }

  const json& require_section(const json& root, std::string_view key,
                              std::string_view contents) const {
    const json* section = optional_section(root, key);
    if (section == nullptr) {
      throw InputError(prefix("") +
                       fmt::format("[{}]: required section is missing (keys: {})", key, contents));
    }
    return *section;
  }

  const json& require(const json& table, std::string_view path, std::string_view key,
                      std::string_view what) const {
    const json* value = find(table, key);
    if (value == nullptr) missing(join(path, key), what);
    return *value;
  }

  // ---- values
  double number(const json& value, std::string_view field, std::string_view what) const {
    if (!value.is_number()) {
      fail(field, describe(value),
           fmt::format("must be a number ({}), not {}", what, type_name(value)));
    }
    return value.get<double>();
  }

  // A sigma: a number, or the string "inf" (JSON text cannot hold inf; scenario_to_json writes
  // the string).
  double sigma(const json& value, std::string_view field, std::string_view what) const {
    if (value.is_string()) {
      std::string text = value.get<std::string>();
      std::transform(text.begin(), text.end(), text.begin(),
                     [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (text == "inf" || text == "+inf" || text == "infinity") {
        return std::numeric_limits<double>::infinity();
      }
    }
    if (!value.is_number()) {
      fail(field, describe(value),
           fmt::format("must be a number ({}) or inf, not {}", what, type_name(value)));
    }
    return value.get<double>();
  }

  Eigen::Vector2d vector2(const json& value, std::string_view field, std::string_view what) const {
    const bool shaped =
        value.is_array() && value.size() == 2 && value[0].is_number() && value[1].is_number();
    if (!shaped) {
      const std::string found =
          value.is_array() ? fmt::format("{} elements", value.size()) : type_name(value);
      fail(field, describe(value),
           fmt::format("must be an array of 2 numbers, {} (found {})", what, found));
    }
    return {value[0].get<double>(), value[1].get<double>()};
  }

  std::string text(const json& value, std::string_view field, std::string_view what) const {
    if (!value.is_string()) {
      fail(field, describe(value),
           fmt::format("must be a string ({}), not {}", what, type_name(value)));
    }
    return value.get<std::string>();
  }

  // One of two exclusive keys (degrees or radians); nullopt when neither is given.
  std::optional<std::pair<std::string_view, const json*>> exclusive(
      const json& table, std::string_view path, std::string_view degrees_key,
      std::string_view radians_key) const {
    const json* degrees = find(table, degrees_key);
    const json* radians = find(table, radians_key);
    if (degrees != nullptr && radians != nullptr) {
      fail(
          join(path, radians_key), describe(*radians),
          fmt::format("give {} or {}, not both", join(path, degrees_key), join(path, radians_key)));
    }
    if (degrees != nullptr) return std::pair{degrees_key, degrees};
    if (radians != nullptr) return std::pair{radians_key, radians};
    return std::nullopt;
  }

  // ---- sections
  Site read_site(const json& section) const {
    check_keys(section, "site", site_keys);
    Site site;
    site.latitude_deg =
        number(require(section, "site", "latitude_deg", "geodetic latitude of the origin, degrees"),
               "site.latitude_deg", "geodetic latitude in degrees, [-90, 90]");
    site.longitude_deg = number(
        require(section, "site", "longitude_deg", "longitude of the origin, degrees east"),
        "site.longitude_deg", "longitude in degrees east");
    if (const json* height = find(section, "height_m")) {
      site.height_m = number(*height, "site.height_m", "height of the origin in metres");
    }
    return site;
  }

  TerrainOptions read_terrain(const json& section) const {
    check_keys(section, "terrain", terrain_keys);
    TerrainOptions terrain;
    terrain.elevation_file =
        text(require(section, "terrain", "elevation_file",
                     "path of an elevation raster GDAL reads (GeoTIFF, SRTM .hgt, DTED), "
                     "relative to the scenario file"),
             "terrain.elevation_file", "a path");
    // Relative to the scenario file's folder (the working folder for text with no file).
    const std::filesystem::path given(terrain.elevation_file);
    terrain.path = given.is_absolute()
                       ? given
                       : (std::filesystem::path(source_name_).parent_path() / given).lexically_normal();
    return terrain;
  }

  // A position: [x, y] in metres, or { latitude_deg, longitude_deg } with a [site].
  Eigen::Vector2d position(const json& value, std::string_view field, std::string_view what) const {
    if (!value.is_object()) return vector2(value, field, what);
    if (!frame_) {
      fail(field, describe(value),
           "a position given as { latitude_deg, longitude_deg } needs a [site] (latitude_deg, "
           "longitude_deg, height_m: the origin of the local frame); or give [x, y] in metres");
    }
    const std::string path(field);
    check_keys(value, path, geodetic_keys);
    const double latitude = number(require(value, path, "latitude_deg", "geodetic latitude, degrees"),
                                   join(path, "latitude_deg"), "degrees");
    const double longitude = number(require(value, path, "longitude_deg", "longitude, degrees east"),
                                    join(path, "longitude_deg"), "degrees");
    if (!(std::isfinite(latitude) && std::abs(latitude) <= 90.0)) {
      fail(join(path, "latitude_deg"), format_value(latitude),
           "must be a geodetic latitude in [-90, 90] degrees");
    }
    if (!std::isfinite(longitude)) {
      fail(join(path, "longitude_deg"), format_value(longitude),
           "must be a finite longitude in degrees east");
    }
    return local_of_geodetic(*frame_, latitude, longitude);
  }

  bool boolean(const json& value, std::string_view field, std::string_view what) const {
    if (!value.is_boolean()) {
      fail(field, describe(value), fmt::format("must be true or false ({}), not {}", what,
                                               type_name(value)));
    }
    return value.get<bool>();
  }

  void read_time(const json& section, TimeOptions& time) const {
    check_keys(section, "time", time_keys);
    time.step_s = number(require(section, "time", "step_s", "sample time T_s in seconds, > 0"),
                         "time.step_s", "sample time T_s in seconds");
    const json& steps = require(section, "time", "steps", "number of steps, an integer >= 1");
    const std::string allowed = fmt::format(
        "must be an integer in [1, {}] (the cap guards against exhausting memory: "
        "every step stores each aircraft's state)",
        max_time_steps);
    double count = 0.0;
    if (steps.is_number_integer()) {
      count = steps.is_number_unsigned() ? static_cast<double>(steps.get<std::uint64_t>())
                                         : static_cast<double>(steps.get<std::int64_t>());
    } else if (steps.is_number_float() && std::isfinite(steps.get<double>()) &&
               std::floor(steps.get<double>()) == steps.get<double>()) {
      count = steps.get<double>();  // 450.0 from a Python float is still a count
    } else if (!steps.is_number()) {
      fail("time.steps", describe(steps), fmt::format("{}, not {}", allowed, type_name(steps)));
    } else {
      fail("time.steps", describe(steps), allowed);
    }
    // Out-of-int values are refused here; the rest of the range is validate()'s.
    if (count < 1.0 || count > static_cast<double>(max_time_steps)) {
      fail("time.steps", describe(steps), allowed);
    }
    time.steps = static_cast<int>(count);
  }

  void read_target(const json& section, TargetOptions& target) const {
    check_keys(section, "target", target_keys);
    target.position_m = position(
        require(section, "target", "position_m",
                "initial target position [x, y] in metres, or { latitude_deg, longitude_deg } "
                "with a [site]"),
        "target.position_m", "[x, y] in metres");
    target.velocity_mps = read_target_velocity(section);
    if (const json* altitude = find(section, "altitude_m")) {
      target.altitude_m = number(*altitude, "target.altitude_m",
                                 "target altitude in metres above the reference plane, >= 0");
    }
    if (const json* ground = find(section, "on_ground")) {
      target.on_ground = boolean(*ground, "target.on_ground",
                                 "true: the target's height is the terrain's ([terrain])");
      if (target.on_ground && find(section, "altitude_m") != nullptr) {
        fail("target.altitude_m", describe(*find(section, "altitude_m")),
             "give target.altitude_m or target.on_ground = true, not both");
      }
    }
  }

  // [target]: velocity_mps = [x, y], or speed_mps with course_deg (the compass direction it
  // moves towards, degrees clockwise from north = +y; east = +x): v = speed [sin c, cos c].
  Eigen::Vector2d read_target_velocity(const json& section) const {
    const json* velocity = find(section, "velocity_mps");
    const json* speed = find(section, "speed_mps");
    const json* course = find(section, "course_deg");
    if (velocity != nullptr) {
      if (speed != nullptr || course != nullptr) {
        const std::string key = speed != nullptr ? "target.speed_mps" : "target.course_deg";
        fail(key, describe(speed != nullptr ? *speed : *course),
             "give target.velocity_mps = [x, y], or target.speed_mps with target.course_deg, "
             "not both");
      }
      return vector2(*velocity, "target.velocity_mps", "[x, y] in m/s");
    }
    if (speed == nullptr && course == nullptr) {
      missing("target.velocity_mps",
              "target velocity [x, y] in m/s ([0, 0] for a static target), or target.speed_mps "
              "with target.course_deg");
    }
    if (speed == nullptr) missing("target.speed_mps", "target speed in m/s, with course_deg");
    const double magnitude = number(*speed, "target.speed_mps", "target speed in m/s");
    if (!(std::isfinite(magnitude) && magnitude >= 0.0)) {
      fail("target.speed_mps", format_value(magnitude), "must be finite and >= 0 (m/s)");
    }
    if (course == nullptr) {
      if (magnitude == 0.0) return Eigen::Vector2d::Zero();
      missing("target.course_deg",
              "compass direction the target moves towards, degrees clockwise from north (+y): "
              "0 north, 90 east; with target.speed_mps");
    }
    const double compass = number(*course, "target.course_deg", "compass degrees");
    if (!(std::isfinite(compass) && std::abs(compass) <= 360.0)) {
      fail("target.course_deg", format_value(compass),
           "must be finite, in [-360, 360] (compass direction the target moves towards, degrees "
           "clockwise from north: 0 north, 90 east, 180 south, 270 west)");
    }
    const auto [sine, cosine] = compass_sin_cos(compass);
    return Eigen::Vector2d(magnitude * sine + 0.0, magnitude * cosine + 0.0);
  }

  // sin and cos of a compass angle in degrees, exact at multiples of 90° (so that "north" has no
  // 1e-16 east component).
  static std::pair<double, double> compass_sin_cos(double degrees) {
    const double quarter = degrees / 90.0;
    if (quarter == std::floor(quarter)) {
      const int q = ((static_cast<int>(quarter) % 4) + 4) % 4;
      constexpr std::array<std::pair<double, double>, 4> table{
          std::pair{0.0, 1.0}, std::pair{1.0, 0.0}, std::pair{0.0, -1.0}, std::pair{-1.0, 0.0}};
      return table[static_cast<std::size_t>(q)];
    }
    return {std::sin(degrees * radians_per_degree), std::cos(degrees * radians_per_degree)};
  }

  void read_aircraft(const json& root, std::vector<AircraftSpec>& aircraft,
                     std::vector<NavigationError>& navigation) const {
    const json* list = find(root, "aircraft");
    if (list == nullptr) {
      throw InputError(prefix("") +
                       "[[aircraft]]: required section is missing (one [[aircraft]] table per "
                       "aircraft, each with position_m and heading_rad)");
    }
    if (!list->is_array()) {
      fail("aircraft", describe(*list),
           fmt::format("must be an array of tables, one per aircraft (in TOML write "
                       "[[aircraft]], with double brackets, once per aircraft), not {}",
                       type_name(*list)));
    }
    for (std::size_t index = 0; index < list->size(); ++index) {
      const json& table = (*list)[index];
      const std::string path = element("aircraft", index);
      if (!table.is_object()) {
        fail(path, describe(table),
             fmt::format("must be a table (position_m, heading_rad, ...), not {}",
                         type_name(table)));
      }
      check_keys(table, path, aircraft_keys);
      AircraftSpec spec;
      if (const json* start = find(table, "start")) {
        on_orbit_.emplace_back(index, read_start(*start, table, path));
      } else {
        spec.position_m = position(require(table, path, "position_m",
                                          "initial position [x, y] in m; or start = { on_orbit = "
                                          "true, polar_angle_deg = ... }"),
                                  join(path, "position_m"), "[x, y] in metres");
        spec.heading_rad = number(require(table, path, "heading_rad",
                                          "initial heading in radians, counter-clockwise "
                                          "from +x"),
                                  join(path, "heading_rad"), "radians, counter-clockwise from +x");
      }
      if (const json* limits = find(table, "speed_limits_mps")) {
        const Eigen::Vector2d pair =
            vector2(*limits, join(path, "speed_limits_mps"), "[min, max] airspeed in m/s");
        spec.limits.min_speed_mps = pair.x();
        spec.limits.max_speed_mps = pair.y();
      }
      if (const json* nominal = find(table, "nominal_speed_mps")) {
        spec.nominal_speed_mps =
            number(*nominal, join(path, "nominal_speed_mps"), "nominal airspeed u_nom in m/s");
      } else if (const AircraftLimits& limits = spec.limits;
                 limits.min_speed_mps > 0.0 && limits.min_speed_mps <= limits.max_speed_mps &&
                 std::isfinite(limits.max_speed_mps) &&
                 (spec.nominal_speed_mps < limits.min_speed_mps ||
                  spec.nominal_speed_mps > limits.max_speed_mps)) {
        // The default u_nom = 20 m/s falls outside limits the file gave: say it was the default.
        fail(join(path, "nominal_speed_mps"),
             fmt::format("{} (the default)", format_value(spec.nominal_speed_mps)),
             fmt::format("must lie within {} = [{}, {}]; give nominal_speed_mps explicitly",
                         join(path, "speed_limits_mps"), format_value(spec.limits.min_speed_mps),
                         format_value(spec.limits.max_speed_mps)));
      }
      if (const json* turn = find(table, "turn_rate_limit_radps")) {
        spec.limits.turn_rate_limit_radps =
            number(*turn, join(path, "turn_rate_limit_radps"), "turn-rate limit in rad/s");
      }
      if (const json* altitude = find(table, "altitude_m")) {
        spec.altitude_m = number(*altitude, join(path, "altitude_m"),
                                 "flight altitude in metres above the reference plane, >= 0");
      }
      if (const json* reference = find(table, "altitude_reference")) {
        const std::string field = join(path, "altitude_reference");
        const std::string name = text(*reference, field, "\"site\" or \"terrain\"");
        if (name == "terrain") {
          spec.altitude_reference = AltitudeReference::terrain;
        } else if (name != "site") {
          const std::string suggestion = closest_name(name, altitude_reference_names);
          fail(field, describe(*reference),
               fmt::format("must be \"site\" (altitude_m in the site's vertical reference) or "
                           "\"terrain\" (altitude_m above the ground below the aircraft){}",
                           suggestion.empty() ? "" : fmt::format("; did you mean \"{}\"?",
                                                                 suggestion)));
        }
      }
      if (const json* power = find(table, "power")) spec.power = read_power(*power, path);
      aircraft.push_back(spec);
      read_navigation(table, path, index, navigation);
    }
    // Every aircraft gets an entry (zero for those without the keys) once one has one.
    if (!navigation.empty()) navigation.resize(aircraft.size());
  }

  // [[aircraft]] power = { mass_kg = ..., ... }: the drag polar and propulsion (flight_cost.hpp).
  // Types and presence here; the ranges are validate()'s (validate_power_model()).
  PowerModel read_power(const json& power, const std::string& path) const {
    const std::string field = join(path, "power");
    if (!power.is_object()) {
      fail(field, describe(power),
           fmt::format("must be a table, power = {{ mass_kg = 13.5, wing_area_m2 = 0.55, cd0 = "
                       "0.0437, oswald_efficiency = 0.9, aspect_ratio = 15.2, air_density_kgpm3 "
                       "= 1.2682, propulsive_efficiency = 0.5 }}, not {}",
                       type_name(power)));
    }
    check_keys(power, field, power_keys);
    const auto value = [&](std::string_view key, std::string_view what) {
      return number(require(power, field, key, fmt::format("{}; every key of power is required "
                                                           "(docs/scenario-files.md)",
                                                           what)),
                    join(field, key), what);
    };
    PowerModel model;
    model.mass_kg = value("mass_kg", "aircraft mass in kg, > 0");
    model.wing_area_m2 = value("wing_area_m2", "wing area S in m^2, > 0");
    model.cd0 = value("cd0", "parasitic drag coefficient C_D0, > 0");
    model.oswald_efficiency = value("oswald_efficiency", "span efficiency e in (0, 1]");
    model.aspect_ratio = value("aspect_ratio", "aspect ratio AR = b^2 / S, > 0");
    model.air_density_kgpm3 = value("air_density_kgpm3", "air density in kg/m^3, > 0");
    model.propulsive_efficiency =
        value("propulsive_efficiency", "thrust power / electrical power, in (0, 1]");
    return model;
  }

  // [[aircraft]] navigation_sigma_m = [horizontal, vertical] and navigation_correlation_time_s
  // (information/nuisance.hpp): the aircraft's own position error.
  void read_navigation(const json& table, const std::string& path, std::size_t index,
                       std::vector<NavigationError>& navigation) const {
    const json* sigmas = find(table, "navigation_sigma_m");
    const json* time = find(table, "navigation_correlation_time_s");
    if (sigmas == nullptr && time == nullptr) return;
    if (sigmas == nullptr) {
      missing(join(path, "navigation_sigma_m"),
              "[horizontal, vertical] standard deviations of the aircraft's navigation error in "
              "metres; required with navigation_correlation_time_s");
    }
    const std::string field = join(path, "navigation_sigma_m");
    const Eigen::Vector2d pair =
        vector2(*sigmas, field,
                "[horizontal, vertical] standard deviations of the aircraft's own position "
                "error in metres (horizontal: of each of east and north)");
    if (!(pair.x() >= 0.0 && pair.y() >= 0.0 && pair.x() <= max_plausible_magnitude &&
          pair.y() <= max_plausible_magnitude)) {
      fail(field, describe(*sigmas), "must be two numbers >= 0 and <= 1e9 (metres; 0: none)");
    }
    NavigationError error;
    error.horizontal_sigma_m = pair.x();
    error.vertical_sigma_m = pair.y();
    if (time != nullptr) {
      const std::string time_field = join(path, "navigation_correlation_time_s");
      error.correlation_time_s = number(
          *time, time_field,
          "correlation time of a Gauss-Markov navigation error in seconds; omit it for an error "
          "constant over the run");
      if (!(error.correlation_time_s > 0.0) || std::isinf(error.correlation_time_s)) {
        fail(time_field, describe(*time),
             "must be finite and > 0 s (omit it for an error constant over the run)");
      }
    }
    if (std::max(pair.x(), pair.y()) > kLargestLikelyNavigationSigmaM) {
      warnings_.push_back(prefix(field) +
                          fmt::format("{} = [{}, {}]: a navigation error of {} m is more than "
                                      "any GNSS or inertial solution we know of; kilometres "
                                      "typed as metres?",
                                      field, format_value(pair.x()), format_value(pair.y()),
                                      format_value(std::max(pair.x(), pair.y()))));
    }
    navigation.resize(index + 1);
    navigation[index] = error;
  }

  void read_policy(const json& section, PolicyParameters& policy) const {
    policy.name = text(require(section, "policy", "name", policy_names_text()), "policy.name",
                       policy_names_text());
    // The policy's own keys are its definition's; an unknown name is validate()'s to report.
    std::vector<std::string_view> allowed(shared_policy_keys.begin(), shared_policy_keys.end());
    std::vector<std::string> own;
    bool known_policy = true;
    try {
      for (const PolicyKey& key : find_policy(policy.name).keys) own.push_back(key.name);
    } catch (const InputError&) {
      known_policy = false;
    }
    if (!known_policy && printable(policy.name) != policy.name) {
      // validate() would quote the name as given, line breaks and all (found by fuzz/).
      fail("policy.name", describe(policy.name), "must be " + policy_names_text());
    }
    for (const std::string& key : own) allowed.push_back(key);
    if (known_policy) check_keys(section, "policy", allowed, policy.name);
    policy.standoff_m =
        number(require(section, "policy", "standoff_m", "standoff radius r_des in metres, > 0"),
               "policy.standoff_m", "standoff radius r_des in metres");
    if (const json* minimum = find(section, "minimum_standoff_m")) {
      policy.minimum_standoff_m =
          number(*minimum, "policy.minimum_standoff_m",
                 "the range no aircraft may come inside, metres; at most standoff_m");
    }
    const auto separation = exclusive(section, "policy", "separation_deg", "separation_rad");
    if (!separation && known_policy && !find_policy(policy.name).uses_separation) {
      policy.separation_rad = M_PI / 2.0;  // ignored by this policy
    } else if (!separation) {
      missing("policy.separation_deg",
              "desired phase separation γ_des in degrees, in [-180, 180]; or give "
              "policy.separation_rad");
    }
    if (!separation) {
      copy_policy_options(section, policy);
      return;
    }
    const std::string field = join("policy", separation->first);
    if (separation->first == "separation_deg") {
      const double degrees =
          number(*separation->second, field, "desired phase separation γ_des in degrees");
      if (!(std::abs(degrees) <= 180.0)) {
        fail(field, format_value(degrees),
             "must be finite, in [-180, 180] (desired phase separation γ_des in degrees)");
      }
      if (degrees != 0.0 && std::abs(degrees) <= 2.0 * M_PI) {
        // 1.5708 is π/2 written in the degree key: legal (a 1.6° separation), rarely meant.
        warnings_.push_back(
            prefix(field) +
            fmt::format("{} = {}: a separation of only {}°; if you meant radians, write "
                        "policy.separation_rad = {} ({:.4g}°)",
                        field, format_value(degrees), format_value(degrees), format_value(degrees),
                        degrees * degrees_per_radian));
      }
      policy.separation_rad = degrees * radians_per_degree;
    } else {
      policy.separation_rad =
          number(*separation->second, field, "desired phase separation γ_des in radians");
      if (std::isfinite(policy.separation_rad) && std::abs(policy.separation_rad) > M_PI &&
          std::abs(policy.separation_rad) <= 180.0) {
        fail(field, format_value(policy.separation_rad),
             fmt::format("must be in [-pi, pi] radians; this looks like degrees: write "
                         "policy.separation_deg = {}",
                         format_value(policy.separation_rad)));
      }
    }
    copy_policy_options(section, policy);
  }

  // Everything else is the policy's: resolve_policy_options() checks types, the definition
  // ranges (both through Scenario::validate(), located there).
  static void copy_policy_options(const json& section, PolicyParameters& policy) {
    policy.options = json::object();
    for (const auto& item : section.items()) {
      if (std::find(shared_policy_keys.begin(), shared_policy_keys.end(), item.key()) ==
          shared_policy_keys.end()) {
        policy.options[item.key()] = item.value();
      }
    }
  }

  static std::string policy_names_text() {
    std::string names;
    for (const std::string& name : available_policies()) {
      names += fmt::format("{}\"{}\"", names.empty() ? "" : ", ", name);
    }
    return "one of " + names;
  }

  // The unit of a channel's noise, in words.
  static std::string unit_words(std::string_view unit) {
    if (unit == "m") return "metres";
    if (unit == "m/s") return "metres per second";
    return std::string(unit);
  }

  // A sigma in degrees or radians (two exclusive keys), converted to radians; nullopt if absent.
  std::optional<double> angle_sigma(const json& section, std::string_view stem,
                                    std::string_view what) const {
    const std::string degrees_key = fmt::format("{}_sigma_deg", stem);
    const std::string radians_key = fmt::format("{}_sigma_rad", stem);
    const auto given = exclusive(section, "sensor", degrees_key, radians_key);
    if (!given) return std::nullopt;
    const std::string field = join("sensor", given->first);
    if (given->first == radians_key) {
      const double radians = sigma(*given->second, field, fmt::format("{} noise in radians", what));
      if (std::isfinite(radians) && radians > kLargestLikelySigmaRad) {
        // 0.5 typed under _rad for half a degree: legal (a 29° noise), rarely meant.
        warnings_.push_back(
            prefix(field) +
            fmt::format("{} = {}: a {} noise of {:.3g}°; if you meant degrees, write {} = {}",
                        field, format_value(radians), what, radians * degrees_per_radian,
                        join("sensor", degrees_key), format_value(radians)));
      }
      return radians;
    }
    const double degrees = sigma(*given->second, field, fmt::format("{} noise in degrees", what));
    if (!(degrees > 0.0)) fail(field, format_value(degrees), sigma_allowed);
    if (std::isfinite(degrees) && degrees < kSmallestLikelySigmaDeg) {
      // 0.0087 typed under _deg for half a degree in radians: legal (31 arcseconds), rarely meant.
      warnings_.push_back(
          prefix(field) +
          fmt::format("{} = {}: a {} noise of only {:.3g} arcseconds; if you meant radians, write "
                      "{} = {} ({:.4g}°)",
                      field, format_value(degrees), what, degrees * 3600.0,
                      join("sensor", radians_key), format_value(degrees),
                      degrees * degrees_per_radian));
    }
    return degrees * radians_per_degree;
  }

  // A channel's bias σ (0 allowed: none); angles in degrees or radians (two exclusive keys),
  // returned in the channel's unit. nullopt if absent.
  std::optional<double> bias_sigma(const json& section, const MeasurementChannel& channel) const {
    // Both keys live until the end of the function: `given` views one of them.
    const std::string degrees_key = bias_sigma_key(channel);
    const std::string radians_key = bias_radians_key(channel);
    std::optional<std::pair<std::string_view, const json*>> given;
    if (in_radians(channel)) {
      given = exclusive(section, "sensor", degrees_key, radians_key);
    } else if (const json* value = find(section, degrees_key)) {
      given = std::pair<std::string_view, const json*>{degrees_key, value};
    }
    if (!given) return std::nullopt;
    const std::string field = join("sensor", given->first);
    const bool degrees = in_radians(channel) && given->first == degrees_key;
    const std::string unit = in_radians(channel) ? (degrees ? "degrees" : "radians")
                                                 : unit_words(channel.unit());
    const double value = number(*given->second, field,
                                fmt::format("standard deviation of the constant {} bias per "
                                            "aircraft, in {}",
                                            channel.name(), unit));
    if (!(value >= 0.0) || value > max_plausible_magnitude) {
      fail(field, describe(*given->second),
           fmt::format("must be >= 0 and <= 1e9 ({}; 0: no bias)", unit));
    }
    const double in_unit = degrees ? value * radians_per_degree : value;
    if (in_radians(channel) && in_unit > kLargestLikelyBiasRad) {
      warnings_.push_back(prefix(field) +
                          fmt::format("{} = {}: a constant {} bias of {:.3g}° is more than any "
                                      "boresight misalignment we know of; {}?",
                                      field, format_value(value), channel.name(),
                                      in_unit * degrees_per_radian,
                                      degrees ? "radians typed under the _deg key, or a typo"
                                              : "degrees typed under the _rad key"));
    }
    return in_unit;
  }

  void read_sensor(const json& section, SensorModel& sensor, NuisanceModel& nuisance) const {
    check_keys(section, "sensor", sensor_keys());
    for (const MeasurementChannel* channel : measurement_channels()) {
      if (const std::optional<double> bias = bias_sigma(section, *channel)) {
        nuisance.bias_sigma[static_cast<std::size_t>(channel->channel())] = *bias;
      }
    }
    // Each measurement channel's noise, from the channel registry (sensing/channels.hpp). Which
    // channels together can locate the target is Scenario::validate()'s to judge (it knows the
    // altitudes the elevation channel needs).
    for (const MeasurementChannel* channel : measurement_channels()) {
      std::optional<double> value;
      if (in_radians(*channel)) {
        value = angle_sigma(section, channel->name(), channel->noise_name());
      } else if (const json* given = find(section, channel->sigma_key())) {
        value = sigma(*given, join("sensor", std::string(channel->sigma_key())),
                      fmt::format("{} in {}", channel->noise_name(), unit_words(channel->unit())));
      }
      if (!value) continue;
      sensor.*(channel->sigma_field()) = *value;
    }
    SensorLimits& limits = sensor.limits;
    if (const json* range = find(section, "max_range_m")) {
      limits.max_range_m = sigma(*range, "sensor.max_range_m",
                                 "largest slant range measured, metres; inf for no limit");
    }
    if (const auto field_of_regard =
            exclusive(section, "sensor", "field_of_regard_deg", "field_of_regard_rad")) {
      const std::string field = join("sensor", field_of_regard->first);
      const bool degrees = field_of_regard->first == "field_of_regard_deg";
      const Eigen::Vector2d pair =
          vector2(*field_of_regard->second, field,
                  degrees ? "[from, to] azimuth from the heading in degrees, counter-clockwise"
                          : "[from, to] azimuth from the heading in radians, counter-clockwise");
      if (degrees) {
        const double from = pair.x(), to = pair.y();
        if (!(std::isfinite(from) && std::isfinite(to) && std::abs(from) <= 360.0 &&
              std::abs(to) <= 360.0 && from < to && to - from <= 360.0)) {
          fail(field, describe(*field_of_regard->second),
               "must be [from, to] in degrees with -360 <= from < to <= 360 and to - from <= 360 "
               "(the sector runs counter-clockwise from `from` to `to`, measured from the "
               "aircraft's heading, e.g. [45, 135] for a left-looking sensor; an empty sector "
               "sees nothing)");
        }
        limits.field_of_regard_rad =
            std::array<double, 2>{from * radians_per_degree, to * radians_per_degree};
      } else {
        limits.field_of_regard_rad = std::array<double, 2>{pair.x(), pair.y()};
      }
    }
    if (const json* probability = find(section, "detection_probability")) {
      limits.detection_probability =
          number(*probability, "sensor.detection_probability",
                 "probability that a measurement in view arrives, in (0, 1]");
    }
    const json* exponent = find(section, "range_sigma_exponent");
    const json* reference = find(section, "range_sigma_reference_m");
    if (exponent != nullptr) {
      limits.range_sigma_exponent = number(*exponent, "sensor.range_sigma_exponent",
                                           "p of sigma_R(r) = sigma_R (r / r_ref)^p");
      if (reference == nullptr && limits.range_sigma_exponent != 0.0) {
        missing("sensor.range_sigma_reference_m",
                "r_ref of sigma_R(r) = sigma_R (r / r_ref)^p in metres: the slant range at which "
                "the range noise is sensor.range_sigma_m; required with range_sigma_exponent");
      }
    }
    if (reference != nullptr) {
      limits.range_sigma_reference_m =
          number(*reference, "sensor.range_sigma_reference_m",
                 "r_ref of sigma_R(r) = sigma_R (r / r_ref)^p in metres");
    }
  }

  void read_estimation(const json& section, EstimationOptions& estimation) const {
    check_keys(section, "estimation", estimation_keys);
    if (const json* model = find(section, "target_model")) {
      const std::string name =
          text(*model, "estimation.target_model", "\"constant_velocity\" or \"static\"");
      if (name == "constant_velocity") {
        estimation.target_model = TargetModel::constant_velocity;
      } else if (name == "static") {
        estimation.target_model = TargetModel::static_position;
      } else {
        const std::string suggestion = closest_name(name, target_model_names);
        fail("estimation.target_model", describe(*model),
             fmt::format(
                 "must be \"constant_velocity\" or \"static\"{}",
                 suggestion.empty() ? "" : fmt::format("; did you mean \"{}\"?", suggestion)));
      }
    }
    if (const json* sigma_m = find(section, "prior_position_sigma_m")) {
      estimation.prior_position_sigma_m = number(*sigma_m, "estimation.prior_position_sigma_m",
                                                 "prior position standard deviation in m");
    }
    if (const json* sigma_mps = find(section, "prior_velocity_sigma_mps")) {
      estimation.prior_velocity_sigma_mps =
          number(*sigma_mps, "estimation.prior_velocity_sigma_mps",
                 "prior velocity standard deviation in m/s");
    }
    if (const json* sigma = find(section, "process_noise_acceleration_sigma_mps2")) {
      estimation.process_noise_acceleration_sigma_mps2 =
          number(*sigma, "estimation.process_noise_acceleration_sigma_mps2",
                 "acceleration noise standard deviation in m/s^2");
    }
    if (const json* sigma = find(section, "process_noise_position_sigma_m")) {
      estimation.process_noise_position_sigma_m =
          number(*sigma, "estimation.process_noise_position_sigma_m",
                 "position random-walk standard deviation per step in m");
    }
  }

  // [wind]: velocity_mps = [x, y], or speed_mps and from_deg (meteorological: the compass
  // direction the wind blows from, degrees clockwise from north = +y; east = +x).
  Eigen::Vector2d read_wind(const json& wind) const {
    check_keys(wind, "wind", wind_keys);
    const json* velocity = find(wind, "velocity_mps");
    const json* speed = find(wind, "speed_mps");
    const json* from = find(wind, "from_deg");
    if (velocity != nullptr) {
      if (speed != nullptr || from != nullptr) {
        const std::string key = speed != nullptr ? "wind.speed_mps" : "wind.from_deg";
        fail(key, describe(speed != nullptr ? *speed : *from),
             "give wind.velocity_mps = [x, y], or wind.speed_mps with wind.from_deg, not both");
      }
      return vector2(*velocity, "wind.velocity_mps", "[x, y] in m/s");
    }
    if (speed == nullptr && from == nullptr) {
      missing("wind.velocity_mps",
              "wind velocity [x, y] in m/s, or wind.speed_mps and wind.from_deg");
    }
    if (speed == nullptr) missing("wind.speed_mps", "wind speed in m/s, with wind.from_deg");
    if (from == nullptr) {
      missing("wind.from_deg",
              "compass direction the wind blows from, degrees clockwise from north (+y), with "
              "wind.speed_mps");
    }
    const double magnitude = number(*speed, "wind.speed_mps", "wind speed in m/s");
    if (!(std::isfinite(magnitude) && magnitude >= 0.0)) {
      fail("wind.speed_mps", format_value(magnitude), "must be finite and >= 0 (m/s)");
    }
    const double compass = number(*from, "wind.from_deg", "compass degrees");
    if (!(std::isfinite(compass) && std::abs(compass) <= 360.0)) {
      fail("wind.from_deg", format_value(compass),
           "must be finite, in [-360, 360] (compass direction the wind blows from, degrees "
           "clockwise from north: 0 north, 90 east, 180 south, 270 west)");
    }
    // From compass φ the air moves towards φ + 180°: v = −speed [sin φ, cos φ] (x east, y north).
    const auto [sine, cosine] = compass_sin_cos(compass);
    return Eigen::Vector2d(-magnitude * sine + 0.0, -magnitude * cosine + 0.0);
  }

  // [[aircraft]] start = { on_orbit = true, polar_angle_deg = θ }: the polar angle in degrees.
  double read_start(const json& start, const json& table, const std::string& path) const {
    const std::string field = join(path, "start");
    if (!start.is_object()) {
      fail(field, describe(start),
           fmt::format("must be a table, start = {{ on_orbit = true, polar_angle_deg = 90 }}, not "
                       "{}",
                       type_name(start)));
    }
    check_keys(start, field, start_keys);
    for (const std::string_view key : {"position_m", "heading_rad"}) {
      if (const json* given = find(table, key)) {
        fail(join(path, key), describe(*given),
             fmt::format("not allowed with {}: the on-orbit start computes the position and "
                         "heading; give one or the other",
                         field));
      }
    }
    const json& on_orbit = require(start, field, "on_orbit", "true");
    if (!on_orbit.is_boolean() || !on_orbit.get<bool>()) {
      fail(join(field, "on_orbit"), describe(on_orbit),
           "must be true (to start elsewhere, give position_m and heading_rad instead of start)");
    }
    const std::string angle_field = join(field, "polar_angle_deg");
    const double degrees = number(
        require(start, field, "polar_angle_deg",
                "polar angle of the start seen from the target, degrees counter-clockwise from +x"),
        angle_field, "degrees counter-clockwise from +x, seen from the target");
    if (!(std::isfinite(degrees) && std::abs(degrees) <= 360.0)) {
      fail(angle_field, format_value(degrees),
           "must be finite, in [-360, 360] (polar angle of the start seen from the target, "
           "degrees counter-clockwise from +x)");
    }
    return degrees * radians_per_degree;
  }

  // Position and heading of the on-orbit starts, once the target, wind and policy are read. A
  // bad standoff or nominal speed is left for validate() to report with its own key.
  void resolve_on_orbit_starts(Scenario& scenario) const {
    for (const auto& [index, angle] : on_orbit_) {
      AircraftSpec& spec = scenario.aircraft[index];
      try {
        const AircraftState start = scenario.on_orbit_start(spec, angle);
        spec.position_m = start.position_m;
        spec.heading_rad = start.heading_rad;
      } catch (const Error&) {
        // A bad standoff, or no field heading at the nominal speed: validate() reports it with
        // its own key (policy.standoff_m, aircraft[i].nominal_speed_mps).
      }
    }
  }

  std::string source_name_;
  const LocationMap* locations_;
  std::optional<LocalFrame> frame_;  // the [site]'s frame while reading
  // Filled while reading (read_* are const readers of the tree; these are their side results).
  mutable std::vector<std::string> warnings_;
  mutable std::vector<std::pair<std::size_t, double>>
      on_orbit_;  // aircraft index, polar angle (rad)
};

// ---- writing ------------------------------------------------------------------------------------

json vector_json(const Eigen::Vector2d& vector) { return json::array({vector.x(), vector.y()}); }

json sigma_json(double value) {
  if (std::isinf(value) && value > 0) return "inf";
  return value;
}

// Degrees that convert back (d · π/180) to exactly `radians` when some double does; among those
// the shortest to print (so 90°, not 90.00000000000001°).
double degrees_for(double radians) {
  const double nearest = radians * degrees_per_radian;
  if (!std::isfinite(nearest)) return nearest;
  double best = nearest;
  std::size_t best_length = std::numeric_limits<std::size_t>::max();
  bool exact_found = false;
  double down = nearest;
  double up = nearest;
  std::vector<double> candidates{nearest};
  for (int step = 0; step < 4; ++step) {
    down = std::nextafter(down, -std::numeric_limits<double>::infinity());
    up = std::nextafter(up, std::numeric_limits<double>::infinity());
    candidates.push_back(down);
    candidates.push_back(up);
  }
  for (const double candidate : candidates) {
    const bool exact = candidate * radians_per_degree == radians;
    const std::size_t length = fmt::format("{}", candidate).size();
    if ((exact && !exact_found) || (exact == exact_found && length < best_length)) {
      best = candidate;
      best_length = length;
      exact_found = exact_found || exact;
    }
  }
  return best;
}

}  // namespace

Scenario parse_scenario_json(const nlohmann::json& tree, std::string_view source_name) {
  return Reader(source_name, nullptr).read(tree);
}

Scenario parse_scenario_json(const nlohmann::json& tree, std::string_view source_name,
                             std::vector<std::string>& warnings) {
  Reader reader(source_name, nullptr);
  Scenario scenario = reader.read(tree);
  warnings = reader.warnings();
  return scenario;
}

Scenario parse_scenario_toml(std::string_view text, std::string_view source_name,
                             std::vector<std::string>& warnings) {
  const TomlTree document = parse_toml_tree(text, source_name);
  LocationMap locations;
  for (const auto& [path, where] : document.locations) {
    locations.emplace(path, SourceLocation{where.first, where.second});
  }
  Reader reader(source_name, &locations);
  Scenario scenario = reader.read(document.tree);
  warnings = reader.warnings();
  return scenario;
}

Scenario parse_scenario_toml(std::string_view text, std::string_view source_name) {
  std::vector<std::string> ignored;
  return parse_scenario_toml(text, source_name, ignored);
}

Scenario load_scenario(const std::filesystem::path& path) {
  std::vector<std::string> ignored;
  return load_scenario(path, ignored);
}

// Found by fuzz/: a policy name, a key and a TOML error holding a line break (scenario files), a
// metric name (sweep specs).
std::string printable(std::string_view text) {
  std::string result;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      result += "\\n";
    } else if (c == '\r') {
      result += "\\r";
    } else if ((byte < 0x20 && c != '\t') || byte == 0x7f) {
      result += fmt::format("\\u{:04x}", byte);
    } else {
      result += c;
    }
  }
  return result;
}

std::string read_text_file(const std::filesystem::path& path, std::string_view what) {
  std::error_code status_error;
  if (std::filesystem::is_directory(path, status_error)) {
    throw InputError(what, path.string(), fmt::format("is a folder, not a .toml {}", what));
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    std::error_code error;
    const bool exists = std::filesystem::exists(path, error);
    throw InputError(what, path.string(),
                     exists ? "cannot be read (check its permissions)"
                            : fmt::format("does not exist (give the path of a .toml {})", what));
  }
  std::ostringstream contents;
  contents << file.rdbuf();
  if (file.bad()) throw InputError(what, path.string(), "could not be read to the end");
  return contents.str();
}

Scenario load_scenario(const std::filesystem::path& path, std::vector<std::string>& warnings) {
  return parse_scenario_toml(read_text_file(path, "scenario file"), path.string(), warnings);
}

std::string TomlTree::prefix(std::string_view key_path) const {
  std::string path(key_path);
  while (!path.empty()) {
    if (const auto found = locations.find(path); found != locations.end()) {
      return location_prefix(source_name, found->second.first, found->second.second);
    }
    const auto cut = path.find_last_of(".[");
    path.resize(cut == std::string::npos ? 0 : cut);
  }
  return source_name.empty() ? std::string() : fmt::format("{}: ", source_name);
}

TomlTree parse_toml_tree(std::string_view text, std::string_view source_name) {
  toml::table document;
  try {
    document = toml::parse(text, source_name);
  } catch (const toml::parse_error& error) {
    const toml::source_position& where = error.source().begin;
    std::string description = printable(error.description());
    // A second [aircraft] (single brackets) redefines the table: say how to write a team.
    if (description.find("'aircraft'") != std::string::npos) {
      description += "; write one [[aircraft]] (double brackets) per aircraft";
    }
    throw InputError(location_prefix(source_name, where.line, where.column) + description);
  }
  LocationMap locations;
  TomlTree result;
  result.tree = toml_to_json(document, "", locations);
  result.source_name = std::string(source_name);
  for (const auto& [path, where] : locations) {
    result.locations.emplace(path, std::pair{where.line, where.column});
  }
  return result;
}

nlohmann::json scenario_to_json(const Scenario& scenario) {
  json aircraft = json::array();
  const std::vector<NavigationError>& navigation = scenario.nuisance.navigation;
  for (std::size_t i = 0; i < scenario.aircraft.size(); ++i) {
    const AircraftSpec& spec = scenario.aircraft[i];
    aircraft.push_back({
        {"position_m", vector_json(spec.position_m)},
        {"heading_rad", spec.heading_rad},
        {"speed_limits_mps", json::array({spec.limits.min_speed_mps, spec.limits.max_speed_mps})},
        {"nominal_speed_mps", spec.nominal_speed_mps},
        {"turn_rate_limit_radps", spec.limits.turn_rate_limit_radps},
        {"altitude_m", spec.altitude_m},
    });
    if (spec.altitude_reference == AltitudeReference::terrain) {
      aircraft.back()["altitude_reference"] = "terrain";
    }
    // The power model only when the aircraft has one.
    if (spec.power) {
      const PowerModel& power = *spec.power;
      aircraft.back()["power"] = {{"mass_kg", power.mass_kg},
                                  {"wing_area_m2", power.wing_area_m2},
                                  {"cd0", power.cd0},
                                  {"oswald_efficiency", power.oswald_efficiency},
                                  {"aspect_ratio", power.aspect_ratio},
                                  {"air_density_kgpm3", power.air_density_kgpm3},
                                  {"propulsive_efficiency", power.propulsive_efficiency}};
    }
    // The navigation error only when the scenario has one (absent = none = the paper's team).
    if (i < navigation.size() && navigation[i].active()) {
      aircraft.back()["navigation_sigma_m"] =
          json::array({navigation[i].horizontal_sigma_m, navigation[i].vertical_sigma_m});
      if (std::isfinite(navigation[i].correlation_time_s)) {
        aircraft.back()["navigation_correlation_time_s"] = navigation[i].correlation_time_s;
      }
    }
  }
  const EstimationOptions& estimation = scenario.estimation;
  json estimation_json = json::object();
  if (estimation.target_model == TargetModel::constant_velocity) {
    estimation_json["target_model"] = "constant_velocity";
    // The Eq. 36 defaults, written out (the resolved scenario).
    estimation_json["prior_position_sigma_m"] = estimation.prior_position_sigma_m.value_or(1000.0);
    estimation_json["prior_velocity_sigma_mps"] =
        estimation.prior_velocity_sigma_mps.value_or(100.0);
  } else {
    estimation_json["target_model"] = "static";
    if (estimation.prior_position_sigma_m) {
      estimation_json["prior_position_sigma_m"] = *estimation.prior_position_sigma_m;
    }
    if (estimation.prior_velocity_sigma_mps) {
      estimation_json["prior_velocity_sigma_mps"] = *estimation.prior_velocity_sigma_mps;
    }
  }
  if (estimation.process_noise_acceleration_sigma_mps2) {
    estimation_json["process_noise_acceleration_sigma_mps2"] =
        *estimation.process_noise_acceleration_sigma_mps2;
  }
  if (estimation.process_noise_position_sigma_m) {
    estimation_json["process_noise_position_sigma_m"] = *estimation.process_noise_position_sigma_m;
  }
  const SensorModel& sensor = scenario.sensor;
  const auto angle_degrees = [](double radians) {
    return std::isinf(radians) ? radians : degrees_for(radians);
  };
  // Each channel's noise (angles in degrees): written when measured, and also as inf when the
  // default sensor measures that channel (so that the default does not come back on reading).
  json sensor_json = json::object();
  for (const MeasurementChannel* channel : measurement_channels()) {
    const double value = channel->sigma(sensor);
    if (std::isinf(value) && std::isinf(channel->sigma(SensorModel{}))) continue;
    sensor_json[std::string(channel->sigma_key())] =
        sigma_json(in_radians(*channel) ? angle_degrees(value) : value);
  }
  // Each channel's bias σ, when there is one (angles in degrees).
  for (const MeasurementChannel* channel : measurement_channels()) {
    const double bias = scenario.nuisance.bias_sigma[static_cast<std::size_t>(channel->channel())];
    if (bias > 0.0) sensor_json[bias_sigma_key(*channel)] = in_radians(*channel) ? degrees_for(bias) : bias;
  }
  const SensorLimits& limits = sensor.limits;
  if (!std::isinf(limits.max_range_m)) sensor_json["max_range_m"] = limits.max_range_m;
  if (limits.field_of_regard_rad) {
    sensor_json["field_of_regard_deg"] =
        json::array({degrees_for((*limits.field_of_regard_rad)[0]),
                     degrees_for((*limits.field_of_regard_rad)[1])});
  }
  if (limits.detection_probability != 1.0) {
    sensor_json["detection_probability"] = limits.detection_probability;
  }
  if (limits.range_sigma_exponent != 0.0) {
    sensor_json["range_sigma_exponent"] = limits.range_sigma_exponent;
    sensor_json["range_sigma_reference_m"] = limits.range_sigma_reference_m;
  }
  json policy_json = {{"name", scenario.policy.name},
                      {"standoff_m", scenario.policy.standoff_m},
                      {"separation_deg", degrees_for(scenario.policy.separation_rad)}};
  if (scenario.policy.minimum_standoff_m) {
    policy_json["minimum_standoff_m"] = *scenario.policy.minimum_standoff_m;
  }
  const json options = resolve_policy_options(scenario.policy);
  for (const auto& item : options.items()) policy_json[item.key()] = item.value();
  json tree = {
      {"time", {{"step_s", scenario.time.step_s}, {"steps", scenario.time.steps}}},
      {"target",
       {{"position_m", vector_json(scenario.target.position_m)},
        {"velocity_mps", vector_json(scenario.target.velocity_mps)},
        {"altitude_m", scenario.target.altitude_m}}},
      {"wind", {{"velocity_mps", vector_json(scenario.wind_velocity_mps)}}},
      {"aircraft", aircraft},
      {"policy", policy_json},
      {"sensor", sensor_json},
      {"estimation", estimation_json},
  };
  // The geodetic keys only when given, so that a scenario without them writes what it always did.
  if (scenario.target.on_ground) {
    tree["target"].erase("altitude_m");
    tree["target"]["on_ground"] = true;
  }
  if (scenario.site) {
    tree["site"] = {{"latitude_deg", scenario.site->latitude_deg},
                    {"longitude_deg", scenario.site->longitude_deg},
                    {"height_m", scenario.site->height_m}};
  }
  if (scenario.terrain) {
    // Absolute, so that the record reads back from any folder (run.json, recommended.toml).
    std::error_code error;
    const std::filesystem::path absolute = std::filesystem::absolute(scenario.terrain->path, error);
    tree["terrain"] = {
        {"elevation_file", (error ? scenario.terrain->path : absolute).lexically_normal().string()}};
  }
  return tree;
}

namespace {

// One value of scenario_to_json's tree as TOML text. Numbers are shortest round-trip ({fmt}'s
// default), with ".0" added to an integral float so that it stays a float; integers stay
// integers (time.steps); the string "inf" (an infinite sigma, which JSON text cannot hold)
// becomes the TOML float inf, which the reader accepts wherever it accepts the string. JSON's
// string escapes are valid TOML basic-string escapes. Arrays and objects are written inline.
std::string toml_value(const json& value) {
  switch (value.type()) {
    case json::value_t::number_float: {
      const double number = value.get<double>();
      if (std::isnan(number)) return "nan";
      if (std::isinf(number)) return number > 0 ? "inf" : "-inf";
      std::string text = fmt::format("{}", number);
      if (text.find_first_of(".en") == std::string::npos) text += ".0";
      return text;
    }
    case json::value_t::string:
      return value.get<std::string>() == "inf" ? "inf" : value.dump();
    case json::value_t::array: {
      std::vector<std::string> items;
      for (const json& item : value) items.push_back(toml_value(item));
      return fmt::format("[{}]", fmt::join(items, ", "));
    }
    case json::value_t::object: {
      std::vector<std::string> items;
      for (const auto& item : value.items()) {
        items.push_back(fmt::format("{} = {}", item.key(), toml_value(item.value())));
      }
      return fmt::format("{{ {} }}", fmt::join(items, ", "));
    }
    default:
      return value.dump();  // integers, booleans
  }
}

void write_toml_table(std::ostringstream& text, std::string_view header, const json& table) {
  text << header << '\n';
  for (const auto& item : table.items()) {
    if (!item.value().is_null()) text << item.key() << " = " << toml_value(item.value()) << '\n';
  }
  text << '\n';
}

}  // namespace

void make_file_references_absolute(nlohmann::json& tree, const std::filesystem::path& folder) {
  if (!tree.is_object()) return;
  const auto terrain = tree.find("terrain");
  if (terrain == tree.end() || !terrain->is_object()) return;
  const auto file = terrain->find("elevation_file");
  if (file == terrain->end() || !file->is_string()) return;
  const std::filesystem::path given(file->get<std::string>());
  if (given.is_absolute()) return;
  std::error_code error;
  const std::filesystem::path absolute = std::filesystem::absolute(folder / given, error);
  *file = (error ? folder / given : absolute).lexically_normal().string();
}

std::string scenario_to_toml(const Scenario& scenario, std::string_view header) {
  return scenario_tree_to_toml(scenario_to_json(scenario), header);
}

std::string scenario_tree_to_toml(const nlohmann::json& tree, std::string_view header) {
  std::ostringstream text;
  std::istringstream lines{std::string(header)};
  for (std::string line; std::getline(lines, line);) {
    text << (line.empty() ? "#" : "# " + line) << '\n';
  }
  if (!header.empty()) text << '\n';
  // Sections in the order of docs/scenario-files.md's complete file; absent ones left out.
  const auto present = [&](const char* section) {
    return tree.contains(section) && !tree[section].is_null();
  };
  for (const char* section : {"site", "terrain", "time", "target", "wind"}) {
    if (present(section)) write_toml_table(text, fmt::format("[{}]", section), tree[section]);
  }
  if (present("aircraft")) {
    for (const json& aircraft : tree["aircraft"]) write_toml_table(text, "[[aircraft]]", aircraft);
  }
  for (const char* section : {"policy", "sensor", "estimation"}) {
    if (present(section)) write_toml_table(text, fmt::format("[{}]", section), tree[section]);
  }
  std::string written = text.str();
  written.pop_back();  // one newline at the end
  return written;
}

}  // namespace standoff
