// manifold(): the invariant manifold from (tau_D, 0), tracked backward (the CLI's 'manifold').
#include "batch.hpp"
#include "bindings.hpp"
#include "chatter/analysis/invariant_manifold.hpp"
#include "convert.hpp"
#include "curve_columns.hpp"

namespace chatter::python {
namespace {

struct manifold_columns {
  py::object branch, sigma, level, tau, phase, w;
  std::int64_t branches = 0, jumps = 0, evaluations = 0;
  bool truncated = false;
};

template <real_number Real>
manifold_columns run_manifold(const py::handle& kappa, const py::handle& r, int levels, const py::handle& seed_distance,
                              const curve_setup& setup, const std::string& precision_text) {
  const parameters<Real> p = parameter_arguments<Real>(kappa, r);
  if (!(p.kappa() > Real(1))) {
    throw error("kappa '" + argument_text(kappa) + "': the manifold from (tau_D, 0) needs kappa > 1");
  }
  manifold_settings<Real> s;
  s.levels = levels;
  s.seed_distance = parse_seed_distance<Real>(argument_text(seed_distance), argument_style::keyword, precision_text);
  s.view = setup.view;
  s.tracking = setup.tracking;
  s.tracking.progress = [](double) { poll_signals(); };
  const impact_map<Real> map(p);
  tracked_curve<Real> c;
  {
    const py::gil_scoped_release free;
    c = invariant_manifold(map, s);
  }
  curve_rows<Real> rows;
  rows.append(c);
  std::vector<std::int64_t> level;
  level.reserve(rows.s.size());
  for (const Real& sigma : rows.s) level.push_back(manifold_parameterisation<Real>::level(sigma));
  const std::vector<py::ssize_t> shape = rows.shape();
  return {int_column(rows.branch, shape, false),
          real_column(rows.s, shape, false),
          int_column(level, shape, false),
          real_column(rows.tau, shape, false),
          real_column(rows.phase, shape, false),
          real_column(rows.w, shape, false),
          static_cast<std::int64_t>(c.branches.size()),
          c.jumps,
          c.evaluations,
          c.truncated};
}

manifold_columns manifold(const py::handle& kappa, const py::handle& r, const py::handle& levels,
                          const py::handle& seed_distance, const py::handle& w_max, const py::handle& w_min,
                          const py::handle& step, const py::handle& phase_span, const py::handle& precision) {
  const precision_choice choice = precision_argument(precision);
  const auto level_count = static_cast<int>(whole_argument("levels", levels, 1, 400));
  const curve_setup setup = curve_keywords(w_max, w_min, step, phase_span);
  return with_precision(choice, [&]<class Real>() {
    return run_manifold<Real>(kappa, r, level_count, seed_distance, setup, argument_text(precision));
  });
}

}  // namespace

void bind_manifold(py::module_& m) {
  py::class_<manifold_columns>(m, "Manifold",
                               "The invariant manifold from (tau_D, 0) as the CLI's 'manifold' columns: the tracked "
                               "points in order along the curve, split into branches where P^-k is discontinuous "
                               "(a backward flight grazes) or the curve leaves the view.")
      .def_readonly("branch", &manifold_columns::branch, "the branch of each point (int64)")
      .def_readonly("sigma", &manifold_columns::sigma,
                    "the curve's parameter: < 0 on the invariant parabola near (tau_D, 0); k + u: P^-k of the "
                    "parabola's point at distance d0 (1 - Theta_inf)^-u")
      .def_readonly("level", &manifold_columns::level, "k, the backward iterate (int64)")
      .def_readonly("tau", &manifold_columns::tau, "absolute impact time: the manifold runs back through periods")
      .def_readonly("phase", &manifold_columns::phase, "tau mod 1")
      .def_readonly("w", &manifold_columns::w, "impact velocity")
      .def_readonly("branches", &manifold_columns::branches)
      .def_readonly("jumps", &manifold_columns::jumps, "discontinuities found")
      .def_readonly("evaluations", &manifold_columns::evaluations, "points of P^-k computed")
      .def_readonly("truncated", &manifold_columns::truncated,
                    "the budget of points or evaluations was reached: parts are coarser than step");
  m.def("manifold", &manifold, py::arg("kappa"), py::arg("r"), py::kw_only(), py::arg("levels") = 50,
        py::arg("seed_distance") = "1e-3", py::arg("w_max") = 1.5, py::arg("w_min") = 0, py::arg("step") = 2e-3,
        py::arg("phase_span") = 1, py::arg("precision") = "double",
        "The invariant manifold from (tau_D, 0) (the CLI's 'manifold'; kappa > 1): levels (1 to 400) backward "
        "iterates of the fundamental domain on the invariant parabola, which starts at tau_D - seed_distance. "
        "The view: w in [w_min, w_max] and phases across phase_span (at most 1); step: the longest segment "
        "between tracked points as a fraction of the view (1e-6 to 0.1). precision: 'double', 'long-double', "
        "'quad' or 'mpfr50'. Ctrl-C interrupts it.");
}

}  // namespace chatter::python
