#include "curve_columns.hpp"

namespace chatter::python {

curve_setup curve_keywords(const py::handle& w_max, const py::handle& w_min, const py::handle& step,
                           const py::handle& phase_span) {
  curve_option_text text;
  text.w_max = argument_text(w_max);
  text.w_min = argument_text(w_min);
  text.step = argument_text(step);
  text.phase_span = argument_text(phase_span);
  return parse_curve_options(text, argument_style::keyword);
}

void poll_signals() {
  constexpr std::int64_t interval = 256;  // a call is a tracked point: micro- to milliseconds
  thread_local std::int64_t calls = 0;
  if (++calls % interval == 0) check_signals();
}

}  // namespace chatter::python
