#pragma once
// The forward impact map P and the backward impact map P^-1 of the paper
// (eqs. 16, 17, 20, 21) with the stick rule, generic over the real type.
//
// The backward flight from (tau, w) is the forward flight from the reflected
// phase 1/2 - tau with velocity w / r: c(1/2 - tau) = c(tau), so one landing
// solver serves both directions. Phases are kept absolute; the reduced phase
// tau - floor(tau) (exact) is used for everything periodic.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <type_traits>

#include "chatter/error.hpp"
#include "chatter/model/departure.hpp"
#include "chatter/model/flight.hpp"
#include "chatter/model/parameters.hpp"
#include "chatter/model/phase.hpp"
#include "chatter/model/state.hpp"
#include "chatter/real.hpp"
#include "chatter/roots/first_landing.hpp"
#include "chatter/roots/tolerance.hpp"
#include "chatter/scalar_isa.hpp"

namespace chatter {

// What happened in one step of the map.
enum class event {
  flight,   // a flight ending in an impact with w > 0 (forward) or from one (backward)
  grazing,  // the flight ends tangentially: the new state has w = 0
  stick,    // forward from w = 0 in S or A: rest until the next detachment, then fly
  rest,     // no flight at all: the state is returned unchanged (forward: kappa <= 1,
            // the ball never lifts off; backward: w = 0 in S or D, no unique past)
  escape,   // the real type cannot resolve the phase of this state or of its flight
            // (|tau| or the flight time beyond 2^(bits - 10) periods, as backward orbits
            // reach by gaining 1/r in velocity per impact): the state is returned unchanged
  // Accumulation points (accumulation.hpp): the new state is (tau_inf, 0), reached after
  // infinitely many impacts in the time flight_time (tail_impacts of them are below the
  // type's underflow level).
  accumulation,  // the ball comes to rest at tau_inf; the next step applies the stick rule
  stuck,         // the pure map cannot pass tau_inf: (tau_inf, 0) is its limit for good
  // Enclosures only (ball.hpp): a decision of the step is not settled by the balls (their
  // radius is too large for it, or the flight grazes); the state is returned unchanged and
  // step_result::reason says which decision.
  undecided,
};

constexpr std::string_view to_string(event e) {
  switch (e) {
    case event::flight:
      return "flight";
    case event::grazing:
      return "grazing";
    case event::stick:
      return "stick";
    case event::rest:
      return "rest";
    case event::escape:
      return "escape";
    case event::accumulation:
      return "accumulation";
    case event::stuck:
      return "stuck";
    case event::undecided:
      return "undecided";
  }
  return "?";
}

template <real_number Real>
struct step_result {
  impact_state<Real> state;  // the next (forward) or previous (backward) impact state
  event what;
  Real flight_time;               // duration of the flight; 0 for rest. After a stick the
                                  // lift-off phase is state.tau - flight_time.
  int evaluations;                // flight evaluations spent (one sincos each)
  std::int64_t tail_impacts = 0;  // accumulation events: impacts of the summed tail before
                                  // w would fall below the type's underflow level
  const char* reason = nullptr;   // undecided events: the decision that was not settled
};

// Everything P and P^-1 precompute from (kappa, r).
template <real_number Real>
class impact_map {
 public:
  explicit impact_map(const parameters<Real>& p, tolerance<Real> tol = {})
      : params_(p), phases_(p.kappa()), constants_(p.kappa()), tol_(tol), resolvable_(resolvable_span(phases_)) {}

  const parameters<Real>& params() const { return params_; }
  const phase_geometry<Real>& phases() const { return phases_; }
  const tolerance<Real>& tol() const { return tol_; }
  const flight_constants<Real>& constants() const { return constants_; }
  // States with |tau| or a flight's phases beyond this escape (resolvable_span).
  const Real& resolvable() const { return resolvable_; }
  // Whether the phases of a flight from tau with velocity v stay resolved.
  bool resolves(const Real& tau, const Real& v) const {
    using std::abs;
    return abs(tau) < resolvable_ && v + constants_.kappa_over_pi + constants_.sqrt_kappa_over_pi < resolvable_;
  }

