// periodic(): the period-1 orbits of P (the bifurcation values kappa_sn(n), kappa_pd(n), or both
// branches at one kappa with their multipliers) and any periodic orbit by Newton's method, as
// the CLI's 'periodic' (double).
#include <complex>
#include <limits>
#include <variant>

#include <pybind11/complex.h>

#include "batch.hpp"
#include "bindings.hpp"
#include "chatter/analysis/periodic_orbits.hpp"
#include "convert.hpp"

namespace chatter::python {
namespace {

struct bifurcation_values {
  py::object n, kappa_sn, kappa_pd, w;
};

struct period_one_columns {
  py::object n, branch, tau, w, genuine, stable, mu1, mu2;
};

struct newton_orbit {
  double tau = 0, w = 0;
  int impacts = 0;
  std::int64_t periods = 0;
  std::complex<double> mu1, mu2;
  double residual = 0;
  int iterations = 0;
};

using periodic_result = std::variant<bifurcation_values, period_one_columns, newton_orbit>;

py::object complex_array(const std::vector<std::complex<double>>& v) {
  py::array_t<std::complex<double>> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

bifurcation_values bifurcation_table(double r, int n_max) {
  std::vector<std::int64_t> n;
  std::vector<double> sn, pd, w;
  for (int k = 1; k <= n_max; ++k) {
    n.push_back(k);
    sn.push_back(saddle_node_kappa(k, r));
    pd.push_back(period_doubling_kappa(k, r));
    w.push_back(2 * r * k / (1 + r));
  }
  const std::vector<py::ssize_t> shape{n_max};
  return {int_column(n, shape, false), real_column(sn, shape, false), real_column(pd, shape, false),
          real_column(w, shape, false)};
}

period_one_columns period_one_table(const impact_map<double>& map, int n_max) {
  std::vector<std::int64_t> n;
  std::vector<std::string_view> branch;
  std::vector<double> tau, w;
  std::vector<bool> genuine, stable;
  std::vector<std::complex<double>> mu1, mu2;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 1; k <= n_max; ++k) {
    for (const period_one_orbit<double>& p : period_one_orbits(map, k)) {
      n.push_back(k);
      branch.emplace_back(p.lower_branch ? "lower" : "upper");
      tau.push_back(p.x.tau);
      w.push_back(p.x.w);
      genuine.push_back(p.genuine);
      stable.push_back(p.genuine && p.stable);
      mu1.push_back(p.genuine ? p.multipliers[0] : std::complex<double>(nan, nan));
      mu2.push_back(p.genuine ? p.multipliers[1] : std::complex<double>(nan, nan));
    }
  }
  const std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(n.size())};
  return {int_column(n, shape, false),
          name_column(branch, shape, false),
          real_column(tau, shape, false),
          real_column(w, shape, false),
          bool_column(genuine, shape, false),
          bool_column(stable, shape, false),
          complex_array(mu1),
          complex_array(mu2)};
}

newton_orbit newton_periodic_orbit(const impact_map<double>& map, const py::handle& orbit, const py::handle& start) {
  const auto [p_value, m_value] = pair_argument("orbit", orbit, "(1, 1)");
  const auto p = static_cast<int>(whole_argument("orbit", p_value, 1, 10000));
  const std::int64_t m = whole_argument("orbit", m_value, 0, 1000000);
  const auto [tau_value, w_value] = pair_argument("start", start, "(0.5, 1.0)");
  const impact_state<double> from{real_argument<double>("start", tau_value),
                                  checked_argument<double>(
                                      "start", w_value, [](double v) { return !(v < 0); }, velocity_rule)};
  periodic_orbit<double> x;
  try {
    const py::gil_scoped_release free;
    x = find_periodic_orbit(map, from, p, m);
  } catch (const error& e) {
    throw error("orbit " + argument_text(orbit) + ", start " + argument_text(start) + ": " + e.what());
  }
  return {x.x.tau, x.x.w, p, m, x.multipliers[0], x.multipliers[1], x.residual, x.iterations};
}

periodic_result periodic(const py::handle& r, const py::handle& kappa, const py::handle& n_max, const py::handle& orbit,
                         const py::handle& start) {
  const double rr = checked_argument<double>("r", r, parameters<double>::valid_r, parameters<double>::r_rule);
  if (!orbit.is_none() || !start.is_none()) {
    if (orbit.is_none() || start.is_none() || kappa.is_none()) throw error("orbit needs kappa and start");
    if (!n_max.is_none()) throw error("n_max goes with the tables of period-1 orbits, not with orbit");
  }
  const auto largest = n_max.is_none() ? 5 : static_cast<int>(whole_argument("n_max", n_max, 1, 1000));
  if (kappa.is_none()) return bifurcation_table(rr, largest);
  const impact_map<double> map(parameters<double>(
      checked_argument<double>("kappa", kappa, parameters<double>::valid_kappa, parameters<double>::kappa_rule), rr));
  if (!orbit.is_none()) return newton_periodic_orbit(map, orbit, start);
  return period_one_table(map, largest);
}

}  // namespace

