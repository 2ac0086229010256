// `standoff optimize SCENARIO --out DIR`: the open-loop optimum of the scenario's criterion
// (optimal/optimum.hpp, docs/optimum.md), written as `simulate` writes a run plus optimizer.json;
// `standoff optimize --compare-policies --out DIR`: every policy against the optimum on the three
// scenarios of the info comparison (paper::optimum_comparison()).
#include <fmt/format.h>

#include <array>
#include <memory>
#include <sstream>
#include <string_view>

#include "commands.hpp"
#include "standoff/error.hpp"
#include "standoff/io/run_tables.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/optimal/optimum.hpp"
#include "standoff/paper/artifacts.hpp"
#include "standoff/simulation.hpp"
#include "standoff/version.hpp"

namespace standoff::cli {
namespace {

struct OptimizeArguments {
  std::string scenario_path;
  std::string out;
  std::string criterion = "log_det";
  std::string algorithm = "slsqp";
  std::string starts;
  int block_steps = 10;
  int max_evaluations = 3000;
  double relative_tolerance = 1e-8;
  bool compare = false;
  bool force = false;
};

constexpr std::array<std::string_view, 4> kOptimizeFiles{"run.json", "trajectory.csv",
                                                         "information.csv", "optimizer.json"};
constexpr std::array<std::string_view, 2> kCompareFiles{"optimum_comparison.csv",
                                                        "optimum_comparison.json"};

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> names;
  std::stringstream stream(text);
  std::string name;
  while (std::getline(stream, name, ',')) {
    if (!name.empty()) names.push_back(name);
  }
  return names;
}

nlohmann::json start_json(const OptimumStart& start) {
  nlohmann::json json{{"policy", start.name},
                      {"places_aircraft", start.places_aircraft},
                      {"simulated", start.simulated}};
  if (!start.simulated) {
    json["note"] = start.note;
    return json;
  }
  json["policy_criterion"] = finite_or_text(start.policy_criterion);
  json["policy_min_range_m"] = start.policy_min_range_m;
  json["start_criterion"] = finite_or_text(start.start_criterion);
  json["start_violation_m"] = start.start_violation_m;
  json["final_criterion"] = finite_or_text(start.final_criterion);
  json["final_violation_m"] = start.final_violation_m;
  json["found_feasible"] = start.found_feasible;
  json["evaluations"] = start.evaluations;
  json["stop_reason"] = start.stop_reason;
  json["converged"] = start.converged;
  return json;
}

nlohmann::json optimizer_record(const OptimumResult& result, const OptimumOptions& options) {
  nlohmann::json starts = nlohmann::json::array();
  for (const OptimumStart& start : result.starts) starts.push_back(start_json(start));
  return {
      {"standoff_version", kVersion},
      {"library", "NLopt"},
      {"algorithm", result.algorithm},
      {"criterion", std::string(optimum_criterion_name(result.criterion))},
      {"criterion_value", finite_or_text(result.criterion_value)},
      {"parameterisation",
       fmt::format("piecewise-constant airspeed and turn rate per aircraft over blocks of {} "
                   "steps ({} blocks), within the aircraft limits",
                   result.block_steps, result.blocks)},
      {"block_steps", result.block_steps},
      {"blocks", result.blocks},
      {"variables", 2 * result.blocks * result.trajectory.aircraft()},
      {"constraints", "1 - r_ik / r_min <= 0 for every aircraft i and epoch k = 1..K"},
      {"constraint_tolerance_m", options.constraint_tolerance_m},
      {"max_violation_m", result.max_violation_m},
      {"max_evaluations_per_start", options.max_evaluations},
      {"relative_tolerance", options.relative_tolerance},
      {"evaluations", result.evaluations},
      {"starts", starts},
      {"best_start", result.starts[static_cast<std::size_t>(result.best_start)].name},
      {"stop_reason", result.stop_reason},
      {"gradient_check",
       {{"relative_error", result.gradient_relative_error},
        {"finite_difference_step", result.finite_difference_step},
        {"what", "||g_analytic - g_central_difference|| / ||g_central_difference|| at the "
                 "optimum, in the controls scaled to [-1, 1]"}}},
      {"seconds", result.seconds},
  };
}

}  // namespace

