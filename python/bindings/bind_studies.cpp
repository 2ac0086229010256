// Sweeps from Python: the spec (a file, TOML text or a dict) run in memory, the results table as
// columns (studies/sweep.hpp). standoff.sweep() wraps it (NumPy columns, or a pandas DataFrame).
#include <filesystem>

#include "bindings.hpp"
#include "standoff/error.hpp"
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
}

}  // namespace standoff::python
