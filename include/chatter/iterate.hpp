#pragma once
// Iterating a discrete map: P^k, P^-k and orbits handed impact by impact to an
// observer. Analyses consume the dynamics only through these concepts: those that follow
// orbits through chattering take a zeno_dynamics, so the caller chooses the accumulation
// policy; those of P itself (its discontinuity sets, manifolds grown by P^-1, periodic orbits
// and their Jacobians) take the impact_map, whose forward and backward steps are the pure map.
#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "chatter/accumulation.hpp"
#include "chatter/cycle_watch.hpp"
#include "chatter/impact_map.hpp"
#include "chatter/model/parameters.hpp"
#include "chatter/model/phase.hpp"
#include "chatter/model/state.hpp"

namespace chatter {

// A discrete map: impact state -> step result.
template <class Map, class Real>
concept discrete_map = requires(const Map& m, const impact_state<Real>& x) {
  { m(x) } -> std::same_as<step_result<Real>>;
};

// P under an accumulation policy, with the model it iterates: the parameters and the phase
// geometry (tau_D, whether the ball lifts off) that analyses need beside the steps. zeno_map is
// one; a wrapper that forwards these is another.
template <class Map, class Real>
concept zeno_dynamics = discrete_map<Map, Real> && requires(const Map& m) {
  { m.policy() } -> std::same_as<zeno_policy>;
  { m.params() } -> std::same_as<const parameters<Real>&>;
  { m.phases() } -> std::same_as<const phase_geometry<Real>&>;
};

// The real type of a map's parameters, for analyses that take no state to deduce it from.
template <class Map>
using map_real_t = std::remove_cvref_t<decltype(std::declval<const Map&>().params().r())>;

template <real_number Real>
struct forward_map {
  impact_map<Real> map;
  step_result<Real> operator()(const impact_state<Real>& x) const { return map.forward(x); }
};

template <real_number Real>
struct backward_map {
  impact_map<Real> map;
  step_result<Real> operator()(const impact_state<Real>& x) const { return map.backward(x); }
};

template <real_number Real>
struct orbit_end {
  impact_state<Real> state;      // the last state reached
  std::int64_t steps;            // steps taken (fewer than asked if the orbit came to rest)
  event last;                    // event of the last step (rest, escape or undecided if it ended early)
  const char* reason = nullptr;  // undecided: the decision that was not settled
};

// One step of an orbit on the reduced phase as the map computed it, for observers that need its
// own frame (the motion in time forms its segments' times there): `from` and `result` have
// phases reduced by `periods` whole periods, and absolute(phase) = periods + phase.
template <real_number Real>
struct reduced_step {
  std::int64_t n;            // the step's number, 1, 2, ...
  Real periods;              // whole periods before the step
  impact_state<Real> from;   // the state it started from (reduced phase)
  step_result<Real> result;  // the map's result (phase reduced by `periods`, not yet by its own)

