#pragma once
// Accumulation points (chattering, Zeno behaviour): infinitely many impacts with
// velocities falling like r^n, in finite time. Three ways to iterate P through
// them, chosen by the caller; the paper's paradox lives between them.
//
//  resolve    the physically exact motion: once the chattering is deep enough for
//             its asymptotic tail to be exact to the type's precision, the tail is
//             summed (tau_inf), the ball rests from tau_inf and lifts off at the next
//             detachment instant (the stick rule of P from (tau_inf, 0)).
//  stall      the pure map of the paper, which cannot go beyond an accumulation
//             point: the orbit ends stuck at its limit (tau_inf, 0).
//  underflow  a plain floating-point iteration: the velocities decay until they fall
//             below the type's underflow level, count as zero, and the stick rule
//             applies (about 3300 impacts per chattering episode in double at r = 0.8).
//
// The tail. From an impact at phase tau in S (c = c(tau) > 0) with small w, a flight
// lasts s = (w/c)(1 - beta w) + O(w^3) and the next velocity is r w (1 + beta w) + O(w^3),
// beta = 2 pi kappa cos(2 pi tau) / (3 c^2); c itself drifts by c' = 3 beta c^2 per unit time.
// Summing the geometric series to second order gives the time to the accumulation point
//   T = w / (c (1 - r)) - beta (w^2 / c) [2 r / ((1 - r)(1 - r^2)) + 1 / (1 - r^2)] + O(q^2 T),
// q = 2 pi kappa w / c^2. The tail is used once q^2 < eps, so its error is below eps T.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string_view>
#include <type_traits>

#include "chatter/error.hpp"
#include "chatter/impact_map.hpp"
#include "chatter/model/phase.hpp"
#include "chatter/real_types.hpp"

