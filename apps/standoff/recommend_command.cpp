// `standoff recommend SCENARIO.toml --out DIR`: which policy, γ_des and standoff to fly
// (docs/recommend.md).
#include "standoff/studies/recommend.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "python_runner.hpp"
#include "standoff/error.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/io/table.hpp"
#include "standoff/version.hpp"
#include "sweep_command.hpp"

namespace standoff::cli {
namespace {

struct RecommendArguments {
  std::string scenario_path;
  std::string out;
  double horizon_s = 0.0;
  std::string criterion = "rho_max";
  double target_m = 0.0;
  std::vector<std::string> vary;
  int vary_points = 3;
  std::string aggregate = "worst";
  double tolerance = 0.02;
  double min_measured_fraction = 0.95;
  std::optional<double> max_mean_power_w;
  std::vector<std::string> policies;
  std::vector<double> separations_deg;
  std::vector<double> standoff_factors;
  int threads = 1;
  bool plot = true;
  bool resume = false;
};

}  // namespace

Runner add_recommend_command(CLI::App& app) {
  auto arguments = std::make_shared<RecommendArguments>();
  app.footer(
      "Which policy, phase separation gamma_des and standoff should your pair of aircraft fly?\n"
      "Takes your scenario (aircraft, sensor, target, wind; its policy.standoff_m is the\n"
      "MINIMUM standoff) and sweeps policy x gamma_des x standoff (the minimum x 1, 1.0125,\n"
      "1.025, 1.05, 1.1, 1.2) x the uncertain parameters (--vary), both aircraft starting on the\n"
      "orbit gamma_des apart. Ranks the candidates by the criterion at the horizon, worst case\n"
      "(or mean) over the uncertainty; a candidate is admissible when its policy is flyable,\n"
      "no aircraft comes inside the minimum in any case, and every aircraft has the target in\n"
      "view (max range, field of regard; P_d aside) at --min-measured-fraction (default 0.95)\n"
      "of the epochs or more in every case: the aircraft that saw the least counts, so a team\n"
      "with one blind sensor is never recommended; when no candidate sees the target, one line\n"
      "says so and the exit status is 2. rad and ideal place aircraft (break the limits): they\n"
      "are shown as references, never recommended.\n"
      "info finds its own separation: it is tried once per standoff (aircraft 90 deg apart).\n"
      "Criteria: rho_max (smallest final rho_max, m; default), eta_hat (largest final\n"
      "det J / det J_ideal with the ideal pair at the minimum standoff), time_to_m (shortest\n"
      "time until rho_max <= --target-m).\n"
      "Candidates within --tolerance (default 2 %) of the best are listed: the ranking is flat\n"
      "there, and any of them may be chosen by other concerns.\n"
      "The cost of flying: when both aircraft have a power model ([[aircraft]] power, see\n"
      "docs/flight-cost.md), every candidate gets the team's electrical energy and the largest\n"
      "mean power of an aircraft, the trade-off (criterion against energy, the non-dominated\n"
      "candidates marked) is printed beside the ranking and drawn in DIR/recommendation_tradeoff\n"
      ".png/.svg, and --max-mean-power-w W excludes the candidates whose aircraft draw more on\n"
      "average (a cap below what level flight needs at the least-power airspeed within the\n"
      "speed limits, or a cap without power models, is refused: exit 2).\n"
      "Writes DIR/recommended.toml (your scenario with the recommended policy, standoff,\n"
      "gamma_des and starts: `standoff simulate DIR/recommended.toml --out RUN --plot` flies it\n"
      "and, without --vary, prints the recommended number); with a [site] also\n"
      "DIR/recommended.geojson (that plan flown, for map tools: standoff export --help);\n"
      "DIR/recommendation.csv (every candidate, ranked), DIR/recommendation.json (the\n"
      "answer, the binding constraint, the best per policy), DIR/recommendation.png/.svg (the\n"
      "criterion against gamma_des per policy at the recommended standoff) and DIR/sweep/ (the\n"
      "sweep database results.sqlite and results.csv it used; see standoff sweep --help).\n"
      "Examples:\n"
      "  standoff recommend examples/recommend_survey_pair.toml --out out/rec --horizon-s 300\n"
      "  standoff recommend my.toml --out out/rec --vary target.speed_mps=0:12 \\\n"
      "      --vary wind.from_deg=0:360 --criterion time_to_m --target-m 5\n"
      "Exit status: 0 done, 2 bad scenario or arguments (or no case ran, or no candidate sees\n"
      "the target), 4 plotting failed\n"
      "(tables complete).");
  app.add_option("scenario", arguments->scenario_path, "your scenario (TOML), two aircraft")
      ->required()
      ->type_name("SCENARIO.toml");
  app.add_option("--out", arguments->out, "output folder (created if missing)")
      ->required()
      ->type_name("DIR");
  app.add_option("--horizon-s", arguments->horizon_s,
                 "time at which the criterion is taken (default: the scenario's duration)")
      ->type_name("S");
  app.add_option("--criterion", arguments->criterion, "rho_max (default), eta_hat or time_to_m")
      ->type_name("NAME");
  app.add_option("--target-m", arguments->target_m, "rho_max to reach for time_to_m (m)")
      ->type_name("X");
  app.add_option("--vary", arguments->vary,
                 "an uncertain parameter KEY=LOW:HIGH (a sweep key; target.speed_mps keeps the "
                 "target's direction, wind.from_deg the wind's speed); repeatable")
      ->type_name("KEY=LO:HI");
  app.add_option("--vary-points", arguments->vary_points,
                 "samples per uncertain range, ends included (default 3)")
      ->type_name("N");
  app.add_option("--aggregate", arguments->aggregate,
                 "worst (default) or mean over the uncertainty")
      ->type_name("HOW");
  app.add_option("--tolerance", arguments->tolerance,
                 "fraction of the best value within which candidates count as equally good "
                 "(default 0.02 = 2 %)")
      ->type_name("F");
  app.add_option("--min-measured-fraction", arguments->min_measured_fraction,
                 "a candidate is admissible only when every aircraft has the target in view "
                 "(max range, field of regard) at this fraction of the epochs or more, in every "
                 "case (default 0.95; 0 turns the check off)")
      ->type_name("F");
  app.add_option("--max-mean-power-w", arguments->max_mean_power_w,
                 "a candidate is admissible only when no aircraft draws more than this mean "
                 "electrical power (W) in any case; needs [[aircraft]] power on both aircraft")
      ->type_name("W");
  app.add_option("--policies", arguments->policies,
                 "policies to try (default gvf gvf_rad rad ideal info)")
      ->type_name("NAME");
  app.add_option("--separations-deg", arguments->separations_deg,
                 "gamma_des values to try (default 0, 15, ..., 180)")
      ->type_name("DEG");
  app.add_option("--standoff-factors", arguments->standoff_factors,
                 "standoffs to try as multiples (>= 1) of the scenario's standoff_m")
      ->type_name("F");
  app.add_option("--threads", arguments->threads, "worker threads (results do not depend on it)")
      ->type_name("T");
  app.add_flag("--resume", arguments->resume, "finish an interrupted recommend in --out");
  app.add_flag("!--no-plot", arguments->plot, "do not draw recommendation.png/.svg");

  return [arguments]() -> int {
    using namespace studies;
    const RecommendArguments& a = *arguments;
    const Scenario scenario = load_scenario(a.scenario_path);  // located errors first
    TomlTree tree =
        parse_toml_tree(read_text_file(a.scenario_path, "scenario file"), a.scenario_path);
    // The sweep and recommended.toml live in DIR: the user's relative files must stay found.
    make_file_references_absolute(tree.tree,
                                  std::filesystem::path(a.scenario_path).parent_path());
    RecommendRequest request;
    if (a.horizon_s != 0.0) request.horizon_s = a.horizon_s;
    if (a.criterion == "rho_max") {
      request.criterion = RecommendCriterion::rho_max;
    } else if (a.criterion == "eta_hat") {
      request.criterion = RecommendCriterion::eta_hat;
    } else if (a.criterion == "time_to_m") {
      request.criterion = RecommendCriterion::time_to_m;
    } else {
      throw InputError("--criterion", a.criterion, "must be rho_max, eta_hat or time_to_m");
    }
    if (a.target_m != 0.0) request.target_m = a.target_m;
    for (const std::string& text : a.vary) request.vary.push_back(parse_vary(text));
    request.vary_points = a.vary_points;
    if (a.aggregate != "worst" && a.aggregate != "mean") {
      throw InputError("--aggregate", a.aggregate, "must be worst or mean");
    }
    request.use_mean = a.aggregate == "mean";
    request.tolerance = a.tolerance;
    request.min_measured_fraction = a.min_measured_fraction;
    request.max_mean_power_w = a.max_mean_power_w;
    if (!a.policies.empty()) request.policies = a.policies;
    if (!a.separations_deg.empty()) request.separations_deg = a.separations_deg;
    if (!a.standoff_factors.empty()) request.standoff_factors = a.standoff_factors;
    const SweepPlan plan = plan_sweep(recommend_spec(tree.tree, a.scenario_path, request));
    const std::filesystem::path out(a.out);
    prepare_output_directory(out);
    std::error_code ignored;
    std::filesystem::remove(out / "recommendation.json", ignored);
    const std::string sweep_dir = (out / "sweep").string();
    const bool show_progress = ::isatty(::fileno(stderr)) != 0;
    run_sweep_serial(plan, sweep_dir, a.threads, a.resume, show_progress);

    const ResultStore store(out / "sweep" / "results.sqlite", plan, true);
    const std::vector<CaseResult> results = store.read();
    const Recommendation recommendation =
        recommend(plan, results, scenario.policy.standoff_m, request);
    write_file_atomically(out / "recommendation.csv", recommendation.table.to_csv());
    std::error_code no_file;
    std::filesystem::remove(out / "recommended.toml", no_file);
    std::filesystem::remove(out / "recommended.geojson", no_file);
    bool wrote_map = false;
    if (recommendation.cases > 0 && recommendation.failed_cases == recommendation.cases) {
      // Nothing ran: one line with the first reason (the CSV has every case's), exit 2.
      throw InputError(fmt::format("recommend: {}", recommendation.answer));
    }
    if (recommendation.nothing_sees_target) {
      // A blind sensor: one line, exit 2 (recommendation.csv has every candidate's fraction).
      throw InputError(fmt::format("recommend: {}", recommendation.answer));
    }

    // The ranked table, top ten admissible candidates and the references.
    const Table& table = recommendation.table;
    const std::string value_column = table.names()[6];
    const bool power = recommendation.has_power;
    std::cout << fmt::format("{:>4}  {:<8} {:>9} {:>10}  {:<22} {:>14} {:>12}", "rank", "policy",
                             "gamma_deg", "standoff_m", "flyable", value_column.substr(0, 14),
                             "closest_m")
              << (power ? fmt::format(" {:>10} {:>9} {:>6}", "energy_kJ", "max_P_W", "pareto")
                        : std::string())
              << "\n";
    int shown = 0;
    std::vector<std::string> references_shown;
    for (std::size_t r = 0; r < table.rows(); ++r) {
      const bool reference = table.text("flyable")[r] != "yes";
      const bool admissible =
          !reference && table.numbers("respects_minimum")[r] == 1.0 &&
          table.numbers("sees_target")[r] == 1.0 && table.text("status")[r] == "ok" &&
          (!recommendation.has_power || table.numbers("within_power")[r] == 1.0);
      const std::string& policy = table.text("policy")[r];
      // The ten best admissible candidates, and the best row of each reference policy.
      bool show = admissible && shown < 10;
      if (reference && table.text("status")[r] == "ok" &&
          std::find(references_shown.begin(), references_shown.end(), policy) ==
              references_shown.end()) {
        references_shown.push_back(policy);
        show = true;
      }
      if (!show) continue;
      shown += admissible;
      const double separation = table.numbers("separation_deg")[r];
      std::cout << fmt::format(
          "{:>4}  {:<8} {:>9} {:>10}  {:<22} {:>14.4g} {:>12.1f}", table.numbers("rank")[r],
          policy, std::isnan(separation) ? std::string("-") : format_value(separation),
          format_value(table.numbers("standoff_m")[r]), table.text("flyable")[r],
          table.numbers(value_column)[r], table.numbers("closest_range_m")[r]);
      if (power) {
        const std::string energy_column = table.names()[12];  // worst_energy_j or mean_energy_j
        std::cout << fmt::format(" {:>10.4g} {:>9.4g} {:>6}", table.numbers(energy_column)[r] / 1e3,
                                 table.numbers("max_mean_power_w")[r],
                                 table.numbers("pareto")[r] == 1.0 ? "*" : "");
      }
      std::cout << "\n";
    }
    std::cout << "\n"
              << recommendation.answer << "\n"
              << recommendation.binding << "\n"
              << recommendation.flatness << "\n";
    if (!recommendation.tradeoff.empty()) std::cout << recommendation.tradeoff << "\n";
    if (recommendation.best) {
      const Candidate& best = *recommendation.best;
      const nlohmann::json chosen = candidate_scenario_tree(tree.tree, a.scenario_path, request, best);
      std::string header = fmt::format(
          "Written by standoff recommend {} from {}.\n{}\n\nstandoff simulate recommended.toml "
          "--out RUN --plot flies it.",
          kVersion, a.scenario_path, recommendation.answer);
      header += request.vary.empty()
                    ? "\nIts final criterion is the number above (the same case)."
                    : "\nIt flies your nominal scenario; the number above is the worst case (or "
                      "mean) over --vary, so simulate gives that scenario's own value.";
      write_file_atomically(out / "recommended.toml", scenario_tree_to_toml(chosen, header) + "\n");
      if (scenario_to_json(scenario).contains("site")) {
        // With a site the recommended plan goes on a map too: recommended.toml flown as
        // `standoff simulate` flies it, written as `standoff export --format geojson` would.
        const Scenario recommended = parse_scenario_json(chosen, "recommended.toml");
        write_file_atomically(out / "recommended.geojson",
                              simulated_map(recommended, "recommended.toml", MapFormat::geojson));
        wrote_map = true;
      }
    }

    nlohmann::json record = recommendation.record;
    record["standoff_version"] = kVersion;
    record["scenario_file"] = a.scenario_path;
    record["scenario"] = scenario_to_json(scenario);
    record["grid"] = {{"policies", request.policies},
                      {"separations_deg", request.separations_deg},
                      {"standoff_factors", request.standoff_factors}};
    record["sweep_database"] = "sweep/results.sqlite";
    record["files"] = {"recommendation.csv", "sweep/results.sqlite", "sweep/results.csv"};
    if (recommendation.best) record["files"].push_back("recommended.toml");
    if (wrote_map) record["files"].push_back("recommended.geojson");
    int status = 0;
    if (a.plot) {
      try {
        status = run_python_module("standoff.recommend_plot", {a.out}, "pass --no-plot");
      } catch (const Error& error) {
        print_error(
            fmt::format("plotting failed: {}; the tables in {} are complete", error.what(), a.out));
        status = 4;
      }
      if (status != 0 && status != 4) {
        print_error(
            fmt::format("plotting failed (python exit status {}); tables complete", status));
        status = 4;
      }
      if (status == 0) record["files"].push_back("recommendation.png");
      if (status == 0 && recommendation.has_power) {
        record["files"].push_back("recommendation_tradeoff.png");
      }
    }
    write_file_atomically(out / "recommendation.json", record.dump(2) + "\n");  // last
    print_progress(fmt::format("recommend: wrote {}", (out / "recommendation.json").string()));
    return status;
  };
}

}  // namespace standoff::cli
