// Monte Carlo estimation against the CRLB (standoff/estimation/monte_carlo.hpp).
#include "bindings.hpp"
#include "standoff/error.hpp"
#include "standoff/estimation/monte_carlo.hpp"

namespace standoff::python {

void bind_estimation(py::module_& module) {
  module.def(
      "monte_carlo",
      [](const Scenario& scenario, long long runs, long long seed, const std::string& estimator,
         const std::string& init, int threads, double covariance_scale,
         const py::object& particles) {
        if (seed < 0) {
          throw InputError("seed", std::to_string(seed),
                           "must be an integer in [0, 9223372036854775807]");
        }
        MonteCarloOptions options;
        options.runs = runs;
        options.seed = static_cast<std::uint64_t>(seed);
        options.threads = threads;
        options.estimator.name = parse_estimator(estimator, "estimator");
        options.estimator.init = parse_initialisation(init, "init");
        options.estimator.covariance_scale = covariance_scale;
        if (!particles.is_none()) {  // None: the default, 1000
          const long long count = particles.cast<long long>();
          if (options.estimator.name != "pf") {
            throw InputError("particles", std::to_string(count), "applies to estimator='pf' only");
          }
          check_particle_count(count, "particles");
          options.estimator.particles = count;
        }
        MonteCarloResult result;
        {
          py::gil_scoped_release release;
          result = run_monte_carlo(scenario, options);
        }
        // E.g. an estimator that ignores the scenario's biases and navigation errors: the CLI's
        // stderr line and run.json "warnings" as a Python RuntimeWarning.
        for (const std::string& warning : result.warnings) {
          if (PyErr_WarnEx(PyExc_RuntimeWarning, warning.c_str(), 1) < 0) {
            throw py::error_already_set();  // warnings filtered to errors
          }
        }
        return table_to_dict(monte_carlo_table(result));
      },
      py::arg("scenario"), py::arg("runs"), py::arg("seed"), py::arg("estimator") = "ekf",
      py::arg("init") = "measurements", py::arg("threads") = 1, py::arg("covariance_scale") = 1.0,
      py::arg("particles") = py::none(),
      "Runs `estimator` ('ekf', 'ukf', 'mle', 'pf', 'ekf_augmented' or 'ekf_schmidt'; "
      "estimators() lists them) `runs` times on "
      "simulated measurements of the "
      "scenario and returns the columns of montecarlo.csv as a dict of NumPy arrays: k, t_s, "
      "rmse_position_m, crlb_position_m, rmse_velocity_mps, crlb_velocity_mps, anees, "
      "anees_lower_95, anees_upper_95, runs_diverged, runs_estimated, rmse_position_se_m, "
      "rmse_velocity_se_mps. init: 'measurements' (default, as the CLI: the first epochs' "
      "fixes) or 'prior' (initial estimate drawn from P0). Bit-identical for any `threads`. covariance_scale scales the "
      "reported covariances (tests of the ANEES check only). particles: the particle "
      "filter's N (estimator='pf' only; default 1000, at most 10000000). ValueError on bad input, "
      "e.g. estimator='mle' with process noise, particles=0. A RuntimeWarning when the estimator "
      "ignores the scenario's sensor biases and navigation errors.");
  module.def(
      "estimators",
      [] {
        py::list estimators;
        for (const EstimatorDefinition* definition : estimator_definitions()) {
          py::dict entry;
          entry["name"] = definition->name;
          entry["title"] = definition->title;
          entry["description"] = definition->description;
          entry["supports_process_noise"] = definition->supports_process_noise;
          entry["estimates_nuisance"] = definition->estimates_nuisance;
          estimators.append(entry);
        }
        return estimators;
      },
      "The registered estimators (the names monte_carlo() and simulate() accept), in the "
      "registry's order: a list of dicts with name, title, description, "
      "supports_process_noise and estimates_nuisance (it models sensor biases and navigation "
      "errors).");
}

}  // namespace standoff::python
