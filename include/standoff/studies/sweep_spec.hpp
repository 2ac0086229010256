#pragma once
// Sweep specs (docs/sweeps.md): a base scenario, the axes that vary it and the metrics to record.
//
//   base = "fig3_gvf.toml"              # relative to the spec; or inline [base.time],
//   [base.policy], ... metrics = ["final_eta_hat", "final_rho_max_m", "time_to_rho_max_s:5",
//   "min_range_m"]
//   [[axis]]
//   key = "policy.name"
//   values = ["gvf", "gvf_rad", "rad"]
//   [[zip]]                             # keys that take their i-th values together
//   [[zip.axis]]
//   key = "policy.separation_deg"
//   linspace = [0, 180, 7]
//   [[zip.axis]]
//   key = "aircraft[2].start.polar_angle_deg"
//   linspace = [0, 180, 7]
//   [montecarlo]                        # optional: an estimator in Monte Carlo per case
//   runs = 200
//   seed = 1
//
// Axes combine as a Cartesian product: the axes in the order written, then the zip groups in the
// order written, the first slowest (nested loops). A key is a scenario key path with 1-based
// aircraft indices ("aircraft[2].nominal_speed_mps"), "aircraft[*].<key>" for every aircraft, or
// the derived "sensor.sigma_hat" (σ̂ = r_min σ_θ / σ_R: sets sensor.range_sigma_m from the case's
// standoff and bearing noise). Every case is a scenario tree parsed by parse_scenario_json, so a
// case gets the same validation and messages as a scenario file; an invalid case is recorded with
// its message, not fatal.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "standoff/estimation/estimators.hpp"
#include "standoff/scenario.hpp"

namespace standoff::studies {

// One key and the values it takes, in order.
struct SweepAxis {
  std::string key;
  std::vector<nlohmann::json> values;
};

// One dimension of the Cartesian product: a single [[axis]], or a [[zip]] group whose axes (all of
// one length) take their i-th values together.
struct SweepDimension {
  std::vector<SweepAxis> axes;
  std::size_t size() const { return axes.empty() ? 0 : axes.front().values.size(); }
};

// A metric as requested in `metrics`: its name and its threshold (the ":X" part), if any.
struct MetricRequest {
  std::string name;                 // "time_to_rho_max_s"
  std::optional<double> threshold;  // X of "time_to_rho_max_s:5" (metres)
};

// [montecarlo]: the estimator run in Monte Carlo for every case (estimation/monte_carlo.hpp).
struct SweepMonteCarlo {
  long long runs = 100;
  std::uint64_t seed = 1;
  EstimatorSettings estimator;
};

struct SweepSpec {
  std::string source_name;  // for messages ("sweep.toml")
  std::string text;         // the spec as written (kept in results.sqlite)
  nlohmann::json base;      // the base scenario tree, before any axis is applied
  std::string base_source;  // the base scenario's file, or "<spec> [base]"
  std::vector<SweepDimension> dimensions;
  std::vector<MetricRequest> metrics;
  std::optional<SweepMonteCarlo> montecarlo;

  // The number of cases: the product of the dimensions' sizes (1 without any).
  std::size_t case_count() const;
  // Every axis, dimension by dimension: the axis columns of the results.
  std::vector<const SweepAxis*> axes() const;
  // What identifies the sweep's results: base, axes, metrics and [montecarlo] (not comments or
  // layout of the text). --resume refuses a database whose spec differs.
  nlohmann::json canonical() const;
};

// Parses and checks a sweep spec written in TOML. This is the one entry point for spec text
// (also the one a fuzzer calls): it reads nothing but `text`, except the base scenario file when
// `base = "file"` names one and base_directory is given (the file is read relative to it; without
// a base_directory a file base is refused). Messages are "<source>:<line>:<col>: <key> = <value>:
// <allowed>". Throws InputError; never runs a case.
SweepSpec parse_sweep_spec(std::string_view text, std::string_view source_name,
                           const std::optional<std::filesystem::path>& base_directory);
// Reads the spec file; the base file is relative to the spec's folder.
SweepSpec load_sweep_spec(const std::filesystem::path& path);
// The same reader over a JSON tree (Python dicts): same keys and messages, without locations;
// `base` must then be a table, or a path relative to base_directory.
SweepSpec parse_sweep_spec_json(const nlohmann::json& tree, std::string_view source_name,
                                const std::optional<std::filesystem::path>& base_directory);

// Sets `key` (a sweep key path) to `value` in a scenario tree. Degree/radian twins
// (separation_deg/separation_rad, ...) are exclusive, so setting one removes the other.
// sensor.sigma_hat is applied by expand (it needs the case's other values). Throws InputError
// naming `field` for a path that does not fit the tree (aircraft[3] of a team of two).
void set_key(nlohmann::json& tree, std::string_view key, const nlohmann::json& value,
             std::string_view field);

}  // namespace standoff::studies