  Real absolute(const Real& phase) const { return periods + phase; }
};

namespace detail {

// The one orbit loop behind iterate and iterate_periodic. With Reduce, the map sees
// the reduced phase and whole periods are counted apart; observer and result see
// absolute phases either way. An observer of reduced_step sees every step, the last one
// too when it ends the orbit (rest, escape, undecided). Steps 1 .. quiet are not shown to the
// observer; on the reduced phase of a binary floating type, whole cycles among them that the
// orbit repeats exactly are passed over (cycle_watch.hpp).
struct no_cycle_watch {};

template <bool Reduce, real_number Real, class Map, class Observer>
orbit_end<Real> run_orbit(const Map& map, const impact_state<Real>& start, std::int64_t steps, Observer&& observer,
                          std::int64_t quiet = 0) {
  constexpr bool sees_reduced_steps = std::is_invocable_v<Observer&, const reduced_step<Real>&>;
  static_assert(Reduce || !sees_reduced_steps, "reduced steps exist only on the reduced phase");
  Real periods(0);
  impact_state<Real> x = start;
  if constexpr (Reduce) {
    periods = floor_of(start.tau);
    x.tau -= periods;
  }
  auto absolute = [&](const impact_state<Real>& y) {
    if constexpr (Reduce) return impact_state<Real>{periods + y.tau, y.w};
    return y;
  };
  // Whether the orbit goes on: an observer returning bool can end it.
  auto goes_on = [](auto&& call) {
    if constexpr (std::is_same_v<decltype(call()), bool>) {
      return static_cast<bool>(call());
    } else {
      call();
      return true;
    }
  };
  event last = event::flight;
  constexpr bool watches = Reduce && watches_cycles_v<Real>;
  [[maybe_unused]] std::conditional_t<watches, cycle_watch<Real>, no_cycle_watch> watch{};
  // The last step is always taken: it gives the orbit's last event.
  [[maybe_unused]] std::int64_t last_passable = std::min(quiet, steps - 1);
  for (std::int64_t n = 1; n <= steps; ++n) {
    if constexpr (watches) {
      if (n <= last_passable && !pass_repeated_cycles(watch, last_passable, n, periods, x)) last_passable = 0;
    }
    step_result<Real> r = map(x);
    last = r.what;
    if (r.what == event::rest || r.what == event::escape || r.what == event::undecided) {
      if constexpr (sees_reduced_steps) {
        if (n > quiet) observer(reduced_step<Real>{n, periods, x, r});
      }
      return {absolute(x), n - 1, last, r.reason};
    }
    auto advance = [&] {
      x = r.state;
      if constexpr (Reduce) {
        const Real whole = floor_of(x.tau);
        periods += whole;
        x.tau -= whole;
        r.state = absolute(x);
      }
    };
    bool more = true;
    if constexpr (sees_reduced_steps) {
      const reduced_step<Real> step{n, periods, x, r};
      advance();
      if (n > quiet) more = goes_on([&] { return observer(step); });
    } else {
      advance();
      if (n > quiet) more = goes_on([&] { return observer(n, r); });
    }
    if (r.what == event::stuck || !more) return {r.state, n, last};  // stuck: the pure map's limit for good
  }
  return {absolute(x), steps, last};
}

}  // namespace detail

// Iterates `steps` times, calling observer(n, result) after step n = 1, 2, ...
// An observer returning bool can end the orbit early by returning false.
// Rest, escape and undecided events return the state unchanged (a rest is a fixed point of
// the map, an escape has no resolvable image, an undecided step none proven), so the orbit ends there; a stuck
// event (accumulation.hpp) ends it at the limit it reports.
template <real_number Real, class Map, class Observer>
requires discrete_map<Map, Real> orbit_end<Real> iterate(const Map& map, const impact_state<Real>& x,
                                                         std::int64_t steps, Observer&& observer) {
  return detail::run_orbit<false, Real>(map, x, steps, observer);
}

template <real_number Real, class Map>
requires discrete_map<Map, Real> orbit_end<Real> iterate(const Map& map, const impact_state<Real>& x,
                                                         std::int64_t steps) {
  return iterate(map, x, steps, [](std::int64_t, const step_result<Real>&) {});
}

// The same, using that the maps are 1-periodic in the phase: P(tau + 1, w) = P(tau, w) + (1, 0).
// The map is applied to the reduced phase tau - floor(tau) (exact) and the whole
// periods are counted apart, so the phase keeps full resolution however long the
// orbit (an absolute phase near 10^4 keeps only 12 digits after the point) and an
// orbit from (tau_D + n, 0) is the same for every n, as in the exact dynamics. The
// observer and the result see absolute phases, periods + reduced phase.
template <real_number Real, class Map, class Observer>
requires discrete_map<Map, Real> orbit_end<Real> iterate_periodic(const Map& map, const impact_state<Real>& start,
                                                                  std::int64_t steps, Observer&& observer) {
  return detail::run_orbit<true, Real>(map, start, steps, observer);
}

// The same orbit with steps 1 .. quiet hidden from the observer, which sees steps quiet + 1 ..
// steps (numbered so). Where the reduced orbit returns exactly to an earlier state among the
// hidden steps, whole cycles of them are passed over uncomputed (cycle_watch.hpp): the observed
// steps and the end are the same to the last bit, at the cost of an orbit's transient only until
// it has settled.
template <real_number Real, class Map, class Observer>
requires discrete_map<Map, Real> orbit_end<Real> iterate_periodic_after(const Map& map, const impact_state<Real>& start,
                                                                        std::int64_t quiet, std::int64_t steps,
                                                                        Observer&& observer) {
  return detail::run_orbit<true, Real>(map, start, steps, observer, quiet);
}

// P^k(x) for k >= 0 and P^-k(x) for k < 0.
template <real_number Real>
impact_state<Real> power(const impact_map<Real>& map, const impact_state<Real>& x, std::int64_t k) {
  if (k >= 0) return iterate(forward_map<Real>{map}, x, k).state;
  return iterate(backward_map<Real>{map}, x, -k).state;
}

}  // namespace chatter
