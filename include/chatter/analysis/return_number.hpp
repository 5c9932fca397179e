#pragma once
// The return number R of the paper's section 5 (Fig. 12), with its reliability.
//
// Definition. The detachment trajectory starts from the lift-off (tau_D, 0); x_1 = P(tau_D, 0)
// is its first impact, x_2, x_3, ... the next ones. R is the number of impacts prior to
// entering the invariant chattering region (chattering_region.hpp): R = j0 - 1 for the first
// index j0 with x_j0 in the ICR. R = 0 when the trajectory chatters directly (kappa < kappa_hat).
// Once it has entered, the ball comes to rest at an accumulation point tau_inf, lifts off at
// the next detachment instant at or after tau_inf and repeats: a periodic motion with repeated
// chattering whose period, in excitation periods, is that instant minus tau_D.
//
// Computation: R is the entry index of x_1 (chattering_entry.hpp), found in one pass from the
// first accumulation point; "no return within R_max" is decided exactly there too.
//
// Reliability. The detachment trajectory is chaotic before it returns (0.1 to 0.5 decimal
// digits lost per impact at r = 0.8), so an R computed in one precision is often not the
// true R. return_number<Low, High> computes the orbit in two precisions from the same binary
// kappa and r, compares them impact by impact and calls the low R converged iff
//   - every impact of the high orbit up to the low one's return agrees with the low one
//     within tol = sqrt(epsilon of Low) in tau (periods) and in w (velocity units
//     of order one), and
//   - both reach the same outcome: the same R and tau_inf within tol (or both no return).
// The high orbit is stopped as soon as the two part beyond tol (unconverged), so it costs
// only the impacts over which the low one is still right (tens to a few hundred).
#include <cmath>
#include <cstdint>
#include <functional>
#include <string_view>
#include <tuple>
#include <vector>

#include "chatter/accumulation.hpp"
#include "chatter/analysis/chattering_entry.hpp"
#include "chatter/analysis/chattering_region.hpp"
#include "chatter/error.hpp"
#include "chatter/impact_map.hpp"
#include "chatter/iterate.hpp"
#include "chatter/real_types.hpp"
#include "chatter/sweep/grid.hpp"
#include "chatter/sweep/parallel.hpp"
#include "chatter/sweep/shared_sweep.hpp"
#include "chatter/sweep/wire.hpp"