namespace chatter {

enum class zeno_policy { resolve, stall, underflow };

constexpr std::string_view to_string(zeno_policy p) {
  switch (p) {
    case zeno_policy::resolve:
      return "resolve";
    case zeno_policy::stall:
      return "stall";
    case zeno_policy::underflow:
      return "underflow";
  }
  return "?";
}

// Velocities below this count as zero under the underflow policy: the type's
// smallest normal number, but no lower than quad's (about 1e-4932). MPFR's
// exponent range reaches 2^-(2^30), which a decay by r per impact would need
// billions of impacts to reach.
// (quad's smallest normal number is 2^-16382, made here with ldexp: Boost 1.74's generic
// float128 -> MPFR conversion is not thread-safe, which made parallel sweeps in run-time
// MPFR precision non-deterministic.)
template <real_number Real>
Real underflow_level() {
  using std::ldexp;
  const Real own = std::numeric_limits<Real>::min();
  const Real floor_ = ldexp(Real(1), std::numeric_limits<quad>::min_exponent - 1);
  return own > floor_ ? own : floor_;
}

// The proven tail (enclosures, design.md section 5). While every flight of the tail stays in a
// window [tau, tau + W] on which c lies in [c_lo, c_hi] with c_lo > 0, a flight from velocity w
// lasts s in [w / c_hi, w / c_lo] (xi'' = -2c), and with |c'| <= D = 2 pi kappa its landing
// velocity differs from w by at most (5/3) D s^2, so w_(n+1) lies in r w_n [1 - g w_0, 1 + g w_0],
// g = (5/3) D / c_lo^2. Summing the two geometric series,
//   T in [w_0 / (c_hi (1 - rho_lo)), w_0 / (c_lo (1 - rho_hi))],  rho = r (1 -+ g w_0),
// valid once rho_hi < 1 and the upper end is within W (then, by induction, every flight is).
// The enclosure's relative width is about 23 q (q = 2 pi kappa w / c^2); it is taken once that
// is below 2^-min(64, bits / 2) (tau_inf keeps that many bits) or the tail is no wider than the
// phase's own radius (a state whose radius has grown gains nothing from more impacts).
template <real_number Real>
Real proven_chattering_tail(const parameters<Real>& p, const impact_state<Real>& x) {
  using std::ldexp;
  const Real zero(0);
  const Real one(1);
  if (!certainly_greater(x.w, zero)) return zero;
  const Real& kappa = p.kappa();
  const Real& r = p.r();
  const int tail_bits = std::min(64, precision_bits<Real>() / 2);
  // Refuse shallow states on point estimates first.
  Real sin_start;
  Real cos_start;
  sin_cos_pi(Real(2 * point_estimate(x.tau)), sin_start, cos_start);
  const Real c0 = point_estimate(Real(one + kappa * sin_start));
  if (!(c0 > zero)) return zero;
  const Real q = point_estimate(Real(two_pi<Real>() * kappa * point_estimate(x.w) / (c0 * c0)));
  if (!(q < ldexp(one, -tail_bits - 5))) return zero;
  const Real w_hi = upper_bound(x.w);
  const Real window = upper_bound(Real(4 * w_hi / (c0 * (one - point_estimate(r)))));
  Real sin_window;
  Real cos_window;
  sin_cos_pi(Real(2 * (x.tau + hull(zero, window))), sin_window, cos_window);
  const Real c_window = one + kappa * sin_window;
  const Real c_lo = lower_bound(c_window);
  const Real c_hi = upper_bound(c_window);
  if (!certainly_greater(c_lo, zero)) return zero;
  const Real g = 10 * pi<Real>() * kappa / (3 * c_lo * c_lo);
  const Real rho_hi = r * (one + g * w_hi);
  const Real rho_lo = r * (one - g * w_hi);
  if (!certainly_less(rho_hi, one)) return zero;
  const Real t_hi = upper_bound(Real(w_hi / (c_lo * (one - rho_hi))));
  const Real t_lo = lower_bound(Real(lower_bound(x.w) / (c_hi * (one - rho_lo))));
  if (!certainly_less(t_hi, window) || !certainly_greater(t_lo, zero)) return zero;
  // Deep enough: the tail is known to tail_bits, or no worse than the phase it adds to.
  const Real width = point_estimate(Real(t_hi - t_lo));
  if (!(width < point_estimate(Real(ldexp(t_lo, -tail_bits))) || width < point_estimate(radius(x.tau)))) return zero;
  return hull(t_lo, t_hi);
}

// The second-order sum T above from (tau, w) with c(tau) > 0, however shallow the state: its
// error is ~q^2 T. Floating point only (enclosures take proven_chattering_tail).
template <real_number Real>
Real second_order_tail(const parameters<Real>& p, const impact_state<Real>& x) {
  using std::cos;
  using std::sin;
  const Real theta = two_pi<Real>() * reduce_phase(x.tau);
  const Real c = Real(1) + p.kappa() * sin(theta);
  const Real& r = p.r();
  const Real beta = two_pi<Real>() * p.kappa() * cos(theta) / (3 * c * c);
  const Real one(1);
  return x.w / (c * (one - r)) - beta * (x.w * x.w / c) * (2 * r / ((one - r) * (one - r * r)) + one / (one - r * r));
}

// A lower bound of q = 2 pi kappa w / c^2 from c <= 1 + kappa, for any tau: chattering_tail's
// first test, and zeno_map's level past which that test refuses.
template <real_number Real>
Real chattering_rate_bound(const parameters<Real>& p, const Real& w) {
  return two_pi<Real>() * p.kappa() * w / ((1 + p.kappa()) * (1 + p.kappa()));
}

// The time from (tau, w) to the accumulation point, if the chattering is deep enough
// for the asymptotic tail to hold to the type's precision; 0 otherwise.
template <real_number Real>
Real chattering_tail(const parameters<Real>& p, const impact_state<Real>& x) {
  using std::sin;
  if constexpr (is_enclosure_v<Real>) return proven_chattering_tail(p, x);
  const Real zero(0);
  if (!(x.w > zero)) return zero;
  // Most impacts are refused here, before the sine and cosine this runs on every step of
  // resolve and stall.
  const Real q_low = chattering_rate_bound(p, x.w);
  if (!(q_low * q_low < epsilon<Real>())) return zero;
  const Real theta = two_pi<Real>() * reduce_phase(x.tau);
  const Real c = Real(1) + p.kappa() * sin(theta);
  if (!(c > zero)) return zero;
  const Real q = two_pi<Real>() * p.kappa() * x.w / (c * c);
  if (!(q * q < epsilon<Real>())) return zero;
  return second_order_tail(p, x);
}

// Impacts until w r^n falls below the underflow level (what the tail stands for in
// a plain iteration).
template <real_number Real>
std::int64_t impacts_to_underflow(const Real& w, const Real& r) {
  using std::log;
  const Real level = underflow_level<Real>();
  if (!(w > level)) return 0;
  const Real n = log(level / w) / log(r);
  return static_cast<std::int64_t>(static_cast<double>(n)) + 1;
}

// P iterated under an accumulation policy: a zeno_dynamics (iterate.hpp).
template <real_number Real>
class zeno_map {
 public:
  // The underflow level is computed once: it costs an ldexp that GCC cannot fold (it sets
  // errno in double), 4 % of a plain iteration's instructions if done per step.
  zeno_map(impact_map<Real> map, zeno_policy policy)
      : map_(std::move(map)),
        policy_(policy),
        underflow_(underflow_level<Real>()),
        tail_refused_(tail_refusal_level(map_.params())) {}

