// `standoff simulate SCENARIO.toml --out DIR`: one closed-loop run and the information it yields.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>
#include <vector>

#include "commands.hpp"
#include "python_runner.hpp"
#include "standoff/error.hpp"
#include "standoff/estimation/monte_carlo.hpp"
#include "standoff/information/circular_error.hpp"
#include "standoff/io/run_tables.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/simulation.hpp"
#include "standoff/version.hpp"

namespace standoff::cli {
namespace {

struct SimulateArguments {
  std::string scenario_path;
  std::string out;
  bool summary_only = false;
  bool force = false;
  bool plot = false;
  long long seed = 1;  // knowledge = "estimate": the realisation's measurement noise
  bool seed_given = false;
  std::string estimator = "ekf";
  std::string init = "measurements";
  std::vector<std::string> export_formats;  // --export: run.geojson, run.kml, run.czml
};

// What `standoff simulate` writes into --out; anything else there is someone else's.
constexpr std::array<std::string_view, 8> kRunFiles{
    "run.json", "trajectory.csv", "information.csv", "run.png", "run.svg",
    "run.geojson", "run.kml", "run.czml"};

}  // namespace

nlohmann::json finite_or_text(double value) {
  if (std::isfinite(value)) return value;
  return format_value(value);
}

void claim_output_directory(const std::filesystem::path& out,
                            std::span<const std::string_view> own_files, std::string_view command,
                            bool force) {
  const auto is_own = [&](const std::string& name) {
    if (std::find(own_files.begin(), own_files.end(), name) != own_files.end()) return true;
    // A temporary of an interrupted atomic write ("run.json.tmp-<pid>-<hex>").
    return std::any_of(own_files.begin(), own_files.end(), [&](std::string_view file) {
      return name.rfind(std::string(file) + ".tmp-", 0) == 0;
    });
  };
  std::error_code error;
  if (!std::filesystem::is_directory(out, error)) return;
  std::vector<std::string> foreign;
  for (const auto& entry : std::filesystem::directory_iterator(out, error)) {
    const std::string name = entry.path().filename().string();
    if (!is_own(name)) foreign.push_back(name);
  }
  std::sort(foreign.begin(), foreign.end());
  if (!foreign.empty() && !force) {
    throw InputError(
        "--out", out.string(),
        fmt::format("holds {} that standoff {} did not write ('{}'{}); choose a new or "
                    "empty folder, or pass --force to write the run beside them",
                    foreign.size() == 1 ? "a file" : fmt::format("{} files", foreign.size()),
                    command, foreign.front(), foreign.size() > 1 ? ", ..." : ""));
  }
  std::filesystem::remove(out / "run.json", error);  // first: its presence vouches for the rest
  for (const std::string_view file : own_files) std::filesystem::remove(out / file, error);
}

namespace {

void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& warning : warnings) print_progress("warning: " + warning);
}


// run.json's summary of a streamed run (simulate_summary()).
nlohmann::json streamed_summary(const RunSummary& summary) {
  constexpr double kDegreesPerRadian = 180.0 / M_PI;
  nlohmann::json json;
  if (summary.min_range_m.size() == 2) {
    json["min_gamma_deg"] = summary.min_gamma_rad * kDegreesPerRadian;
    json["max_gamma_deg"] = summary.max_gamma_rad * kDegreesPerRadian;
  }
  json["min_range_m"] = std::vector<double>(summary.min_range_m.begin(), summary.min_range_m.end());
  json["min_range_t_s"] =
      std::vector<double>(summary.min_range_t_s.begin(), summary.min_range_t_s.end());
  json["max_range_m"] = std::vector<double>(summary.max_range_m.begin(), summary.max_range_m.end());
  json["measured_epochs"] =
      std::vector<double>(summary.measured_epochs.begin(), summary.measured_epochs.end());
  // The same per-aircraft fractions as a stored run's headline (Visibility::measured_fraction).
  std::vector<double> fractions;
  for (int i = 0; i < summary.visibility.aircraft(); ++i) {
    fractions.push_back(summary.visibility.measured_fraction(i));
  }
  json["measured_fraction"] = fractions;
  json["visibility"] = visibility_json(summary.visibility);
  json["flight_cost"] = flight_cost_json(summary.flight_cost);
  json["placed_steps"] = summary.placed_steps;
  const Criteria& criteria = summary.final_criteria;
  json["final_eta_hat"] = summary.final_eta_hat;
  json["final_rho_max_m"] = finite_or_text(criteria.rho_max_m);
  json["final_a_position_m2"] = finite_or_text(criteria.a_position_m2);
  if (criteria.has_velocity) {
    json["final_a_velocity_m2ps2"] = finite_or_text(criteria.a_velocity_m2ps2);
    json["final_e_velocity_mps"] = finite_or_text(criteria.e_velocity_mps);
  }
  if (summary.hybrid) {
    json["final_rho_max_noise_only_m"] =
        finite_or_text(summary.final_noise_only_criteria.rho_max_m);
  }
  json["final_log_det_J"] = finite_or_text(summary.final_log_det);
  json["final_singular"] = criteria.singular;
  return json;
}

