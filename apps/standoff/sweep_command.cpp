// `standoff sweep SPEC.toml --out DIR`: a design study over scenario keys, stored in
// DIR/results.sqlite, exported to DIR/results.csv (docs/sweeps.md).
#include "sweep_command.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "commands.hpp"
#include "standoff/error.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/io/table.hpp"
#include "standoff/version.hpp"

namespace standoff::cli {
namespace {

struct SweepArguments {
  std::string spec_path;
  std::string out;
  std::string export_dir;
  int threads = 1;
  bool resume = false;
  bool progress = false;
};

}  // namespace

bool running_under_mpi() {
  for (const char* variable :
       {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"}) {
    if (std::getenv(variable) != nullptr) return true;
  }
  // srun without an MPI launcher environment: several tasks of one step.
  const char* tasks = std::getenv("SLURM_STEP_NUM_TASKS");
  return tasks != nullptr && std::atoi(tasks) > 1;
}

std::size_t export_results(const std::filesystem::path& out, double elapsed_s, int processes,
                           int threads) {
  using namespace studies;
  const std::filesystem::path database = out / "results.sqlite";
  const nlohmann::json canonical = stored_spec(database);
  const SweepPlan plan =
      plan_sweep(parse_sweep_spec_json(canonical, database.string(), std::nullopt));
  const ResultStore store(database, plan, true);
  const std::vector<CaseResult> rows = store.read();
  const Table table = results_table(plan, rows);
  std::error_code ignored;
  std::filesystem::remove(out / "run.json", ignored);  // would vouch for a stale table
  write_file_atomically(out / "results.csv", table.to_csv());
  std::size_t failed = 0;
  for (const CaseResult& row : rows) failed += row.status != CaseStatus::ok;
  const bool complete = rows.size() == plan.cases.size();
  nlohmann::json run;
  run["standoff_version"] = kVersion;
  run["spec"] = canonical;
  run["cases"] = plan.cases.size();
  run["cases_stored"] = rows.size();
  run["cases_failed"] = failed;
  run["complete"] = complete;
  run["columns"] = table.names();
  run["metrics"] = nlohmann::json::array();
  for (const MetricRequest& metric : plan.spec.metrics) {
    for (const MetricInfo& info : metric_catalog()) {
      if (info.name == metric.name) {
        run["metrics"].push_back(
            {{"name", metric.name},
             {"threshold_m",
              metric.threshold ? nlohmann::json(*metric.threshold) : nlohmann::json()},
             {"unit", info.unit},
             {"description", info.description}});
      }
    }
  }
  if (elapsed_s > 0.0) {
    run["elapsed_s"] = elapsed_s;
    run["processes"] = processes;
    run["threads_per_process"] = threads;
  }
  run["files"] = {"results.sqlite", "results.csv"};
  write_file_atomically(out / "run.json", run.dump(2) + "\n");
  if (!complete) {
    print_progress(
        fmt::format("warning: {} holds {} of {} cases; run the sweep again with "
                    "--resume to finish it (run.json says \"complete\": false)",
                    database.string(), rows.size(), plan.cases.size()));
  }
  return rows.size();
}

Runner add_sweep_command(CLI::App& app) {
  auto arguments = std::make_shared<SweepArguments>();
  std::string metric_names;
  for (const studies::MetricInfo& info : studies::metric_catalog()) {
    metric_names += fmt::format("{}{}{}", metric_names.empty() ? "" : ", ", info.name,
                                info.takes_threshold ? "[:X]" : "");
  }
  app.footer(
      "Run a design study: a base scenario varied along axes (scenario keys), every case\n"
      "simulated and measured. The spec (TOML; docs/sweeps.md, examples/sweep_*.toml):\n"
      "  base = \"fig3_gvf.toml\"            # relative to the spec, or inline [base.*] tables\n"
      "  metrics = [\"final_eta_hat\", \"final_rho_max_m\", \"time_to_rho_max_s:5\", "
      "\"min_range_m\"]\n"
      "  [[axis]]\n"
      "  key = \"policy.name\"\n"
      "  values = [\"gvf\", \"gvf_rad\", \"rad\"]\n"
      "  [[axis]]\n"
      "  key = \"sensor.sigma_hat\"          # or any scenario key path, aircraft[2].x, "
      "aircraft[*].x\n"
      "  logspace = [0.01, 100, 9]          # from, to (values, not exponents), n; or linspace\n"
      "  [[zip]]                            # keys that vary together\n"
      "  [[zip.axis]] ... [[zip.axis]] ...\n"
      "Metrics (definitions and units: docs/sweeps.md): " +
      metric_names +
      ".\n"
      "Every case is validated before any runs; an invalid case is recorded with its error.\n"
      "Writes:\n"
      "  DIR/results.sqlite  the spec and one row per case (axis values, metrics, status, error,\n"
      "                      seconds), committed in batches: kill the sweep at any moment and\n"
      "                      --resume finishes only the missing cases\n"
      "  DIR/results.csv     the same table: case, status (ok, invalid, infeasible), the axes,\n"
      "                      the metrics (units in the names; nan where not applicable), error,\n"
      "                      seconds\n"
      "  DIR/run.json        the spec as resolved, the metrics with units, totals (written last)\n"
      "Results are identical for every --threads and under MPI (seconds aside):\n"
      "  mpirun -np 4 standoff sweep SPEC.toml --out DIR         (rank 0 writes the database)\n"
      "  srun --ntasks=64 --mpi=pmix standoff sweep SPEC.toml --out DIR   (Slurm)\n"
      "Examples:\n"
      "  standoff sweep examples/sweep_fig11.toml --out out/fig11 --threads 2\n"
      "  standoff sweep examples/sweep_fig11.toml --out out/fig11 --resume   (after a kill)\n"
      "  standoff sweep --export out/fig11                        (results.csv from the database)\n"
      "Progress (cases done/total, cases/s, ETA, failures) goes to stderr when it is a terminal,\n"
      "or with --progress.\n"
      "Exit status: 0 done (invalid or infeasible cases included), 2 bad spec or arguments.");
  app.add_option("spec", arguments->spec_path, "sweep spec (TOML)")->type_name("SPEC.toml");
  app.add_option("--out", arguments->out, "output folder (created if missing)")->type_name("DIR");
  app.add_option("--threads", arguments->threads,
                 "worker threads per process, 1..256 (results do not depend on it)")
      ->type_name("T");
  app.add_flag("--resume", arguments->resume,
               "finish an interrupted sweep in --out (same spec): only the missing cases run");
  app.add_option("--export", arguments->export_dir,
                 "write DIR/results.csv and DIR/run.json from DIR/results.sqlite, run nothing")
      ->type_name("DIR");
  app.add_flag("--progress", arguments->progress,
               "print progress on stderr even when it is not a terminal");

  return [arguments]() -> int {
    using namespace studies;
    const SweepArguments& a = *arguments;
    if (!a.export_dir.empty()) {
      if (!a.spec_path.empty() || !a.out.empty()) {
        throw InputError("--export", a.export_dir,
                         "runs nothing: give --export DIR alone (not with a spec or --out)");
      }
      const std::size_t rows = export_results(a.export_dir, 0.0, 1, 1);
      print_progress(fmt::format("sweep: exported {} rows to {}", rows,
                                 (std::filesystem::path(a.export_dir) / "results.csv").string()));
      return 0;
    }
    if (a.spec_path.empty()) {
      throw InputError("spec", "missing", "give a sweep spec (SPEC.toml), or --export DIR");
    }
    if (a.out.empty()) throw InputError("--out", "missing", "give the output folder, --out DIR");
    if (a.threads < 1 || a.threads > 256) {
      throw InputError("--threads", std::to_string(a.threads), "must be an integer in [1, 256]");
    }
    const bool show_progress = a.progress || ::isatty(::fileno(stderr)) != 0;
    if (running_under_mpi()) {
#ifdef STANDOFF_WITH_MPI
      return run_sweep_mpi(a.spec_path, a.out, a.threads, a.resume, show_progress);
#else
      throw UnavailableError(
          "this standoff was built without MPI (STANDOFF_MPI=OFF); run it without mpirun "
          "(--threads T), or rebuild with libopenmpi-dev installed");
#endif
    }
    const SweepPlan plan = plan_sweep(load_sweep_spec(a.spec_path));
    return run_sweep_serial(plan, a.out, a.threads, a.resume, show_progress);
  };
}

SweepSetup open_sweep(const studies::SweepPlan& plan, const std::string& out, bool resume) {
  using namespace studies;
  prepare_output_directory(out);
  const std::filesystem::path directory(out);
  std::error_code ignored;
  std::filesystem::remove(directory / "run.json", ignored);
  SweepSetup setup;
  setup.store = std::make_unique<ResultStore>(directory / "results.sqlite", plan, resume);
  const std::vector<bool> stored = setup.store->stored();
  std::size_t invalid = 0;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    if (!stored[i]) setup.pending.push_back(i);
    invalid += !plan.cases[i].scenario;
  }
  setup.already_done = plan.cases.size() - setup.pending.size();
  setup.already_failed = setup.store->stored_failures();
  print_progress(fmt::format("sweep: {} cases ({} invalid), {} metric columns{}", plan.cases.size(),
                             invalid, plan.metric_columns.size(),
                             setup.already_done > 0
                                 ? fmt::format("; resuming: {} stored, {} to run",
                                               setup.already_done, setup.pending.size())
                                 : ""));
  return setup;
}

int finish_sweep(const std::string& out, double elapsed_s, int processes, int threads,
                 std::size_t ran) {
  const std::size_t rows = export_results(out, elapsed_s, processes, threads);
  print_progress(fmt::format("sweep: ran {} cases in {:.1f} s ({:.0f} cases/s); {} rows; wrote {}",
                             ran, elapsed_s, elapsed_s > 0 ? ran / elapsed_s : 0.0, rows,
                             (std::filesystem::path(out) / "results.csv").string()));
  return 0;
}

int run_sweep_serial(const studies::SweepPlan& plan, const std::string& out, int threads,
                     bool resume, bool show_progress) {
  using namespace studies;
  SweepSetup setup = open_sweep(plan, out, resume);
  SweepOptions options;
  options.threads = threads;
  options.on_results = [&](std::vector<CaseResult>&& batch) { setup.store->write(batch); };
  if (show_progress) {
    options.progress = [](const SweepProgress& progress) {
      print_progress(format_progress(progress));
    };
  }
  const auto start = std::chrono::steady_clock::now();
  execute_sweep(plan, setup.pending, options, setup.already_done, setup.already_failed);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  setup.store.reset();
  return finish_sweep(out, elapsed, 1, threads, setup.pending.size());
}

}  // namespace standoff::cli
