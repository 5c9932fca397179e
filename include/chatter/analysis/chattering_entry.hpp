#pragma once
// How many impacts an orbit makes before it enters the invariant chattering region: 0 for a
// state in the ICR, j for a state in P^-j(ICR) but in no earlier pre-image (Fig. 11). The
// return number R of the detachment trajectory is this index of its first impact P(tau_D, 0).
//
// One pass, no re-runs: follow the caller's dynamics from x to its first accumulation point
// tau_inf. Every state x_j before it has that accumulation ahead, so x_j is in the ICR iff its
// next detachment instant is >= tau_inf (chattering_region.hpp); next detachment is
// non-decreasing along the orbit, so the entry is the first state after the last detachment
// instant before tau_inf. "Not within max_index" is exact as well: once the first state of the
// current block of states (those sharing a next detachment instant) has index > max_index,
// none before it was in the ICR.
//
// The dynamics (a zeno_dynamics, iterate.hpp) must reach accumulation points: policy resolve
// (the orbit rests there, event accumulation) or stall (it ends there, event stuck). Both sum
// the same tail, so they give the same entry, index and tau_inf; only the last event differs.
// Underflow is refused: it has no accumulation point, only the impact where w underflows.
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "chatter/accumulation.hpp"
#include "chatter/error.hpp"
#include "chatter/iterate.hpp"
#include "chatter/model/phase.hpp"
#include "chatter/roots/tolerance.hpp"
#include "chatter/sweep/parallel.hpp"

