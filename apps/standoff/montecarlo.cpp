// `standoff montecarlo SCENARIO.toml --runs N --seed S --out DIR`: an estimator in Monte Carlo
// against the Cramér–Rao bound (docs/estimation.md).
#include <fmt/format.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string_view>

#include "commands.hpp"
#include "standoff/error.hpp"
#include "standoff/estimation/monte_carlo.hpp"
#include "standoff/io/run_tables.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/io/table.hpp"
#include "standoff/simulation.hpp"
#include "standoff/version.hpp"

namespace standoff::cli {
namespace {

struct MonteCarloArguments {
  std::string scenario_path;
  std::string out;
  long long runs = 0;
  long long seed = 0;
  std::string estimator = "ekf";
  // The first fixes: the prior-drawn start diverges in most runs of an ordinary scenario
  // (docs/estimation.md, "The start"); --init prior keeps the paper's study.
  std::string init = "measurements";
  long long particles = 1000;
  bool particles_given = false;
  int threads = 1;
  bool progress = false;
  bool plot = false;
  bool force = false;
};

// What `standoff montecarlo` writes into --out; anything else there is someone else's.
constexpr std::array<std::string_view, 6> kMonteCarloFiles{
    "run.json", "montecarlo.csv", "runs.csv", ".runs.csv.part", "montecarlo.png", "montecarlo.svg"};


// runs.csv, streamed: rows go to a hidden temporary file in DIR that is renamed when complete.
class RunsFile {
 public:
  explicit RunsFile(const std::filesystem::path& path)
      : path_(path), temporary_(path.parent_path() / ("." + path.filename().string() + ".part")) {
    stream_.open(temporary_, std::ios::out | std::ios::trunc);
    if (!stream_) throw IoError(fmt::format("cannot write {}", temporary_.string()));
    stream_ << "run,final_position_error_m,final_velocity_error_mps,final_nees,diverged,"
               "first_diverged_epoch\n";
  }
  ~RunsFile() {
    if (!committed_) {
      stream_.close();
      std::error_code ignored;
      std::filesystem::remove(temporary_, ignored);
    }
  }
  void add(const RunRecord& r) {
    stream_ << r.run << ',' << format_value(r.final_position_error_m) << ','
            << format_value(r.final_velocity_error_mps) << ',' << format_value(r.final_nees) << ','
            << (r.diverged ? 1 : 0) << ',' << r.first_diverged_epoch << '\n';
  }
  void commit() {
    stream_.flush();
    stream_.close();
    if (!stream_) throw IoError(fmt::format("writing {} failed", temporary_.string()));
    std::filesystem::rename(temporary_, path_);
    committed_ = true;
  }

