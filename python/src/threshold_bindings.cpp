// kappa_hat(): the threshold kappa_hat(r) for one r or an array of them, the CLI's 'threshold'
// columns r, kappa_hat, digits, below, above, evaluations (and proven with precision='auto').
#include "batch.hpp"
#include "bindings.hpp"
#include "chatter/analysis/proven_threshold.hpp"
#include "chatter/analysis/threshold.hpp"
#include "chatter/io/decimal_text.hpp"
#include "convert.hpp"
#include "decimal_arguments.hpp"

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

// The CLI's --precision auto columns, below and above as text.
struct proven_threshold_columns {
  py::object r, kappa_hat, digits, below, above, evaluations, proven;
};

proven_threshold_columns run_proven(const py::handle& r, int digits, int max_digits, unsigned threads) {
  const decimal_batch b = read_decimal_batch("r", r);
  std::vector<decimal_parameter> rs;
  for (std::size_t i = 0; i < b.texts.size(); ++i) {
    rs.push_back(
        parse_decimal_value(element_name("r", b.scalar, i), b.texts[i], valid_r_enclosure, parameters<double>::r_rule));
  }
  check_proven_threshold_digits("digits", digits, "max_digits", max_digits);
  std::vector<proven_threshold> results;
  std::vector<std::string> prefixes, below, above;
  std::vector<std::int64_t> shared, evaluations;
  std::vector<bool> proven;
  try {
    const py::gil_scoped_release free;
    results = proven_kappa_hat_sweep(rs, digits, max_digits, threads, [](std::int64_t, std::int64_t) {});
    for (const proven_threshold& t : results) {
      const precision_scope<ball> scope(static_cast<unsigned>(t.digits));
      below.push_back(bracket_end_text(t.below, digits));
      above.push_back(bracket_end_text(t.above, digits));
      const decimal_prefix p = common_decimal_prefix(below.back(), above.back());
      prefixes.push_back(p.text);
      shared.push_back(p.digits);
      evaluations.push_back(t.evaluations);
      proven.push_back(t.proven);
    }
  } catch (const item_error& e) {
    throw error(element_name("r", b.scalar, static_cast<std::size_t>(e.index())) + ": " + e.what());
  }
  return {text_column(b.texts, b.shape, b.scalar), text_column(prefixes, b.shape, b.scalar),
          int_column(shared, b.shape, b.scalar),   text_column(below, b.shape, b.scalar),
          text_column(above, b.shape, b.scalar),   int_column(evaluations, b.shape, b.scalar),
          bool_column(proven, b.shape, b.scalar)};
}

py::object kappa_hat(const py::handle& r, const py::handle& precision, const py::handle& digits,
                     const py::handle& threads, const py::handle& max_digits) {
  const precision_choice p = as_runtime_mpfr(precision_argument(precision, {.mpfr_digits = true, .proven = true}));
  const int d = digits.is_none() ? 0 : static_cast<int>(whole_argument("digits", digits, 1, 100000));
  const auto t = static_cast<unsigned>(whole_argument("threads", threads, 0, 1024));
  const int ladder = max_digits_argument(max_digits, p.proven());
  if (p.proven()) {
    return py::cast(
        run_proven(r, d > 0 ? d : default_proven_threshold_digits, ladder, thread_count(static_cast<int>(t))));
  }
  return py::cast(with_precision<true>(p, [&]<class Real>() -> threshold_columns {
    if constexpr (std::is_same_v<Real, mpfr50>) {
      throw std::logic_error("kappa_hat: mpfr50 runs as mpfr:50");
    } else {
      return run_kappa_hat<Real>(r, d, p, argument_text(precision), thread_count(static_cast<int>(t)));
    }
  }));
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
  py::class_<proven_threshold_columns>(
      m, "ProvenThreshold",
      "kappa_hat(r) enclosed on balls (precision='auto') as the CLI's auto columns: arrays of r's shape, or "
      "scalars for a scalar r.")
      .def_readonly("r", &proven_threshold_columns::r, "r as the decimal the run encloses (str)")
      .def_readonly("kappa_hat", &proven_threshold_columns::kappa_hat,
                    "the decimal prefix below and above share: a proven truncation of kappa_hat (str)")
      .def_readonly("digits", &proven_threshold_columns::digits, "its significant digits")
      .def_readonly("below", &proven_threshold_columns::below,
                    "an exact point proven below kappa_hat, to digits + 6 significant digits (str)")
      .def_readonly("above", &proven_threshold_columns::above, "an exact point proven above it (str)")
      .def_readonly("evaluations", &proven_threshold_columns::evaluations, "evaluations of the predicate")
      .def_readonly("proven", &proven_threshold_columns::proven, "True iff the bracket reached the digits asked");
  m.def("kappa_hat", &kappa_hat, py::arg("r"), py::kw_only(), py::arg("precision") = "double",
        py::arg("digits") = py::none(), py::arg("threads") = 0, py::arg("max_digits") = py::none(),
        "The threshold kappa_hat(r) by bisection of the detachment trajectory's predicate (the CLI's "
        "'threshold'): below it the trajectory from (tau_D, 0) chatters and rests before tau_D + 1, above it "
        "an impact falls after tau_D + 1. r: a float (exact), a decimal string (read in the precision) or an "
        "array of them; precision: 'double', 'long-double', 'quad', 'mpfr50' or 'mpfr:D'; digits: bisect to "
        "this many significant digits (default: what the precision supports); threads: 0 for all cores. The "
        "bracket is that of the predicate as computed: rounding in the orbit can move its last digit or two, "
        "so check them against a second precision. Returns a Threshold.\n\n"
        "precision='auto' encloses kappa_hat on balls (Arb), as the CLI's --precision auto: r is a decimal, a str "
        "as typed, a float its exact binary value written out in full; every kappa of the bisection is decided on "
        "enclosures, so below and above are exact points on proven sides; where a kappa next to kappa_hat is "
        "undecided the bisection resumes with twice the digits, up to max_digits (20 to 100000, default 20000; "
        "only with 'auto'). digits defaults to 30 there and needs digits + 20 <= max_digits. Returns a "
        "ProvenThreshold: the CLI's auto columns r, kappa_hat, digits, below, above (decimal str), evaluations, "
        "proven.");
}

}  // namespace chatter::python
