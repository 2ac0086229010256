// `standoff reproduce`: every figure and table of the paper as CSV + JSON, rendered to PNG/SVG
// with a report by the Python package.
#include <fmt/format.h>

#include <chrono>
#include <sstream>

#include "commands.hpp"
#include "python_runner.hpp"
#include "standoff/error.hpp"
#include "standoff/paper/artifacts.hpp"

namespace standoff::cli {
namespace {

struct ReproduceArguments {
  std::string out;
  std::string only;
  bool no_render = false;
  paper::ReproduceOptions options;
};

std::vector<std::string> parse_only(const std::string& only) {
  std::vector<std::string> names;
  if (only.empty()) {
    for (const auto& info : paper::artifact_catalog()) names.push_back(info.name);
    return names;
  }
  std::stringstream stream(only);
  std::string name;
  while (std::getline(stream, name, ',')) {
    if (name.empty()) continue;
    if (!paper::is_artifact(name)) {
      std::string allowed;
      for (const auto& info : paper::artifact_catalog())
        allowed += (allowed.empty() ? "" : ", ") + info.name;
      throw InputError("--only", name, "unknown artifact; one of " + allowed);
    }
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  if (names.empty()) throw InputError("--only", "\"" + only + "\"", "names no artifact");
  return names;
}

std::string artifact_help() {
  std::string text =
      "Reproduce the paper's figures and tables. For each artifact writes DIR/<artifact>.csv\n"
      "(one row per point, units in column names) and DIR/<artifact>.json (every parameter and\n"
      "standoff's version), then renders DIR/<artifact>.png and .svg and DIR/report.html +\n"
      "DIR/report.md (figures, Table 1 beside the paper, a checklist of the paper's statements\n"
      "with verdicts computed from the data) with /usr/bin/python3 ($STANDOFF_PYTHON overrides).\n"
      "Files are written whole or not at all. Artifacts:\n";
  for (const auto& info : paper::artifact_catalog())
    text += fmt::format("  {:<7} {}\n", info.name, info.description);
  text += "Exit status: 0 done, 2 bad argument or input, 4 rendering failed (tables complete).";
  return text;
}

// The overall progress of a reproduction: each artifact weighs its typical CPU time (the
// catalog's), the running one by the fraction of its work it reports; the time left extrapolates
// the elapsed time. A fraction update prints a line at most every 2 s.
class OverallProgress {
 public:
  explicit OverallProgress(const std::vector<std::string>& names) {
    for (const std::string& name : names) total_weight_ += weight_of(name);
  }
  void start(const std::string& name) {
    current_weight_ = weight_of(name);
    current_fraction_ = 0.0;
  }
  void finish() {
    done_weight_ += current_weight_;
    current_weight_ = 0.0;
  }
  void artifact_fraction(double fraction) {
    current_fraction_ = fraction;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_line_ < std::chrono::seconds(2) || fraction >= 1.0) return;
    last_line_ = now;
    print_progress(fmt::format("{} {:.0f}% of this artifact", prefix(), 100.0 * fraction));
  }
  // "[ 38%, about 44 s left]" ("[ 38%]" before there is anything to extrapolate from).
  std::string prefix() const {
    const double fraction = (done_weight_ + current_weight_ * current_fraction_) / total_weight_;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    if (fraction <= 0.0 || elapsed < 0.5) return fmt::format("[{:3.0f}%]", 100.0 * fraction);
    return fmt::format("[{:3.0f}%, about {:.0f} s left]", 100.0 * fraction,
                       elapsed * (1.0 - fraction) / fraction);
  }

 private:
  static double weight_of(const std::string& name) {
    for (const auto& info : paper::artifact_catalog())
      if (info.name == name) return info.typical_cpu_s;
    return 0.1;
  }
  const std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_line_ = started_;
  double total_weight_ = 0.0, done_weight_ = 0.0, current_weight_ = 0.0, current_fraction_ = 0.0;
};

}  // namespace

Runner add_reproduce_command(CLI::App& app) {
  auto arguments = std::make_shared<ReproduceArguments>();
  app.footer(artifact_help());
  app.add_option("--out", arguments->out, "output folder (created if missing)")
      ->required()
      ->type_name("DIR");
  app.add_option("--only", arguments->only,
                 "comma-separated artifacts to produce (default: all), e.g. fig5,fig6,fig7")
      ->type_name("LIST");
  app.add_flag("--no-render", arguments->no_render, "write CSV + JSON only; no figures, no report");
  app.add_option("--surface-points", arguments->options.surface_points,
                 "fig5 grid points per axis (r_hat in [0, 2], gamma_hat in [0, pi] rad)")
      ->capture_default_str();
  app.add_option("--curve-points", arguments->options.curve_points,
                 "fig6 samples of x in [0, pi]; fig7 samples of sigma_hat in [1e-2, 1e2]")
      ->capture_default_str();
  app.add_option("--sigma-points", arguments->options.sigma_points,
                 "fig11 samples of sigma_hat in [1e-2, 1e2] (log-spaced)")
      ->capture_default_str();
  app.add_option("--info-sigma-points", arguments->options.info_sigma_points,
                 "info comparison: samples of sigma_hat in [1e-2, 1e2] (one info run each)")
      ->capture_default_str();
  app.add_option("--settling-grid-points", arguments->options.settling_grid_points,
                 "fig9 settling-time grid points per axis (r_hat x gamma_hat)")
      ->capture_default_str();
  app.add_option("--estimator-runs", arguments->options.estimator_runs,
                 "estimators: Monte Carlo runs of each EKF initialisation per (policy, sigma_hat)")
      ->capture_default_str();
  app.add_option("--mle-runs", arguments->options.mle_runs,
                 "estimators: Monte Carlo runs of the batch MLE per (policy, sigma_hat)")
      ->capture_default_str();
  app.add_option("--threads", arguments->options.threads,
                 "worker threads for estimators and info (0: every core); the tables are the "
                 "same for any count")
      ->capture_default_str();

  return [arguments]() {
    const std::vector<std::string> names = parse_only(arguments->only);
    arguments->options.validate();
    prepare_output_directory(arguments->out);
    OverallProgress overall(names);
    arguments->options.progress = [&](const std::string& message) {
      print_progress(fmt::format("{} {}", overall.prefix(), message));
    };
    arguments->options.fraction_done = [&](double fraction) {
      overall.artifact_fraction(fraction);
    };
    std::vector<std::string> written;
    for (const std::string& name : names) {
      const auto start = std::chrono::steady_clock::now();
      overall.start(name);
      print_progress(fmt::format("{} {}: computing", overall.prefix(), name));
      for (const Artifact& artifact : paper::compute_artifact(name, arguments->options)) {
        write_artifact(arguments->out, artifact);
        written.push_back(artifact.name);
      }
      overall.finish();
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      print_progress(fmt::format("{} {}: written ({:.2f} s)", overall.prefix(), name, seconds));
    }
    if (!arguments->no_render) {
      print_progress("rendering figures and report");
      std::string list;
      for (const auto& name : names) list += (list.empty() ? "" : ",") + name;
      int status = 0;
      try {
        status = run_python_module("standoff.render", {arguments->out, "--only", list},
                                   "pass --no-render");
      } catch (const Error& error) {
        print_error(fmt::format("rendering failed: {}; the CSV and JSON tables in {} are complete",
                                error.what(), arguments->out));
        return 4;
      }
      if (status != 0) {
        print_error(
            fmt::format("rendering failed (python exit status {}); the CSV and JSON "
                        "tables in {} are complete",
                        status, arguments->out));
        return 4;
      }
      print_progress(fmt::format("report: {}/report.html", arguments->out));
    }
    return 0;
  };
}

}  // namespace standoff::cli