// What η̂ is measured against, said where it is printed: the planar ideal team of
// docs/design.md ("Normalising η̂", "The η̂ reference with altitude").
std::string eta_hat_reference(const Scenario& scenario, double eta_hat) {
  const bool elevated = std::any_of(
      scenario.aircraft.begin(), scenario.aircraft.end(),
      [&](const AircraftSpec& spec) { return spec.altitude_m != scenario.target.altitude_m; });
  std::string text = fmt::format(
      "det J / det J_ideal; the ideal is {} aircraft in the target's plane at r_min = {} m, always "
      "in view, with this sensor's range and bearing noise",
      scenario.aircraft.size() == 1 ? std::string("one") : std::to_string(scenario.aircraft.size()),
      format_value(scenario.policy.minimum_range_m()));
  if (scenario.sensor.measures_velocity()) {
    // The ideal has no range rate: its information counts as the team's gain over the ideal.
    text += "; the ideal has no range rate, so eta_hat also counts the range rate's information";
  } else if (eta_hat > 1.0) {
    text += std::isinf(scenario.sensor.elevation_sigma_rad) || !elevated
                ? "; above 1: the team measures from closer than r_min"
                : "; above 1: the team also measures elevation from above, which the planar ideal "
                  "cannot";
  }
  return text;
}

// The run's headline on stdout, and the same numbers for run.json's summary: final ρ_max,
// √trace and CEP of the position CRLB, η̂ (with what it is against), the closest range of each
// aircraft against the minimum standoff, and the fraction of epochs each had the target in view.
nlohmann::json print_headline(const Scenario& scenario, const Trajectory& trajectory,
                              const InformationHistory& history) {
  nlohmann::json headline;
  if (history.epochs() == 0) return headline;
  const int last = history.epochs() - 1;
  Eigen::Matrix2d covariance;
  covariance << history.position_covariance_m2(last, 0), history.position_covariance_m2(last, 1),
      history.position_covariance_m2(last, 1), history.position_covariance_m2(last, 2);
  const double rho = history.rho_max_m(last);
  const double root_trace = std::sqrt(history.a_position_m2(last));
  const double cep = circular_error_probable_m(covariance);
  const double cep95 = circular_error_radius_m(covariance, 0.95);
  const double eta = history.eta_hat(last);
  const double horizon_s = history.epoch(last) * scenario.time.step_s;
  const Visibility visibility = trajectory.visibility(scenario.sensor.limits);
  const double minimum = scenario.policy.minimum_range_m();
  std::string ranges, views;
  std::vector<double> fractions;
  for (int i = 0; i < trajectory.aircraft(); ++i) {
    const double closest = trajectory.range_m.col(i).minCoeff();
    const double fraction = visibility.measured_fraction(i);
    fractions.push_back(fraction);
    ranges += fmt::format("{}{} {:.1f} m{}", ranges.empty() ? "" : ", ", i + 1, closest,
                          comes_inside_standoff(closest, minimum) ? " (inside)" : "");
    views += fmt::format("{}{} {:.0f} %", views.empty() ? "" : ", ", i + 1, 100.0 * fraction);
  }
  const double detection = scenario.sensor.limits.detection_probability;
  fmt::print(
      "after {} s: rho_max {:.3g} m, sqrt(trace) {:.3g} m, CEP {:.3g} m, CEP95 {:.3g} m (position "
      "CRLB, 1 sigma semi-major axis / RMS radius / 50 % and 95 % circles)\n"
      "eta_hat {:.3g} ({})\n"
      "closest range (minimum standoff {} m): aircraft {}\n"
      "target in view, fraction of {} epochs: aircraft {}{}\n",
      format_value(horizon_s), rho, root_trace, cep, cep95, eta, eta_hat_reference(scenario, eta),
      format_value(minimum), ranges, visibility.epochs, views,
      detection < 1.0
          ? fmt::format(" (each measurement arrives with P_d = {})", format_value(detection))
          : std::string());
  if (history.hybrid) {
    const double noise_only = history.rho_max_noise_only_m(last);
    fmt::print(
        "with the measurement noise only: rho_max {:.3g} m; the bound above includes the "
        "scenario's sensor biases and navigation errors ({:.2f}x; `standoff budget` splits it)\n",
        noise_only, rho / noise_only);
    headline["final_rho_max_noise_only_m"] = finite_or_text(noise_only);
    headline["bound"] = "hybrid: measurement noise, sensor biases and navigation errors";
  }
  headline["final_sqrt_trace_m"] = finite_or_text(root_trace);
  headline["final_cep_m"] = finite_or_text(cep);
  headline["final_cep95_m"] = finite_or_text(cep95);
  headline["measured_fraction"] = fractions;
  headline["minimum_standoff_m"] = minimum;
  headline["eta_hat_reference"] = eta_hat_reference(scenario, eta);
  return headline;
}

