// The explorer's entry points (embind): the standoff library compiled to WebAssembly, called by
// web/page/explorer.js. Everything crosses as JSON text (scenarios, policies, messages) or as
// Float64Array copies (per-row series), so the page holds no pointer into the module's memory.
//
//   policies()                      the registry: name, summary, keys (default, unit, meaning)
//   parseToml(text, source_name)    a dropped scenario file, read by the CLI's reader
//   scenarioToml(json_text, header) the page's scenario as TOML that `standoff simulate` reads
//   run(json_text, curve_points)    simulate + information + η̂_final against σ̂ (Fig. 11 curve)
//   version()                       standoff's version
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "standoff/error.hpp"
#include "standoff/information/basis.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/policies/registry.hpp"
#include "standoff/simulation.hpp"
#include "standoff/version.hpp"

namespace standoff::web {
namespace {

using emscripten::val;
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

double elapsed_ms(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// A copy (not a view) of n doubles as a JavaScript Float64Array.
val float64_array(const double* data, Eigen::Index n) {
  return val::global("Float64Array")
      .new_(emscripten::typed_memory_view(static_cast<std::size_t>(n), data));
}
val float64_array(const Eigen::VectorXd& vector) {
  return float64_array(vector.data(), vector.size());
}
// One Float64Array per column (aircraft) of a row-per-step matrix.
val columns(const Eigen::MatrixXd& matrix) {
  val list = val::array();
  for (Eigen::Index i = 0; i < matrix.cols(); ++i) {
    list.call<void>("push", float64_array(matrix.col(i).data(), matrix.rows()));
  }
  return list;
}

// JSON numbers cannot be inf; the page reads these strings back with Number().
json number_or_text(double value) {
  if (std::isfinite(value)) return value;
  return std::isnan(value) ? json("nan") : json(value > 0 ? "inf" : "-inf");
}

val failure(const std::string& message) {
  val out = val::object();
  out.set("ok", false);
  out.set("error", message);
  return out;
}

std::string policies() {
  json list = json::array();
  for (const std::string& name : available_policies()) {
    const PolicyDefinition& definition = find_policy(name);
    json keys = json::array();
    for (const PolicyKey& key : definition.keys) {
      keys.push_back({{"name", key.name},
                      {"default", key.default_value},
                      {"unit", key.unit},
                      {"description", key.description}});
    }
    list.push_back({{"name", definition.name},
                    {"summary", definition.summary},
                    {"keys", keys},
                    {"places_aircraft", definition.places_aircraft},
                    {"depends_on_sensor", definition.depends_on_sensor}});
  }
  return list.dump();
}

std::string parse_toml(const std::string& text, const std::string& source_name) {
  try {
    std::vector<std::string> warnings;
    const Scenario scenario = parse_scenario_toml(text, source_name, warnings);
    return json{{"ok", true}, {"scenario", scenario_to_json(scenario)}, {"warnings", warnings}}
        .dump();
  } catch (const Error& error) {
    return json{{"ok", false}, {"error", error.what()}}.dump();
  }
}

std::string scenario_toml(const std::string& scenario_json, const std::string& header) {
  try {
    const Scenario scenario = parse_scenario_json(json::parse(scenario_json), "");
    return json{{"ok", true}, {"toml", scenario_to_toml(scenario, header)}}.dump();
  } catch (const Error& error) {
    return json{{"ok", false}, {"error", error.what()}}.dump();
  } catch (const json::exception& error) {
    return json{{"ok", false}, {"error", error.what()}}.dump();
  }
}

// η̂_K (the final epoch) for each σ̂ of `sigma_hat`, σ_θ fixed at the scenario's and
// σ_R = r_min σ_θ / σ̂, on this scenario's trajectory (docs/design.md, fact 1). Without process
// noise through the information basis (fact 2); with it, one recursion per σ̂.
Eigen::VectorXd eta_hat_against_sigma_hat(const Scenario& scenario, const Trajectory& trajectory,
                                          const Eigen::VectorXd& sigma_hat) {
  const SensingGeometry geometry = trajectory.sensing_geometry();
  const InformationOptions options = scenario.information_options();
  const double standoff_m = scenario.policy.standoff_m;
  const SensorModel& sensor = scenario.sensor;
  if (!options.process_noise || options.process_noise->isZero(0.0)) {
    const InformationBasis basis(geometry, options, sensor.limits);
    return basis.eta_hat(basis.epochs(), sigma_hat, standoff_m, sensor.bearing_sigma_rad,
                         sensor.elevation_sigma_rad);
  }
  Eigen::VectorXd eta_hat(sigma_hat.size());
  for (Eigen::Index i = 0; i < sigma_hat.size(); ++i) {
    SensorModel swept = sensor;
    swept.range_sigma_m = sigma_hat[i] > 0.0 ? standoff_m * sensor.bearing_sigma_rad / sigma_hat[i]
                                             : std::numeric_limits<double>::infinity();
    const InformationHistory history = information_history(geometry, swept, options, standoff_m);
    eta_hat[i] = history.eta_hat[history.epochs() - 1];
  }
  return eta_hat;
}

val run(const std::string& scenario_json, int curve_points) {
  const Clock::time_point start = Clock::now();
  try {
    std::vector<std::string> warnings;
    const Scenario scenario = parse_scenario_json(json::parse(scenario_json), "", warnings);
    const double parse_ms = elapsed_ms(start);
    const Trajectory trajectory = simulate(scenario);
    const double simulate_ms = elapsed_ms(start) - parse_ms;
    const InformationHistory history = scenario_information(scenario, trajectory);
    const double information_ms = elapsed_ms(start) - parse_ms - simulate_ms;
    // The same visibility warnings and fractions as `standoff simulate` (docs/tables.md).
    const Visibility visibility = trajectory.visibility(scenario.sensor.limits);
    for (std::string& warning : visibility_warnings(visibility, scenario.sensor.limits)) {
      warnings.push_back(std::move(warning));
    }
    std::vector<double> measured_fraction;
    for (int i = 0; i < visibility.aircraft(); ++i) {
      measured_fraction.push_back(visibility.measured_fraction(i));
    }

    val out = val::object();
    out.set("ok", true);
    json meta = {
        {"scenario", scenario_to_json(scenario)},
        {"warnings", warnings},
        {"sigma_hat", number_or_text(scenario.sensor.sigma_hat(scenario.policy.standoff_m))},
        {"has_velocity", history.has_velocity},
        {"aircraft", trajectory.aircraft()},
        {"measured_fraction", measured_fraction}};
    const int last = history.epochs() - 1;
    meta["final_eta_hat"] = number_or_text(history.eta_hat[last]);
    meta["final_rho_max_m"] = number_or_text(history.rho_max_m[last]);
    meta["final_singular"] = static_cast<bool>(history.singular[last]);

    out.set("time_s", float64_array(trajectory.time_s));
    out.set("x_m", columns(trajectory.x_m));
    out.set("y_m", columns(trajectory.y_m));
    out.set("heading_rad", columns(trajectory.heading_rad));
    out.set("speed_mps", columns(trajectory.speed_mps));
    out.set("range_m", columns(trajectory.range_m));
    out.set("target_x_m", float64_array(trajectory.target_x_m));
    out.set("target_y_m", float64_array(trajectory.target_y_m));
    out.set("gamma_rad", float64_array(trajectory.gamma_rad));
    const auto measured = trajectory.measured(scenario.sensor.limits);
    out.set("measured", columns(measured.cast<double>()));

    Eigen::VectorXd epoch_time_s = history.epoch.cast<double>() * scenario.time.step_s;
    out.set("epoch_time_s", float64_array(epoch_time_s));
    out.set("eta_hat", float64_array(history.eta_hat));
    out.set("rho_max_m", float64_array(history.rho_max_m));
    out.set("p_xx_m2", float64_array(history.position_covariance_m2.col(0).eval()));
    out.set("p_xy_m2", float64_array(history.position_covariance_m2.col(1).eval()));
    out.set("p_yy_m2", float64_array(history.position_covariance_m2.col(2).eval()));

    // The Fig. 11 curve of this scenario: log-spaced σ̂ from 1e-2 to 1e2, and the current σ̂
    // evaluated the same way (a check: it must equal final_eta_hat).
    const Clock::time_point curve_start = Clock::now();
    if (std::isfinite(scenario.sensor.bearing_sigma_rad) && curve_points >= 2 &&
        !find_policy(scenario.policy.name).depends_on_sensor) {
      Eigen::VectorXd sigma_hat(curve_points + 1);
      for (int i = 0; i < curve_points; ++i) {
        sigma_hat[i] = std::pow(10.0, -2.0 + 4.0 * i / (curve_points - 1));
      }
      sigma_hat[curve_points] = scenario.sensor.sigma_hat(scenario.policy.standoff_m);
      const Eigen::VectorXd eta_hat = eta_hat_against_sigma_hat(scenario, trajectory, sigma_hat);
      out.set("curve_sigma_hat", float64_array(sigma_hat.data(), curve_points));
      out.set("curve_eta_hat", float64_array(eta_hat.data(), curve_points));
      meta["curve_eta_hat_at_sigma_hat"] = number_or_text(eta_hat[curve_points]);
    } else {
      meta["curve_note"] = std::isfinite(scenario.sensor.bearing_sigma_rad)
                               ? "the policy depends on the sensor: one simulation per sigma_hat"
                               : "range only (sigma_theta = inf): sigma_hat is infinite";
    }
    const double curve_ms = elapsed_ms(curve_start);
    meta["timing_ms"] = {{"parse", parse_ms},
                         {"simulate", simulate_ms},
                         {"information", information_ms},
                         {"curve", curve_ms},
                         {"total", elapsed_ms(start)}};
    out.set("meta", meta.dump());
    return out;
  } catch (const Error& error) {
    return failure(error.what());
  } catch (const json::exception& error) {
    return failure(std::string("scenario: ") + error.what());
  }
}

}  // namespace
}  // namespace standoff::web

EMSCRIPTEN_BINDINGS(standoff) {
  emscripten::function("policies", &standoff::web::policies);
  emscripten::function("parseToml", &standoff::web::parse_toml);
  emscripten::function("scenarioToml", &standoff::web::scenario_toml);
  emscripten::function("run", &standoff::web::run);
  emscripten::function(
      "version", +[] { return std::string(standoff::kVersion); });
}
