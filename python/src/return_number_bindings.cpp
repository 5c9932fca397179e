// return_number(): the return number R of the detachment trajectory at one kappa or an array of
// them, in a precision checked against a higher one (the CLI's 'return-number' LOW,HIGH columns),
// or proven on balls with precision='auto' (its auto columns).
#include <limits>

#include "batch.hpp"
#include "bindings.hpp"
#include "chatter/analysis/proven_return_number.hpp"
#include "chatter/analysis/return_number.hpp"
#include "chatter/io/decimal_text.hpp"
#include "convert.hpp"
#include "decimal_arguments.hpp"

namespace chatter::python {
namespace {

struct return_number_columns {
  py::object kappa, R, status, converged, tau_inf, period, R_high, status_high, agreed;
};

template <real_number Low, real_number High>
return_number_columns run_pair(const py::handle& kappa, const py::handle& r, std::int64_t max_impacts,
                               unsigned high_digits, unsigned threads) {
  const Low r_low = checked_argument<Low>("r", r, parameters<Low>::valid_r, parameters<Low>::r_rule);
  batch<Low> b = read_batch<Low>({{"kappa", kappa}});
  const std::vector<Low>& ks = b.values[0];
  for (std::size_t i = 0; i < ks.size(); ++i) {
    check_argument<Low>(
        element_name("kappa", b.scalar, i), value_text(ks[i]), ks[i],
        [](const Low& k) { return k > Low(1) && is_finite(k); }, lift_off_rule);
  }
  const double bytes = return_number_kept_bytes<Low>(static_cast<std::int64_t>(ks.size()), threads, max_impacts);
  if (bytes > max_kept_orbit_bytes) {
    throw error("max_impacts " + std::to_string(max_impacts) + ": the orbits kept at once need " +
                std::to_string(bytes / (1 << 30)) + " GiB, more than 2 GiB (fewer threads or a smaller R_max)");
  }
  std::vector<return_number_result<Low>> results;
  {
    const py::gil_scoped_release free;
    results = return_number_sweep<Low, High>(ks, r_low, zeno_policy::resolve, max_impacts, high_digits, threads,
                                             [](std::int64_t, std::int64_t) {});
  }
  std::vector<std::int64_t> R, period, R_high, agreed;
  std::vector<std::string_view> status, status_high;
  std::vector<bool> converged;
  std::vector<Low> tau_inf;
  for (const return_number_result<Low>& x : results) {
    const bool ret = x.low.status == return_status::returned;
    const bool stopped = x.low.status != return_status::undecided && !x.converged && x.high.impacts == 0;
    R.push_back(ret ? x.low.R : -1);
    status.emplace_back(to_string(x.low.status));
    converged.push_back(x.converged);
    tau_inf.push_back(ret ? x.low.tau_inf : Low(std::numeric_limits<double>::quiet_NaN()));
    period.push_back(ret ? x.low.period : -1);
    R_high.push_back(x.high.status == return_status::returned ? x.high.R : -1);
    status_high.emplace_back(stopped ? "stopped" : to_string(x.high.status));
    agreed.push_back(x.agreed);
  }
  return {real_column(ks, b.shape, b.scalar),      int_column(R, b.shape, b.scalar),
          name_column(status, b.shape, b.scalar),  bool_column(converged, b.shape, b.scalar),
          real_column(tau_inf, b.shape, b.scalar), int_column(period, b.shape, b.scalar),
          int_column(R_high, b.shape, b.scalar),   name_column(status_high, b.shape, b.scalar),
          int_column(agreed, b.shape, b.scalar)};
}

// The CLI's --precision auto columns.
struct proven_return_columns {
  py::object kappa, R, status, proven, digits, tau_inf, tau_inf_radius, period, impacts, reason;
};

proven_return_columns run_proven(const py::handle& kappa, const py::handle& r, std::int64_t max_impacts, int max_digits,
                                 unsigned threads) {
  const decimal_parameter r_text =
      parse_decimal_value("r", decimal_argument("r", r), valid_r_enclosure, parameters<double>::r_rule);
  const decimal_batch b = read_decimal_batch("kappa", kappa);
  std::vector<decimal_parameter> ks;
  for (std::size_t i = 0; i < b.texts.size(); ++i) {
    ks.push_back(
        parse_decimal_value(element_name("kappa", b.scalar, i), b.texts[i], lifts_off_enclosure, lift_off_rule));
  }
  std::vector<proven_return> results;
  std::vector<std::string> tau_inf, tau_inf_radius;
  {
    const py::gil_scoped_release free;
    results = proven_return_number_sweep(ks, r_text, max_impacts, precision_ladder{max_digits, 0}, threads,
                                         [](std::int64_t, std::int64_t) {});
    for (const proven_return& x : results) {
      const bool ret = x.proven && x.status == return_status::returned;
      tau_inf.push_back(ret ? proven_value_text(x.tau_inf) : "");
      tau_inf_radius.push_back(ret ? radius_text(x.tau_inf) : "");
    }
  }
  std::vector<std::int64_t> R, digits, period, impacts;
  std::vector<std::string_view> status;
  std::vector<bool> proven;
  std::vector<std::string> reason;
  for (const proven_return& x : results) {
    const bool ret = x.proven && x.status == return_status::returned;
    R.push_back(ret ? x.R : -1);
    status.emplace_back(to_string(x.status));
    proven.push_back(x.proven);
    digits.push_back(x.digits);
    period.push_back(ret ? x.period : -1);
    impacts.push_back(x.impacts);
    reason.push_back(x.reason);
  }
  return {text_column(b.texts, b.shape, b.scalar),        int_column(R, b.shape, b.scalar),
          name_column(status, b.shape, b.scalar),         bool_column(proven, b.shape, b.scalar),
          int_column(digits, b.shape, b.scalar),          text_column(tau_inf, b.shape, b.scalar),
          text_column(tau_inf_radius, b.shape, b.scalar), int_column(period, b.shape, b.scalar),
          int_column(impacts, b.shape, b.scalar),         text_column(reason, b.shape, b.scalar)};
}

py::object return_number(const py::handle& kappa, const py::handle& r, const py::handle& precision,
                         const py::handle& max_impacts, const py::handle& threads, const py::handle& max_digits) {
  const std::int64_t r_max = whole_argument("max_impacts", max_impacts, 0, 1000000000);
  const auto t = thread_count(static_cast<int>(whole_argument("threads", threads, 0, 1024)));
  const bool proven = argument_text(precision) == "auto";
  const int ladder = max_digits_argument(max_digits, proven);
  if (proven) return py::cast(run_proven(kappa, r, r_max, ladder, t));
  const std::string text = argument_text(precision);
  std::pair<precision_choice, precision_choice> pair;
  try {
    pair = parse_precision_pair("", text);
  } catch (const error& e) {
    throw error(std::string("precision") + e.what());
  }
  const precision_choice low = pair.first;
  const precision_choice high = pair.second;
  const precision_scope<mpfr_dynamic> scope(high.name == "mpfr" ? high.digits10 : 50U);
  return py::cast(with_precision<true>(low, [&]<class Low>() -> return_number_columns {
    return with_precision<true>(high, [&]<class High>() -> return_number_columns {
      if constexpr (!std::is_same_v<Low, mpfr_dynamic> && !std::is_same_v<Low, mpfr50> &&
                    !std::is_same_v<High, mpfr50> && !std::is_same_v<High, double> &&
                    (runtime_precision<High>::value ||
                     std::numeric_limits<High>::digits > std::numeric_limits<Low>::digits)) {
        return run_pair<Low, High>(kappa, r, r_max, high.digits10, t);
      } else {
        throw error("precision '" + text + "': HIGH must have more bits than LOW");
      }
    });
  }));
}

}  // namespace

void bind_return_number(py::module_& m) {
  py::class_<return_number_columns>(m, "ReturnNumbers",
                                    "The return number at each kappa as the CLI's 'return-number' LOW,HIGH columns: "
                                    "arrays of kappa's shape, or scalars for a scalar kappa. Integer columns hold -1 "
                                    "and tau_inf NaN where the CLI leaves the field empty.")
      .def_readonly("kappa", &return_number_columns::kappa, "kappa as read in LOW")
      .def_readonly("R", &return_number_columns::R, "LOW's R: impacts before the first one in the chattering region")
      .def_readonly("status", &return_number_columns::status, "returned, no-return (R > R_max) or undecided")
      .def_readonly("converged", &return_number_columns::converged,
                    "True iff the HIGH orbit agrees with the LOW one within sqrt(eps_LOW) at every impact up to the "
                    "return and reaches the same R and tau_inf (or also no return)")
      .def_readonly("tau_inf", &return_number_columns::tau_inf,
                    "the accumulation point where the ball comes to rest (the orbit starts at tau_D in [0, 1))")
      .def_readonly("period", &return_number_columns::period,
                    "excitation periods of the periodic motion with repeated chattering")
      .def_readonly("R_high", &return_number_columns::R_high, "the HIGH orbit's own R")
      .def_readonly("status_high", &return_number_columns::status_high,
                    "the HIGH orbit's outcome; 'stopped' where it parted from the LOW one")
      .def_readonly("agreed", &return_number_columns::agreed, "impacts on which the two orbits agree");
  py::class_<proven_return_columns>(
      m, "ProvenReturnNumbers",
      "The return number proven on balls (precision='auto') at each kappa as the CLI's auto columns: arrays of "
      "kappa's shape, or scalars for a scalar kappa. Integer columns hold -1 and the str columns '' where the "
      "CLI leaves the field empty.")
      .def_readonly("kappa", &proven_return_columns::kappa, "kappa as the decimal the run encloses (str)")
      .def_readonly("R", &proven_return_columns::R, "the proven R where returned")
      .def_readonly("status", &proven_return_columns::status, "returned, no-return (R > R_max, proven) or undecided")
      .def_readonly("proven", &proven_return_columns::proven,
                    "True iff the status was decided with every step on balls (agreement of two precisions never "
                    "sets it)")
      .def_readonly("digits", &proven_return_columns::digits,
                    "working decimal digits of the deciding run (of the last one tried if undecided)")
      .def_readonly("tau_inf", &proven_return_columns::tau_inf,
                    "the accumulation point, every digit shown proven (to 1 unit in the last) (str)")
      .def_readonly("tau_inf_radius", &proven_return_columns::tau_inf_radius, "its radius (str)")
      .def_readonly("period", &proven_return_columns::period,
                    "excitation periods of the periodic motion with repeated chattering")
      .def_readonly("impacts", &proven_return_columns::impacts, "explicit impacts of the deciding run")
      .def_readonly("reason", &proven_return_columns::reason,
                    "why the last run was undecided (str; the CLI's CSV writes its commas as ';')");
  m.def("return_number", &return_number, py::arg("kappa"), py::arg("r"), py::kw_only(),
        py::arg("precision") = "double,quad", py::arg("max_impacts") = 10000, py::arg("threads") = 0,
        py::arg("max_digits") = py::none(),
        "The return number R (the paper's Fig. 12) of the trajectory from the detachment point (tau_D, 0): its "
        "impacts before the first one in the invariant chattering region, computed in LOW and checked against HIGH "
        "(precision 'LOW,HIGH': LOW double, long-double or quad; HIGH long-double, quad, mpfr50 or mpfr:D with "
        "more bits), as the CLI's 'return-number'. kappa (> 1): a float (exact), a decimal string (read in LOW) or "
        "an array of them; max_impacts: R_max, larger R count as no return; threads: 0 for all cores. The GIL is "
        "released while the orbits run. Returns ReturnNumbers.\n\n"
        "precision='auto' proves R on balls (Arb), as the CLI's --precision auto: kappa and r are decimals, a str "
        "as typed, a float its exact binary value written out in full; every decision up to the answer is made on "
        "enclosures, and a run that cannot decide one is repeated with more digits, up to max_digits (20 to "
        "100000, default 20000; only with 'auto'). Returns ProvenReturnNumbers: the CLI's auto columns kappa, R, "
        "status, proven, digits, tau_inf, tau_inf_radius, period, impacts, reason.");
}

}  // namespace chatter::python
