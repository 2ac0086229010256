// `standoff budget SCENARIO --out DIR`: the error budget (docs/error-budget.md) — the bound of
// the scenario's trajectory with each error source alone and all together.
#include <fmt/format.h>

#include <array>
#include <memory>
#include <string_view>

#include "commands.hpp"
#include "standoff/error.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/simulation.hpp"
#include "standoff/studies/budget.hpp"
#include "standoff/version.hpp"

namespace standoff::cli {
namespace {

struct BudgetArguments {
  std::string scenario_path;
  std::string out;
  bool force = false;
  bool plot = false;
};

constexpr std::array<std::string_view, 4> kBudgetFiles{"run.json", "budget.csv", "budget.png",
                                                       "budget.svg"};

}  // namespace

Runner add_budget_command(CLI::App& app) {
  auto arguments = std::make_shared<BudgetArguments>();
  app.footer(
      "The error budget of a scenario: the Cramer-Rao bound of its trajectory with the\n"
      "measurement noise only, with each error source the scenario gives alone, and with all\n"
      "together (the hybrid bound of docs/error-budget.md). The sources are the keys\n"
      "  [sensor]     range_bias_sigma_m, bearing_bias_sigma_deg, elevation_bias_sigma_deg\n"
      "               (a constant bias per aircraft; _rad keys for the angles)\n"
      "  [[aircraft]] navigation_sigma_m = [horizontal, vertical] (the aircraft's own position\n"
      "               error), navigation_correlation_time_s (Gauss-Markov instead of constant)\n"
      "The trajectory is flown once (the policies steer on the truth, so it does not depend on\n"
      "the errors). Writes:\n"
      "  DIR/budget.csv       one row per source: source, description, rho_max_m (1 sigma\n"
      "                       semi-major axis of the final position bound), sqrt_trace_m (its\n"
      "                       RMS radius), cep50_m, cep95_m (circles holding the error with\n"
      "                       probability 0.5 and 0.95), rho_max_ratio (to noise only), and\n"
      "                       e_velocity_mps with the constant-velocity model\n"
      "  DIR/run.json         the scenario as resolved, the budget, standoff's version, warnings\n"
      "  DIR/budget.png, .svg with --plot: the budget as a bar chart\n"
      "Example:\n"
      "  standoff budget examples/camera_pair_budget.toml --out out/budget --plot\n"
      "Exit status: 0 done, 2 bad scenario or infeasible run, 4 plotting failed (tables "
      "complete).");
  app.add_option("scenario", arguments->scenario_path, "scenario file (TOML)")
      ->required()
      ->type_name("SCENARIO.toml");
  app.add_option("--out", arguments->out, "output folder (created if missing)")
      ->required()
      ->type_name("DIR");
  app.add_flag("--force", arguments->force,
               "write into an --out folder even if it holds files budget did not write");
  app.add_flag("--plot", arguments->plot,
               "also draw DIR/budget.png and DIR/budget.svg (needs the Python package and "
               "matplotlib)");
  return [arguments]() {
    std::vector<std::string> warnings;
    const Scenario scenario = load_scenario(arguments->scenario_path, warnings);
    const std::filesystem::path out(arguments->out);
    claim_output_directory(out, kBudgetFiles, "budget", arguments->force);
    prepare_output_directory(arguments->out);
    if (scenario.nuisance.empty()) {
      warnings.push_back(
          "the scenario gives no error source beyond the measurement noise (no "
          "[sensor] *_bias_sigma_* and no [[aircraft]] navigation_sigma_m): the budget is the "
          "noise-only bound alone, the floor of an ideal team");
    }
    const Trajectory trajectory = simulate(scenario);
    // The budget assumes the target in view: say how much of the run it was not (simulate's
    // words), and when never, that every row is the prior alone.
    const std::vector<std::string> seen =
        visibility_warnings(trajectory.visibility(scenario.sensor.limits), scenario.sensor.limits);
    warnings.insert(warnings.end(), seen.begin(), seen.end());
    for (const std::string& warning : warnings) print_progress("warning: " + warning);
    const ErrorBudget budget = error_budget(scenario, trajectory);
    const Table table = budget_table(budget);
    nlohmann::json rows = nlohmann::json::array();
    for (const BudgetEntry& entry : budget.entries) {
      rows.push_back({{"source", entry.source},
                      {"description", entry.description},
                      {"rho_max_m", finite_or_text(entry.criteria.rho_max_m)},
                      {"sqrt_trace_m", finite_or_text(entry.sqrt_trace_m)},
                      {"cep50_m", finite_or_text(entry.cep50_m)},
                      {"cep95_m", finite_or_text(entry.cep95_m)}});
    }
    nlohmann::json run;
    run["standoff_version"] = kVersion;
    run["scenario_file"] = arguments->scenario_path;
    run["scenario"] = scenario_to_json(scenario);
    run["budget"] = {{"horizon_s", budget.horizon_s},
                     {"bound", "hybrid Cramer-Rao bound of the final epoch (docs/error-budget.md)"},
                     {"rows", rows}};
    run["warnings"] = warnings;
    run["files"] = {"budget.csv"};
    write_file_atomically(out / "budget.csv", table.to_csv());
    write_file_atomically(out / "run.json", run.dump(2) + "\n");  // last: the run is complete
    const double reference = budget.entries.front().criteria.rho_max_m;
    fmt::print("error budget after {} s (final position bound; rho_max = 1 sigma semi-major "
               "axis, CEP = 50 % circle):\n",
               format_value(budget.horizon_s));
    for (const BudgetEntry& entry : budget.entries) {
      fmt::print("  {:<58} rho_max {:>9.3g} m ({:>5.2f}x)  CEP {:>9.3g} m  CEP95 {:>9.3g} m\n",
                 entry.description, entry.criteria.rho_max_m,
                 entry.criteria.rho_max_m / reference, entry.cep50_m, entry.cep95_m);
    }
    print_progress(fmt::format("wrote {}", out.string()));
    if (arguments->plot) {
      const int status = render_folder_plot(arguments->out, "leave out --plot");
      if (status != 0) return status;
      print_progress(fmt::format("plot: {}/budget.png", arguments->out));
    }
    return 0;
  };
}

}  // namespace standoff::cli
