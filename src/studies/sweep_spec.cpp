// Sweep specs: TOML (through io's TomlTree, so messages are located like a scenario file's) or a
// JSON tree → SweepSpec. Structure and types are checked here; each case's scenario is checked by
// the scenario reader when the plan is made (sweep.cpp).
#include "standoff/studies/sweep_spec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "standoff/error.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/studies/sweep.hpp"

namespace standoff::studies {
namespace {

using json = nlohmann::json;

constexpr std::array<std::string_view, 6> kSpecKeys{"base",    "axis",       "zip",
                                                    "metrics", "montecarlo", "description"};
constexpr std::array<std::string_view, 4> kAxisKeys{"key", "values", "linspace", "logspace"};
constexpr std::array<std::string_view, 1> kZipKeys{"axis"};
constexpr std::array<std::string_view, 5> kMonteCarloKeys{"runs", "seed", "estimator", "init",
                                                          "particles"};
// Upper bounds on the number of cases and on the values of one linspace/logspace axis, so that a
// typo (linspace = [0, 1, 1e9], or axes whose product is 1e12) is refused before memory is spent
// on the expansion: each axis is checked against the product of the axes before it, so a spec
// never expands more than about kMaxAxisValues values in all.
constexpr std::size_t kMaxCases = 10'000'000;
constexpr std::size_t kMaxAxisValues = 100'000;

std::string describe(const json& value) {
  std::string text = value.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

std::string key_list(std::span<const std::string_view> keys) {
  std::string list;
  for (const auto key : keys) list += fmt::format("{}{}", list.empty() ? "" : ", ", key);
  return list;
}

class SpecReader {
 public:
  SpecReader(std::string_view source_name, const TomlTree* located,
             const std::optional<std::filesystem::path>& base_directory)
      : source_name_(source_name), located_(located), base_directory_(base_directory) {}

  SweepSpec read(const json& root) {
    if (!root.is_object())
      fail("sweep", describe(root), "must be a table of keys (base, axis, ...)");
    check_keys(root, "", kSpecKeys);
    SweepSpec spec;
    spec.source_name = source_name_;
    read_base(root, spec);
    if (const json* axes = find(root, "axis")) {
      const json& list = array_of_tables(*axes, "axis", "[[axis]]");
      for (std::size_t i = 0; i < list.size(); ++i) {
        spec.dimensions.push_back({{read_axis(list[i], element("axis", i), cases_before(spec))}});
      }
    }
    if (const json* zips = find(root, "zip")) {
      const json& list = array_of_tables(*zips, "zip", "[[zip]]");
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string path = element("zip", i);
        check_keys(list[i], path, kZipKeys);
        const json* members = find(list[i], "axis");
        if (members == nullptr) {
          fail(path, describe(list[i]),
               "needs two or more [[zip.axis]] tables (key and values|linspace|logspace each)");
        }
        const json& axes = array_of_tables(*members, path + ".axis", "[[zip.axis]]");
        if (axes.size() < 2) {
          fail(path, describe(list[i]),
               "a zip group needs two or more [[zip.axis]] tables; a single key is an [[axis]]");
        }
        SweepDimension dimension;
        const double before = cases_before(spec);
        for (std::size_t j = 0; j < axes.size(); ++j) {
          dimension.axes.push_back(read_axis(axes[j], element(path + ".axis", j), before));
          if (dimension.axes.back().values.size() != dimension.axes.front().values.size()) {
            fail(element(path + ".axis", j), describe(axes[j]),
                 fmt::format("a zip group's axes take their values together, so each needs as many "
                             "values as the first ({}), not {}",
                             dimension.axes.front().values.size(),
                             dimension.axes.back().values.size()));
          }
        }
        spec.dimensions.push_back(std::move(dimension));
      }
    }
    // One key may not be varied twice.
    std::vector<std::string> keys;
    for (const SweepDimension& dimension : spec.dimensions) {
      for (const SweepAxis& axis : dimension.axes) {
        if (std::find(keys.begin(), keys.end(), axis.key) != keys.end()) {
          fail("axis", fmt::format("\"{}\"", axis.key), "each key may be varied by one axis only");
        }
        keys.push_back(axis.key);
      }
    }
    read_metrics(root, spec);
    if (const json* montecarlo = find(root, "montecarlo")) read_montecarlo(*montecarlo, spec);
    return spec;
  }

 private:
  std::string prefix(std::string_view field) const {
    if (located_ != nullptr) return located_->prefix(field);
    return source_name_.empty() ? std::string() : fmt::format("{}: ", source_name_);
  }

  // The field and the value may hold user text (a key path, a metric name): escaped, so that the
  // message is one line (a fuzz finding).
  [[noreturn]] void fail(std::string_view field, std::string_view value,
                         std::string_view allowed) const {
    throw InputError(prefix(field) +
                     InputError(printable(field), printable(value), allowed).what());
  }

  static std::string element(std::string_view parent, std::size_t index) {
    return fmt::format("{}[{}]", parent, index + 1);
  }

  static const json* find(const json& table, std::string_view key) {
    const auto found = table.find(key);
    if (found == table.end() || found->is_null()) return nullptr;
    return &*found;
  }

  void check_keys(const json& table, std::string_view path,
                  std::span<const std::string_view> allowed) const {
    if (!table.is_object()) {
      fail(path, describe(table), fmt::format("must be a table (keys: {})", key_list(allowed)));
    }
    for (const auto& item : table.items()) {
      if (std::find(allowed.begin(), allowed.end(), item.key()) != allowed.end()) continue;
      const std::string suggestion = closest_name(item.key(), allowed);
      const std::string field = path.empty() ? item.key() : fmt::format("{}.{}", path, item.key());
      fail(field, describe(item.value()),
           fmt::format("unknown key{}; {}allowed: {}",
                       path.empty() ? "" : fmt::format(" in {}", path),
                       suggestion.empty() ? "" : fmt::format("did you mean \"{}\"? ", suggestion),
                       key_list(allowed)));
    }
  }

  const json& array_of_tables(const json& value, std::string_view field,
                              std::string_view toml_form) const {
    if (!value.is_array() || value.empty() ||
        !std::all_of(value.begin(), value.end(), [](const json& v) { return v.is_object(); })) {
      fail(field, describe(value),
           fmt::format("must be an array of tables (in TOML write {} once per entry)", toml_form));
    }
    return value;
  }

  double number(const json& value, std::string_view field, std::string_view what) const {
    if (!value.is_number())
      fail(field, describe(value), fmt::format("must be a number ({})", what));
    return value.get<double>();
  }

  // ---- base
  void read_base(const json& root, SweepSpec& spec) const {
    const json* base = find(root, "base");
    if (base == nullptr) {
      throw InputError(prefix("") +
                       "base: required key is missing (base = \"scenario.toml\", relative to the "
                       "spec, or an inline [base] table with the scenario's sections)");
    }
    if (base->is_object()) {
      spec.base = *base;
      // An inline base's files are relative to the spec's folder; the cases are parsed elsewhere.
      make_file_references_absolute(
          spec.base, base_directory_ ? *base_directory_
                                     : std::filesystem::path(source_name_).parent_path());
      spec.base_source = fmt::format("{} [base]", source_name_);
      try {
        parse_scenario_json(spec.base, spec.base_source);
      } catch (const Error& error) {
        throw InputError(prefix("base") + error.what());
      }
      return;
    }
    if (!base->is_string()) {
      fail("base", describe(*base),
           "must be a scenario file name (relative to the spec) or an inline [base] table");
    }
    if (!base_directory_) {
      fail("base", describe(*base),
           "a base file is not allowed here (no folder to read it from); give an inline [base] "
           "table");
    }
    const std::filesystem::path path = *base_directory_ / base->get<std::string>();
    std::string text;
    try {
      text = read_text_file(path, "scenario file");
    } catch (const InputError& error) {
      fail("base", describe(*base), error.what());
    }
    TomlTree tree = parse_toml_tree(text, path.string());
    // Check it now as a scenario file, with its own locations (a case's messages have none).
    parse_scenario_toml(text, path.string());
    spec.base = std::move(tree.tree);
    make_file_references_absolute(spec.base, path.parent_path());  // cases are parsed elsewhere
    spec.base_source = path.string();
  }

  // ---- axes
  // The number of cases of the dimensions read so far.
  static double cases_before(const SweepSpec& spec) {
    double product = 1.0;
    for (const SweepDimension& dimension : spec.dimensions) product *= double(dimension.size());
    return product;
  }

  // Refuses an axis of n values after dimensions of `before` cases when the product is too large.
  void check_case_count(double before, double n, const std::string& field,
                        const json& given) const {
    if (before * n > double(kMaxCases)) {
      fail(field, describe(given),
           fmt::format("the sweep would have {} cases; at most {} are allowed",
                       format_value(before * n), kMaxCases));
    }
  }

  // One [[axis]] or [[zip.axis]] table, after dimensions of `before` cases.
  SweepAxis read_axis(const json& table, const std::string& path, double before) const {
    check_keys(table, path, kAxisKeys);
    SweepAxis axis;
    const json* key = find(table, "key");
    if (key == nullptr || !key->is_string() || key->get<std::string>().empty()) {
      fail(path + ".key", key == nullptr ? "missing" : describe(*key),
           "must be a scenario key path such as \"policy.separation_deg\", "
           "\"aircraft[2].nominal_speed_mps\", \"aircraft[*].altitude_m\" or \"sensor.sigma_hat\"");
    }
    axis.key = key->get<std::string>();
    check_key_syntax(axis.key, path + ".key");
    const json* values = find(table, "values");
    const json* linspace = find(table, "linspace");
    const json* logspace = find(table, "logspace");
    const int given = (values != nullptr) + (linspace != nullptr) + (logspace != nullptr);
    if (given != 1) {
      fail(path, fmt::format("\"{}\"", axis.key),
           "give exactly one of values = [...], linspace = [from, to, n] or logspace = [from, to, "
           "n]");
    }
    if (values != nullptr) {
      if (!values->is_array() || values->empty()) {
        fail(path + ".values", describe(*values), "must be a non-empty array of values");
      }
      check_case_count(before, double(values->size()), path + ".values", *values);
      for (const json& value : *values) axis.values.push_back(value);
      return axis;
    }
    const bool logarithmic = logspace != nullptr;
    const std::string field = path + (logarithmic ? ".logspace" : ".linspace");
    const json& range = logarithmic ? *logspace : *linspace;
    if (!range.is_array() || range.size() != 3) {
      fail(field, describe(range), "must be [from, to, n]: two numbers and a count n >= 1");
    }
    const double from = number(range[0], field, "from");
    const double to = number(range[1], field, "to");
    const bool integral = range[2].is_number_integer() ||
                          (range[2].is_number_float() && std::isfinite(range[2].get<double>()) &&
                           std::floor(range[2].get<double>()) == range[2].get<double>());
    const double count = range[2].is_number() ? range[2].get<double>() : 0.0;
    if (!integral || count < 1.0 || count > double(kMaxAxisValues)) {
      fail(field, describe(range), fmt::format("n must be an integer in [1, {}]", kMaxAxisValues));
    }
    check_case_count(before, count, field, range);
    if (!std::isfinite(from) || !std::isfinite(to)) {
      fail(field, describe(range), "from and to must be finite");
    }
    if (logarithmic && !(from > 0.0 && to > 0.0)) {
      fail(field, describe(range),
           "from and to must be > 0 (they are the first and last values, not exponents)");
    }
    const auto n = static_cast<std::size_t>(count);
    const double a = logarithmic ? std::log10(from) : from;
    const double b = logarithmic ? std::log10(to) : to;
    for (std::size_t i = 0; i < n; ++i) {
      double value = 0.0;
      if (i == 0) {
        value = from;  // ends exact
      } else if (i + 1 == n) {
        value = to;
      } else {
        // b − a overflows for ends of opposite sign near the largest double: then the weighted
        // sum, which stays between the ends (otherwise the usual form, bit for bit as before).
        const double f = double(i) / double(n - 1);
        const double t =
            std::isfinite(b - a) ? a + (b - a) * double(i) / double(n - 1) : a * (1.0 - f) + b * f;
        value = logarithmic ? std::pow(10.0, t) : t;
      }
      axis.values.emplace_back(value);
    }
    return axis;
  }

  // "name(.name | [index] | [*])*" with 1-based indices.
  void check_key_syntax(const std::string& key, const std::string& field) const {
    std::size_t position = 0;
    bool expect_name = true;
    const auto bad = [&](std::string_view why) { fail(field, fmt::format("\"{}\"", key), why); };
    while (position < key.size()) {
      if (expect_name) {
        const std::size_t start = position;
        while (position < key.size() &&
               (std::isalnum(static_cast<unsigned char>(key[position])) || key[position] == '_')) {
          ++position;
        }
        if (position == start) bad("expected a key name such as policy.separation_deg");
        expect_name = false;
      } else if (key[position] == '.') {
        ++position;
        expect_name = true;
      } else if (key[position] == '[') {
        const std::size_t close = key.find(']', position);
        if (close == std::string::npos) bad("an index needs a closing ]");
        const std::string index = key.substr(position + 1, close - position - 1);
        const bool digits = !index.empty() && index.size() < 6 &&
                            std::all_of(index.begin(), index.end(), [](char c) {
                              return std::isdigit(static_cast<unsigned char>(c));
                            });
        if (index != "*" && (!digits || std::stoi(index) < 1)) {
          bad("an index is a 1-based number ([1], [2], ...) or [*] for every element");
        }
        position = close + 1;
      } else {
        bad("expected . or [ after a key name");
      }
    }
    if (expect_name) bad("a key path must end with a key name");
  }

  // ---- metrics
  void read_metrics(const json& root, SweepSpec& spec) const {
    const json* metrics = find(root, "metrics");
    std::vector<std::string> names;
    if (metrics == nullptr) {
      names = {"final_eta_hat", "final_rho_max_m", "min_range_m", "max_standoff_violation_m",
               "min_gamma_deg", "max_gamma_deg"};
    } else {
      if (!metrics->is_array() || metrics->empty() ||
          !std::all_of(metrics->begin(), metrics->end(),
                       [](const json& v) { return v.is_string(); })) {
        fail("metrics", describe(*metrics),
             "must be a non-empty array of metric names (docs/sweeps.md), e.g. [\"final_eta_hat\", "
             "\"time_to_rho_max_s:5\"]");
      }
      for (const json& name : *metrics) names.push_back(name.get<std::string>());
    }
    std::vector<std::string_view> known;
    for (const MetricInfo& info : metric_catalog()) known.push_back(info.name);
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::string field = element("metrics", i);
      MetricRequest request;
      const std::string& text = names[i];
      const auto colon = text.find(':');
      request.name = text.substr(0, colon);
      const auto info = std::find_if(metric_catalog().begin(), metric_catalog().end(),
                                     [&](const MetricInfo& m) { return m.name == request.name; });
      if (info == metric_catalog().end()) {
        const std::string suggestion = closest_name(request.name, known);
        fail(field, fmt::format("\"{}\"", text),
             fmt::format("unknown metric; {}known: {}",
                         suggestion.empty() ? "" : fmt::format("did you mean \"{}\"? ", suggestion),
                         key_list(known)));
      }
      if (colon != std::string::npos) {
        if (!info->takes_threshold) {
          fail(field, fmt::format("\"{}\"", text),
               fmt::format("{} takes no threshold (no \":X\")", request.name));
        }
        const std::string threshold = text.substr(colon + 1);
        double value = std::numeric_limits<double>::quiet_NaN();
        try {
          std::size_t used = 0;
          value = std::stod(threshold, &used);
          if (used != threshold.size()) value = std::numeric_limits<double>::quiet_NaN();
        } catch (const std::exception&) {
        }
        if (!(std::isfinite(value) && value > 0.0)) {
          fail(field, fmt::format("\"{}\"", text),
               "the threshold after ':' must be a number of metres > 0, e.g. "
               "\"time_to_rho_max_s:5\"");
        }
        request.threshold = value;
      } else if (request.name == "time_to_rho_max_s") {
        fail(
            field, fmt::format("\"{}\"", text),
            "needs its threshold in metres: \"time_to_rho_max_s:X\", e.g. \"time_to_rho_max_s:5\"");
      }
      if (info->needs_montecarlo && find(root, "montecarlo") == nullptr) {
        fail(field, fmt::format("\"{}\"", text),
             "needs a [montecarlo] table (runs, seed; optional estimator, init)");
      }
      const bool duplicate =
          std::any_of(spec.metrics.begin(), spec.metrics.end(), [&](const MetricRequest& m) {
            return m.name == request.name && m.threshold == request.threshold;
          });
      if (duplicate) fail(field, fmt::format("\"{}\"", text), "is listed twice");
      spec.metrics.push_back(request);
    }
  }

