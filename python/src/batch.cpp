#include "batch.hpp"

namespace chatter::python::detail {

bool is_scalar_argument(py::handle value) {
  if (py::isinstance<py::str>(value)) return true;
  if (py::isinstance<py::array>(value)) return py::array::ensure(value).ndim() == 0;
  return !PySequence_Check(value.ptr());
}

py::array as_array(std::string_view name, py::handle value) {
  const py::module_ np = py::module_::import("numpy");
  py::array a;
  try {
    a = np.attr("asarray")(value);
  } catch (const py::error_already_set& e) {
    throw error(std::string(name) + ": not an array of real numbers (" + std::string(e.what()) + ")");
  }
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'O' && kind != 'U') {
    throw error(std::string(name) + ": an array of dtype " + py::str(a.dtype()).cast<std::string>() +
                ", not of real numbers");
  }
  return a;
}

std::vector<py::ssize_t> broadcast_shape(const std::vector<std::pair<std::string_view, py::array>>& arrays) {
  const py::module_ np = py::module_::import("numpy");
  py::list shapes;
  for (const auto& [name, array] : arrays) shapes.append(array.attr("shape"));
  try {
    return np.attr("broadcast_shapes")(*shapes).cast<std::vector<py::ssize_t>>();
  } catch (const py::error_already_set&) {
    std::string names, text;
    for (const auto& [name, array] : arrays) {
      names += (names.empty() ? "" : ", ") + std::string(name);
      text += (text.empty() ? "" : " and ") + py::str(array.attr("shape")).cast<std::string>();
    }
    throw error(names + ": shapes " + text + " do not broadcast together");
  }
}

}  // namespace chatter::python::detail

namespace chatter::python {

std::string element_name(std::string_view name, bool scalar, std::size_t i) {
  return scalar ? std::string(name) : std::string(name) + "[" + std::to_string(i) + "]";
}

}  // namespace chatter::python