  const impact_map<Real>& map() const { return map_; }
  zeno_policy policy() const { return policy_; }
  const parameters<Real>& params() const { return map_.params(); }
  const phase_geometry<Real>& phases() const { return map_.phases(); }

  step_result<Real> operator()(const impact_state<Real>& x) const {
    const Real zero(0);
    if (policy_ != zeno_policy::underflow && !refuses_tail(x.w)) {
      const Real tail = chattering_tail(map_.params(), x);
      if (tail > zero) return accumulate(x.tau + tail, tail, impacts_to_underflow(x.w, map_.params().r()));
    }
    step_result<Real> s = map_.forward(x);
    if (s.what == event::undecided) return s;
    // (Enclosures prove their accumulation points in the tail instead.)
    if (!is_enclosure_v<Real> && certainly_greater(s.state.w, zero) && certainly_less(s.state.w, underflow_)) {
      // Deeper than the type resolves (resolve and stall reach this only where c
      // is tiny, next to a detachment phase): the accumulation point is here.
      return accumulate(s.state.tau, s.flight_time, 0);
    }
    return s;
  }

 private:
  // The velocity from which on chattering_tail refuses at its first test, q_low^2 >= eps (q_low
  // is linear in w), with a factor 2 to spare for the rounding of both: the step then need not
  // ask (a product and a division an impact). Hardware types only; the others always ask.
  static Real tail_refusal_level(const parameters<Real>& p) {
    if constexpr (std::is_floating_point_v<Real>) {
      using std::sqrt;
      return 2 * sqrt(epsilon<Real>()) / chattering_rate_bound(p, Real(1));
    } else {
      return Real(0);  // unused
    }
  }
  bool refuses_tail(const Real& w) const {
    if constexpr (std::is_floating_point_v<Real>) return w >= tail_refused_;
    return false;
  }

  step_result<Real> accumulate(const Real& tau_inf, const Real& duration, std::int64_t tail) const {
    const event what = policy_ == zeno_policy::stall ? event::stuck : event::accumulation;
    return {{tau_inf, Real(0)}, what, duration, 0, tail};
  }

  impact_map<Real> map_;
  zeno_policy policy_;
  Real underflow_;
  Real tail_refused_;  // see tail_refusal_level
};

}  // namespace chatter
