#pragma once
// The arguments and results of the proven runs (precision='auto'). Their parameters are decimal
// texts that the library encloses at each working precision (io/decimal_text.hpp): a str is the
// decimal as typed, an int its digits, a float or an mpmath.mpf its exact binary value written
// out in full (0.8 is 0.8000000000000000444089209850062616169452667236328125), never a nearby
// decimal. Their results are the CLI's decimal strings, every digit shown proven.
#include <string>
#include <string_view>
#include <vector>

#include <pybind11/pybind11.h>

namespace chatter::python {

namespace py = pybind11;

// One argument as decimal text; "NAME: ..." where it is no number (NaN and infinities get
// parse_real's message).
std::string decimal_argument(std::string_view name, py::handle value);

// A scalar or an array of them, each element as decimal text, with the array's shape.
struct decimal_batch {
  std::vector<std::string> texts;
  std::vector<py::ssize_t> shape;
  bool scalar = true;
};
decimal_batch read_decimal_batch(std::string_view name, py::handle value);

// Texts as an object array of str of that shape (their lengths vary), or a str.
py::object text_column(const std::vector<std::string>& texts, const std::vector<py::ssize_t>& shape, bool scalar);

// The keyword max_digits: None for the ladder's default; given without precision='auto', the
// CLI's error.
int max_digits_argument(py::handle value, bool proven);

}  // namespace chatter::python