// One line on stdout with each powered aircraft's mean electrical power and energy
// (docs/flight-cost.md); nothing for a team without power models, whose output stays as it was.
void print_flight_cost(const std::vector<FlightCost>& costs) {
  std::string line;
  for (std::size_t i = 0; i < costs.size(); ++i) {
    if (!costs[i].has_power) continue;
    line += fmt::format("{}{} {:.4g} W ({:.4g} kJ)", line.empty() ? "" : ", ", i + 1,
                        costs[i].mean_power_w, costs[i].energy_j / 1000.0);
  }
  if (!line.empty()) {
    fmt::print("mean electrical power over {} s (energy): aircraft {}\n",
               format_value(costs.front().duration_s), line);
  }
}

}  // namespace

int render_folder_plot(const std::string& out, const std::string& without) {
  int status = 0;
  try {
    status = run_python_module("standoff.render", {out}, without);
  } catch (const Error& error) {
    print_error(
        fmt::format("plotting failed: {}; the run's tables in {} are complete", error.what(), out));
    return 4;
  }
  if (status != 0) {
    print_error(
        fmt::format("plotting failed (python exit status {}); the run's tables in {} are complete",
                    status, out));
    return 4;
  }
  return 0;
}

Runner add_simulate_command(CLI::App& app) {
  auto arguments = std::make_shared<SimulateArguments>();
  app.footer(
      "Simulate a scenario file (TOML; see docs/scenario-files.md and examples/) and compute the\n"
      "Fisher information the team collects. Writes:\n"
      "  DIR/trajectory.csv   one row per step k = 0..steps: k, t_s, per aircraft i x{i}_m, "
      "y{i}_m,\n"
      "                       psi{i}_rad, speed{i}_mps, turn_rate{i}_radps, placed{i} (1 = placed "
      "by\n"
      "                       the policy, breaking the limits), target_x_m, target_y_m, r{i}_m,\n"
      "                       theta{i}_rad, gamma_rad (two aircraft), slant_range{i}_m, "
      "measured{i}\n"
      "                       (1 = the sensor sees the target); row k's commands act on [k, k+1];\n"
      "                       every r is a horizontal distance; with [site] also lat{i}_deg,\n"
      "                       lon{i}_deg, target_lat_deg, target_lon_deg; with [terrain] also\n"
      "                       height{i}_m, occluded{i} (1 = the terrain blocks the line of sight),\n"
      "                       target_height_m (docs/terrain.md)\n"
      "  DIR/information.csv  one row per epoch k = 1..steps: k, t_s, t_hat (k T_s u_nom / "
      "r_des),\n"
      "                       log_det_J, eta_hat (det J / det J_ideal), rho_max_m (sqrt of the "
      "largest\n"
      "                       eigenvalue of the position CRLB), a_position_m2 (its trace); with "
      "the\n"
      "                       constant-velocity model a_velocity_m2ps2, e_velocity_mps; then\n"
      "                       p_xx_m2, p_xy_m2, p_yy_m2 (the 2x2 position CRLB); with sensor\n"
      "                       biases or navigation errors these are the hybrid bound and\n"
      "                       rho_max_noise_only_m stands beside them (docs/error-budget.md)\n"
      "  DIR/run.json         the scenario as resolved, sigma_hat, standoff's version, a summary\n"
      "                       (min/max range per aircraft, ..., flight_cost: each aircraft's\n"
      "                       turn and speed effort and, with [[aircraft]] power, its energy\n"
      "                       and mean power; docs/flight-cost.md), and the warnings printed\n"
      "  DIR/run.png, .svg    with --plot: ground tracks with CRLB ellipses, ranges, gamma,\n"
      "                       eta_hat and rho_max against time, and the cost of flying\n"
      "                       (electrical power, or airspeed without a power model)\n"
      "  DIR/run.geojson, run.kml, run.czml\n"
      "                       with --export FORMAT (needs a [site]): the tracks, the target, the\n"
      "                       minimum standoff and the bound's 1 sigma and 95 % ellipses every\n"
      "                       60 s for map tools, as `standoff export DIR` writes them\n"
      "Legal but probably unintended settings (a radian value in a degree key, a run that came\n"
      "inside the standoff, ...) print one 'warning:' line each on stderr; so does an aircraft\n"
      "that has the target out of view at some epochs (how many, lost to the max range, the\n"
      "field of regard, and the expected loss to P_d), and a team that sees nothing (the bound\n"
      "is then the prior alone). run.json's summary.visibility has the counts per aircraft.\n"
      "An --out folder holding files simulate did not write is refused unless --force.\n"
      "A policy that plans on an estimate (info with policy.knowledge = \"estimate\") flies one\n"
      "closed-loop realisation: measurements with noise drawn from --seed, the --estimator in the\n"
      "loop (--init measurements by default), the policy steering on its estimate; it is run 0 of\n"
      "`standoff montecarlo --seed S --estimator E --init I` with the same settings.\n"
      "The trajectory's target is the truth; information.csv is the CRLB of that trajectory;\n"
      "run.json records the seed and the estimator. --seed, --estimator, --init change nothing "
      "else.\n"
      "With --summary-only the run streams: nothing per step is stored (memory does not grow with\n"
      "time.steps) and only DIR/run.json is written, with the final criteria.\n"
      "The scenario is validated in full first; errors name the key, the value and what is "
      "allowed.\n"
      "Examples:\n"
      "  standoff simulate examples/fig3_gvf.toml --out out/gvf --plot\n"
      "  standoff simulate examples/fig3_info_estimate.toml --seed 7 --out out/info_estimate\n"
      "Exit status: 0 done, 2 bad scenario or infeasible run, 4 plotting failed (tables "
      "complete).");
  app.add_option("scenario", arguments->scenario_path, "scenario file (TOML)")
      ->required()
      ->type_name("SCENARIO.toml");
  app.add_option("--out", arguments->out, "output folder (created if missing)")
      ->required()
      ->type_name("DIR");
  app.add_flag("--summary-only", arguments->summary_only,
               "stream the run and write only run.json with the final criteria (for runs of "
               "millions of steps)");
  app.add_flag("--force", arguments->force,
               "write into an --out folder even if it holds files simulate did not write");
  app.add_option("--seed", arguments->seed,
                 "policy.knowledge = \"estimate\": seed of the realisation's measurement noise, an "
                 "integer >= 0 (default 1)")
      ->each([arguments](const std::string&) { arguments->seed_given = true; });
  app.add_option("--estimator", arguments->estimator,
                 "policy.knowledge = \"estimate\": the estimator in the loop, ekf (default), ukf "
                 "or mle");
  app.add_option("--init", arguments->init,
                 "policy.knowledge = \"estimate\": the estimator's initialisation, measurements "
                 "(default: the first fixes; docs/estimation.md shows the prior-initialised EKF "
                 "diverging on the Table 1 scenario) or prior");
  app.add_flag("--plot", arguments->plot,
               "also draw DIR/run.png and DIR/run.svg (needs the Python package and matplotlib)");
  app.add_option("--export", arguments->export_formats,
                 "also write the run for map tools as DIR/run.geojson, run.kml or run.czml "
                 "(geojson, kml, czml; repeatable; needs a [site]; ellipses every 60 s: "
                 "standoff export --help)")
      ->type_name("FORMAT");

  return [arguments]() {
    std::vector<std::string> warnings;
    const Scenario scenario = load_scenario(arguments->scenario_path, warnings);
    if (arguments->summary_only && arguments->plot) {
      throw InputError("--plot", "with --summary-only",
                       "a streamed run stores no trajectory to plot; drop one of the two");
    }
    if (arguments->seed < 0) {
      throw InputError("--seed", std::to_string(arguments->seed), "must be an integer >= 0");
    }
    EstimatorSettings estimator;
    estimator.name = parse_estimator(arguments->estimator, "--estimator");
    estimator.init = parse_initialisation(arguments->init, "--init");
    const bool steered = plans_on_estimate(scenario);
    if (steered && arguments->summary_only) {
      throw InputError("--summary-only", "with policy.knowledge = \"estimate\"",
                       "the closed loop on an estimator is stored, not streamed; drop "
                       "--summary-only");
    }
    if (!steered && (arguments->seed_given || arguments->estimator != "ekf" ||
                     arguments->init != "measurements")) {
      warnings.push_back(
          "--seed, --estimator and --init only matter for a policy that plans on an estimate "
          "(policy.knowledge = \"estimate\"); this run has no random element and ignores them");
    }
    std::vector<MapFormat> map_formats;
    for (const std::string& text : arguments->export_formats) {
      map_formats.push_back(parse_map_format(text, "--export"));
    }
    if (!map_formats.empty() && arguments->summary_only) {
      throw InputError("--export", "with --summary-only",
                       "a streamed run stores no trajectory to draw on a map; drop one of the two");
    }
    const nlohmann::json scenario_record = scenario_to_json(scenario);
    if (!map_formats.empty() && !scenario_record.contains("site")) {
      throw InputError(fmt::format(
          "--export {}: the run has no [site]: add [site] latitude_deg, longitude_deg (and "
          "height_m) to the scenario, so that its local x/y can be placed on the map "
          "(docs/scenario-files.md, docs/maps.md)",
          arguments->export_formats.front()));
    }
    const std::filesystem::path out(arguments->out);
    claim_output_directory(out, kRunFiles, "simulate", arguments->force);
    prepare_output_directory(arguments->out);
    print_warnings(warnings);
    if (arguments->summary_only) {
      const RunSummary summary = simulate_summary(scenario);
      std::vector<std::string> run_warnings;
      const double minimum = scenario.policy.minimum_range_m();
      for (int i = 0; i < summary.min_range_m.size(); ++i) {
        // The same words and definition as range_warnings() of a stored run.
        if (comes_inside_standoff(summary.min_range_m(i), minimum)) {
          run_warnings.push_back(fmt::format(
              "aircraft[{}] came {:.3g} m inside the minimum standoff {} m: min range {:.2f} m at "
              "t = {} s; the bound there is better than the standoff allows",
              i + 1, minimum - summary.min_range_m(i), format_value(minimum),
              summary.min_range_m(i), format_value(summary.min_range_t_s(i))));
        }
      }
      for (std::string& warning :
           visibility_warnings(summary.visibility, scenario.sensor.limits)) {
        run_warnings.push_back(std::move(warning));
      }
      print_warnings(run_warnings);
      warnings.insert(warnings.end(), run_warnings.begin(), run_warnings.end());
      nlohmann::json run;
      run["standoff_version"] = kVersion;
      run["scenario_file"] = arguments->scenario_path;
      run["scenario"] = scenario_to_json(scenario);
      run["sigma_hat"] = finite_or_text(scenario.sensor.sigma_hat(scenario.policy.standoff_m));
      run["summary"] = streamed_summary(summary);
      print_flight_cost(summary.flight_cost);
      run["warnings"] = warnings;
      run["files"] = nlohmann::json::array();
      write_file_atomically(out / "run.json", run.dump(2) + "\n");
      print_progress(fmt::format("streamed {} steps of {} aircraft; wrote {}", scenario.time.steps,
                                 scenario.aircraft.size(), (out / "run.json").string()));
      return 0;
    }
    const Trajectory trajectory =
        steered
            ? simulate_estimated(scenario, static_cast<std::uint64_t>(arguments->seed), estimator)
            : simulate(scenario);
    const InformationHistory history = scenario_information(scenario, trajectory);
    std::vector<std::string> run_warnings =
        range_warnings(trajectory, scenario.policy.minimum_range_m());
    const Visibility visibility = trajectory.visibility(scenario.sensor.limits);
    for (std::string& warning : visibility_warnings(visibility, scenario.sensor.limits)) {
      run_warnings.push_back(std::move(warning));
    }
    print_warnings(run_warnings);
    warnings.insert(warnings.end(), run_warnings.begin(), run_warnings.end());

    nlohmann::json run;
    run["standoff_version"] = kVersion;
    run["scenario_file"] = arguments->scenario_path;
    run["scenario"] = scenario_to_json(scenario);
    const double sigma_hat = scenario.sensor.sigma_hat(scenario.policy.standoff_m);
    run["sigma_hat"] = std::isfinite(sigma_hat) ? nlohmann::json(sigma_hat) : nlohmann::json("inf");
    run["summary"] = run_summary(trajectory, history);
    run["summary"].update(print_headline(scenario, trajectory, history));
    run["summary"]["visibility"] = visibility_json(visibility);
    const std::vector<FlightCost> flight_cost = trajectory_flight_cost(scenario, trajectory);
    print_flight_cost(flight_cost);
    run["summary"]["flight_cost"] = flight_cost_json(flight_cost);
    if (steered) {
      run["closed_loop"] = {{"seed", arguments->seed},
                            {"estimator", estimator.name},
                            {"init", std::string(initialisation_name(estimator.init))},
                            {"monte_carlo_run", 0},
                            {"run_seed", "splitmix64(splitmix64(seed) xor 0)"}};
    }
    run["warnings"] = warnings;
    run["files"] = {"trajectory.csv", "information.csv"};

    const Table trajectory_csv = trajectory_table(trajectory, scenario.sensor.limits);
    const Table information_csv =
        information_table(history, scenario.time.step_s,
                          scenario.aircraft.front().nominal_speed_mps, scenario.policy.standoff_m);
    write_file_atomically(out / "trajectory.csv", trajectory_csv.to_csv());
    write_file_atomically(out / "information.csv", information_csv.to_csv());
    if (!map_formats.empty()) {
      // From the tables just written (the same numbers as the CSV files), so the files equal
      // `standoff export DIR` with the default options.
      const MapRun map = map_run_from_tables(run, trajectory_csv, information_csv);
      for (const MapFormat format : map_formats) {
        const std::string name = map_file_name(format);
        write_file_atomically(out / name, map_text(map, format));
        run["files"].push_back(name);
      }
    }
    // run.json last: its presence says the run is complete.
    write_file_atomically(out / "run.json", run.dump(2) + "\n");
    print_progress(fmt::format("simulated {} steps of {} aircraft; wrote {}", scenario.time.steps,
                               scenario.aircraft.size(), out.string()));
    if (arguments->plot) {
      const int status = render_folder_plot(arguments->out, "leave out --plot");
      if (status != 0) return status;
      print_progress(fmt::format("plot: {}/run.png", arguments->out));
    }
    return 0;
  };
}