  void read_montecarlo(const json& table, SweepSpec& spec) const {
    check_keys(table, "montecarlo", kMonteCarloKeys);
    SweepMonteCarlo montecarlo;
    const json* runs = find(table, "runs");
    if (runs == nullptr || !runs->is_number_integer() || runs->get<long long>() < 1 ||
        runs->get<long long>() > 100'000'000) {
      fail("montecarlo.runs", runs == nullptr ? "missing" : describe(*runs),
           "must be an integer in [1, 100000000] (Monte Carlo runs per case)");
    }
    montecarlo.runs = runs->get<long long>();
    const json* seed = find(table, "seed");
    if (seed == nullptr || !seed->is_number_integer() || seed->get<long long>() < 0) {
      fail("montecarlo.seed", seed == nullptr ? "missing" : describe(*seed),
           "must be an integer >= 0 (every case uses this seed: its runs see the same noise)");
    }
    montecarlo.seed = static_cast<std::uint64_t>(seed->get<long long>());
    if (const json* estimator = find(table, "estimator")) {
      if (!estimator->is_string())
        fail("montecarlo.estimator", describe(*estimator), estimator_names_text());
      try {
        montecarlo.estimator.name =
            parse_estimator(estimator->get<std::string>(), "montecarlo.estimator");
      } catch (const InputError& error) {
        throw InputError(prefix("montecarlo.estimator") + error.what());
      }
    }
    if (const json* init = find(table, "init")) {
      if (!init->is_string()) fail("montecarlo.init", describe(*init), "prior or measurements");
      try {
        montecarlo.estimator.init =
            parse_initialisation(init->get<std::string>(), "montecarlo.init");
      } catch (const InputError& error) {
        throw InputError(prefix("montecarlo.init") + error.what());
      }
    }
    if (const json* particles = find(table, "particles")) {
      if (!particles->is_number_integer()) {
        fail("montecarlo.particles", describe(*particles),
             fmt::format("must be an integer in [1, {}]", kMaxParticles));
      }
      if (montecarlo.estimator.name != "pf") {
        fail("montecarlo.particles", describe(*particles), "applies to estimator = \"pf\" only");
      }
      try {
        check_particle_count(particles->get<long long>(), "montecarlo.particles");
      } catch (const InputError& error) {
        throw InputError(prefix("montecarlo.particles") + error.what());
      }
      montecarlo.estimator.particles = particles->get<long long>();
    }
    spec.montecarlo = montecarlo;
  }

