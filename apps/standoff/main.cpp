// The `standoff` command-line tool: reproduce the paper, simulate a scenario file.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <map>

#include "commands.hpp"
#include "standoff/error.hpp"
#include "standoff/version.hpp"

namespace standoff::cli {

void print_error(const std::string& message) { std::cerr << "standoff: " << message << '\n'; }
void print_progress(const std::string& message) {
  std::cerr << "standoff: " << message << '\n' << std::flush;
}

}  // namespace standoff::cli

int main(int argc, char** argv) {
  using namespace standoff;
  CLI::App app{
      "standoff: how well can a team of aircraft geolocate a ground target under a given\n"
      "orbit-coordination policy? Computes Cramer-Rao (Fisher-information) bounds of "
      "range-bearing\n"
      "geolocalization for aircraft orbiting a static or constant-velocity target, after\n"
      "'Sensitivity of Cooperative Target Geolocalization to Orbit Coordination'.\n\n"
      "Units: metres, seconds, radians inside; degrees only where a name says _deg.\n"
      "Nondimensional: sigma_hat = r_min*sigma_theta/sigma_R, r_hat = (r - r_min)/r_min,\n"
      "gamma_hat = gamma - pi/2, t_hat = k*T_s*u_nom/r_min, eta_hat = det J / det J_ideal.\n\n"
      "Examples:\n"
      "  standoff reproduce --out out/paper            every figure and table, and a report\n"
      "  standoff reproduce --out out --only fig5,fig7 some artifacts\n"
      "  standoff simulate examples/fig3_gvf.toml --out out/gvf --plot\n"
      "  standoff plot out/gvf                         run.png/run.svg of a simulate folder\n"
      "  standoff policies                             the policies and their [policy] keys\n"
      "  standoff montecarlo examples/fig3_gvf.toml --runs 2000 --seed 1 --out out/mc\n"
      "  standoff explore                              the browser explorer on 127.0.0.1\n\n"
      "  standoff sweep examples/sweep_fig11.toml --out out/fig11 --threads 2\n"
      "  standoff recommend examples/recommend_survey_pair.toml --out out/rec --horizon-s 300\n"
      "  standoff budget examples/camera_pair_budget.toml --out out/budget --plot\n"
      "  standoff export out/run --format kml --out out/run.kml  tracks and ellipses on a map\n"
      "  standoff optimize examples/fig3_gvf.toml --out out/optimum\n\n"
      "Exit status: 0 done; 2 bad argument, bad input or infeasible request (one line on\n"
      "stderr names the field, the value and what is allowed); 3 capability not built yet;\n"
      "4 a file could not be written or read, or rendering failed (the CSV and JSON tables\n"
      "are complete); 5 not available in this build (e.g. MPI); 1 internal error (a defect).\n"
      "'standoff SUBCOMMAND --help' explains each subcommand.\n",
      "standoff"};
  app.set_version_flag("--version", std::string(kVersion));
  app.require_subcommand(1);
  app.fallthrough();
  // Each subcommand: its name, its line in `standoff --help`, and what registers its options.
  struct Subcommand {
    const char* name;
    const char* summary;
    cli::Runner (*add)(CLI::App&);
  };
  static constexpr Subcommand subcommands[] = {
      {"reproduce", "every figure and table of the paper as CSV + JSON, figures and a report",
       cli::add_reproduce_command},
      {"simulate", "run a scenario file: trajectory, Fisher information, criteria",
       cli::add_simulate_command},
      {"policies", "the coordination policies, what each does, and the keys each accepts",
       cli::add_policies_command},
      {"montecarlo", "an estimator (ekf, ukf, mle, pf, ekf_augmented, ekf_schmidt) in Monte Carlo against the Cramer-Rao bound",
       cli::add_montecarlo_command},
      {"plot", "draw run.png/run.svg of a simulate folder (tracks, ellipses, criteria)",
       cli::add_plot_command},
      {"explore", "the browser explorer: move a control, see the orbits and the bound change",
       cli::add_explore_command},
      {"sweep", "a design study: scenario keys varied on axes, metrics per case, SQLite + CSV",
       cli::add_sweep_command},
      {"recommend", "which policy, gamma_des and standoff to fly for your scenario (a sweep)",
       cli::add_recommend_command},
      {"budget", "the error budget: the bound with each bias and navigation error, and all",
       cli::add_budget_command},
      {"export", "a simulate folder as GeoJSON, KML or CZML for map tools (needs a [site])",
       cli::add_export_command},
      {"optimize", "the open-loop optimum of the criterion (NLopt): the reference for every policy",
       cli::add_optimize_command},
  };
  std::map<CLI::App*, cli::Runner> runners;
  for (const Subcommand& subcommand : subcommands) {
    CLI::App* command = app.add_subcommand(subcommand.name, subcommand.summary);
    runners[command] = subcommand.add(*command);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForVersion& version) {
    return app.exit(version);
  } catch (const CLI::ParseError& error) {
    cli::print_error(std::string(error.what()) + " (see standoff --help)");
    return 2;
  }
  try {
    for (auto& [command, run] : runners) {
      if (command->parsed()) return run();
    }
  } catch (const std::exception& error) {  // one line; the exit status of its kind
    const ErrorKindInfo& kind = describe(error_kind(error));
    cli::print_error(fmt::format("{}{}", kind.message_prefix, error.what()));
    return kind.exit_status;
  }
  return 0;
}
