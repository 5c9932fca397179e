// discontinuity(): the sets B^k and F^k where P^-k and P^k are discontinuous, the invariant
// manifold they cross and their crossings (the CLI's 'discontinuity').
#include <algorithm>

#include "batch.hpp"
#include "bindings.hpp"
#include "chatter/analysis/curve_crossings.hpp"
#include "chatter/analysis/discontinuity_sets.hpp"
#include "convert.hpp"
#include "curve_columns.hpp"

namespace chatter::python {
namespace {

struct crossing_columns {
  py::object b_k, f_k, phase, w, s_b, s_f;
};

struct discontinuity_columns {
  py::object set, k, branch, s, tau, phase, w;
  py::object crossings = py::none();
  std::int64_t points = 0, jumps = 0, truncated = 0;
};

crossing_columns crossing_table(const std::vector<std::array<int, 2>>& pairs,
                                const std::vector<curve_crossing>& crossings) {
  std::vector<std::int64_t> b_k, f_k;
  std::vector<double> phase, w, s_b, s_f;
  for (std::size_t i = 0; i < crossings.size(); ++i) {
    b_k.push_back(pairs[i][0]);
    f_k.push_back(pairs[i][1]);
    phase.push_back(crossings[i].phase);
    w.push_back(crossings[i].w);
    s_b.push_back(crossings[i].s_a);
    s_f.push_back(crossings[i].s_b);
  }
  const std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(crossings.size())};
  return {int_column(b_k, shape, false), int_column(f_k, shape, false),  real_column(phase, shape, false),
          real_column(w, shape, false),  real_column(s_b, shape, false), real_column(s_f, shape, false)};
}

struct discontinuity_arguments {
  int k = 10, k_f = 10;
  bool with_b = true, with_f = true, crossings = false;
  int manifold_levels = 0;
  curve_setup setup;
  unsigned threads = 1;
};

template <real_number Real>
discontinuity_columns run_discontinuity(const py::handle& kappa, const py::handle& r,
                                        const discontinuity_arguments& a) {
  const parameters<Real> p = parameter_arguments<Real>(kappa, r);
  if (!(p.kappa() > Real(1)))
    throw error("kappa '" + argument_text(kappa) + "': the sets need a lift-off phase, kappa > 1");
  const impact_map<Real> map(p);
  discontinuity_request request;
  request.backward = a.with_b ? a.k : 0;
  request.forward = a.with_f ? a.k_f : 0;
  request.manifold_levels = a.manifold_levels;
  request.view = a.setup.view;
  request.tracking = a.setup.tracking;
  request.tracking.progress = [](double) { poll_signals(); };
  discontinuity_family<Real> sets;
  std::vector<std::array<int, 2>> pairs;
  std::vector<curve_crossing> crossings;
  {
    const py::gil_scoped_release free;
    sets = discontinuity_sets(map, request, a.threads, [](std::int64_t, std::int64_t) {});
    if (a.crossings && a.with_b && a.with_f) {
      for (int j = 1; j <= a.k; ++j) {
        for (int k = 1; k <= a.k_f; ++k) {
          for (const curve_crossing& h :
               curve_crossings(sets.backward[j - 1], sets.forward[k - 1], a.setup.view.w_span)) {
            pairs.push_back({j, k});
            crossings.push_back(h);
          }
        }
      }
    }
  }
  // The CLI's row order: for k = 1, 2, ...: B^k, then F^k; the manifold (set W, k = 0) last.
  curve_rows<Real> rows;
  std::vector<std::string_view> set;
  std::vector<std::int64_t> ks;
  discontinuity_columns out;
  auto add = [&](std::string_view name, int k, const tracked_curve<Real>& c) {
    const std::size_t before = rows.branch.size();
    rows.append(c);
    set.insert(set.end(), rows.branch.size() - before, name);
    ks.insert(ks.end(), rows.branch.size() - before, k);
    out.points += c.points();
    out.jumps += c.jumps;
    out.truncated += c.truncated ? 1 : 0;
  };
  for (int k = 1; k <= std::max(request.backward, request.forward); ++k) {
    if (k <= request.backward) add("B", k, sets.backward[k - 1]);
    if (k <= request.forward) add("F", k, sets.forward[k - 1]);
  }
  if (sets.manifold) add("W", 0, *sets.manifold);
  const std::vector<py::ssize_t> shape = rows.shape();
  out.set = name_column(set, shape, false);
  out.k = int_column(ks, shape, false);
  out.branch = int_column(rows.branch, shape, false);
  out.s = real_column(rows.s, shape, false);
  out.tau = real_column(rows.tau, shape, false);
  out.phase = real_column(rows.phase, shape, false);
  out.w = real_column(rows.w, shape, false);
  if (a.crossings) out.crossings = py::cast(crossing_table(pairs, crossings));
  return out;
}

discontinuity_columns discontinuity(const py::handle& kappa, const py::handle& r, const py::handle& k,
                                    const py::handle& k_f, const py::handle& sets, const py::handle& manifold_levels,
                                    const py::handle& crossings, const py::handle& w_max, const py::handle& w_min,
                                    const py::handle& step, const py::handle& phase_span, const py::handle& precision,
                                    const py::handle& threads) {
  const precision_choice choice = precision_argument(precision);
  discontinuity_arguments a;
  a.k = static_cast<int>(whole_argument("k", k, 1, 60));
  const std::size_t family = parse_choice("sets", argument_text(sets), {"B", "F", "BF"});
  a.with_b = family != 1;
  a.with_f = family != 0;
  if (!k_f.is_none() && !a.with_f) throw error("k_f goes with sets F or BF");
  a.k_f = k_f.is_none() ? a.k : static_cast<int>(whole_argument("k_f", k_f, 1, 60));
  a.manifold_levels = static_cast<int>(whole_argument("manifold_levels", manifold_levels, 0, 400));
  if (!py::isinstance<py::bool_>(crossings)) throw error("crossings: '" + argument_text(crossings) + "' is not a bool");
  a.crossings = crossings.cast<bool>();
  a.setup = curve_keywords(w_max, w_min, step, phase_span);
  a.threads = thread_count(static_cast<int>(whole_argument("threads", threads, 0, 1024)));
  return with_precision(choice, [&]<class Real>() { return run_discontinuity<Real>(kappa, r, a); });
}

}  // namespace

