// icr(): the invariant chattering region (its border, whether states lie in it, and the entry
// index of its pre-images on a grid), the CLI's 'icr'.
#include <cmath>

#include "batch.hpp"
#include "bindings.hpp"
#include "chatter/analysis/chattering_entry.hpp"
#include "chatter/analysis/chattering_region.hpp"
#include "chatter/analysis/chattering_region_border.hpp"
#include "chatter/io/curve_text.hpp"
#include "convert.hpp"
#include "curve_columns.hpp"

namespace chatter::python {
namespace {

struct region_columns {
  py::object tau_c, tau_d;
  double area = 0;
  py::object border_tau, border_phase, border_w;
  py::object tau = py::none(), w = py::none(), inside_border = py::none(), inside_dynamic = py::none(),
             entry = py::none();                                                     // with tau and w
  py::object grid_phase = py::none(), grid_w = py::none(), entry_grid = py::none();  // with preimages
};

struct grid_arguments {
  int preimages = -1;  // -1: no grid
  int nx = 480, ny = 240;
  double w_max = 1;
  unsigned threads = 1;
};

template <real_number Real>
void test_states(region_columns& out, const chattering_region_border<Real>& icr, const zeno_map<Real>& exact,
                 const py::handle& tau, const py::handle& w) {
  batch<Real> b = read_batch<Real>({{"tau", tau}, {"w", w}});
  const std::vector<Real>& taus = b.values[0];
  const std::vector<Real>& ws = b.values[1];
  check_states(b);
  std::vector<bool> border(b.size()), dynamic(b.size());
  std::vector<std::int64_t> entry(b.size());
  {
    const py::gil_scoped_release free;
    for (std::size_t i = 0; i < b.size(); ++i) {
      const impact_state<Real> x{taus[i], ws[i]};
      border[i] = icr.contains(x);
      dynamic[i] = chatters_before_detachment(exact, x, 1000000).in_region();
      entry[i] = entry_code(chattering_entry(exact, x, 20));
      check_signals();
    }
  }
  out.tau = real_column(taus, b.shape, b.scalar);
  out.w = real_column(ws, b.shape, b.scalar);
  out.inside_border = bool_column(border, b.shape, b.scalar);
  out.inside_dynamic = bool_column(dynamic, b.shape, b.scalar);
  out.entry = int_column(entry, b.shape, b.scalar);
}

template <real_number Real>
void preimage_grid(region_columns& out, const zeno_map<Real>& exact, double tau_c, const grid_arguments& g) {
  std::vector<int> codes;
  {
    const py::gil_scoped_release free;
    codes = entry_index_grid(exact, tau_c, tau_c + 1, g.w_max, g.nx, g.ny, g.preimages, g.threads);
  }
  std::vector<double> phase(static_cast<std::size_t>(g.nx)), w(static_cast<std::size_t>(g.ny));
  for (int i = 0; i < g.nx; ++i) {
    const double t = tau_c + (i + 0.5) / g.nx;
    phase[static_cast<std::size_t>(i)] = t - std::floor(t);
  }
  for (int j = 0; j < g.ny; ++j) w[static_cast<std::size_t>(j)] = g.w_max * (j + 0.5) / g.ny;
  out.grid_phase = real_column(phase, {g.nx}, false);
  out.grid_w = real_column(w, {g.ny}, false);
  py::array_t<std::int32_t> grid({g.ny, g.nx});
  std::copy(codes.begin(), codes.end(), grid.mutable_data());
  out.entry_grid = grid;
}

template <real_number Real>
region_columns run_icr(const py::handle& kappa, const py::handle& r, int levels, const py::handle& tau,
                       const py::handle& w, const grid_arguments& g) {
  const parameters<Real> p = parameter_arguments<Real>(kappa, r);
  if (!(p.kappa() > Real(1))) {
    throw error("kappa '" + argument_text(kappa) + "': the region needs a detachment phase, kappa > 1");
  }
  const impact_map<Real> map(p);
  tracking_settings tracking;
  tracking.progress = [](double) { poll_signals(); };
  std::optional<chattering_region_border<Real>> icr;
  {
    const py::gil_scoped_release free;
    icr = find_chattering_region(map, levels, tracking);
  }
  if (!icr) {
    throw error(no_chattering_region_text(argument_style::keyword, argument_text(kappa),
                                          levels > 0 ? levels : chattering_region_levels(map, Real(1) / 1000)));
  }
  region_columns out;
  out.tau_c = to_python(icr->tau_c);
  out.tau_d = to_python(icr->tau_d);
  out.area = icr->area();
  std::vector<Real> border_tau, border_phase, border_w;
  for (const impact_state<Real>& x : icr->arc) {
    border_tau.push_back(x.tau);
    border_phase.push_back(reduce_phase(x.tau));
    border_w.push_back(x.w);
  }
  const std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(icr->arc.size())};
  out.border_tau = real_column(border_tau, shape, false);
  out.border_phase = real_column(border_phase, shape, false);
  out.border_w = real_column(border_w, shape, false);
  const zeno_map<Real> exact(map, zeno_policy::resolve);  // the region is that of the exact motion
  if (!tau.is_none()) test_states(out, *icr, exact, tau, w);
  if (g.preimages >= 0) preimage_grid(out, exact, static_cast<double>(icr->tau_c), g);
  return out;
}

region_columns icr(const py::handle& kappa, const py::handle& r, const py::handle& levels, const py::handle& tau,
                   const py::handle& w, const py::handle& preimages, const py::handle& grid, const py::handle& w_max,
                   const py::handle& threads, const py::handle& precision) {
  const precision_choice choice = precision_argument(precision);
  const int level_count = levels.is_none() ? 0 : static_cast<int>(whole_argument("levels", levels, 1, 5000));
  if (tau.is_none() != w.is_none()) throw error("tau and w go together: the states to test");
  if (!tau.is_none() && !preimages.is_none()) throw error("preimages excludes tau and w");
  grid_arguments g;
  if (!preimages.is_none()) g.preimages = static_cast<int>(whole_argument("preimages", preimages, 0, 20));
  if (!grid.is_none()) {
    if (preimages.is_none()) throw error("grid needs preimages");
    const auto [nx, ny] = pair_argument("grid", grid, "(480, 240)");
    g.nx = static_cast<int>(whole_argument("grid", nx, 1, 4000));
    g.ny = static_cast<int>(whole_argument("grid", ny, 1, 4000));
  }
  g.w_max = checked_argument<double>("w_max", w_max, is_positive, positive_rule);
  g.threads = thread_count(static_cast<int>(whole_argument("threads", threads, 0, 1024)));
  return with_precision(choice, [&]<class Real>() { return run_icr<Real>(kappa, r, level_count, tau, w, g); });
}

}  // namespace