  std::string source_name_;
  const TomlTree* located_;
  std::optional<std::filesystem::path> base_directory_;
};

// Splits "aircraft[2].start.polar_angle_deg" into names and indices (index: 1-based, 0 for [*]).
struct PathPart {
  std::string name;
  std::vector<int> indices;
};
std::vector<PathPart> split_key(std::string_view key) {
  std::vector<PathPart> parts;
  std::size_t position = 0;
  while (position < key.size()) {
    PathPart part;
    while (position < key.size() && key[position] != '.' && key[position] != '[') {
      part.name += key[position++];
    }
    while (position < key.size() && key[position] == '[') {
      const std::size_t close = key.find(']', position);
      const std::string_view index = key.substr(position + 1, close - position - 1);
      part.indices.push_back(index == "*" ? 0 : std::stoi(std::string(index)));
      position = close + 1;
    }
    if (position < key.size() && key[position] == '.') ++position;
    parts.push_back(std::move(part));
  }
  return parts;
}

// Keys that exclude each other: setting one removes the other.
std::optional<std::string> twin_key(const std::string& name) {
  const auto ends_with = [&](std::string_view suffix) {
    return name.size() > suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends_with("_deg")) return name.substr(0, name.size() - 4) + "_rad";
  if (ends_with("_rad")) return name.substr(0, name.size() - 4) + "_deg";
  return std::nullopt;
}

void set_path(json& node, std::span<const PathPart> parts, const json& value, std::string_view key,
              std::string_view field) {
  const PathPart& part = parts.front();
  if (!node.is_object()) {
    throw InputError(field, fmt::format("\"{}\"", key),
                     fmt::format("\"{}\" sits inside a value that is not a table", part.name));
  }
  json* target = &node[part.name];
  std::vector<json*> targets{target};
  for (const int index : part.indices) {
    std::vector<json*> next;
    for (json* element : targets) {
      if (!element->is_array()) {
        throw InputError(field, fmt::format("\"{}\"", key),
                         fmt::format("{} is not an array in the base scenario", part.name));
      }
      if (index == 0) {
        for (json& item : *element) next.push_back(&item);
      } else if (static_cast<std::size_t>(index) <= element->size()) {
        next.push_back(&(*element)[static_cast<std::size_t>(index - 1)]);
      } else {
        throw InputError(field, fmt::format("\"{}\"", key),
                         fmt::format("the base scenario has {} {} (indices count from 1)",
                                     element->size(), part.name));
      }
    }
    targets = std::move(next);
  }
  for (json* element : targets) {
    if (parts.size() == 1) {
      *element = value;
      if (const auto twin = twin_key(part.name); twin && part.indices.empty()) node.erase(*twin);
    } else {
      if (element->is_null()) *element = json::object();
      set_path(*element, parts.subspan(1), value, key, field);
    }
  }
}

// JSON text cannot hold inf or nan (nlohmann writes null); the readers take "inf" for a sigma.
json finite_text(const json& value) {
  if (value.is_number_float() && !std::isfinite(value.get<double>())) {
    return format_value(value.get<double>());
  }
  if (value.is_object() || value.is_array()) {
    json copy = value;
    for (auto& item : copy) item = finite_text(item);
    return copy;
  }
  return value;
}

}  // namespace

