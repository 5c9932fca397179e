#pragma once
// The exact continuous motion behind an impact sequence: the gap xi, the relative
// velocity w, the table and the ball at any time, through flights, chattering
// tails and phases of persistent contact (dimensionless: time in periods, xi and
// heights in units of 2 pi^2 g / Omega^2, velocities in pi g / Omega).
//
// simulate_events runs the event-driven motion from a state (xi0, w0) at t = t0 that
// need not be an impact: it lands first (the first root of xi0 + flight), then
// iterates P under an accumulation policy.
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "chatter/accumulation.hpp"
#include "chatter/error.hpp"
#include "chatter/impact_map.hpp"
#include "chatter/iterate.hpp"
#include "chatter/model/departure.hpp"
#include "chatter/model/flight.hpp"
#include "chatter/roots/first_landing.hpp"

namespace chatter {

// The table's position -(kappa / 2 pi^2) sin 2 pi t, in the units of the gap.
template <real_number Real>
Real table_position(const Real& kappa, const Real& t) {
  using std::sin;
  return -kappa / (2 * pi<Real>() * pi<Real>()) * sin(two_pi<Real>() * t);
}

template <real_number Real>
struct motion_sample {
  Real t;
  Real gap;       // xi >= 0
  Real velocity;  // relative velocity w
  Real table;     // table position -(kappa / 2 pi^2) sin 2 pi t
  Real ball;      // gap + table
};

// One piece of the motion: a flight from (t0, gap0, w0), or contact (xi = w = 0).
template <real_number Real>
struct motion_segment {
  Real t0;
  Real t1;
  bool contact;
  Real gap0;
  Real w0;
};

template <real_number Real>
class motion {
 public:
  // The motion keeps every segment to sample it afterwards; a run with more than max_segments
  // (about 40 bytes each in double) is refused as it reaches them, before it exhausts the memory
  // (a long t_end in chattering: some 80 segments a period).
  static constexpr std::size_t default_max_segments = std::size_t(1) << 24;
  explicit motion(const parameters<Real>& p, std::size_t max_segments = default_max_segments)
      : p_(p), k_(p.kappa()), max_segments_(max_segments) {}

  const std::vector<motion_segment<Real>>& segments() const { return segments_; }
  void add(const motion_segment<Real>& s) {
    if (!(s.t1 > s.t0)) return;
    if (segments_.size() >= max_segments_) {
      throw error("simulate: the motion has more than " + std::to_string(max_segments_) +
                  " segments before t_end, all kept to sample it: a shorter t_end, or the map's orbit, which "
                  "keeps no steps");
    }
    segments_.push_back(s);
  }
  // The time up to which the motion is known.
  Real end() const { return segments_.empty() ? Real(0) : segments_.back().t1; }

  // The state at time t inside segment s.
  motion_sample<Real> at(const motion_segment<Real>& s, const Real& t) const {
    motion_sample<Real> out{t, Real(0), Real(0), Real(0), Real(0)};
    out.table = table_position(k_.kappa, t);
    if (!s.contact) {
      const Real dt = t - s.t0;
      if (dt > Real(0)) {
        Real sn;
        Real cs;
        sin_cos(k_.two_pi * s.t0, sn, cs);
        const flight_point<Real> f = flight<Real>(k_, s.w0, sn, cs, s.gap0).at(dt);
        out.gap = f.gap > Real(0) ? f.gap : Real(0);  // rounding at the landing
        out.velocity = f.velocity;
      } else {
        out.gap = s.gap0;
        out.velocity = s.w0;
      }
    }
    out.ball = out.gap + out.table;
    return out;
  }

  // The time at which the motion starts.
  Real start() const { return segments_.empty() ? Real(0) : segments_.front().t0; }

  // n + 1 samples evenly spaced on [start(), min(until, end())] (n >= 1).
  std::vector<motion_sample<Real>> sample(std::int64_t n, const Real& until) const {
    std::vector<motion_sample<Real>> out;
    if (segments_.empty() || n < 1) return out;
    out.reserve(static_cast<std::size_t>(n + 1));
    std::size_t i = 0;
    const Real t0 = start();
    const Real t_end = until < end() ? until : end();
    for (std::int64_t j = 0; j <= n; ++j) {
      const Real t = t0 + (t_end - t0) * Real(j) / Real(n);
      while (i + 1 < segments_.size() && segments_[i].t1 < t) ++i;
      out.push_back(at(segments_[i], t));
    }
    return out;
  }

