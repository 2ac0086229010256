#pragma once
// Shared declarations of the pybind11 module standoff._core (one bind_<area>.cpp per area).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>

#include "standoff/io/table.hpp"

namespace standoff::python {

namespace py = pybind11;

void bind_sensing(py::module_& module);
void bind_information(py::module_& module);
void bind_analysis(py::module_& module);
void bind_simulation(py::module_& module);
void bind_paper(py::module_& module);
void bind_estimation(py::module_& module);
void bind_studies(py::module_& module);
void bind_maps(py::module_& module);
void bind_optimal(py::module_& module);

// Python object (dict / list / str / number / bool / None / NumPy scalar or array) → JSON tree,
// keeping inf and nan as doubles. Throws InputError naming `path` for anything else.
nlohmann::json to_json(py::handle object, const std::string& path = "scenario");
// JSON tree → Python object.
py::object from_json(const nlohmann::json& tree);
// A table as a dict of column name → 1-D NumPy array (numbers) or list of str (text).
py::dict table_to_dict(const Table& table);

}  // namespace standoff::python