  step_result<Real> forward(const impact_state<Real>& x) const { return decided_step(x, direction::forward); }
  step_result<Real> backward(const impact_state<Real>& x) const { return decided_step(x, direction::backward); }

  step_result<Real> step(const impact_state<Real>& x, direction d) const {
    return d == direction::forward ? forward(x) : backward(x);
  }

 private:
  // Flights and phases below this keep 10 bits of the phase and 4 of the shortest convexity piece
  // (the lift-off phases L shrink like sqrt(kappa - 1) / pi as kappa -> 1; a flight whose piece
  // ends round onto each other cannot be walked).
  static Real resolvable_span(const phase_geometry<Real>& g) {
    using std::ldexp;
    const Real phase_span = ldexp(Real(1), precision_bits<Real>() - 10);
    if (!g.lifts_off) return phase_span;
    const Real lift_off = point_estimate(g.lift_off_length);
    const Real sticking = point_estimate(g.sticking_length);
    const Real piece_span = ldexp(lift_off < sticking ? lift_off : sticking, precision_bits<Real>() - 4);
    return piece_span < phase_span ? piece_span : phase_span;
  }

  // On enclosures a decision that the balls do not settle ends the step as event::undecided.
  // A step computes with 64 bits more than the state's more accurate value still has right (at
  // most the working precision): along a chaotic orbit the radius eats the bits, and rounding
  // far below the radius would only cost time. (The less accurate value would not do: near the
  // border of the chattering region w keeps few bits while tau must keep all of its own.)
  step_result<Real> decided_step(const impact_state<Real>& x, direction d) const {
    if constexpr (is_enclosure_v<Real>) {
      const long working = precision_bits<Real>();
      const long accurate = std::clamp(std::max(accuracy_bits(x.tau), accuracy_bits(x.w)), 0L, working);  // exact: huge
      const long bits = std::min(working, accurate + 64);
      const precision_scope<Real> enough(typename precision_scope<Real>::bits{static_cast<int>(bits)});
      try {
        return d == direction::forward ? forward_step(x) : backward_step(x);
      } catch (const undecided& e) {
        step_result<Real> out{x, event::undecided, Real(0), 0};
        out.reason = e.reason();
        return out;
      }
    } else {
      return d == direction::forward ? forward_step(x) : backward_step(x);
    }
  }
  step_result<Real> forward_step(const impact_state<Real>& x) const;
  step_result<Real> backward_step(const impact_state<Real>& x) const;