 private:
  std::filesystem::path path_, temporary_;
  std::ofstream stream_;
  bool committed_ = false;
};

}  // namespace

Runner add_montecarlo_command(CLI::App& app) {
  auto arguments = std::make_shared<MonteCarloArguments>();
  app.footer(
      "Run an estimator N times on simulated measurements of the scenario (fresh noise,\n"
      "drop-outs and initial estimate per run; the same aircraft paths, or with process noise\n"
      "each run's own closed loop around its drawn target) and compare it with the Cramer-Rao\n"
      "bound (with process noise: the posterior CRLB). A policy that plans on an estimate (info\n"
      "with policy.knowledge = \"estimate\") flies each run on its own estimator, and the bound\n"
      "is the posterior CRLB over those runs' own paths. Writes:\n"
      "  DIR/montecarlo.csv  one row per epoch k = 1..steps: k, t_s, rmse_position_m,\n"
      "                      crlb_position_m (sqrt trace of the bound's position block),\n"
      "                      rmse_velocity_mps, crlb_velocity_mps, anees (mean NEES / state\n"
      "                      dimension; 1 when consistent), anees_lower_95, anees_upper_95 (chi^2\n"
      "                      band for N runs), runs_diverged (error > 5 sqrt trace CRLB_pos),\n"
      "                      runs_estimated, rmse_position_se_m, rmse_velocity_se_mps (Monte\n"
      "                      Carlo standard errors)\n"
      "  DIR/runs.csv        one row per run: final errors, NEES, diverged, first diverged epoch\n"
      "  DIR/run.json        every parameter, the seed, the estimator's settings, the totals\n"
      "                      (written last: its presence means the study is complete)\n"
      "  DIR/montecarlo.png, .svg  with --plot: RMSE against sqrt(CRLB) over time (position,\n"
      "                      velocity), RMSE/sqrt(CRLB), ANEES with its chi^2 95 % band\n"
      "                      (also later: standoff plot DIR)\n"
      "Run r draws from mt19937_64 seeded by splitmix64(splitmix64(seed) xor r): the outputs are\n"
      "bit-identical for any --threads. Progress (runs, runs/s, ETA) goes to stderr when it is a\n"
      "terminal, or with --progress. See docs/estimation.md.\n"
      "The estimator starts from the first fixes (--init measurements) unless --init prior.\n"
      "Warnings (one 'warning:' line each on stderr, and in run.json's warnings): an aircraft\n"
      "that has the target in view at fewer than all epochs (why: max range, field of regard,\n"
      "P_d), a team that sees nothing (the bound is the prior alone), more than 10 % of runs\n"
      "diverged at the last epoch (how many, and what to try).\n"
      "A scenario with sensor biases or navigation errors: every run draws them, the bound is\n"
      "the hybrid one, and an estimator other than ekf_augmented and ekf_schmidt ignores them\n"
      "(a warning says so). See docs/error-budget.md.\n"
      "An --out folder holding files montecarlo did not write is refused unless --force.\n"
      "Examples:\n"
      "  standoff montecarlo examples/fig3_gvf.toml --runs 2000 --seed 1 --out out/mc --plot\n"
      "  standoff montecarlo examples/fig3_info_estimate.toml --runs 64 --seed 1 \\\n"
      "      --threads 2 --out out/mc_info\n"
      "  standoff montecarlo examples/camera_pair_budget.toml --runs 1000 --seed 1 \\\n"
      "      --estimator ekf_augmented --out out/mc_budget\n"
      "  standoff montecarlo examples/fig3_gvf.toml --runs 2000 --seed 1 --estimator mle \\\n"
      "      --threads 2 --out out/mc-mle\n"
      "  standoff montecarlo examples/fig3_gvf.toml --runs 2000 --seed 1 --init prior \\\n"
      "      --out out/mc-prior   (the paper's naive start, drawn from P0)\n"
      "  standoff montecarlo examples/fig3_gvf.toml --runs 200 --seed 1 --estimator pf \\\n"
      "      --particles 1000 --threads 2 --out out/mc-pf\n"
      "Exit status: 0 done, 2 bad input (e.g. --runs 0, a negative --seed, --estimator mle with\n"
      "process noise, --particles 0), 4 plotting failed (tables complete).");
  app.add_option("scenario", arguments->scenario_path, "scenario file (TOML)")
      ->required()
      ->type_name("SCENARIO.toml");
  app.add_option("--runs", arguments->runs, "Monte Carlo runs N >= 1")->required()->type_name("N");
  app.add_option("--seed", arguments->seed, "seed of the study, an integer >= 0")
      ->required()
      ->type_name("S");
  // The registry's names ("ekf (default), ukf or mle").
  app.add_option("--estimator", arguments->estimator,
                 fmt::format("ekf (default), {}",
                             estimator_names_text().substr(std::string_view("ekf, ").size())))
      ->type_name("NAME");

  app.add_option("--init", arguments->init,
                 "measurements (default: the first epochs' fixes) or prior (initial estimate "
                 "drawn from P0, which diverges in most runs of an ordinary scenario)")
      ->type_name("HOW");
  CLI::Option* particles =
      app.add_option(
             "--particles", arguments->particles,
             fmt::format("particles of --estimator pf (default 1000, at most {})", kMaxParticles))
          ->type_name("N");
  app.add_option("--threads", arguments->threads, "worker threads (results do not depend on it)")
      ->type_name("T");
  app.add_flag("--progress", arguments->progress,
               "print progress on stderr even when it is not a terminal");
  app.add_flag("--force", arguments->force,
               "write into an --out folder even if it holds files montecarlo did not write");
  app.add_flag("--plot", arguments->plot,
               "also draw DIR/montecarlo.png and .svg (needs the Python package and matplotlib)");
  app.add_option("--out", arguments->out, "output folder (created if missing)")
      ->required()
      ->type_name("DIR");

  return [arguments, particles]() {
    arguments->particles_given = particles->count() > 0;
    const MonteCarloArguments& a = *arguments;
    const Scenario scenario = load_scenario(a.scenario_path);
    if (a.runs < 1) {
      throw InputError("--runs", std::to_string(a.runs), "must be an integer >= 1");
    }
    if (a.seed < 0) {
      throw InputError("--seed", std::to_string(a.seed),
                       "must be an integer in [0, 9223372036854775807]");
    }
    if (a.threads < 1 || a.threads > 256) {
      throw InputError("--threads", std::to_string(a.threads), "must be an integer in [1, 256]");
    }
    MonteCarloOptions options;
    options.runs = a.runs;
    options.seed = static_cast<std::uint64_t>(a.seed);
    options.threads = a.threads;
    options.estimator.name = parse_estimator(a.estimator, "--estimator");
    options.estimator.init = parse_initialisation(a.init, "--init");
    if (a.particles_given && options.estimator.name != "pf") {
      throw InputError("--particles", std::to_string(a.particles),
                       fmt::format("applies to --estimator pf only (this study runs {})",
                                   options.estimator.name));
    }
    check_particle_count(a.particles, "--particles");
    options.estimator.particles = a.particles;
    options.validate();
    // A misfit (mle with process noise) is refused before anything is written.
    {
      const InformationOptions information = scenario.information_options();
      const bool noise =
          information.process_noise && information.process_noise->cwiseAbs().maxCoeff() > 0.0;
      if (noise && !estimator_definition(options.estimator.name).supports_process_noise) {
        throw InputError("--estimator", options.estimator.name,
                         fmt::format("needs a deterministic target: the scenario sets "
                                     "estimation.process_noise_*; use {}, or remove the process "
                                     "noise",
                                     estimator_names_text(true)));
      }
    }
    const std::filesystem::path out(a.out);
    // Refuses a folder of someone else's files; removes run.json first (it would vouch for files
    // not yet written) and the old figure (it would show the old study).
    claim_output_directory(out, kMonteCarloFiles, "montecarlo", a.force);
    prepare_output_directory(a.out);

    // What the sensor sees along the study's path, warned before the runs: the scenario's own
    // trajectory (every run's when there is no process noise; with process noise the nominal
    // target's), or run 0's closed loop for a policy that plans on an estimate.
    const bool steered = plans_on_estimate(scenario);
    const Trajectory path = steered ? simulate_estimated(scenario, options.seed, options.estimator)
                                    : simulate(scenario);
    const Visibility visibility = path.visibility(scenario.sensor.limits);
    std::vector<std::string> warnings = visibility_warnings(visibility, scenario.sensor.limits);
    for (const std::string& warning : warnings) print_progress("warning: " + warning);

    const bool show_progress = a.progress || ::isatty(::fileno(stderr)) != 0;
    const auto start = std::chrono::steady_clock::now();
    auto last_print = start;
    if (show_progress) {
      options.progress = [&](long long done) {
        const auto now = std::chrono::steady_clock::now();
        if (now - last_print < std::chrono::seconds(1) && done < a.runs) return;
        if (now - start < std::chrono::seconds(1)) return;  // quiet for short studies
        last_print = now;
        const double elapsed = std::chrono::duration<double>(now - start).count();
        const double rate = done / elapsed;
        print_progress(fmt::format("montecarlo: {}/{} runs, {:.0f} runs/s, ETA {:.0f} s", done,
                                   a.runs, rate, (a.runs - done) / rate));
      };
    }
    RunsFile runs_file(out / "runs.csv");
    options.on_run = [&](const RunRecord& record) { runs_file.add(record); };
    const MonteCarloResult result = run_monte_carlo(scenario, options);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    const Table table = monte_carlo_table(result);
    write_file_atomically(out / "montecarlo.csv", table.to_csv());
    runs_file.commit();

    const Eigen::Index last = result.epoch.size() - 1;
    // More than 10 % of the runs ending diverged is not an estimator near its bound: say how
    // many and what to try (the start first, then an estimator that linearises less).
    if (10 * result.runs_diverged_final > result.runs) {
      const bool has_prior_start =
          options.estimator.init == Initialisation::prior &&
          scenario.information_options().prior_information().cwiseAbs().maxCoeff() > 0.0;
      const std::string advice =
          has_prior_start ? "try --init measurements (start from the first fixes)"
          : options.estimator.name == "mle" || options.estimator.name == "pf"
              ? "try more epochs (time.steps), a closer standoff or a less noisy sensor; the "
                "geometry may not observe the target"
              : "try --estimator ukf or pf (or mle without process noise), more epochs "
                "(time.steps), or a less noisy sensor";
      const std::string warning = fmt::format(
          "{} of {} runs ({:.3g} %) diverged (position error > {} sqrt(trace CRLB) at the last "
          "epoch; {} at some epoch) with --estimator {} --init {}: {}",
          result.runs_diverged_final, result.runs, 100.0 * double(result.runs_diverged_final) /
                                                      double(result.runs),
          format_value(options.divergence_factor), result.runs_ever_diverged, a.estimator, a.init,
          advice);
      print_progress("warning: " + warning);
      warnings.push_back(warning);
    }
    nlohmann::json run;
    run["standoff_version"] = kVersion;
    run["scenario_file"] = a.scenario_path;
    run["scenario"] = scenario_to_json(scenario);
    run["sigma_hat"] = finite_or_text(scenario.sensor.sigma_hat(scenario.policy.standoff_m));
    run["runs"] = a.runs;
    run["seed"] = a.seed;
    run["threads"] = a.threads;
    run["random"] = {{"generator", "std::mt19937_64"},
                     {"run_seed", "splitmix64(splitmix64(seed) xor run)"}};
    nlohmann::json estimator = {
        {"name", a.estimator},
        {"init", a.init},
        {"covariance_scale", options.estimator.covariance_scale},
    };
    const bool has_prior =
        scenario.information_options().prior_information().cwiseAbs().maxCoeff() > 0.0;
    const std::string init_used = has_prior ? a.init : "measurements";
    estimator["init_used"] =
        has_prior ? a.init : "measurements (the model has no prior to draw from)";
    // The estimator's own record of its form and settings (its registry definition).
    estimator.update(
        estimator_definition(options.estimator.name).record(options.estimator, has_prior));
    run["estimator"] = estimator;
    run["bound"] =
        plans_on_estimate(scenario)
            ? "posterior CRLB with E[H^T R^-1 H] averaged over the runs' own closed loops (the "
              "policy plans on each run's estimator, policy.knowledge = \"estimate\")"
        : scenario.estimation.process_noise_acceleration_sigma_mps2.value_or(0.0) > 0.0 ||
                scenario.estimation.process_noise_position_sigma_m.value_or(0.0) > 0.0
            ? "posterior CRLB with E[H^T R^-1 H] averaged over the runs' true targets and "
              "their closed loops (each run's aircraft steer on its drawn target)"
        : !scenario.nuisance.empty()
            ? "hybrid CRLB (target block of the augmented information with every aircraft's "
              "biases and navigation errors, docs/error-budget.md) along the scenario's "
              "(deterministic) target path, as standoff simulate"
            : "CRLB along the scenario's (deterministic) target path, as standoff simulate";
    run["divergence"] = {
        {"factor", options.divergence_factor},
        {"definition",
         "position estimate not finite, or position error > factor * sqrt(trace CRLB_pos,k)"}};
    nlohmann::json final_epoch = {
        {"k", result.epoch(last)},
        {"rmse_position_m", finite_or_text(result.rmse_position_m(last))},
        {"rmse_position_se_m", finite_or_text(result.rmse_position_se_m(last))},
        {"crlb_position_m", finite_or_text(result.crlb_position_m(last))},
        {"position_efficiency_ratio",
         finite_or_text(result.rmse_position_m(last) / result.crlb_position_m(last))},
        {"position_efficiency_ratio_se",
         finite_or_text(result.rmse_position_se_m(last) / result.crlb_position_m(last))},
        {"anees", finite_or_text(result.anees(last))},
        {"anees_lower_95", finite_or_text(result.anees_lower_95(last))},
        {"anees_upper_95", finite_or_text(result.anees_upper_95(last))},
        {"runs_estimated", result.runs_estimated(last)},
    };
    if (result.has_velocity) {
      final_epoch["rmse_velocity_mps"] = finite_or_text(result.rmse_velocity_mps(last));
      final_epoch["rmse_velocity_se_mps"] = finite_or_text(result.rmse_velocity_se_mps(last));
      final_epoch["crlb_velocity_mps"] = finite_or_text(result.crlb_velocity_mps(last));
      final_epoch["velocity_efficiency_ratio"] =
          finite_or_text(result.rmse_velocity_mps(last) / result.crlb_velocity_mps(last));
    }
    int epochs_outside_band = 0;
    for (Eigen::Index j = 0; j < result.anees.size(); ++j) {
      epochs_outside_band += !(result.anees(j) >= result.anees_lower_95(j) &&
                               result.anees(j) <= result.anees_upper_95(j));
    }
    run["totals"] = {
        {"final_epoch", final_epoch},
        {"runs_ever_diverged", result.runs_ever_diverged},
        {"runs_diverged_final", result.runs_diverged_final},
        {"epochs_anees_outside_band", epochs_outside_band},
        {"epochs", result.epoch.size()},
        {"elapsed_s", elapsed},
        {"run_epochs_per_s", elapsed > 0.0 ? a.runs * result.epoch.size() / elapsed : 0.0}};
    run["visibility"] = visibility_json(visibility);
    run["visibility"]["trajectory"] =
        steered ? "run 0's closed loop (the policy plans on its estimate)"
        : scenario.estimation.process_noise_acceleration_sigma_mps2.value_or(0.0) > 0.0 ||
                scenario.estimation.process_noise_position_sigma_m.value_or(0.0) > 0.0
            ? "the nominal target's (each run flies its own drawn target)"
            : "the scenario's (every run's)";
    std::vector<double> fractions;
    for (int i = 0; i < visibility.aircraft(); ++i) {
      fractions.push_back(visibility.measured_fraction(i));
    }
    run["measured_fraction"] = fractions;
    // The estimator's own warnings (it ignores the scenario's biases and navigation errors).
    warnings.insert(warnings.end(), result.warnings.begin(), result.warnings.end());
    run["warnings"] = warnings;
    run["files"] = {"montecarlo.csv", "runs.csv"};
    run["columns"] = table.names();
    write_file_atomically(out / "run.json", run.dump(2) + "\n");  // last
    print_progress(fmt::format(
        "montecarlo: {} runs of {} ({} init), {} epochs in {:.1f} s; final RMSE/sqrt(CRLB) "
        "position {:.3f} +- {:.3f}; wrote {}",
        a.runs, a.estimator, init_used, result.epoch.size(), elapsed,
        result.rmse_position_m(last) / result.crlb_position_m(last),
        result.rmse_position_se_m(last) / result.crlb_position_m(last), out.string()));
    for (const std::string& warning : result.warnings) {
      print_progress("warning: " + warning);
    }
    if (a.plot) {
      const int status = render_folder_plot(a.out, "leave out --plot");
      if (status != 0) return status;
      print_progress(fmt::format("plot: {}/montecarlo.png", a.out));
    }
    return 0;
  };
}

}  // namespace standoff::cli
