// kappa_hat(): the threshold kappa_hat(r) for one r or an array of them, the CLI's 'threshold'
// columns r, kappa_hat, digits, below, above, evaluations.
#include "batch.hpp"
#include "bindings.hpp"
#include "chatter/analysis/threshold.hpp"
#include "convert.hpp"

namespace chatter::python {
namespace {

struct threshold_columns {
  py::object r, kappa_hat, digits, below, above, evaluations;
};

template <real_number Real>
threshold_columns run_kappa_hat(const py::handle& r, int digits, const precision_choice& precision,
                                const std::string& precision_text, unsigned threads) {
  const precision_scope<Real> scope(precision.digits10);
  const int bits = threshold_bits<Real>("digits", digits, precision_text);
  batch<Real> b = read_batch<Real>({{"r", r}});
  const std::vector<Real>& rs = b.values[0];
  for (std::size_t i = 0; i < rs.size(); ++i) {
    check_argument<Real>(element_name("r", b.scalar, i), value_text(rs[i]), rs[i], parameters<Real>::valid_r,
                         parameters<Real>::r_rule);
  }
  std::vector<threshold_bracket<Real>> brackets;
  try {
    const py::gil_scoped_release free;
    brackets = kappa_hat_sweep<Real>(rs, bits, precision.digits10, threads, [](std::int64_t, std::int64_t) {});
  } catch (const item_error& e) {
    throw error(element_name("r", b.scalar, static_cast<std::size_t>(e.index())) + ": " + e.what());
  }
  std::vector<Real> below, above;
  py::list prefixes;
  std::vector<std::int64_t> shared, evaluations;
  for (const threshold_bracket<Real>& t : brackets) {
    below.push_back(t.below);
    above.push_back(t.above);
    const decimal_prefix p = common_decimal_prefix(format_real(t.below), format_real(t.above));
    prefixes.append(p.text);
    shared.push_back(p.digits);
    evaluations.push_back(t.evaluations);
  }
  // The prefixes as an object array of str: their lengths vary with the digits.
  const py::object prefix_column =
      b.scalar ? py::object(prefixes[0])
               : py::module_::import("numpy").attr("array")(prefixes, "object").attr("reshape")(py::cast(b.shape));
  return {real_column(rs, b.shape, b.scalar),    prefix_column,
          int_column(shared, b.shape, b.scalar), real_column(below, b.shape, b.scalar),
          real_column(above, b.shape, b.scalar), int_column(evaluations, b.shape, b.scalar)};
}

threshold_columns kappa_hat(const py::handle& r, const py::handle& precision, const py::handle& digits,
                            const py::handle& threads) {
  const precision_choice p = as_runtime_mpfr(precision_argument(precision, {.mpfr_digits = true}));
  const int d = digits.is_none() ? 0 : static_cast<int>(whole_argument("digits", digits, 1, 100000));
  const auto t = static_cast<unsigned>(whole_argument("threads", threads, 0, 1024));
  return with_precision<true>(p, [&]<class Real>() -> threshold_columns {
    if constexpr (std::is_same_v<Real, mpfr50>) {
      throw std::logic_error("kappa_hat: mpfr50 runs as mpfr:50");
    } else {
      return run_kappa_hat<Real>(r, d, p, argument_text(precision), thread_count(static_cast<int>(t)));
    }
  });
}

}  // namespace

void bind_threshold(py::module_& m) {
  py::class_<threshold_columns>(m, "Threshold",
                                "kappa_hat(r) as the CLI's 'threshold' columns: arrays of r's shape, or scalars for "
                                "a scalar r.")
      .def_readonly("r", &threshold_columns::r, "r as read in the precision")
      .def_readonly("kappa_hat", &threshold_columns::kappa_hat,
                    "the decimal prefix below and above share: a correct truncation of kappa_hat (str)")
      .def_readonly("digits", &threshold_columns::digits, "its significant digits")
      .def_readonly("below", &threshold_columns::below,
                    "a kappa where the detachment trajectory rests before tau_D + 1")
      .def_readonly("above", &threshold_columns::above, "a kappa where it does not")
      .def_readonly("evaluations", &threshold_columns::evaluations, "evaluations of that predicate");
  m.def("kappa_hat", &kappa_hat, py::arg("r"), py::kw_only(), py::arg("precision") = "double",
        py::arg("digits") = py::none(), py::arg("threads") = 0,
        "The threshold kappa_hat(r) by bisection of the detachment trajectory's predicate (the CLI's "
        "'threshold'): below it the trajectory from (tau_D, 0) chatters and rests before tau_D + 1, above it "
        "an impact falls after tau_D + 1. r: a float (exact), a decimal string (read in the precision) or an "
        "array of them; precision: 'double', 'long-double', 'quad', 'mpfr50' or 'mpfr:D'; digits: bisect to "
        "this many significant digits (default: what the precision supports); threads: 0 for all cores. The "
        "bracket is that of the predicate as computed: rounding in the orbit can move its last digit or two, "
        "so check them against a second precision.");
}

}  // namespace chatter::python
