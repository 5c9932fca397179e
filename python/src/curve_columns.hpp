#pragma once
// What the curve functions (manifold, discontinuity) share: the view and tracking keywords, read
// by the library's rules, and tracked curves as flat columns in the order of the CLI's rows.
#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

#include "batch.hpp"
#include "chatter/io/curve_text.hpp"
#include "convert.hpp"

namespace chatter::python {

// The keywords w_max, w_min, step and phase_span (a figure's phase_from has no say in Python).
curve_setup curve_keywords(const py::handle& w_max, const py::handle& w_min, const py::handle& step,
                           const py::handle& phase_span);

// For the library's progress callbacks, which run without the GIL and on worker threads inside
// items: every so many calls on a thread, KeyboardInterrupt where Ctrl-C was pressed.
void poll_signals();

template <real_number Real>
struct curve_rows {
  std::vector<std::int64_t> branch;
  std::vector<Real> s, tau, phase, w;

  void append(const tracked_curve<Real>& c) {
    for (std::size_t b = 0; b < c.branches.size(); ++b) {
      for (const curve_point<Real>& p : c.branches[b]) {
        using std::floor;
        branch.push_back(static_cast<std::int64_t>(b));
        s.push_back(p.s);
        tau.push_back(p.x.tau);
        phase.push_back(Real(p.x.tau - floor(p.x.tau)));
        w.push_back(p.x.w);
      }
    }
  }
  std::vector<py::ssize_t> shape() const { return {static_cast<py::ssize_t>(branch.size())}; }
};

}  // namespace chatter::python