Runner add_plot_command(CLI::App& app) {
  auto directory = std::make_shared<std::string>();
  app.footer(
      "Draw the plot of a folder written by `standoff simulate`, `montecarlo` or `budget` (the\n"
      "same as their --plot):\n"
      "  simulate folder    RUN_DIR/run.png, .svg: ground tracks with the target path and CRLB\n"
      "                     error ellipses, the range of each aircraft against the standoff,\n"
      "                     gamma, eta_hat and rho_max against time\n"
      "  montecarlo folder  RUN_DIR/montecarlo.png, .svg: RMSE against sqrt(CRLB) (position,\n"
      "                     velocity), RMSE/sqrt(CRLB), ANEES with its chi^2 95 % band\n"
      "  budget folder      RUN_DIR/budget.png, .svg: the error budget as a bar chart\n"
      "Examples:\n"
      "  standoff plot out/gvf\n"
      "  standoff plot out/mc\n"
      "Exit status: 0 done, 2 neither kind of folder, 4 plotting failed.");
  app.add_option("run_dir", *directory, "folder written by standoff simulate or montecarlo")
      ->required()
      ->type_name("RUN_DIR");
  return [directory]() {
    const std::filesystem::path path(*directory);
    std::error_code error;
    for (const char* kind : {"montecarlo", "budget"}) {
      if (std::filesystem::exists(path / "run.json", error) &&
          std::filesystem::exists(path / fmt::format("{}.csv", kind), error)) {
        const int status = render_folder_plot(*directory, "plot the CSV tables yourself");
        if (status == 0) print_progress(fmt::format("plot: {}/{}.png", *directory, kind));
        return status;
      }
    }
    for (const char* file : {"run.json", "trajectory.csv", "information.csv"}) {
      if (!std::filesystem::exists(path / file, error)) {
        throw InputError("run_dir", *directory,
                         fmt::format("has no {}; give a folder written by standoff simulate "
                                     "(without --summary-only), montecarlo or budget",
                                     file));
      }
    }
    const int status = render_folder_plot(*directory, "plot the CSV tables yourself");
    if (status == 0) print_progress(fmt::format("plot: {}/run.png", *directory));
    return status;
  };
}

}  // namespace standoff::cli