namespace chatter {

// A state resting on the table at phase 1/2 (c = 1 > 0, sticking) before the detachment instant
// tau_D of its period: the stick rule lifts it off at tau_D exactly, so its image is P(tau_D, 0)
// without a computed phase being snapped to tau_D (which an enclosure never is).
template <real_number Real>
impact_state<Real> resting_before_detachment() {
  return {Real(1) / 2, Real(0)};
}

// The smallest detachment instant tau_D + k > tau; within the phase snap of one counts as at it.
template <real_number Real>
Real next_detachment(const phase_geometry<Real>& g, const Real& tau) {
  using std::floor;
  return g.tau_d + floor(tau - g.tau_d + tolerance<Real>::phase_snap(tau)) + 1;
}

// Its k, as an integer (orbits that count periods compare these exactly).
template <real_number Real>
std::int64_t next_detachment_index(const phase_geometry<Real>& g, const Real& tau) {
  using std::floor;
  return static_cast<std::int64_t>(floor(tau - g.tau_d + tolerance<Real>::phase_snap(tau))) + 1;
}

// The smallest detachment instant tau_D + k >= tau (within the phase snap): where a ball
// that came to rest at tau lifts off again.
template <real_number Real>
Real detachment_at_or_after(const phase_geometry<Real>& g, const Real& tau) {
  using std::ceil;
  return g.tau_d + ceil(tau - g.tau_d - tolerance<Real>::phase_snap(tau));
}

// The rule of every analysis decided at accumulation points (entry, region, return number).
inline constexpr const char* accumulation_point_rule =
    "needs accumulation points: zeno policy resolve or stall, not underflow";

// Throws chatter::error, naming the analysis and the rule, for a policy without accumulation points.
inline void require_accumulation_points(zeno_policy policy, std::string_view analysis) {
  if (policy == zeno_policy::underflow) {
    throw error(std::string(analysis) + ": " + accumulation_point_rule);
  }
}

enum class entry_status {
  entered,     // the orbit enters the ICR at index <= max_index
  not_within,  // it does not enter by max_index
  undecided,   // stopped first: escape, the safety cap, or the caller's observer
};

constexpr std::string_view to_string(entry_status s) {
  switch (s) {
    case entry_status::entered:
      return "entered";
    case entry_status::not_within:
      return "not-within";
    case entry_status::undecided:
      return "undecided";
  }
  return "?";
}

template <real_number Real>
struct chattering_entry_result {
  entry_status status = entry_status::undecided;
  std::int64_t index = -1;          // entered: impacts from x before the first state in the ICR
  Real tau_inf{};                   // the first accumulation point, if reached (undecided: its tail ran past tau_D)
  std::int64_t impacts = 0;         // explicit impacts computed
  impact_state<Real> last_state{};  // the last state reached (x itself before any impact)
  event last = event::flight;       // the event of the last step taken
  const char* reason = nullptr;     // an undecided step (enclosures): the decision not settled
};

// The entry as one integer, as grids and tables store it: the index when entered, else one of these.
inline constexpr int entry_code_not_within = -1;
inline constexpr int entry_code_undecided = -2;

template <real_number Real>
int entry_code(const chattering_entry_result<Real>& e) {
  switch (e.status) {
    case entry_status::entered:
      return static_cast<int>(e.index);
    case entry_status::not_within:
      return entry_code_not_within;
    case entry_status::undecided:
      break;
  }
  return entry_code_undecided;
}

// Impacts allowed past max_index before giving up: one chattering episode takes about
// (bits / 2) ln 2 / (-ln r) explicit impacts before its tail is summed, a few thousand at
// most even for MPFR with hundreds of digits at r = 0.95.
inline constexpr std::int64_t entry_safety_impacts = 1000000;

// The entry of x under `dynamics` (see the top of the file). on_impact(n, x_n) -> bool sees
// every explicit impact and may stop the orbit (undecided).
template <class Dynamics, class OnImpact, real_number Real = map_real_t<Dynamics>>
requires zeno_dynamics<Dynamics, Real> chattering_entry_result<Real> chattering_entry(const Dynamics& dynamics,
                                                                                      const impact_state<Real>& x,
                                                                                      std::int64_t max_index,
                                                                                      OnImpact&& on_impact) {
  require_accumulation_points(dynamics.policy(), "chattering entry");
  if (!dynamics.phases().lifts_off) throw error("chattering entry: needs kappa > 1 (a detachment phase)");
  if (max_index < 0) throw error("chattering entry: the largest index must be >= 0");
  const phase_geometry<Real>& g = dynamics.phases();
  chattering_entry_result<Real> out;
  out.last_state = x;
  std::int64_t block = next_detachment_index(g, x.tau);  // next detachment of the latest state
  std::int64_t first_of_block = 0;
  const orbit_end<Real> end = iterate_periodic<Real>(
      dynamics, x, max_index + 1 + entry_safety_impacts, [&](std::int64_t n, const step_result<Real>& s) {
        out.last = s.what;
        if (s.what == event::accumulation || s.what == event::stuck || s.what == event::stick) {
          // A stick is a rest from a state with w = 0 (a grazing landing, or x itself).
          out.tau_inf = s.what == event::stick ? out.last_state.tau : s.state.tau;
          if (out.tau_inf > g.tau_d + Real(block)) return false;  // a tail past tau_D: undecided
          out.index = first_of_block;
          out.status = first_of_block <= max_index ? entry_status::entered : entry_status::not_within;
          return false;
        }
        out.impacts = n;
        out.last_state = s.state;
        const std::int64_t k = next_detachment_index(g, s.state.tau);
        if (k != block) {
          block = k;
          first_of_block = n;
        }
        if (first_of_block > max_index) {
          out.status = entry_status::not_within;
          return false;
        }
        return static_cast<bool>(on_impact(n, s.state));
      });
  if (end.last == event::escape || end.last == event::undecided) out.last = end.last;
  out.reason = end.reason;
  return out;
}

template <class Dynamics, real_number Real = map_real_t<Dynamics>>
requires zeno_dynamics<Dynamics, Real> chattering_entry_result<Real> chattering_entry(const Dynamics& dynamics,
                                                                                      const impact_state<Real>& x,
                                                                                      std::int64_t max_index) {
  return chattering_entry(dynamics, x, max_index, [](std::int64_t, const impact_state<Real>&) { return true; });
}

// The entry code (entry_code) on a grid of states: nx phases from phase_lo (cell centres, one
// period wide at most) times ny velocities in (0, w_max]. Row-major from the lowest w;
// bit-identical for any threads. The workers share `dynamics`, whose steps must be safe to
// take concurrently (zeno_map's are: they are const and keep no state).
template <class Dynamics, real_number Real = map_real_t<Dynamics>>
requires zeno_dynamics<Dynamics, Real> std::vector<int> entry_index_grid(
    const Dynamics& dynamics, double phase_lo, double phase_hi, double w_max, int nx, int ny, int max_index,
    unsigned threads, const std::function<void(std::int64_t rows_done, std::int64_t rows)>& progress = {}) {
  require_accumulation_points(dynamics.policy(), "entry index grid");
  if (nx < 1 || ny < 1) throw error("entry index grid: at least one cell each way");
  if (!(phase_hi > phase_lo && phase_hi - phase_lo <= 1 && w_max > 0)) {
    throw error("entry index grid: phases must span (0, 1] periods and w_max must be > 0");
  }
  std::vector<int> out(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), entry_code_undecided);
  parallel_for(
      ny, threads,
      [&](std::int64_t j) {
        for (int i = 0; i < nx; ++i) {
          const impact_state<Real> x{Real(phase_lo + (phase_hi - phase_lo) * (i + 0.5) / nx),
                                     Real(w_max * (static_cast<double>(j) + 0.5) / ny)};
          const chattering_entry_result<Real> e = chattering_entry(dynamics, x, max_index);
          out[static_cast<std::size_t>(j) * nx + i] = entry_code(e);
        }
      },
      [&](std::int64_t done) {
        if (progress) progress(done, ny);
      });
  return out;
}

}  // namespace chatter