void bind_discontinuity(py::module_& m) {
  py::class_<crossing_columns>(m, "Crossings",
                               "Where each B^j crosses each F^k (the paper's points H), accurate to the tracking "
                               "(about step^2): the CLI's '--crossings' columns.")
      .def_readonly("b_k", &crossing_columns::b_k, "j of B^j")
      .def_readonly("f_k", &crossing_columns::f_k, "k of F^k")
      .def_readonly("phase", &crossing_columns::phase, "tau mod 1 of the crossing")
      .def_readonly("w", &crossing_columns::w)
      .def_readonly("s_b", &crossing_columns::s_b, "the seed parameter of B^j there")
      .def_readonly("s_f", &crossing_columns::s_f, "the seed parameter of F^k there");
  py::class_<discontinuity_columns>(
      m, "DiscontinuitySets",
      "The discontinuity sets as the CLI's 'discontinuity' columns: for each set (B, F, and W for the manifold) "
      "and k the tracked points in order of the seed parameter s, split into branches at discontinuities.")
      .def_readonly("set", &discontinuity_columns::set,
                    "'B' (P^-k of the zero-velocity line), 'F' (P^k of it) or "
                    "'W' (the invariant manifold, k = 0)")
      .def_readonly("k", &discontinuity_columns::k)
      .def_readonly("branch", &discontinuity_columns::branch, "the branch within the curve (set, k)")
      .def_readonly("s", &discontinuity_columns::s,
                    "the seed parameter: the phase in (tau_D, tau_A) of the zero-velocity point, or the "
                    "manifold's sigma")
      .def_readonly("tau", &discontinuity_columns::tau, "absolute impact time")
      .def_readonly("phase", &discontinuity_columns::phase, "tau mod 1")
      .def_readonly("w", &discontinuity_columns::w)
      .def_readonly("crossings", &discontinuity_columns::crossings, "Crossings with crossings=True, else None")
      .def_readonly("points", &discontinuity_columns::points)
      .def_readonly("jumps", &discontinuity_columns::jumps, "discontinuities within the sets")
      .def_readonly("truncated", &discontinuity_columns::truncated,
                    "curves that reached the budget of points or evaluations (coarser than step)");
  m.def("discontinuity", &discontinuity, py::arg("kappa"), py::arg("r"), py::kw_only(), py::arg("k") = 10,
        py::arg("k_f") = py::none(), py::arg("sets") = "BF", py::arg("manifold_levels") = 0,
        py::arg("crossings") = false, py::arg("w_max") = 0.5, py::arg("w_min") = 0, py::arg("step") = 2e-3,
        py::arg("phase_span") = 1, py::arg("precision") = "double", py::arg("threads") = 0,
        "The discontinuity sets B^k = P^-k and F^k = P^k of the zero-velocity line for k = 1..k (the CLI's "
        "'discontinuity'; kappa > 1): B^k emanates from (tau_D, 0), F^k from (tau_A, 0) and ends at "
        "P^k(tau_D, 0). k_f: the largest k of F^k if it differs; sets: 'B', 'F' or 'BF'; manifold_levels > 0 "
        "also tracks the invariant manifold (set 'W'); crossings=True adds where each B^j crosses each F^k. The "
        "view and step as for manifold(); threads: 0 for all cores (the same curves for any count). Ctrl-C "
        "interrupts it.");
}

}  // namespace chatter::python