std::size_t SweepSpec::case_count() const {
  std::size_t count = 1;
  for (const SweepDimension& dimension : dimensions) count *= dimension.size();
  return count;
}

std::vector<const SweepAxis*> SweepSpec::axes() const {
  std::vector<const SweepAxis*> all;
  for (const SweepDimension& dimension : dimensions) {
    for (const SweepAxis& axis : dimension.axes) all.push_back(&axis);
  }
  return all;
}

nlohmann::json SweepSpec::canonical() const {
  json axes = json::array();
  json zips = json::array();
  for (const SweepDimension& dimension : dimensions) {
    json group = json::array();
    for (const SweepAxis& axis : dimension.axes) {
      group.push_back({{"key", axis.key}, {"values", finite_text(json(axis.values))}});
    }
    if (dimension.axes.size() == 1) {
      axes.push_back(group.front());
    } else {
      zips.push_back({{"axis", group}});
    }
  }
  json metric_names = json::array();
  for (const MetricRequest& metric : metrics) {
    metric_names.push_back(metric.threshold
                               ? fmt::format("{}:{}", metric.name, format_value(*metric.threshold))
                               : metric.name);
  }
  json tree = {{"base", finite_text(base)}, {"metrics", metric_names}};
  if (!axes.empty()) tree["axis"] = axes;
  if (!zips.empty()) tree["zip"] = zips;
  if (montecarlo) {
    tree["montecarlo"] = {{"runs", montecarlo->runs},
                          {"seed", montecarlo->seed},
                          {"estimator", montecarlo->estimator.name},
                          {"init", std::string(initialisation_name(montecarlo->estimator.init))}};
    // Only a particle filter has a particle count (other specs' trees are unchanged).
    if (montecarlo->estimator.name == "pf") {
      tree["montecarlo"]["particles"] = montecarlo->estimator.particles;
    }
  }
  return tree;
}