Runner add_optimize_command(CLI::App& app) {
  auto arguments = std::make_shared<OptimizeArguments>();
  app.footer(
      "The optimum the policies are compared with (docs/optimum.md): the open-loop airspeed and\n"
      "turn-rate histories of every aircraft, within their limits, that maximise the scenario's\n"
      "information criterion at the horizon, with the target's motion known, no aircraft inside\n"
      "the minimum standoff (policy.minimum_standoff_m, else standoff_m) at any epoch, and the\n"
      "sensor's limits as in the bound (out of view: no information). Controls are piecewise\n"
      "constant over --block-steps steps; NLopt's SLSQP (or MMA) with analytic gradients runs\n"
      "from every registered policy's own command history (averaged over the blocks). Writes:\n"
      "  DIR/trajectory.csv, DIR/information.csv, DIR/run.json   as `standoff simulate` (the\n"
      "                       same columns; the policy column of run.json is the scenario's)\n"
      "  DIR/optimizer.json   algorithm, criterion, evaluations, each start (the policy's own\n"
      "                       criterion, its start's, and where the optimiser took it), the max\n"
      "                       constraint violation, the gradient check, the stop reason\n"
      "With --compare-policies (no SCENARIO): each policy's criterion against the optimum on\n"
      "the Table 1 scenario, the fast target and the crosswind at sigma_hat 0.1, 1, 10:\n"
      "  DIR/optimum_comparison.csv, .json   (gap_percent = 100 (1 - det J / det J_opt))\n"
      "Examples:\n"
      "  standoff optimize examples/fig3_gvf.toml --out out/optimum\n"
      "  standoff optimize examples/fig3_gvf.toml --out out/optimum --criterion rho_max\n"
      "  standoff optimize --compare-policies --out out/optimum-table\n"
      "Exit status: 0 done, 2 bad scenario or option, 3 not built yet (built without NLopt; a\n"
      "range-rate sensor, biases, navigation errors or process noise), 4 the optimiser did not\n"
      "converge (its reason is printed; nothing is written as a result).");
  app.add_option("scenario", arguments->scenario_path, "scenario file (TOML)")
      ->type_name("SCENARIO.toml");
  app.add_option("--out", arguments->out, "output folder (created if missing)")
      ->required()
      ->type_name("DIR");
  app.add_option("--criterion", arguments->criterion,
                 "log_det (default: maximise log det J_K), a_position (minimise the trace of the "
                 "position bound) or rho_max (minimise the final rho_max)");
  app.add_option("--block-steps", arguments->block_steps,
                 "steps per piecewise-constant control block (default 10)");
  app.add_option("--algorithm", arguments->algorithm, "slsqp (default) or mma");
  app.add_option("--max-evaluations", arguments->max_evaluations,
                 "criterion evaluations per start (default 3000)");
  app.add_option("--relative-tolerance", arguments->relative_tolerance,
                 "stop when the criterion changes by less than this fraction (default 1e-8)");
  app.add_option("--starts", arguments->starts,
                 "comma-separated policies whose commands start the optimiser (default: all)");
  app.add_flag("--compare-policies", arguments->compare,
               "the comparison table of docs/optimum.md instead of one scenario");
  app.add_flag("--force", arguments->force,
               "write into an --out folder even if it holds files optimize did not write");
  return [arguments]() {
    OptimumOptions options;
    options.criterion = parse_optimum_criterion(arguments->criterion, "--criterion");
    options.algorithm = arguments->algorithm;
    options.block_steps = arguments->block_steps;
    options.max_evaluations = arguments->max_evaluations;
    options.relative_tolerance = arguments->relative_tolerance;
    options.start_policies = split_names(arguments->starts);
    const std::filesystem::path out(arguments->out);
    if (arguments->compare) {
      if (!arguments->scenario_path.empty()) {
        throw InputError("--compare-policies", arguments->scenario_path,
                         "runs its own three scenarios; give no SCENARIO with it");
      }
      if (!optimizer_available()) optimize_trajectories(Scenario{}, options);  // NotYetError
      claim_output_directory(out, kCompareFiles, "optimize", arguments->force);
      prepare_output_directory(arguments->out);
      const Artifact artifact = paper::optimum_comparison(options, [](const std::string& m) {
        print_progress(m);
      });
      write_artifact(out, artifact);
      print_progress(fmt::format("wrote {}", out.string()));
      return 0;
    }
    if (arguments->scenario_path.empty()) {
      throw InputError("scenario", "(none)",
                       "give a scenario file, or --compare-policies for the comparison table");
    }
    std::vector<std::string> warnings;
    const Scenario scenario = load_scenario(arguments->scenario_path, warnings);
    claim_output_directory(out, kOptimizeFiles, "optimize", arguments->force);
    prepare_output_directory(arguments->out);
    for (const std::string& warning : warnings) print_progress("warning: " + warning);
    const OptimumResult result = optimize_trajectories(scenario, options);
    const Trajectory& trajectory = result.trajectory;
    const InformationHistory history = scenario_information(scenario, trajectory);
    const Visibility visibility = trajectory.visibility(scenario.sensor.limits);
    for (std::string& warning : visibility_warnings(visibility, scenario.sensor.limits)) {
      print_progress("warning: " + warning);
      warnings.push_back(std::move(warning));
    }
    nlohmann::json run;
    run["standoff_version"] = kVersion;
    run["scenario_file"] = arguments->scenario_path;
    run["scenario"] = scenario_to_json(scenario);
    run["sigma_hat"] = finite_or_text(scenario.sensor.sigma_hat(scenario.policy.standoff_m));
    run["summary"] = run_summary(trajectory, history);
    run["summary"]["visibility"] = visibility_json(visibility);
    run["summary"]["minimum_standoff_m"] = scenario.policy.minimum_range_m();
    run["trajectory_source"] =
        "standoff optimize: the open-loop optimum (optimizer.json), not the scenario's policy";
    run["warnings"] = warnings;
    run["files"] = {"trajectory.csv", "information.csv", "optimizer.json"};
    write_file_atomically(out / "trajectory.csv",
                          trajectory_table(trajectory, scenario.sensor.limits).to_csv());
    write_file_atomically(
        out / "information.csv",
        information_table(history, scenario.time.step_s,
                          scenario.aircraft.front().nominal_speed_mps, scenario.policy.standoff_m)
            .to_csv());
    write_file_atomically(out / "optimizer.json", optimizer_record(result, options).dump(2) + "\n");
    write_file_atomically(out / "run.json", run.dump(2) + "\n");  // last: the run is complete
    const OptimumStart& best = result.starts[static_cast<std::size_t>(result.best_start)];
    std::string line = fmt::format("optimum {} = {:.6g} ({} from the {} start, {} evaluations, "
                                   "{:.1f} s); policies:",
                                   optimum_criterion_name(result.criterion), result.criterion_value,
                                   result.stop_reason, best.name, result.evaluations,
                                   result.seconds);
    fmt::print("{}\n", line);
    for (const OptimumStart& start : result.starts) {
      if (!start.simulated) {
        fmt::print("  {:<8} not simulated: {}\n", start.name, start.note);
        continue;
      }
      fmt::print("  {:<8} {:.6g}{}\n", start.name, start.policy_criterion,
                 start.places_aircraft ? " (places aircraft: not bound by the optimum)" : "");
    }
    print_progress(fmt::format("wrote {}", out.string()));
    return 0;
  };
}

}  // namespace standoff::cli
