// Sweeps from Python: the spec (a file, TOML text or a dict) run in memory, the results table as
// columns (studies/sweep.hpp). standoff.sweep() wraps it (NumPy columns, or a pandas DataFrame).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "standoff/error.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/studies/recommend.hpp"
#include "standoff/studies/sweep.hpp"

namespace standoff::python {

void bind_studies(py::module_& module) {
  module.def(
      "_sweep_table",
      [](const py::object& spec, int threads) {
        studies::SweepSpec parsed;
        const std::filesystem::path here = std::filesystem::current_path();
        if (py::isinstance<py::str>(spec)) {
          const std::string text = spec.cast<std::string>();
          std::error_code error;
          if (text.find('\n') == std::string::npos && text.find('=') == std::string::npos &&
              std::filesystem::exists(text, error)) {
            parsed = studies::load_sweep_spec(text);
          } else if (text.find('=') == std::string::npos) {
            throw InputError("spec", text,
                             "is neither a sweep spec file that exists nor TOML text");
          } else {
            parsed = studies::parse_sweep_spec(text, "spec", here);
          }
        } else if (py::isinstance<py::dict>(spec)) {
          parsed = studies::parse_sweep_spec_json(to_json(spec, "spec"), "spec", here);
        } else if (py::hasattr(spec, "__fspath__")) {
          parsed = studies::load_sweep_spec(py::str(spec.attr("__fspath__")()).cast<std::string>());
        } else {
          throw InputError("spec", py::str(py::repr(spec)).cast<std::string>(),
                           "must be a path, TOML text or a dict with the keys of a spec file");
        }
        const studies::SweepPlan plan = studies::plan_sweep(std::move(parsed));
        Table table;
        {
          py::gil_scoped_release release;
          table = studies::run_sweep(plan, threads);
        }
        return table_to_dict(table);
      },
      py::arg("spec"), py::arg("threads") = 1,
      "Runs a sweep in memory (docs/sweeps.md) and returns its table as a dict of column name -> "
      "NumPy array (numbers) or list of str (text). Use standoff.sweep().");

  module.def(
      "_recommend",
      [](const py::object& scenario, std::optional<double> horizon_s, const std::string& criterion,
         std::optional<double> target_m, const std::vector<std::string>& vary, int vary_points,
         const std::string& aggregate, double tolerance, std::vector<std::string> policies,
         std::vector<double> separations_deg, std::vector<double> standoff_factors,
         int threads, double min_measured_fraction, std::optional<double> max_mean_power_w) {
        // The scenario: a TOML file's path (as the CLI takes it) or a dict of its sections.
        nlohmann::json tree;
        std::string source = "scenario";
        if (py::isinstance<py::dict>(scenario)) {
          tree = to_json(scenario, "scenario");
        } else {
          source = py::str(py::hasattr(scenario, "__fspath__") ? scenario.attr("__fspath__")()
                                                                 : scenario)
                       .cast<std::string>();
          const std::string text = read_text_file(source, "scenario file");
          parse_scenario_toml(text, source);  // located errors first, as the CLI
          tree = parse_toml_tree(text, source).tree;
        }
        studies::RecommendRequest request;
        request.horizon_s = horizon_s;
        if (criterion == "rho_max") {
          request.criterion = studies::RecommendCriterion::rho_max;
        } else if (criterion == "eta_hat") {
          request.criterion = studies::RecommendCriterion::eta_hat;
        } else if (criterion == "time_to_m") {
          request.criterion = studies::RecommendCriterion::time_to_m;
        } else {
          throw InputError("criterion", criterion, "must be rho_max, eta_hat or time_to_m");
        }
        request.target_m = target_m;
        for (const std::string& text : vary) request.vary.push_back(studies::parse_vary(text));
        request.vary_points = vary_points;
        if (aggregate != "worst" && aggregate != "mean") {
          throw InputError("aggregate", aggregate, "must be worst or mean");
        }
        request.use_mean = aggregate == "mean";
        request.tolerance = tolerance;
        request.min_measured_fraction = min_measured_fraction;
        request.max_mean_power_w = max_mean_power_w;
        if (!policies.empty()) request.policies = std::move(policies);
        if (!separations_deg.empty()) request.separations_deg = std::move(separations_deg);
        if (!standoff_factors.empty()) request.standoff_factors = std::move(standoff_factors);
        studies::RecommendRun run;
        {
          py::gil_scoped_release release;
          run = studies::run_recommend(tree, source, request, threads);
        }
        const studies::Recommendation& recommendation = run.recommendation;
        py::dict result;
        result["table"] = table_to_dict(recommendation.table);
        result["answer"] = recommendation.answer;
        result["binding"] = recommendation.binding;
        result["flatness"] = recommendation.flatness;
        result["tradeoff"] = recommendation.tradeoff;
        result["record"] = from_json(recommendation.record);
        if (recommendation.best) {
          result["recommended_scenario"] = from_json(
              studies::candidate_scenario_tree(tree, source, request, *recommendation.best));
        } else {
          result["recommended_scenario"] = py::none();
        }
        return result;
      },
      py::arg("scenario"), py::arg("horizon_s") = py::none(), py::arg("criterion") = "rho_max",
      py::arg("target_m") = py::none(), py::arg("vary") = std::vector<std::string>{},
      py::arg("vary_points") = 3, py::arg("aggregate") = "worst", py::arg("tolerance") = 0.02,
      py::arg("policies") = std::vector<std::string>{},
      py::arg("separations_deg") = std::vector<double>{},
      py::arg("standoff_factors") = std::vector<double>{}, py::arg("threads") = 1,
      py::arg("min_measured_fraction") = 0.95, py::arg("max_mean_power_w") = py::none(),
      "standoff recommend in memory; use standoff.recommend().");
}

}  // namespace standoff::python