namespace chatter {

enum class return_status {
  returned,   // entered the ICR after R <= R_max impacts
  no_return,  // none of x_1 .. x_(R_max + 1) is in the ICR
  undecided,  // stopped before deciding (escape, the safety cap, or the caller's observer)
};

constexpr std::string_view to_string(return_status s) {
  switch (s) {
    case return_status::returned:
      return "returned";
    case return_status::no_return:
      return "no-return";
    case return_status::undecided:
      return "undecided";
  }
  return "?";
}

template <real_number Real>
struct detachment_return {
  return_status status = return_status::undecided;
  std::int64_t R = -1;           // returned: impacts before the first one in the ICR
  Real tau_inf{};                // returned: the first accumulation point (the orbit starts at tau_D in [0, 1))
  std::int64_t period = 0;       // returned: excitation periods of the periodic motion with repeated chattering
  std::int64_t impacts = 0;      // explicit impacts computed
  const char* reason = nullptr;  // undecided on enclosures: the decision not settled
};

// The detachment trajectory under `dynamics` up to its return; on_impact(j, x_j) -> bool sees
// every explicit impact and may stop the orbit (status undecided) by returning false. R is the
// entry index (chattering_entry.hpp) of its first impact x_1 = P(tau_D, 0), so the dynamics
// must reach accumulation points: resolve or stall, which give the same R, tau_inf and period.
template <class Dynamics, class OnImpact, real_number Real = map_real_t<Dynamics>>
requires zeno_dynamics<Dynamics, Real> detachment_return<Real> follow_detachment_orbit(const Dynamics& dynamics,
                                                                                       std::int64_t max_return,
                                                                                       OnImpact&& on_impact) {
  using std::floor;
  require_accumulation_points(dynamics.policy(), "return number");
  if (!dynamics.phases().lifts_off) throw error("return number: needs kappa > 1 (a detachment phase)");
  if (max_return < 0) throw error("return number: R_max must be >= 0");
  const phase_geometry<Real>& g = dynamics.phases();
  detachment_return<Real> out;
  const step_result<Real> lift_off = dynamics(resting_before_detachment<Real>());
  if (lift_off.what == event::undecided) {
    out.reason = lift_off.reason;
    return out;
  }
  const impact_state<Real> first = lift_off.state;
  out.impacts = 1;
  if (!static_cast<bool>(on_impact(1, first))) return out;
  const chattering_entry_result<Real> e = chattering_entry(
      dynamics, first, max_return,
      [&](std::int64_t n, const impact_state<Real>& x) { return static_cast<bool>(on_impact(n + 1, x)); });
  out.impacts += e.impacts;
  out.reason = e.reason;
  if (e.status == entry_status::entered) {
    out.status = return_status::returned;
    out.R = e.index;
    out.tau_inf = e.tau_inf;
    out.period = static_cast<std::int64_t>(floor(detachment_at_or_after(g, e.tau_inf) - g.tau_d + Real(1) / 2));
  } else if (e.status == entry_status::not_within) {
    out.status = return_status::no_return;
  }
  return out;
}

template <class Dynamics, real_number Real = map_real_t<Dynamics>>
requires zeno_dynamics<Dynamics, Real> detachment_return<Real> follow_detachment_orbit(const Dynamics& dynamics,
                                                                                       std::int64_t max_return) {
  return follow_detachment_orbit(dynamics, max_return, [](std::int64_t, const impact_state<Real>&) { return true; });
}

// The return number at one kappa in two precisions (see the top of the file).
template <real_number Low>
struct return_number_result {
  Low kappa;
  detachment_return<Low> low;
  detachment_return<Low> high;  // the high orbit's own outcome (in Low); undecided if it was stopped at the parting
  bool converged = false;
  std::int64_t agreed = 0;  // impacts on which the two orbits agree within tol
};

// Over the wire between the processes of a sweep (sweep/wire.hpp).
template <real_number Real>
constexpr auto wire_members(const detachment_return<Real>*) {
  using T = detachment_return<Real>;
  return std::tuple{&T::status, &T::R, &T::tau_inf, &T::period, &T::impacts, &T::reason};
}
template <real_number Low>
constexpr auto wire_members(const return_number_result<Low>*) {
  using T = return_number_result<Low>;
  return std::tuple{&T::kappa, &T::low, &T::high, &T::converged, &T::agreed};
}

// The agreement tolerance of a Low orbit against a more precise one: sqrt(epsilon), half the
// digits, so that agreement leaves no doubt and the parting is seen well before the low
// orbit has lost everything.
template <real_number Low>
Low return_tolerance() {
  using std::sqrt;
  return sqrt(epsilon<Low>());
}

// kappa and r are Low values; the high orbit uses the same binary values; both orbits follow P
// under `policy` (resolve or stall). For a run-time precision High the caller's thread must have
// set its precision (precision_scope).
// progress (optional) gets the fraction of the most work left to do, every 2^16 impacts: the low
// orbit's impacts of R_max, then the high orbit's.
template <real_number Low, real_number High>
return_number_result<Low> return_number(const Low& kappa, const Low& r, zeno_policy policy, std::int64_t max_return,
                                        const std::function<void(double)>& progress = {}) {
  using std::abs;
  if (!(precision_bits<High>() > precision_bits<Low>())) {
    throw error("return number: the high precision must have more bits than the low one");
  }
  require_accumulation_points(policy, "return number");
  return_number_result<Low> out{kappa, {}, {}, false, 0};
  std::vector<impact_state<Low>> orbit;
  const zeno_map<Low> low_map{impact_map<Low>{parameters<Low>(kappa, r)}, policy};
  const double most = 2 * (static_cast<double>(max_return) + 1);
  auto report = [&](std::int64_t j, double done_before) {
    if (progress && j % 65536 == 0) progress((done_before + static_cast<double>(j)) / most);
  };
  out.low = follow_detachment_orbit(low_map, max_return, [&](std::int64_t j, const impact_state<Low>& x) {
    orbit.push_back(x);
    report(j, 0);
    return true;
  });
  if (out.low.status == return_status::undecided) return out;
  const High tol = convert_real<High>(return_tolerance<Low>());
  const High tau_inf_low = convert_real<High>(out.low.tau_inf);
  bool parted = false;
  const zeno_map<High> high_map{impact_map<High>{parameters<High>(convert_real<High>(kappa), convert_real<High>(r))},
                                policy};
  const detachment_return<High> h =
      follow_detachment_orbit(high_map, max_return, [&](std::int64_t j, const impact_state<High>& x) {
        report(j, most / 2);
        const auto i = static_cast<std::size_t>(j - 1);
        if (i < orbit.size()) {
          parted =
              abs(x.tau - convert_real<High>(orbit[i].tau)) > tol || abs(x.w - convert_real<High>(orbit[i].w)) > tol;
        } else {
          // Past the low orbit's last explicit impact: the rest of its chattering, which the
          // low precision summed as a tail, must stay before its accumulation point.
          parted = out.low.status != return_status::returned || x.tau > tau_inf_low + tol;
        }
        if (!parted) out.agreed = j;
        return !parted;
      });
  if (parted) return out;
  out.high = {h.status, h.R, convert_real<Low>(h.tau_inf), h.period, h.impacts};
  out.converged = h.status == out.low.status &&
                  (h.status == return_status::no_return ||
                   (h.status == return_status::returned && h.R == out.low.R && abs(h.tau_inf - tau_inf_low) <= tol));
  return out;
}

// The return number at each kappa (every kappa > 1) on the workers' threads and processes,
// results by index (bit-identical for any count of either); progress(done, total) after each kappa.
// high_digits10 sets a run-time High precision (mpfr_dynamic) in every worker thread.
template <real_number Low, real_number High, class Progress>
std::vector<return_number_result<Low>> return_number_sweep(const std::vector<Low>& kappa, const Low& r,
                                                           zeno_policy policy, std::int64_t max_return,
                                                           unsigned high_digits10, const sweep_workers& workers,
                                                           Progress&& progress) {
  for (const Low& k : kappa) {
    if (!(k > Low(1))) throw error("return number: every kappa must be > 1 (a detachment phase)");
  }
  if (!parameters<Low>::valid_r(r)) throw error(std::string("return number: ") + parameters<Low>::r_rule);
  require_accumulation_points(policy, "return number");
  const precision_scope<High> caller(high_digits10);
  return shared_results<return_number_result<Low>>(
      static_cast<std::int64_t>(kappa.size()), workers,
      [&](std::int64_t i) {
        const precision_scope<High> worker(high_digits10);
        return return_number<Low, High>(kappa[static_cast<std::size_t>(i)], r, policy, max_return);
      },
      progress);
}

// Bytes the low orbits of a sweep keep at once: an orbit of up to R_max + 1 states in each of
// min(points, threads) threads. Sweeps keep them within max_kept_orbit_bytes.
inline constexpr double max_kept_orbit_bytes = 2.0 * (1 << 30);
template <real_number Low>
double return_number_kept_bytes(std::int64_t points, unsigned threads, std::int64_t max_return) {
  const double orbits = static_cast<double>(std::min<std::int64_t>(points, threads));
  return orbits * static_cast<double>(max_return + 1) * static_cast<double>(sizeof(impact_state<Low>));
}

}  // namespace chatter