void bind_periodic(py::module_& m) {
  py::class_<bifurcation_values>(m, "PeriodOneBifurcations",
                                 "Where the period-1 orbit of flight time n exists and is stable: arrays over n = "
                                 "1..n_max (the CLI's 'periodic' table without --kappa).")
      .def_readonly("n", &bifurcation_values::n, "flight time, in periods")
      .def_readonly("kappa_sn", &bifurcation_values::kappa_sn, "saddle-node: the orbit exists from n pi (1-r)/(1+r)")
      .def_readonly("kappa_pd", &bifurcation_values::kappa_pd, "its stable branch period-doubles here")
      .def_readonly("w", &bifurcation_values::w, "the orbit's velocity 2 r n / (1 + r)");
  py::class_<period_one_columns>(m, "PeriodOneOrbits",
                                 "Both branches of the period-1 orbits at one kappa for n = 1..n_max (the CLI's "
                                 "'periodic --kappa' columns; the multipliers as complex numbers).")
      .def_readonly("n", &period_one_columns::n, "flight time, in periods")
      .def_readonly("branch", &period_one_columns::branch, "'lower' (sin 2 pi tau < 0) or 'upper'")
      .def_readonly("tau", &period_one_columns::tau, "the impact phase in [0, 1)")
      .def_readonly("w", &period_one_columns::w, "the impact velocity")
      .def_readonly("genuine", &period_one_columns::genuine,
                    "False where the flight would touch the table before s = n (then no stability is given)")
      .def_readonly("stable", &period_one_columns::stable,
                    "both multipliers inside the unit circle (False where "
                    "not genuine)")
      .def_readonly("mu1", &period_one_columns::mu1,
                    "the eigenvalues of the Jacobian of P (complex; NaN where not "
                    "genuine)")
      .def_readonly("mu2", &period_one_columns::mu2);
  py::class_<newton_orbit>(m, "PeriodicOrbit",
                           "A periodic orbit P^p(x) = x + (m, 0) found by Newton's method (the CLI's 'periodic "
                           "--orbit' row).")
      .def_readonly("tau", &newton_orbit::tau, "one point of the orbit")
      .def_readonly("w", &newton_orbit::w)
      .def_readonly("impacts", &newton_orbit::impacts, "p: impacts per period of the orbit")
      .def_readonly("periods", &newton_orbit::periods, "m: excitation periods per period of the orbit")
      .def_readonly("mu1", &newton_orbit::mu1, "the Floquet multipliers, eigenvalues of the Jacobian of P^p")
      .def_readonly("mu2", &newton_orbit::mu2)
      .def_readonly("residual", &newton_orbit::residual, "|P^p(x) - x - (m, 0)|")
      .def_readonly("iterations", &newton_orbit::iterations, "Newton steps");
  m.def("periodic", &periodic, py::arg("r"), py::arg("kappa") = py::none(), py::kw_only(),
        py::arg("n_max") = py::none(), py::arg("orbit") = py::none(), py::arg("start") = py::none(),
        "Periodic orbits of P in double (the CLI's 'periodic'). Without kappa: PeriodOneBifurcations, the values "
        "kappa_sn(n) and kappa_pd(n) for n = 1..n_max (default 5, at most 1000). With kappa: PeriodOneOrbits, both "
        "branches of each period-1 orbit with their multipliers. With kappa, orbit=(p, m) and start=(tau, w): "
        "PeriodicOrbit, the orbit of p impacts in m periods that Newton's method finds from start.");
}

}  // namespace chatter::python