SweepSpec parse_sweep_spec(std::string_view text, std::string_view source_name,
                           const std::optional<std::filesystem::path>& base_directory) {
  const TomlTree tree = parse_toml_tree(text, source_name);
  SweepSpec spec = SpecReader(source_name, &tree, base_directory).read(tree.tree);
  spec.text = std::string(text);
  return spec;
}

SweepSpec load_sweep_spec(const std::filesystem::path& path) {
  const std::string text = read_text_file(path, "sweep spec");
  return parse_sweep_spec(
      text, path.string(),
      path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path());
}

SweepSpec parse_sweep_spec_json(const nlohmann::json& tree, std::string_view source_name,
                                const std::optional<std::filesystem::path>& base_directory) {
  SweepSpec spec = SpecReader(source_name, nullptr, base_directory).read(tree);
  spec.text = tree.dump(2);
  return spec;
}

void set_key(nlohmann::json& tree, std::string_view key, const nlohmann::json& value,
             std::string_view field) {
  // Derived keys: the target's speed along its base direction; the wind as speed and compass
  // direction even when the base gives its velocity.
  const bool target_by_course = tree.contains("target") && tree["target"].is_object() &&
                                !tree["target"].contains("velocity_mps");
  if (key == "target.course_deg" || (key == "target.speed_mps" && target_by_course)) {
    // The file's own form (speed_mps, course_deg); a velocity_mps base is converted to it
    // (course = compass direction of travel, clockwise from north = +y).
    json& target = tree["target"];
    if (!target.is_object()) target = json::object();
    if (target.contains("velocity_mps")) {
      const json velocity = target["velocity_mps"];
      double x = 0.0, y = 0.0;
      if (velocity.is_array() && velocity.size() == 2 && velocity[0].is_number() &&
          velocity[1].is_number()) {
        x = velocity[0].get<double>();
        y = velocity[1].get<double>();
      }
      target.erase("velocity_mps");
      target["speed_mps"] = std::hypot(x, y);
      double course = std::hypot(x, y) > 0.0 ? std::atan2(x, y) * 180.0 / M_PI : 0.0;
      if (course < 0.0) course += 360.0;
      target["course_deg"] = course;
    }
    if (!target.contains("speed_mps")) target["speed_mps"] = 0.0;
    if (!target.contains("course_deg")) target["course_deg"] = 0.0;
    target[key == "target.course_deg" ? "course_deg" : "speed_mps"] = value;
    return;
  }
  if (key == "target.speed_mps") {
    if (!value.is_number()) {
      throw InputError(field, describe(value), "must be a number (target speed in m/s)");
    }
    double dx = 1.0, dy = 0.0;
    if (tree.contains("target") && tree["target"].contains("velocity_mps")) {
      const json& velocity = tree["target"]["velocity_mps"];
      if (velocity.is_array() && velocity.size() == 2 && velocity[0].is_number() &&
          velocity[1].is_number()) {
        const double x = velocity[0].get<double>(), y = velocity[1].get<double>();
        if (std::hypot(x, y) > 0.0) {
          dx = x / std::hypot(x, y);
          dy = y / std::hypot(x, y);
        }
      }
    }
    const double speed = value.get<double>();
    tree["target"]["velocity_mps"] = json::array({speed * dx, speed * dy});
    return;
  }
  if (key == "wind.from_deg" || key == "wind.speed_mps") {
    json& wind = tree["wind"];
    if (!wind.is_object()) wind = json::object();
    if (wind.contains("velocity_mps")) {
      const json velocity = wind["velocity_mps"];
      double x = 0.0, y = 0.0;
      if (velocity.is_array() && velocity.size() == 2 && velocity[0].is_number() &&
          velocity[1].is_number()) {
        x = velocity[0].get<double>();
        y = velocity[1].get<double>();
      }
      // v = −speed [sin φ, cos φ] (x east, y north; φ the compass direction it blows from).
      wind.erase("velocity_mps");
      wind["speed_mps"] = std::hypot(x, y);
      double from = std::hypot(x, y) > 0.0 ? std::atan2(-x, -y) * 180.0 / M_PI : 0.0;
      if (from < 0.0) from += 360.0;
      wind["from_deg"] = from;
    }
    if (!wind.contains("speed_mps")) wind["speed_mps"] = 0.0;
    if (!wind.contains("from_deg")) wind["from_deg"] = 0.0;
    wind[key == "wind.from_deg" ? "from_deg" : "speed_mps"] = value;
    return;
  }
  const std::vector<PathPart> parts = split_key(key);
  set_path(tree, parts, value, key, field);
}

}  // namespace standoff::studies
