#pragma once
// The threshold kappa_hat(r) of the paper's sections 3 to 6, where the chattering of the
// detachment trajectory stops coming to rest within the period of its lift-off.
//
// Criterion (a predicate on kappa at fixed r): "the detachment trajectory from (tau_D, 0)
// comes to rest at an accumulation point tau_inf strictly before the next detachment
// instant tau_D + 1", i.e. (tau_D, 0) is in the invariant chattering region
// (chattering_region.hpp) with tau_inf < tau_D + 1. True below kappa_hat (the ball chatters
// and rests until tau_D + 1, Fig. 13), false above (the chattering is interrupted: an impact
// falls after tau_D + 1, Fig. 14). At kappa_hat the forward iterates of the detachment point
// lie on the invariant manifold and accumulate exactly at tau_D + 1.
//
// Deciding it near kappa_hat. There the impacts approach (tau_D + 1, 0) along the invariant
// parabola w = C lambda d^2 (d = tau_D + 1 - tau): c(tau) ~ C d, so q = 2 pi kappa w / c^2
// stays of order lambda and the chattering tail never applies; the exact map is followed
// impact by impact. lambda_n (parabola_lambda) runs off from the repelling fixed point
// lambda_inf of the lambda-map: down to 0 below kappa_hat (then the tail sums the rest,
// before tau_D + 1), up past 2/3 above (the next flight crosses tau_D + 1). Per impact d
// shrinks by 1 - Theta(lambda_inf) (0.875 at r = 0.8) while |lambda - lambda_inf| grows by
// f'(lambda_inf) (1.25 at r = 0.8), so the side is decided long before d reaches the phase
// resolution unless kappa is within a few ulps of kappa_hat; then the test says undecided
// and the bisection stops there.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iomanip>
#include <sstream>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "chatter/analysis/chattering_region.hpp"
#include "chatter/error.hpp"
#include "chatter/impact_map.hpp"
#include "chatter/roots/bisection.hpp"
#include "chatter/sweep/parallel.hpp"
#include "chatter/sweep/shared_sweep.hpp"
#include "chatter/sweep/wire.hpp"

namespace chatter {

enum class threshold_side { below, above, undecided };

constexpr std::string_view to_string(threshold_side s) {
  switch (s) {
    case threshold_side::below:
      return "below";
    case threshold_side::above:
      return "above";
    case threshold_side::undecided:
      return "undecided";
  }
  return "?";
}

// Impacts allowed for one decision: a few hundred suffice next to kappa_hat.
inline constexpr std::int64_t threshold_impact_budget = 100000;

// The predicate at kappa (> 1): below iff the detachment trajectory rests strictly before tau_D + 1.
// It starts from its first impact x_1 = P(tau_D, 0) (the lift-off by the stick rule, so that no
// computed phase is snapped to tau_D), whose next detachment instant is tau_D + 1 unless the
// first flight already passes it. On balls a decision the enclosures do not settle makes the
// side undecided.
template <real_number Real>
threshold_side detachment_side(const Real& kappa, const Real& r) {
  const impact_map<Real> map{parameters<Real>(kappa, r)};
  if (!map.phases().lifts_off) throw error("threshold: kappa must be > 1 (a detachment phase)");
  try {
    const step_result<Real> lift_off = map.forward(resting_before_detachment<Real>());
    if (lift_off.what == event::undecided) return threshold_side::undecided;
    if (!(lift_off.state.tau < map.phases().tau_d + Real(1))) return threshold_side::above;
    const chattering_region_test<Real> t =
        chatters_before_detachment(zeno_map<Real>{map, zeno_policy::resolve}, lift_off.state, threshold_impact_budget);
    switch (t.verdict) {
      case region_verdict::inside:
        return t.tau_inf < t.detachment ? threshold_side::below : threshold_side::above;
      case region_verdict::outside:
        return threshold_side::above;
      case region_verdict::undecided:
        return threshold_side::undecided;
    }
  } catch (const undecided&) {
  }
  return threshold_side::undecided;
}

template <real_number Real>
struct threshold_bracket {
  Real below;                            // detachment_side(below) == below
  Real above;                            // detachment_side(above) == above
  int evaluations = 0;                   // predicate evaluations, the bracket search included
  root_stop reason = root_stop::budget;  // why the bisection stopped (bisection.hpp)

