#pragma once
// Subcommands of the `standoff` tool. Each registers its options on the CLI11 app and returns
// the function that runs it (exit status).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>

#include "standoff/io/map_export.hpp"
#include "standoff/scenario.hpp"

namespace standoff::cli {

using Runner = std::function<int()>;

Runner add_reproduce_command(CLI::App& app);
Runner add_simulate_command(CLI::App& app);
Runner add_policies_command(CLI::App& app);
Runner add_montecarlo_command(CLI::App& app);
Runner add_plot_command(CLI::App& app);
Runner add_explore_command(CLI::App& app);

// Draws the plot of a simulate or montecarlo folder with the Python package (standoff.render);
// 0, or 4 when rendering failed (the message is printed and, when Python cannot be found or
// started, ends with `without`: how to do without it).
int render_folder_plot(const std::string& out, const std::string& without);
Runner add_sweep_command(CLI::App& app);
Runner add_recommend_command(CLI::App& app);
Runner add_budget_command(CLI::App& app);
Runner add_export_command(CLI::App& app);

// Writes the simulate folder `run_dir` as a map file `out` (atomically); returns its path.
// InputError when the run has no [site] (docs/maps.md).
std::string export_run_map(const std::filesystem::path& run_dir, MapFormat format,
                           const std::filesystem::path& out, const MapExportOptions& options);
// Simulates `scenario` (as `standoff simulate` does) and returns the run as a map file's text
// with the default export options; InputError when the scenario has no [site].
std::string simulated_map(const Scenario& scenario, const std::string& scenario_file,
                          MapFormat format);
Runner add_optimize_command(CLI::App& app);

// Refuses an --out folder that holds files other than `own_files` (what `standoff <command>`
// writes there; a temporary "<file>.tmp-..." counts as its file) unless `force`, so that old and
// new outputs never mix; then removes the previous run's files, run.json first.
void claim_output_directory(const std::filesystem::path& out,
                            std::span<const std::string_view> own_files, std::string_view command,
                            bool force);

// A number for run.json: itself when finite, else its text ("inf", "-inf", "nan"), which JSON
// cannot hold as a number.
nlohmann::json finite_or_text(double value);

// One line on stderr, prefixed with "standoff: ".
void print_error(const std::string& message);
// Progress line on stderr (long runs), prefixed with "standoff: ".
void print_progress(const std::string& message);

}  // namespace standoff::cli
