#include "bindings.hpp"
#include "standoff/paper/artifacts.hpp"

namespace standoff::python {

void bind_paper(py::module_& module) {
  module.def(
      "artifact_catalog",
      [] {
        py::dict catalog;
        for (const auto& info : paper::artifact_catalog())
          catalog[py::str(info.name)] = info.description;
        return catalog;
      },
      "dict: artifact name -> what it shows, in report order.");
  module.def(
      "compute_artifact",
      [](const std::string& name, int surface_points, int curve_points, int sigma_points,
         int settling_grid_points, int estimator_runs, int mle_runs, int info_sigma_points,
         int threads) {
        paper::ReproduceOptions options;
        options.threads = threads;
        options.estimator_runs = estimator_runs;
        options.mle_runs = mle_runs;
        options.info_sigma_points = info_sigma_points;
        options.surface_points = surface_points;
        options.curve_points = curve_points;
        options.sigma_points = sigma_points;
        options.settling_grid_points = settling_grid_points;
        std::vector<Artifact> artifacts;
        {
          py::gil_scoped_release release;
          artifacts = paper::compute_artifact(name, options);
        }
        py::dict out;
        for (const Artifact& artifact : artifacts) {
          out[py::str(artifact.name)] = table_to_dict(artifact.table);
        }
        return out;
      },
      py::arg("name"), py::arg("surface_points") = paper::ReproduceOptions{}.surface_points,
      py::arg("curve_points") = paper::ReproduceOptions{}.curve_points,
      py::arg("sigma_points") = paper::ReproduceOptions{}.sigma_points,
      py::arg("settling_grid_points") = paper::ReproduceOptions{}.settling_grid_points,
      py::arg("estimator_runs") = paper::ReproduceOptions{}.estimator_runs,
      py::arg("mle_runs") = paper::ReproduceOptions{}.mle_runs,
      py::arg("info_sigma_points") = paper::ReproduceOptions{}.info_sigma_points,
      py::arg("threads") = paper::ReproduceOptions{}.threads,
      "Compute a paper artifact (see artifact_catalog()) as tables: dict table name -> dict "
      "column -> array, the same tables `standoff reproduce` writes (fig9 gives fig9 and "
      "fig9_settling). threads: worker threads for estimators and info (0: every core); the "
      "tables do not depend on it.");
  module.def(
      "artifact_parameters",
      [](const std::string& name) {
        paper::ReproduceOptions options;
        py::dict out;
        for (const Artifact& artifact : paper::compute_artifact(name, options))
          out[py::str(artifact.name)] = from_json(artifact.parameters);
        return out;
      },
      py::arg("name"), "The JSON record of parameters of an artifact's tables.");
  module.def("fixed_offset_geometry", &paper::fixed_offset_geometry, py::arg("epochs"),
             py::arg("standoff_m"), py::arg("speed_mps"), py::arg("step_s"), py::arg("r_hat"),
             py::arg("gamma_hat_rad"),
             "Sec. V.A geometry: aircraft 1 orbits at r_min, aircraft 2 at the rigid offset "
             "(r_hat, gamma_hat).");
}

}  // namespace standoff::python
