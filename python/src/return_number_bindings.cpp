// return_number(): the return number R of the detachment trajectory at one kappa or an array of
// them, in a precision checked against a higher one (the CLI's 'return-number' LOW,HIGH columns).
#include <limits>

#include "batch.hpp"
#include "bindings.hpp"
#include "chatter/analysis/return_number.hpp"
#include "convert.hpp"

namespace chatter::python {
namespace {

struct return_number_columns {
  py::object kappa, R, status, converged, tau_inf, period, R_high, status_high, agreed;
};

constexpr const char* lift_off_rule = "every kappa must be > 1 (the return number needs a detachment phase)";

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

return_number_columns return_number(const py::handle& kappa, const py::handle& r, const py::handle& precision,
                                    const py::handle& max_impacts, const py::handle& threads) {
  const std::int64_t r_max = whole_argument("max_impacts", max_impacts, 0, 1000000000);
  const auto t = thread_count(static_cast<int>(whole_argument("threads", threads, 0, 1024)));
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
  return with_precision<true>(low, [&]<class Low>() -> return_number_columns {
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
  });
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
  m.def("return_number", &return_number, py::arg("kappa"), py::arg("r"), py::kw_only(),
        py::arg("precision") = "double,quad", py::arg("max_impacts") = 10000, py::arg("threads") = 0,
        "The return number R (the paper's Fig. 12) of the trajectory from the detachment point (tau_D, 0): its "
        "impacts before the first one in the invariant chattering region, computed in LOW and checked against HIGH "
        "(precision 'LOW,HIGH': LOW double, long-double or quad; HIGH long-double, quad, mpfr50 or mpfr:D with "
        "more bits), as the CLI's 'return-number'. kappa (> 1): a float (exact), a decimal string (read in LOW) or "
        "an array of them; max_impacts: R_max, larger R count as no return; threads: 0 for all cores. The GIL is "
        "released while the orbits run.");
}

}  // namespace chatter::python