  Real estimate() const { return (below + above) / 2; }
  // The bisection stopped at a kappa the precision cannot decide; the bracket is the last proven one.
  bool undecided() const { return reason == root_stop::undecided; }
  // The bracket is as narrow as asked.
  bool reached_width() const { return reason == root_stop::bracketed; }
};

template <real_number Real>
constexpr auto wire_members(const threshold_bracket<Real>*) {
  using T = threshold_bracket<Real>;
  return std::tuple{&T::below, &T::above, &T::evaluations, &T::reason};
}

// Smallest kappa (> 1) at which the scan looks for the first change of side, and its step:
// kappa_hat(r) lies in (1, 3) for r in [0.05, 0.95] (2.744 at r = 0.05, 1.063 at r = 0.95).
template <real_number Real>
struct threshold_scan {
  Real first = Real(1) + Real(1) / 64;
  Real step = Real(1) / 64;
  Real last = Real(4);
};

// Halves a bracket (below, above) of kappa_hat(r) to a relative width of 2^-bits, or until a
// kappa is undecided or the type resolves no kappa inside (`reason` says which; the bracket is
// the last proven one). progress (optional) gets the fraction of the halvings done after each.
template <real_number Real>
threshold_bracket<Real> refine_kappa_hat(const Real& r, threshold_bracket<Real> b, int bits,
                                         const std::function<void(double)>& progress = {}) {
  auto side = [&](const Real& kappa) {
    switch (detachment_side(kappa, r)) {
      case threshold_side::below:
        return bracket_side::lo;
      case threshold_side::above:
        return bracket_side::hi;
      case threshold_side::undecided:
        break;
    }
    return bracket_side::undecided;
  };
  const bisection_result<Real> h = bisect(side, b.below, b.above, tolerance<Real>(bits), {.progress = progress});
  if (h.reason == root_stop::budget) throw error("internal: the bisection of kappa_hat spent its budget");
  return {h.lo, h.hi, b.evaluations + h.evaluations, h.reason};
}

// A kappa in an error message (to double's digits: the scan's points are dyadic).
template <real_number Real>
std::string kappa_text(const Real& kappa) {
  std::ostringstream text;
  text << std::setprecision(17) << static_cast<double>(point_estimate(kappa));
  return text.str();
}

// kappa_hat(r) by bisection of detachment_side: the first change from below to above on the
// scan grid, then halving to a relative width of 2^-bits (default: the type's bits - 8). Where
// kappa_hat lies below the scan's start (r near 1, where kappa_hat - 1 is about 1.4 (1 - r)),
// the scan looks between 1 and its start, halving the distance to 1. Throws chatter::error,
// naming the kappa, if the scan finds no change or meets an undecided kappa.
template <real_number Real>
threshold_bracket<Real> kappa_hat(const Real& r, int bits = 0, threshold_scan<Real> scan = {},
                                  const std::function<void(double)>& progress = {}) {
  if (!parameters<Real>::valid_r(r)) throw error(std::string("threshold: ") + parameters<Real>::r_rule);
  if (bits <= 0) bits = precision_bits<Real>() - 8;
  int evaluations = 0;
  auto side = [&](const Real& kappa) {
    ++evaluations;
    const threshold_side s = detachment_side(kappa, r);
    if (s == threshold_side::undecided) {
      throw error("threshold: kappa = " + kappa_text(kappa) +
                  " is undecided: the detachment trajectory neither rests nor passes tau_D + 1 within " +
                  std::to_string(threshold_impact_budget) + " impacts or the precision");
    }
    return s;
  };
  using std::ldexp;
  const Real closest_to_one = Real(1) + ldexp(Real(1), 16 - precision_bits<Real>());
  Real lo = scan.first;
  Real hi = lo;
  if (side(lo) == threshold_side::above) {
    do {
      hi = lo;
      lo = point_estimate(Real(1 + (lo - 1) / 2));
      if (lo < closest_to_one)
        throw error("threshold: the detachment trajectory rests at no kappa above 1 that the scan tries");
    } while (side(lo) == threshold_side::above);
    return refine_kappa_hat(r, threshold_bracket<Real>{lo, hi, evaluations}, bits, progress);
  }
  for (;;) {
    hi = lo + scan.step;
    if (hi > scan.last) throw error("threshold: no change of side up to kappa = " + kappa_text(scan.last));
    if (side(hi) == threshold_side::above) break;
    lo = hi;
  }
  return refine_kappa_hat(r, threshold_bracket<Real>{lo, hi, evaluations}, bits, progress);
}

// Bits to bisect to for `digits` significant digits (3.33 bits per digit and a few more), or with
// digits = 0 all the type supports (its bits - 8). Throws chatter::error ("NAME D: PRECISION
// supports about N significant digits here") where the type supports fewer.
template <real_number Real>
int threshold_bits(std::string_view name, int digits, std::string_view precision_name) {
  const int supported = precision_bits<Real>() - 8;
  const int bits = digits > 0 ? static_cast<int>(std::ceil(digits * 3.3219280948873623)) + 4 : supported;
  if (bits > supported) {
    throw error(std::string(name) + " " + std::to_string(digits) + ": " + std::string(precision_name) +
                " supports about " + std::to_string(static_cast<int>(supported / 3.3219280948873623)) +
                " significant digits here");
  }
  return bits;
}

// kappa_hat at each r on the workers' threads and processes, brackets by index (bit-identical
// for any count of either); progress(done, total) after each r, and for a single r within_one(fraction) as its
// bisection goes. digits10 sets a run-time precision (mpfr_dynamic) in every worker thread.
// A chatter::error of one r is rethrown as item_error with that r's index.
template <real_number Real, class Progress>
std::vector<threshold_bracket<Real>> kappa_hat_sweep(const std::vector<Real>& r, int bits, unsigned digits10,
                                                     const sweep_workers& workers, Progress&& progress,
                                                     const std::function<void(double)>& within_one = {}) {
  const auto n = static_cast<std::int64_t>(r.size());
  sweep_workers w = workers;
  if (n == 1) w.threads = 1;
  return shared_results<threshold_bracket<Real>>(
      n, w,
      [&](std::int64_t i) {
        const precision_scope<Real> worker(digits10);
        try {
          return kappa_hat<Real>(r[static_cast<std::size_t>(i)], bits, {},
                                 n == 1 ? within_one : std::function<void(double)>());
        } catch (const error& e) {
          throw item_error(i, e.what());
        }
      },
      progress, threshold_bracket<Real>{Real(0), Real(0)});
}

}  // namespace chatter