 private:
  parameters<Real> p_;
  flight_constants<Real> k_;
  std::size_t max_segments_;
  std::vector<motion_segment<Real>> segments_;
};

// What simulate_events saw: each step of P (from the first impact on) goes to the
// observer, with the state it started from.
template <real_number Real>
struct simulation_counts {
  std::int64_t impacts = 0;
  std::int64_t accumulations = 0;
  std::int64_t contact_phases = 0;  // rests after an accumulation or from a resting state
  event last = event::flight;
};

// The first landing from a state (gap0 > 0, w0) at time t that is not an impact.
template <real_number Real>
landing<Real> first_landing_from_gap(const impact_map<Real>& map, const Real& t, const Real& gap0, const Real& w0) {
  const flight_constants<Real> k(map.params().kappa());
  const Real phi = reduce_phase(t);
  const phase_set set = classify(map.phases(), phi, tolerance<Real>::phase_snap(t));
  const departure<Real> d = depart(map.phases(), phi, set, direction::forward);
  const flight<Real> f(k, w0, d.sin_phase, d.cos_phase, gap0);
  return first_landing(f, d.pieces, map.tol());
}

template <real_number Real, class Observer>
simulation_counts<Real> simulate_events(motion<Real>& m, const zeno_map<Real>& z, const Real& t0, const Real& gap0,
                                        const Real& w0, const Real& t_end, Observer&& observer) {
  const impact_map<Real>& map = z.map();
  const Real zero(0);
  simulation_counts<Real> counts;
  impact_state<Real> x{t0, w0};
  if (gap0 > zero) {
    const landing<Real> l = first_landing_from_gap(map, t0, gap0, w0);
    m.add({t0, t0 + l.s, false, gap0, w0});
    x = {t0 + l.s, l.grazing ? zero : Real(-map.params().r() * l.velocity)};
    if (!(x.tau <= t_end)) return counts;  // the first landing is after the end: a flight only
    ++counts.impacts;
    observer(impact_state<Real>{t0, w0}, step_result<Real>{x, l.grazing ? event::grazing : event::flight, l.s, 0});
  } else if (w0 < zero) {
    x = {t0, Real(-map.params().r() * w0)};  // an impact at t0
    ++counts.impacts;
  }
  if (!(x.tau < t_end)) return counts;
  // The orbit on the reduced phase (iterate_periodic): every lift-off from (tau_D, 0) starts the
  // same flight. The segments' times are formed in the map's frame, periods + phase.
  iterate_periodic<Real>(z, x, std::numeric_limits<std::int64_t>::max(), [&](const reduced_step<Real>& step) {
    step_result<Real> s = step.result;
    const Real start = step.absolute(step.from.tau);
    const Real end = step.absolute(s.state.tau);
    switch (s.what) {
      case event::flight:
      case event::grazing:
        m.add({start, end, false, zero, step.from.w});
        break;
      case event::stick: {
        const Real lift = step.absolute(s.state.tau - s.flight_time);
        m.add({start, lift, true, zero, zero});
        m.add({lift, end, false, zero, zero});
        break;
      }
      case event::accumulation:
      case event::stuck:
        m.add({start, end, true, zero, zero});  // the chattering tail: xi ~ w^2
        break;
      case event::rest:
        m.add({start, t_end, true, zero, zero});
        break;
      case event::escape:
      case event::undecided:  // enclosures only; the motion in time runs on floating point
        break;
    }
    // A step that ends after t_end is motion up to t_end (its segments above), not an event of the run.
    const bool open_ended = s.what == event::rest || s.what == event::escape || s.what == event::undecided;
    if (!open_ended && !(end <= t_end)) {
      if (s.what == event::stick) ++counts.contact_phases;  // it began inside the run
      return false;
    }
    counts.impacts += s.what == event::flight || s.what == event::grazing || s.what == event::stick;
    counts.contact_phases += s.what == event::stick || s.what == event::rest;
    counts.accumulations += s.what == event::accumulation || s.what == event::stuck;
    counts.last = s.what;
    s.state.tau = end;
    observer(impact_state<Real>{start, step.from.w}, s);
    return end < t_end;
  });
  return counts;
}

}  // namespace chatter
