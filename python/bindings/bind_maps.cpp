// Map files from Python (io/map_export.hpp): a simulate folder as GeoJSON, KML or CZML.
// standoff.export() wraps it.
#include <filesystem>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "standoff/io/map_export.hpp"

namespace standoff::python {

void bind_maps(py::module_& module) {
  module.def(
      "_export_map",
      [](const std::string& run_dir, const std::string& format, std::optional<std::string> out,
         double ellipse_every_s, const std::string& start_utc) {
        const MapFormat parsed = parse_map_format(format, "format");
        MapExportOptions options;
        options.ellipse_every_s = ellipse_every_s;
        options.start_utc = start_utc;
        std::string text;
        {
          py::gil_scoped_release release;
          text = map_text(map_run_from_folder(run_dir, options), parsed);
          if (out) write_file_atomically(*out, text);
        }
        return text;
      },
      py::arg("run_dir"), py::arg("format"), py::arg("out") = py::none(),
      py::arg("ellipse_every_s") = 60.0, py::arg("start_utc") = MapExportOptions{}.start_utc,
      "The map file of a simulate folder (its text; written atomically to out when given). Use "
      "standoff.export().");
}

}  // namespace standoff::python
