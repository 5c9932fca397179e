// lambda_map(): the lambda-map of the paper's section 5 and its fixed point, the CLI's 'lambda'.
#include "batch.hpp"
#include "bindings.hpp"
#include "chatter/analysis/lambda_map.hpp"
#include "convert.hpp"

namespace chatter::python {
namespace {

struct lambda_columns {
  py::object r, lambda_inf, theta_inf;
  py::object lam = py::none(), f = py::none(), theta = py::none();              // with lam
  py::object kappa = py::none(), tau_d = py::none(), coefficient = py::none();  // with kappa
};

lambda_columns lambda_map_of(const py::handle& r, const py::handle& lam, const py::handle& kappa) {
  const double rr = checked_argument<double>("r", r, parameters<double>::valid_r, parameters<double>::r_rule);
  const double inf = lambda_fixed_point(rr);
  lambda_columns out{py::float_(rr), py::float_(inf), py::float_(lambda_theta(inf))};
  if (!lam.is_none()) {
    batch<double> b = read_batch<double>({{"lam", lam}});
    const std::vector<double>& ls = b.values[0];
    std::vector<double> f(ls.size()), theta(ls.size());
    for (std::size_t i = 0; i < ls.size(); ++i) {
      check_argument<double>(
          element_name("lam", b.scalar, i), value_text(ls[i]), ls[i], [](double l) { return l > 0 && l < 2.0 / 3; },
          "lambda must lie in (0, 2/3)");
      f[i] = lambda_map(ls[i], rr);
      theta[i] = lambda_theta(ls[i]);
    }
    out.lam = real_column(ls, b.shape, b.scalar);
    out.f = real_column(f, b.shape, b.scalar);
    out.theta = real_column(theta, b.shape, b.scalar);
  }
  if (!kappa.is_none()) {
    const double k = checked_argument<double>(
        "kappa", kappa, [](double x) { return x > 1 && std::isfinite(x); }, "the invariant parabola needs kappa > 1");
    const impact_map<double> map(parameters<double>(k, rr));
    out.kappa = py::float_(k);
    out.tau_d = py::float_(map.phases().tau_d);
    out.coefficient = py::float_(parabola_coefficient(map));
  }
  return out;
}

}  // namespace

void bind_lambda(py::module_& m) {
  py::class_<lambda_columns>(m, "LambdaMap",
                             "The lambda-map f(lambda) = -r (1 - (1 - lambda) / (1 - Theta)^2), Theta = 3/2 - "
                             "sqrt(9/4 - 3 lambda) (paper, eqs. 24, 25), as the CLI's 'lambda' columns.")
      .def_readonly("r", &lambda_columns::r)
      .def_readonly("lambda_inf", &lambda_columns::lambda_inf, "the fixed point of f in (0, 2/3)")
      .def_readonly("theta_inf", &lambda_columns::theta_inf, "Theta(lambda_inf)")
      .def_readonly("lam", &lambda_columns::lam, "the lambda given (None without lam)")
      .def_readonly("f", &lambda_columns::f, "f(lambda)")
      .def_readonly("theta", &lambda_columns::theta, "Theta(lambda)")
      .def_readonly("kappa", &lambda_columns::kappa, "the kappa given (None without kappa)")
      .def_readonly("tau_d", &lambda_columns::tau_d, "its detachment phase")
      .def_readonly("coefficient", &lambda_columns::coefficient,
                    "the invariant parabola is w = coefficient * lambda_inf * (tau_d - tau)^2");
  m.def("lambda_map", &lambda_map_of, py::arg("r"), py::kw_only(), py::arg("lam") = py::none(),
        py::arg("kappa") = py::none(),
        "The lambda-map at r (double, as the CLI's 'lambda'): its fixed point lambda_inf and Theta there; with "
        "lam (a scalar or an array in (0, 2/3)) also f(lam) and Theta(lam); with kappa (> 1) the invariant "
        "parabola's tau_d and coefficient.");
}

}  // namespace chatter::python
