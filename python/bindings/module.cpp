// standoff._core: the C++ library for Python. Errors: standoff::InputError and
// InfeasibleError → ValueError (same message as the CLI prints), NotYetError →
// NotImplementedError.
#include "bindings.hpp"
#include "standoff/error.hpp"
#include "standoff/version.hpp"

namespace standoff::python {

nlohmann::json to_json(py::handle object, const std::string& path) {
  if (object.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(object)) return object.cast<bool>();
  if (py::isinstance<py::int_>(object)) return object.cast<long long>();
  if (py::isinstance<py::float_>(object)) return object.cast<double>();
  if (py::isinstance<py::str>(object)) return object.cast<std::string>();
  if (py::isinstance<py::dict>(object)) {
    nlohmann::json tree = nlohmann::json::object();
    for (auto item : object.cast<py::dict>()) {
      const std::string key = py::str(item.first);
      tree[key] = to_json(item.second, path + "." + key);
    }
    return tree;
  }
  if (py::isinstance<py::array>(object)) return to_json(object.attr("tolist")(), path);
  // NumPy scalars and other numbers.
  if (py::hasattr(object, "item") && py::hasattr(object, "dtype")) {
    return to_json(object.attr("item")(), path);
  }
  if (py::isinstance<py::list>(object) || py::isinstance<py::tuple>(object)) {
    nlohmann::json tree = nlohmann::json::array();
    std::size_t index = 0;
    for (auto item : object)
      tree.push_back(to_json(item, path + "[" + std::to_string(index++) + "]"));
    return tree;
  }
  throw InputError(path, py::str(py::repr(object)).cast<std::string>(),
                   "must be a dict, list, str, number or bool");
}

py::object from_json(const nlohmann::json& tree) {
  switch (tree.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(tree.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(tree.get<long long>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(tree.get<unsigned long long>());
    case nlohmann::json::value_t::number_float:
      return py::float_(tree.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(tree.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const auto& item : tree) list.append(from_json(item));
      return list;
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& [key, value] : tree.items()) dict[py::str(key)] = from_json(value);
      return dict;
    }
    default:
      return py::none();
  }
}

py::dict table_to_dict(const Table& table) {
  py::dict columns;
  for (const std::string& name : table.names()) {
    try {
      const auto& numbers = table.numbers(name);
      py::array_t<double> array(static_cast<py::ssize_t>(numbers.size()));
      std::copy(numbers.begin(), numbers.end(), array.mutable_data());
      columns[py::str(name)] = array;
    } catch (const std::out_of_range&) {
      columns[py::str(name)] = py::cast(table.text(name));
    }
  }
  return columns;
}

}  // namespace standoff::python

namespace {

PyObject* python_exception(standoff::ErrorKind kind) {
  switch (kind) {
    case standoff::ErrorKind::input:
    case standoff::ErrorKind::infeasible:
      return PyExc_ValueError;
    case standoff::ErrorKind::not_yet:
      return PyExc_NotImplementedError;
    case standoff::ErrorKind::io:
      return PyExc_OSError;
    case standoff::ErrorKind::not_converged:
    case standoff::ErrorKind::unavailable:
    case standoff::ErrorKind::internal:
      return PyExc_RuntimeError;
  }
  return PyExc_RuntimeError;
}

[[noreturn]] void throw_error_of_type(const std::string& type_name, const std::string& message) {
  if (type_name == "InputError") throw standoff::InputError(message);
  if (type_name == "InfeasibleError") throw standoff::InfeasibleError(message);
  if (type_name == "NotYetError") throw standoff::NotYetError(message);
  if (type_name == "IoError") throw standoff::IoError(message);
  if (type_name == "NotConvergedError") throw standoff::NotConvergedError(message);
  if (type_name == "UnavailableError") throw standoff::UnavailableError(message);
  if (type_name == "InternalError") throw standoff::InternalError(message);
  throw standoff::InputError("type_name", type_name, "must name a standoff error type");
}

}  // namespace

PYBIND11_MODULE(_core, module) {
  namespace py = pybind11;
  using namespace standoff::python;
  module.doc() =
      "standoff: Cramer-Rao bounds of cooperative target geolocalization under orbit "
      "coordination.\n\n"
      "Units: metres, seconds, radians (degrees only where a name ends in _deg).\n"
      "Nondimensional: sigma_hat = r_min*sigma_theta/sigma_R, r_hat = (r - r_min)/r_min,\n"
      "gamma_hat = gamma - pi/2, eta_hat = det J / det J_ideal.\n"
      "Bad input raises ValueError with the same message as the standoff CLI; a capability not\n"
      "built yet NotImplementedError, a file or system failure OSError, a capability this build\n"
      "lacks or a defect (broken invariant) RuntimeError.";
  module.attr("__version__") = standoff::kVersion;
  py::register_exception_translator([](std::exception_ptr pointer) {
    try {
      if (pointer) std::rethrow_exception(pointer);
    } catch (const standoff::Error& error) {  // the Python exception of its kind (error.hpp)
      PyErr_SetString(python_exception(standoff::error_kind(error)), error.what());
    }
  });
  // For the tests of that translation: raises the standoff error named `type_name`.
  module.def(
      "_raise_error",
      [](const std::string& type_name, const std::string& message) {
        throw_error_of_type(type_name, message);
      },
      py::arg("type_name"), py::arg("message"));
  bind_sensing(module);
  bind_information(module);
  bind_analysis(module);
  bind_simulation(module);
  bind_paper(module);
  bind_estimation(module);
  bind_studies(module);
  bind_maps(module);
  bind_optimal(module);
}