void bind_icr(py::module_& m) {
  py::class_<region_columns>(m, "ChatteringRegion",
                             "The invariant chattering region: the states between the zero-velocity line and the "
                             "arc of the invariant manifold from (tau_D, 0) back to its first return to w = 0 at "
                             "(tau_C, 0) (the CLI's 'icr').")
      .def_readonly("tau_c", &region_columns::tau_c, "where the border meets w = 0, bisected dynamically")
      .def_readonly("tau_d", &region_columns::tau_d, "the detachment phase")
      .def_readonly("area", &region_columns::area, "the region's area in the (tau, w) plane")
      .def_readonly("border_tau", &region_columns::border_tau,
                    "the border's points from tau_D down to tau_C (absolute tau)")
      .def_readonly("border_phase", &region_columns::border_phase, "their phases, tau mod 1")
      .def_readonly("border_w", &region_columns::border_w)
      .def_readonly("tau", &region_columns::tau, "the states tested (with tau and w; else None)")
      .def_readonly("w", &region_columns::w)
      .def_readonly("inside_border", &region_columns::inside_border, "inside by the border")
      .def_readonly("inside_dynamic", &region_columns::inside_dynamic,
                    "inside by the dynamics: the ball comes to rest before the next detachment instant")
      .def_readonly("entry", &region_columns::entry,
                    "impacts before the orbit enters the region; -1 if not within 20, -2 if undecided (the orbit "
                    "escapes the precision or reaches the safety cap first)")
      .def_readonly("grid_phase", &region_columns::grid_phase,
                    "with preimages: the grid's phases (NX cell centres over one period from tau_C)")
      .def_readonly("grid_w", &region_columns::grid_w, "its velocities (NY cell centres in (0, w_max])")
      .def_readonly("entry_grid", &region_columns::entry_grid,
                    "the entry index, shape (NY, NX): 0 in the region, j in its j-th pre-image, -1 not within "
                    "preimages impacts, -2 undecided");
  m.def("icr", &icr, py::arg("kappa"), py::arg("r"), py::kw_only(), py::arg("levels") = py::none(),
        py::arg("tau") = py::none(), py::arg("w") = py::none(), py::arg("preimages") = py::none(),
        py::arg("grid") = py::none(), py::arg("w_max") = 1.0, py::arg("threads") = 0, py::arg("precision") = "double",
        "The invariant chattering region at kappa (> 1; it exists for kappa >= kappa_hat) and r (the CLI's "
        "'icr'): its border, tau_C, tau_D and area. levels: backward iterates of the manifold searched for its "
        "return to w = 0 (1 to 5000; default: enough for r). With tau and w (scalars or arrays, broadcast): "
        "whether those states lie in the region and the impacts before they enter it. With preimages=J (0 to "
        "20): the entry index on a grid of cells (NX, NY) (grid, default (480, 240)) over one period from tau_C "
        "and w in (0, w_max], on threads (0: all cores). precision: 'double', 'long-double', 'quad' or 'mpfr50'.");
}

}  // namespace chatter::python
