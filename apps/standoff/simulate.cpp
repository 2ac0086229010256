// `standoff simulate SCENARIO.toml --out DIR`: one closed-loop run and the information it yields.
#include <fmt/format.h>

#include "commands.hpp"
#include "standoff/error.hpp"
#include "standoff/io/run_tables.hpp"
#include "standoff/io/scenario.hpp"
#include "standoff/version.hpp"

namespace standoff::cli {
namespace {

struct SimulateArguments {
  std::string scenario_path;
  std::string out;
};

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
      "                       theta{i}_rad, gamma_rad (two aircraft); row k's commands act on [k, "
      "k+1]\n"
      "  DIR/information.csv  one row per epoch k = 1..steps: k, t_s, t_hat (k T_s u_nom / "
      "r_des),\n"
      "                       log_det_J, eta_hat (det J / det J_ideal), rho_max_m (sqrt of the "
      "largest\n"
      "                       eigenvalue of the position CRLB), a_criterion (trace J^-1), "
      "e_criterion\n"
      "                       (smallest eigenvalue of J)\n"
      "  DIR/run.json         the scenario as resolved, sigma_hat, standoff's version, a summary\n"
      "The scenario is validated in full first; errors name the key, the value and what is "
      "allowed.\n"
      "Exit status: 0 done, 2 bad scenario or infeasible run.");
  app.add_option("scenario", arguments->scenario_path, "scenario file (TOML)")
      ->required()
      ->type_name("SCENARIO.toml");
  app.add_option("--out", arguments->out, "output folder (created if missing)")
      ->required()
      ->type_name("DIR");

  return [arguments]() {
    const Scenario scenario = load_scenario(arguments->scenario_path);
    prepare_output_directory(arguments->out);
    const Trajectory trajectory = simulate(scenario);
    const InformationHistory history = scenario_information(scenario, trajectory);
    const std::filesystem::path out(arguments->out);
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

    write_file_atomically(out / "trajectory.csv", trajectory_table(trajectory).to_csv());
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
