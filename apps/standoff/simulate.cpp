// `standoff simulate SCENARIO.toml --out DIR`: one closed-loop run and the information it yields.
#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "commands.hpp"
#include "standoff/error.hpp"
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
};

nlohmann::json finite_or_text(double value) {
  if (std::isfinite(value)) return value;
  return format_value(value);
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
  json["max_range_m"] = std::vector<double>(summary.max_range_m.begin(), summary.max_range_m.end());
  json["measured_epochs"] =
      std::vector<double>(summary.measured_epochs.begin(), summary.measured_epochs.end());
  json["placed_steps"] = summary.placed_steps;
  const Criteria& criteria = summary.final_criteria;
  json["final_eta_hat"] = summary.final_eta_hat;
  json["final_rho_max_m"] = finite_or_text(criteria.rho_max_m);
  json["final_a_position_m2"] = finite_or_text(criteria.a_position_m2);
  if (criteria.has_velocity) {
    json["final_a_velocity_m2ps2"] = finite_or_text(criteria.a_velocity_m2ps2);
    json["final_e_velocity_mps"] = finite_or_text(criteria.e_velocity_mps);
  }
  json["final_log_det_J"] = finite_or_text(criteria.log_det);
  json["final_singular"] = criteria.singular;
  return json;
}

}  // namespace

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
      "                       every r is a horizontal distance\n"
      "  DIR/information.csv  one row per epoch k = 1..steps: k, t_s, t_hat (k T_s u_nom / "
      "r_des),\n"
      "                       log_det_J, eta_hat (det J / det J_ideal), rho_max_m (sqrt of the "
      "largest\n"
      "                       eigenvalue of the position CRLB), a_position_m2 (its trace); with "
      "the\n"
      "                       constant-velocity model a_velocity_m2ps2, e_velocity_mps\n"
      "  DIR/run.json         the scenario as resolved, sigma_hat, standoff's version, a summary\n"
      "With --summary-only the run streams: nothing per step is stored (memory does not grow with\n"
      "time.steps) and only DIR/run.json is written, with the final criteria.\n"
      "The scenario is validated in full first; errors name the key, the value and what is "
      "allowed.\n"
      "Exit status: 0 done, 2 bad scenario or infeasible run.");
  app.add_option("scenario", arguments->scenario_path, "scenario file (TOML)")
      ->required()
      ->type_name("SCENARIO.toml");
  app.add_option("--out", arguments->out, "output folder (created if missing)")
      ->required()
      ->type_name("DIR");
  app.add_flag("--summary-only", arguments->summary_only,
               "stream the run and write only run.json with the final criteria (for runs of "
               "millions of steps)");

  return [arguments]() {
    const Scenario scenario = load_scenario(arguments->scenario_path);
    prepare_output_directory(arguments->out);
    const std::filesystem::path out(arguments->out);
    if (arguments->summary_only) {
      std::error_code ignored;
      std::filesystem::remove(out / "run.json", ignored);
      const RunSummary summary = simulate_summary(scenario);
      nlohmann::json run;
      run["standoff_version"] = kVersion;
      run["scenario_file"] = arguments->scenario_path;
      run["scenario"] = scenario_to_json(scenario);
      run["sigma_hat"] = finite_or_text(scenario.sensor.sigma_hat(scenario.policy.standoff_m));
      run["summary"] = streamed_summary(summary);
      run["files"] = nlohmann::json::array();
      write_file_atomically(out / "run.json", run.dump(2) + "\n");
      print_progress(fmt::format("streamed {} steps of {} aircraft; wrote {}", scenario.time.steps,
                                 scenario.aircraft.size(), (out / "run.json").string()));
      return 0;
    }
    const Trajectory trajectory = simulate(scenario);
    const InformationHistory history = scenario_information(scenario, trajectory);
    // A run.json left by an earlier run would vouch for files this run has not written yet.
    std::error_code ignored;
    std::filesystem::remove(out / "run.json", ignored);

    nlohmann::json run;
    run["standoff_version"] = kVersion;
    run["scenario_file"] = arguments->scenario_path;
    run["scenario"] = scenario_to_json(scenario);
    const double sigma_hat = scenario.sensor.sigma_hat(scenario.policy.standoff_m);
    run["sigma_hat"] = std::isfinite(sigma_hat) ? nlohmann::json(sigma_hat) : nlohmann::json("inf");
    run["summary"] = run_summary(trajectory, history);
    run["files"] = {"trajectory.csv", "information.csv"};

    write_file_atomically(out / "trajectory.csv",
                          trajectory_table(trajectory, scenario.sensor.limits).to_csv());
    write_file_atomically(
        out / "information.csv",
        information_table(history, scenario.time.step_s,
                          scenario.aircraft.front().nominal_speed_mps, scenario.policy.standoff_m)
            .to_csv());
    // run.json last: its presence says the run is complete.
    write_file_atomically(out / "run.json", run.dump(2) + "\n");
    print_progress(fmt::format("simulated {} steps of {} aircraft; wrote {}", scenario.time.steps,
                               scenario.aircraft.size(), out.string()));
    return 0;
  };
}

}  // namespace standoff::cli