  parameters<Real> params_;
  phase_geometry<Real> phases_;
  flight_constants<Real> constants_;
  tolerance<Real> tol_;
  Real resolvable_;  // see resolvable_span
};

namespace detail {

template <real_number Real>
void check_state(const impact_state<Real>& x) {
  if (!is_finite(x.tau)) throw error("tau must be finite");
  if (!is_finite(x.w) || x.w < Real(0)) throw error("w must be finite and >= 0");
}

template <real_number Real>
landing<Real> fly(const phase_geometry<Real>& g, const flight_constants<Real>& k, const tolerance<Real>& tol,
                  const Real& phi, phase_set set, const Real& v, direction d) {
  const departure<Real> start = depart(g, phi, set, d);
  const flight<Real> f(k, v, start.sin_phase, start.cos_phase);
  return first_landing(f, start.pieces, tol);
}

// P's step from x, with the flights fly(phi, set, v, direction) (flights() below, or their build for
// another instruction set): the one text of the step for every build.
template <real_number Real, class Fly>
step_result<Real> forward_step(const impact_map<Real>& m, const impact_state<Real>& x, const Fly& fly) {
  check_state(x);
  if (!m.resolves(x.tau, x.w)) return {x, event::escape, Real(0), 0};
  const phase_geometry<Real>& phases = m.phases();
  const Real base = floor_of(x.tau);
  const Real phi = x.tau - base;
  phase_set set = classify(phases, phi, tolerance<Real>::phase_snap(x.tau));
  Real start = x.tau;
  event what = event::flight;
  if (x.w == Real(0) && (set == phase_set::sticking || set == phase_set::attachment)) {
    if (!phases.lifts_off) return {x, event::rest, Real(0), 0};
    // Stick rule: rest until the next detachment instant, then fly from (tau_D, 0).
    start = base + phases.tau_d + (phi > phases.tau_d ? Real(1) : Real(0));
    set = phase_set::detachment;
    what = event::stick;
  }
  const landing<Real> l = fly(phi, set, x.w, direction::forward);
  if (l.grazing && what == event::flight) what = event::grazing;
  const Real w_next = l.grazing ? Real(0) : Real(m.params().r() * (Real(0) - l.velocity));  // never -0
  return {{start + l.s, w_next}, what, l.s, l.evaluations};
}

// P^-1's step from x, likewise.
template <real_number Real, class Fly>
step_result<Real> backward_step(const impact_map<Real>& m, const impact_state<Real>& x, const Fly& fly) {
  check_state(x);
  const Real phi = reduce_phase(x.tau);
  const phase_set set = classify(m.phases(), phi, tolerance<Real>::phase_snap(x.tau));
  if (x.w == Real(0) && (set == phase_set::sticking || set == phase_set::detachment)) {
    return {x, event::rest, Real(0), 0};  // resting: the past is not unique
  }
  const Real v = x.w / m.params().r();
  if (!m.resolves(x.tau, v)) return {x, event::escape, Real(0), 0};
  const landing<Real> l = fly(phi, set, v, direction::backward);
  const Real w_prev = l.grazing ? Real(0) : Real(Real(0) - l.velocity);
  return {{x.tau - l.s, w_prev}, l.grazing ? event::grazing : event::flight, l.s, l.evaluations};
}

// The flights of m, for the steps above.
template <real_number Real>
auto flights(const impact_map<Real>& m) {
  return [&m](const Real& phi, phase_set set, const Real& v, direction d) {
    return fly(m.phases(), m.constants(), m.tol(), phi, set, v, d);
  };
}

// The steps with the landing search, the root solver and the flight's evaluations inlined into
// them (flatten), for the hardware types, whose arithmetic is cheap beside the calls: out of line,
// every sample, bracket and flight point goes through memory (in double 160 instructions an
// impact, 11 % of them). The rarely taken paths stay out of line (noinline); the other types
// would only pay compile time for it.
template <real_number Real>
[[gnu::flatten]] step_result<Real> forward_step_inlined(const impact_map<Real>& m, const impact_state<Real>& x) {
  return forward_step(m, x, flights(m));
}
template <real_number Real>
[[gnu::flatten]] step_result<Real> backward_step_inlined(const impact_map<Real>& m, const impact_state<Real>& x) {
  return backward_step(m, x, flights(m));
}

namespace x86_64_v3 {
// impact_map<double>'s steps built for x86-64-v3 (src/instantiate_double_x86_64_v3.cpp), without
// contractions into fused multiply-adds: the same bits in fewer instructions (three-operand forms,
// rounding in one instruction). Taken where scalar_map_isa() says so.
step_result<double> forward_step(const impact_map<double>& m, const impact_state<double>& x);
step_result<double> backward_step(const impact_map<double>& m, const impact_state<double>& x);
// Whether that unit was built for x86-64-v3 (off x86-64, and with compilers whose inlining leaves
// shared functions behind, it is built for the baseline and never chosen).
extern const bool built;
}  // namespace x86_64_v3

}  // namespace detail

template <real_number Real>
step_result<Real> impact_map<Real>::forward_step(const impact_state<Real>& x) const {
  if constexpr (std::is_same_v<Real, double>) {
    if (detail::scalar_map_uses_x86_64_v3()) return detail::x86_64_v3::forward_step(*this, x);
  }
  if constexpr (std::is_floating_point_v<Real>) {
    return detail::forward_step_inlined(*this, x);
  } else {
    return detail::forward_step(*this, x, detail::flights(*this));
  }
}

template <real_number Real>
step_result<Real> impact_map<Real>::backward_step(const impact_state<Real>& x) const {
  if constexpr (std::is_same_v<Real, double>) {
    if (detail::scalar_map_uses_x86_64_v3()) return detail::x86_64_v3::backward_step(*this, x);
  }
  if constexpr (std::is_floating_point_v<Real>) {
    return detail::backward_step_inlined(*this, x);
  } else {
    return detail::backward_step(*this, x, detail::flights(*this));
  }
}

}  // namespace chatter
