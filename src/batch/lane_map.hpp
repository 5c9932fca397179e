#pragma once
// P under an accumulation policy, and P^-1, in double, on lane_count independent states at once:
// the same arithmetic as zeno_map<double> and impact_map<double>::backward (accumulation.hpp,
// impact_map.hpp, model/departure.hpp, model/flight.hpp, roots/first_landing.hpp,
// roots/bracketed_newton.hpp), written on lanes in the same order, so that every lane it completes
// carries the scalar map's bits. The common path is here: an impact from a lift-off or sticking
// phase with w > 0, forward too shallow for the chattering tail, whose flight
// walks concave pieces and convex ones that start upwards or dip below zero (jumping over those
// the far bound clears), and lands in a Halley search. A lane that meets anything else (a stick or
// a rest, a state near a detachment or attachment phase, the tail of an accumulation, a walk of
// more than 64 pieces, a gap minimum to search, a value the scalar code treats apart) is marked
// `fallback`: the caller takes that step with the scalar map. tests/batch/lane_orbits_test.cpp
// holds the lanes to the scalar map's bits.
#include <cstdint>

#include "chatter/sin_cos_pi.hpp"
#include "lanes.hpp"

namespace chatter::detail::CHATTER_LANES_TARGET {

// sin(pi x) and cos(pi x) on lanes, as sin_cos_pi(double) (sin_cos_pi.hpp). Lanes with
// |x| >= 2^50 (or not finite) are added to `outside`, and their results are meaningless.
inline void sin_cos_pi(const lane_double& x, lane_double& s, lane_double& c, lane_mask& outside) {
  const lane_double round_to_half = splat(0x1.8p51);
  const lane_mask inside = abs(x) < splat(0x1p50);
  outside |= ~inside;
  const lane_double y = select(inside, x, splat(0.0));
  const lane_double half_turns = (y + round_to_half) - round_to_half;
  const lane_double r = y - half_turns;
  lane_double sr;
  lane_double cr;
  chatter::detail::sin_cos_pi_kernel(r, sr, cr);
  const lane_int quadrant = whole_to_int(2 * half_turns);  // its two low bits (|n| <= 2^51)
  const lane_mask swap = has_bit(quadrant, 1);
  const lane_double sin_sign = select(has_bit(quadrant, 2), splat(-1.0), splat(1.0));
  const lane_double cos_sign = select(has_bit(plus(quadrant, 1), 2), splat(-1.0), splat(1.0));
  s = sin_sign * select(swap, cr, sr);
  c = cos_sign * select(swap, sr, cr);
}

// The model's constants in registers.
struct model_lanes {
  const lane_model& model;
  lane_double kappa, r;
  lane_double kappa_over_pi, kappa_over_two_pi_sq, sqrt_kappa_over_pi, taylor_step_limit, cancellation_floor;
  lane_double taylor_factors[5];
  lane_mask lifts_off;
  lane_double tau_d, tau_a, lift_off_length, sticking_length, sin_boundary, cos_detachment;
  lane_double resolvable;
  lane_mask uses_tail;
  lane_mask backward;
};

inline model_lanes load(const lane_model& m) {
  return {m,
          load(m.kappa),
          load(m.r),
          load(m.kappa_over_pi),
          load(m.kappa_over_two_pi_sq),
          load(m.sqrt_kappa_over_pi),
          load(m.taylor_step_limit),
          load(m.cancellation_floor),
          {load(m.taylor_factors[0]), load(m.taylor_factors[1]), load(m.taylor_factors[2]), load(m.taylor_factors[3]),
           load(m.taylor_factors[4])},
          load(m.lifts_off),
          load(m.tau_d),
          load(m.tau_a),
          load(m.lift_off_length),
          load(m.sticking_length),
          load(m.sin_boundary),
          load(m.cos_detachment),
          load(m.resolvable),
          load(m.uses_tail),
          load(m.backward)};
}

// Per lane: the next state, the flight time and the evaluations, as step_result<double> has
// them, for the lanes not in `fallback` (whose step the caller takes with the scalar map).
struct lane_step {
  lane_double tau, w, flight_time;
  lane_int evaluations;
  lane_mask fallback;
};

namespace lanes {

// pi and 2 pi rounded to double, as chatter::pi<double>() and two_pi<double>() (lane_support.cpp
// checks them): literals, so that this unit initialises nothing at start-up.
inline constexpr double pi_d = 0x1.921fb54442d18p+1;
inline constexpr double two_pi_d = 0x1.921fb54442d18p+2;

struct lane_point {
  lane_double s, gap_rate, gap, velocity, acceleration, jerk;
};

using CHATTER_LANES_TARGET::select;
inline lane_point select(const lane_mask& m, const lane_point& yes, const lane_point& no) {
  return {select(m, yes.s, no.s),
          select(m, yes.gap_rate, no.gap_rate),
          select(m, yes.gap, no.gap),
          select(m, yes.velocity, no.velocity),
          select(m, yes.acceleration, no.acceleration),
          select(m, yes.jerk, no.jerk)};
}

// flight<double> from an impact (gap 0), one lane each.
struct lane_flight {
  const model_lanes& k;
  lane_double v, sin0, cos0, c0;
  lane_mask& fallback;

  lane_point complete(const lane_double& s, const lane_double& gap, const lane_double& rate, const lane_double& sin_y,
                      const lane_double& versine) const {
    lane_point p;
    p.s = s;
    p.gap_rate = rate;
    p.gap = gap;
    const lane_double forcing_velocity = k.kappa_over_pi * (sin0 * sin_y + cos0 * versine);
    p.velocity = v - 2 * s - forcing_velocity;
    p.acceleration = -2 * (1.0 + k.kappa * (sin0 * (1.0 - versine) + cos0 * sin_y));
    p.jerk = -2 * two_pi_d * k.kappa * (cos0 * (1.0 - versine) - sin0 * sin_y);
    return p;
  }

  lane_point evaluate(const lane_double& s, const lane_double& sin_y, const lane_double& versine) const {
    const lane_double y = two_pi_d * s;
    const lane_double forcing = k.kappa_over_two_pi_sq * (cos0 * (sin_y - y) - sin0 * versine);
    const lane_double rise = s * (v - s) + forcing;
    return complete(s, 0.0 + rise, rise / s, sin_y, versine);
  }

  // flight::at on the lanes in `want` (the others compute on s = 1 and are ignored).
  lane_point at(lane_double s, const lane_mask& want) const {
    s = select(want, s, splat(1.0));
    lane_double sp;
    lane_double cp;
    sin_cos_pi(s, sp, cp, fallback);
    const lane_double y = two_pi_d * s;
    const lane_double sin_y = 2 * sp * cp;
    const lane_double versine = 2 * sp * sp;
    const lane_mask direct = abs(y) >= 0.5;
    // evaluate()'s gap and rate where 2 pi s >= 1/2, the series' below; the rest is complete()'s.
    const lane_double far_forcing = k.kappa_over_two_pi_sq * (cos0 * (sin_y - y) - sin0 * versine);
    const lane_double rise = s * (v - s) + far_forcing;
    if (!any(want & ~direct)) return complete(s, 0.0 + rise, rise / s, sin_y, versine);
    // The series of (sin y - y) / y from the first coefficient the later ones leave unchanged.
    const int terms = k.model.series_terms;
    const lane_double y2 = y * y;
    lane_mask cut = splat_mask(true);
    lane_int top = splat_int(terms - 1);
    for (int t = terms - 1; t > 0; --t) {
      cut &= y2 < k.model.series_exact_below[t - 1];
      top = minus_one(top, cut);
    }
    lane_double sum = splat(k.model.series_c[terms - 1]);
    for (int j = terms - 2; j >= 0; --j) {
      const double cj = k.model.series_c[j];
      sum = select(greater(top, j), cj + y2 * sum, splat(cj));
    }
    const lane_double sin_defect = y2 * sum;
    fallback |= want & ~direct & (abs(v) + s * s < k.cancellation_floor * s);  // flight::near_zero_of_c
    const lane_double versine_over_s = 2 * sp * (sp / s);
    const lane_double forcing = k.kappa_over_two_pi_sq * (cos0 * two_pi_d * sin_defect - sin0 * versine_over_s);
    const lane_double rate = v - s + forcing;
    if (!any(want & direct)) return complete(s, 0.0 + rate * s, rate, sin_y, versine);
    return complete(s, select(direct, 0.0 + rise, 0.0 + rate * s), select(direct, rise / s, rate), sin_y, versine);
  }

  lane_point at_known_phase(const lane_double& s, const lane_double& sin_end, const lane_double& cos_end,
                            const lane_mask& want) const {
    const lane_mask series = want & (two_pi_d * s < 1.0);
    const lane_double sin_y = sin_end * cos0 - cos_end * sin0;
    const lane_double versine = 1.0 - (cos_end * cos0 + sin_end * sin0);
    lane_point p = evaluate(s, sin_y, versine);
    if (any(series)) {
      const lane_point q = at(s, series);
      p.gap_rate = select(series, q.gap_rate, p.gap_rate);
      p.gap = select(series, q.gap, p.gap);
      p.velocity = select(series, q.velocity, p.velocity);
    }
    return p;
  }

  // flight::near and flight::velocity_after.
  struct turned_forcing {
    lane_double kappa_cos, rise, turn;
  };
  turned_forcing turned(const lane_point& p, const lane_double& d) const {
    lane_double sin_d;
    lane_double cos_d;
    sin_cos_pi(2 * d, sin_d, cos_d, fallback);  // the same bits as sin_cos_pi_small for |d| <= 1/8
    const lane_double versine_d = 1.0 - cos_d;
    const lane_double kappa_sin = -(p.acceleration / 2 + 1.0);
    const lane_double kappa_cos = -p.jerk / (2 * two_pi_d);
    return {kappa_cos, kappa_cos * sin_d - kappa_sin * versine_d, -kappa_cos * versine_d - kappa_sin * sin_d};
  }
  lane_double four_pi_sq() const { return splat(4 * pi_d * pi_d); }

  // On the lanes in `want` (the others' results are meaningless).
  lane_point near(const lane_point& p, const lane_double& d, const lane_mask& want) const {
    const lane_mask taylor = abs(d) < k.taylor_step_limit;
    lane_point q{p.s + d, splat(0.0), splat(0.0), splat(0.0), splat(0.0), splat(0.0)};
    if (any(want & taylor)) {
      const lane_double fps = four_pi_sq();
      const lane_double fourth = -fps * (p.acceleration + 2);
      const lane_double fifth = -fps * p.jerk;
      const lane_double sixth = -fps * fourth;
      q.gap = p.gap +
              d * (p.velocity + d * (p.acceleration / 2 + d * (p.jerk / 6 + d * (fourth / 24 + d * (fifth / 120)))));
      q.velocity = taylor_velocity(p, d, fourth, fifth);
      q.acceleration = p.acceleration + d * (p.jerk + d * (fourth / 2 + d * (fifth / 6)));
      q.jerk = p.jerk + d * (fourth + d * (fifth / 2 + d * (sixth / 6)));
    }
    if (any(want & ~taylor)) {
      const turned_forcing t = turned(p, d);
      q.gap = select(taylor, q.gap, p.gap + d * (p.velocity - t.kappa_cos / pi_d - d) + t.rise / (pi_d * two_pi_d));
      q.velocity = select(taylor, q.velocity, p.velocity - 2 * d + t.turn / pi_d);
      q.acceleration = select(taylor, q.acceleration, p.acceleration - 2 * t.rise);
      q.jerk = select(taylor, q.jerk, p.jerk - 2 * two_pi_d * t.turn);
    }
    q.gap_rate = (q.gap - 0.0) / q.s;
    return q;
  }

  lane_double taylor_velocity(const lane_point& p, const lane_double& d, const lane_double& fourth,
                              const lane_double& fifth) const {
    return p.velocity + d * (p.acceleration + d * (p.jerk / 2 + d * (fourth / 6 + d * (fifth / 24))));
  }

  lane_double velocity_after(const lane_point& p, const lane_double& d, const lane_mask& want) const {
    const lane_mask taylor = abs(d) < k.taylor_step_limit;
    lane_double velocity = splat(0.0);
    if (any(want & taylor)) {
      const lane_double fps = four_pi_sq();
      velocity = taylor_velocity(p, d, -fps * (p.acceleration + 2), -fps * p.jerk);
    }
    if (any(want & ~taylor)) velocity = select(taylor, velocity, p.velocity - 2 * d + turned(p, d).turn / pi_d);
    return velocity;
  }

  lane_double duration_bound() const { return v + k.kappa_over_pi + k.sqrt_kappa_over_pi; }

  lane_double gap_scale(const lane_double& s) const {
    return abs(v) * s + s * s + k.kappa_over_two_pi_sq * (2 + two_pi_d * s);
  }

  // flight::short_flight_estimate (0 where there is none).
  lane_double short_flight_estimate(const lane_mask& want) const {
    const lane_double* f = k.taylor_factors;
    lane_mask going = want & (c0 > 0.0) & (v > 0.0);
    lane_mask none = ~going;
    const lane_double d2_plus_2 = 2 - 2 * c0;
    const lane_double d3 = -2 * two_pi_d * k.kappa * cos0;
    const lane_double g0 = v;
    const lane_double g1 = -c0;
    const lane_double g2 = f[0] * d3;
    const lane_double g3 = f[1] * d2_plus_2;
    const lane_double g4 = f[2] * d3;
    const lane_double g5 = f[3] * d2_plus_2;
    const lane_double g6 = f[4] * d3;
    lane_double s = g0 / c0;
    for (int i = 0; i < 4 && any(going); ++i) {
      const lane_double g = g0 + s * (g1 + s * (g2 + s * (g3 + s * (g4 + s * (g5 + s * g6)))));
      const lane_double dg = g1 + s * (2 * g2 + s * (3 * g3 + s * (4 * g4 + s * (5 * g5 + s * 6 * g6))));
      const lane_mask no_slope = going & ~(dg < 0.0);
      const lane_double step = g / dg;
      const lane_double next = s - step;
      const lane_mask away = going & ~no_slope & ~((next > s / 2) & (next < 2 * s));
      none |= no_slope | away;
      going &= ~(no_slope | away);
      s = select(going, next, s);
      going &= ~(abs(step) * 1048576 < s);
    }
    return select(none, splat(0.0), s);
  }
};

// bracketed_newton with landing_evaluations, on the lanes in `active`. Per lane: the search
// from `guess` in (lo, hi), from_start as solve_landing's, and the landing (root, velocity,
// full evaluations) where it converged. Lanes whose search ends otherwise, or meets a case the
// scalar solver treats apart (subnormal slopes), are added to `failed`.
struct lane_landing {
  lane_double s, velocity, bracket_hi;
  lane_int full;  // full evaluations
};

inline lane_landing landing_search(const lane_flight& f, lane_mask active, lane_double lo, lane_double hi,
                                   lane_double x, const lane_mask& from_start, lane_mask& failed) {
  constexpr double rel = 0x1p-50;  // tolerance<double>(): 53 - 3 bits
  auto bisect = [](const lane_double& a, const lane_double& b) {
    const lane_mask geometric = (a > 0.0) & (b > 4 * a);
    const lane_double safe_a = select(geometric, a, splat(1.0));
    const lane_double safe_b = select(geometric, b, splat(1.0));
    return select(geometric, sqrt(safe_a) * sqrt(safe_b), (a + b) / 2);
  };
  x = select(~((x > lo) & (x < hi)), bisect(lo, hi), x);
  lane_double previous_step = 2 * (hi - lo);
  lane_double root = x;
  lane_point full_one{};
  lane_point last{};
  lane_int full = splat_int(0);
  lane_mask converged = splat_mask(false);
  const int budget = 4 * 50 + 64;
  for (int evaluation = 0; any(active); ++evaluation) {
    if (evaluation == budget) {
      failed |= active;
      break;
    }
    // landing_evaluations::operator()
    const lane_double d = x - full_one.s;
    const lane_double end = select(d < 0.0, full_one.s + d, full_one.s);
    const lane_mask carried = (two_pi_d * end >= 0.5) & (abs(d) <= 0.125);
    const lane_mask fresh = active & ~carried;
    if (any(active & carried))
      last = select(active, f.near(full_one, d, active & carried), last);  // a converged lane keeps its last evaluation
    if (any(fresh)) {
      const lane_point p = f.at(x, fresh);
      full_one = select(fresh, p, full_one);
      last = select(fresh, p, last);
      full = plus_one(full, fresh);
    }
    // landing_sample
    const lane_double fourth = -f.four_pi_sq() * (last.acceleration + 2);
    const lane_double inverse = 1.0 / x;
    const lane_mask finite_inverse = is_finite(inverse);
    const bool divides = any(active & ~finite_inverse);
    auto over_s = [&](const lane_double& v) {
      return divides ? select(finite_inverse, v * inverse, v / x) : v * inverse;
    };
    const lane_double slope = over_s(last.velocity - last.gap_rate);
    const lane_double curvature = over_s(last.acceleration - 2 * slope);
    const lane_double third = over_s(last.jerk - 3 * curvature);
    const lane_double value = select(from_start, last.gap_rate, last.gap);
    const lane_double derivative = select(from_start, slope, last.velocity);
    const lane_double second = select(from_start, curvature, last.acceleration);
    const lane_double third_d = select(from_start, third, last.jerk);
    const lane_double fourth_d = select(from_start, over_s(fourth - 4 * third), fourth);
    // bracketed_newton's step
    const lane_mask exact = active & (value == 0.0);
    root = select(exact, x, root);
    lo = select(exact, x, lo);
    hi = select(exact, x, hi);
    converged |= exact;
    active &= ~exact;
    const lane_mask positive = value > 0.0;
    lo = select(active & positive, x, lo);
    hi = select(active & ~positive, x, hi);
    const lane_double newton_sq = derivative * derivative;
    const lane_double halley = 2 * newton_sq - value * second;
    const lane_mask use_halley = (halley > 0.0) & (halley <= 4 * newton_sq);
    lane_double next = select(use_halley, x - 2 * value * derivative / halley, x - value / derivative);
    failed |= active & (newton_sq < 0x1p-1022);  // the scalar solver's subnormal branch
    lane_double step = abs(next - x);
    const lane_mask law = (second != 0.0) & (step <= abs(x) / 1024);
    const lane_double third_bound = abs(third_d) + abs(fourth_d) * step;
    const lane_double second_bound = abs(second) + third_bound * step;
    const lane_double c2 = second_bound / abs(2 * derivative);
    const lane_double left =
        select(use_halley, (c2 * c2 + third_bound / abs(6 * derivative)) * step * step * step, c2 * step * step);
    const lane_mask error_law_met = law & (4 * left <= rel * abs(next));
    const lane_mask done =
        active & is_finite(next) & ((step <= rel * abs(x)) | (error_law_met & (next >= lo) & (next <= hi)));
    root = select(done, next, root);
    converged |= done;
    active &= ~done;
    const lane_mask bisects = ~is_finite(next) | ~((next > lo) & (next < hi)) | ~(step <= previous_step / 2);
    if (any(active & bisects)) {
      next = select(bisects, bisect(lo, hi), next);
      step = select(bisects, abs(next - x), step);
    }
    previous_step = select(active, step, previous_step);
    root = select(active, next, root);
    const lane_mask stuck = active & ((hi - lo <= rel * abs(hi)) | (next == x));
    converged |= stuck;  // root_stop::bracketed and root_stop::resolution count as converged
    active &= ~stuck;
    x = select(active, next, x);
  }
  failed |= ~converged;
  return {root, f.velocity_after(last, root - last.s, converged), hi, full};
}

// hermite_guess (first_landing.hpp).
inline lane_double hermite_guess(const lane_double& a, const lane_double& gap_a, const lane_double& velocity_a,
                                 const lane_double& curvature_a, const lane_double& b, const lane_double& gap_b,
                                 const lane_double& velocity_b) {
  const lane_double curvature_b = splat(0.0);
  const lane_double h = b - a;
  const lane_double m0 = h * velocity_a;
  const lane_double m1 = h * velocity_b;
  const lane_double q0 = h * h * curvature_a;
  const lane_double q1 = h * h * curvature_b;
  const lane_double r0 = gap_b - gap_a - m0 - q0 / 2;
  const lane_double r1 = m1 - m0 - q0;
  const lane_double r2 = q1 - q0;
  const lane_double c2 = q0 / 2;
  const lane_double c3 = 10 * r0 - 4 * r1 + r2 / 2;
  const lane_double c4 = -15 * r0 + 7 * r1 - r2;
  const lane_double c5 = 6 * r0 - 3 * r1 + r2 / 2;
  const lane_double tangent = 1.0 - gap_b / m1;
  lane_double t = tangent;
  lane_mask going = splat_mask(true);
  for (int step = 0; step < 3; ++step) {
    const lane_double p = gap_a + t * (m0 + t * (c2 + t * (c3 + t * (c4 + t * c5))));
    const lane_double dp = m0 + t * (2 * c2 + t * (3 * c3 + t * (4 * c4 + t * 5 * c5)));
    going &= dp < 0.0;
    t = select(going, t - p / dp, t);
  }
  t = select((t > 0.0) & (t < 1.0), t, tangent);
  return a + t * h;
}

}  // namespace lanes

// One step on every lane in `live`: of zeno_map<double> on the forward lanes, of P^-1
// (impact_map::backward_step) on the backward ones, whose flight is the forward flight from the
// reflected phase (departure.hpp).
inline lane_step zeno_step(const lane_model& model, const lane_double& tau, const lane_double& w,
                           const lane_mask& live) {
  const model_lanes k = load(model);
  const lane_mask back = k.backward;
  using lanes::lane_flight;
  lane_step out{tau, w, splat(0.0), splat_int(0), ~live};
  lane_mask& fallback = out.fallback;
  // check_state, the tail's test (chattering_tail, forward) and resolves, on the flight's velocity.
  fallback |= ~is_finite(tau) | ~is_finite(w) | ~(w > 0.0);
  const lane_mask single = ~k.lifts_off;  // kappa <= 1: one concave piece, every phase in S
  const lane_double one_plus_kappa = 1.0 + k.kappa;
  const lane_double q_low = lanes::two_pi_d * k.kappa * w / (one_plus_kappa * one_plus_kappa);
  // Where the cheap bound does not refuse the tail, the scalar test decides (its sine is libm's).
  const lane_mask tail_candidates = ~fallback & ~back & k.uses_tail & (q_low * q_low < 0x1p-52);
  if (any(tail_candidates)) {
    for (int i = 0; i < lane_count; ++i) {
      if (tail_candidates.test(i) && takes_chattering_tail(*k.model.maps[i], impact_state<double>{tau[i], w[i]})) {
        fallback.set(i, true);
      }
    }
  }
  const lane_double flight_v = any(back) ? select(back, w / k.r, w) : w;  // no division in forward runs
  fallback |= ~((abs(tau) < k.resolvable) & (flight_v + k.kappa_over_pi + k.sqrt_kappa_over_pi < k.resolvable));
  const lane_mask ok = ~fallback;
  const lane_double safe_tau = select(ok, tau, splat(0.0));
  const lane_double v = select(ok, flight_v, splat(1.0));
  // classify: D and A go to the scalar map.
  const lane_double base = floor(safe_tau);
  const lane_double phi = safe_tau - base;
  const lane_double snap = 4 * 0x1p-52 * max(splat(1.0), abs(safe_tau));
  auto near_phase = [&](const lane_double& p) {
    const lane_double d = abs(phi - p);
    return (d <= snap) | (1.0 - d <= snap);
  };
  fallback |= k.lifts_off & (near_phase(k.tau_d) | near_phase(k.tau_a));
  const lane_mask sticking = single | ~((phi > k.tau_d) & (phi < k.tau_a));
  // depart: the end of the phase set the flight starts in, in its direction.
  lane_double sin0;
  lane_double cos0;
  sin_cos_pi(2 * phi, sin0, cos0, fallback);
  cos0 = select(back, -cos0, cos0);
  const lane_double set_end = select(sticking != back, k.tau_d, k.tau_a);
  lane_double first_end = select(back, phi - set_end, set_end - phi);
  first_end = select(first_end < 0.0, first_end + 1, first_end);
  first_end = select(single, splat(0.0), first_end);
  const lane_mask starts_concave = sticking;
  const lane_double second_length = select(starts_concave, k.lift_off_length, k.sticking_length);
  const lane_flight f{k, v, sin0, cos0, 1.0 + k.kappa * sin0, fallback};

  // first_landing
  const lane_double s_end = f.duration_bound() * (1 + 16 * 0x1p-52);
  lane_int evaluations = splat_int(0);
  lane_double a = splat(0.0);
  lane_double gap_a = splat(0.0);
  lane_double velocity_a = v;
  lane_double m = splat(0.0);
  lane_mask odd = splat_mask(false);
  auto piece_end = [&](const lane_double& m_, const lane_mask& odd_) {
    return select(odd_, first_end + m_ + second_length, first_end + m_);
  };
  lane_mask concave = starts_concave;
  lane_double b = select(single, s_end, first_end);
  // The far bound: the walk jumps over the pieces where xi > 0 for certain.
  const lane_double p_far = v - k.kappa_over_pi * cos0;
  const lane_double disc = p_far * p_far + 4 * (0.0 - k.kappa_over_two_pi_sq * (1.0 + sin0));
  const lane_mask has_far = disc > 0.0;
  const lane_double root_disc = sqrt(select(has_far, disc, splat(0.0)));
  const lane_double far_lo = select(has_far, max(splat(0.0), (p_far - root_disc) / 2), splat(0.0));
  lane_double far_hi = select(has_far, (p_far + root_disc) / 2, splat(0.0));
  auto first_piece_lo = [&](const lane_double& b_) {
    const lane_double lo = min(v / (1 + k.kappa), b_ / 2);
    fallback |= ~(lo > 0.0);  // the scalar solver's subnormal start
    return lo;
  };
  const lane_double short_estimate =
      f.short_flight_estimate(concave & (v < (1 / (4 * lanes::pi_d)) * (1 + k.kappa * f.sin0)));

  // The requests for the search: its bracket, guess and form, per lane.
  lane_mask request = splat_mask(false);
  lane_double lo_r = splat(0.0);
  lane_double hi_r = splat(1.0);
  lane_double guess_r = splat(0.5);
  lane_mask from_start_r = splat_mask(false);
  lane_mask short_r = splat_mask(false);
  auto ask = [&](const lane_mask& lanes, const lane_double& lo, const lane_double& hi, const lane_double& guess,
                 const lane_mask& from_start) {
    lo_r = select(lanes, lo, lo_r);
    hi_r = select(lanes, hi, hi_r);
    guess_r = select(lanes, guess, guess_r);
    from_start_r = (lanes & from_start) | (~lanes & from_start_r);
    request |= lanes;
  };
  auto solve_from_start = [&](const lane_mask& lanes, const lane_double& b_, const lane_double& fallback_guess) {
    lane_double guess = short_estimate;
    const lane_mask own = (guess > 0.0) & (guess < b_);
    const lane_double c0 = 1.0 + k.kappa * f.sin0;
    guess = select(own, guess, select(c0 > 0.0, v / c0, fallback_guess));
    ask(lanes, first_piece_lo(b_), b_, guess, splat_mask(true));
  };
  {
    const lane_mask short_lanes = ~fallback & ~single & (short_estimate > 0.0) & (short_estimate < b / 2);
    ask(short_lanes, first_piece_lo(b), b, short_estimate, splat_mask(true));
    short_r = short_lanes;
    // A single piece is the last one: its root is searched at once.
    solve_from_start(~fallback & single, b, b / 2);
  }
  lane_mask walking = ~fallback & ~request;
  constexpr int max_walk = 64;  // longer walks go to the scalar map
  for (int piece = 0; any(walking); ++piece) {
    if (piece == max_walk) {
      fallback |= walking;
      break;
    }
    const lane_mask last_piece = walking & ~(b < s_end);
    b = select(last_piece, s_end, b);
    {
      const lane_mask at_start = (a == 0.0);
      const lane_mask concave_last = last_piece & concave;
      solve_from_start(concave_last & at_start, b, b / 2);
      const lane_double guess = select(velocity_a < 0.0, a - gap_a / velocity_a, (a + b) / 2);
      ask(concave_last & ~at_start, a, b, guess, splat_mask(false));
      ask(last_piece & ~concave & (velocity_a < 0.0), a, b, a, splat_mask(false));
      walking &= ~request;
      fallback |= walking & last_piece;  // a last convex piece that starts upwards
      walking &= ~last_piece;
    }
    // first_landing's jump over far pieces (jump_over_far_pieces), before the piece is evaluated.
    const lane_mask rises_from_a = (velocity_a > 0.0) | (concave & (gap_a > 0.0));
    const lane_mask in_far = walking & ((a > far_lo) | ((b > far_lo) & rises_from_a)) & (far_hi > a);
    lane_mask jumps = splat_mask(false);
    if (any(in_far)) {
      const lane_double room = far_hi - first_end;
      const lane_mask even_lanes = splat_mask(false);
      const lane_mask odd_lanes = splat_mask(true);
      lane_double m_even = floor(room);
      lane_double m_odd = floor(room - second_length);
      m_even = select(piece_end(m_even, even_lanes) < far_hi, m_even, m_even - 1);
      m_odd = select(piece_end(m_odd, odd_lanes) < far_hi, m_odd, m_odd - 1);
      const lane_mask jump_odd = piece_end(m_odd, odd_lanes) > piece_end(m_even, even_lanes);
      const lane_double m_jump = select(jump_odd, m_odd, m_even);
      const lane_double jump_end = piece_end(m_jump, jump_odd);
      jumps = in_far & (jump_end > b);
      if (any(jumps)) {
        const lane_mask ends_concave = jump_odd != starts_concave;
        const lanes::lane_point fj = f.at_known_phase(jump_end, k.sin_boundary,
                                                      select(ends_concave, k.cos_detachment, -k.cos_detachment), jumps);
        evaluations = plus_one(evaluations, jumps);
        a = select(jumps, jump_end, a);
        gap_a = select(jumps, fj.gap, gap_a);
        velocity_a = select(jumps, fj.velocity, velocity_a);
        m = select(jumps, m_jump, m);
        odd = select(jumps, jump_odd, odd);
        far_hi = select(jumps, a, far_hi);
      }
    }
    const lane_mask evaluated = walking & ~jumps & (b > a);
    const lanes::lane_point fb =
        f.at_known_phase(b, k.sin_boundary, select(concave, k.cos_detachment, -k.cos_detachment), evaluated);
    evaluations = plus_one(evaluations, evaluated);
    {
      const lane_mask lands = evaluated & (fb.gap <= 0.0);
      const lane_mask at_start = (a == 0.0);
      solve_from_start(lands & concave & at_start, b, b);
      const lane_double curvature_a = select(at_start, -2 * (1 + k.kappa * f.sin0), splat(0.0));
      if (any(lands & concave & ~at_start)) {
        const lane_double guess = lanes::hermite_guess(a, gap_a, velocity_a, curvature_a, b, fb.gap, fb.velocity);
        ask(lands & concave & ~at_start, a, b, guess, splat_mask(false));
      }
      const lane_mask downwards = evaluated & ~concave & (velocity_a < 0.0);
      ask(downwards & lands, a, b, a, splat_mask(false));
      const lane_mask minimum = downwards & ~lands & (fb.velocity > 0.0);
      if (any(minimum)) {
        const lane_double x_t = (fb.gap - gap_a + velocity_a * a - fb.velocity * b) / (velocity_a - fb.velocity);
        const lane_double resolution = 16 * 0x1p-52 * f.gap_scale(b);
        const lane_double tangent_floor = gap_a + velocity_a * (x_t - a);
        fallback |= minimum & ~(tangent_floor > resolution);  // the gap's minimum is searched there
      }
      walking &= ~request & ~fallback;
    }
    a = select(evaluated & walking, b, a);
    gap_a = select(evaluated & walking, fb.gap, gap_a);
    velocity_a = select(evaluated & walking, fb.velocity, velocity_a);
    m = select(walking & odd, m + 1, m);
    odd = select(walking, ~odd, odd);
    concave = select(walking, odd != starts_concave, concave);
    b = select(walking, piece_end(m, odd), b);
    fallback |= walking & ~(b > a);
    walking &= ~fallback;
  }
  request &= ~fallback;
  lane_mask failed = splat_mask(false);
  const lanes::lane_landing l = lanes::landing_search(f, request, lo_r, hi_r, guess_r, from_start_r, failed);
  fallback |= request & failed;
  // short_landing accepts only a root clear of the piece's end.
  fallback |= short_r & ~((l.bracket_hi < hi_r) | (l.s < hi_r - hi_r / 1024));
  const lane_double velocity = select(l.velocity > 0.0, splat(0.0), l.velocity);
  out.tau = select(back, tau - l.s, tau + l.s);
  out.w = select(back, 0.0 - velocity, k.r * (0.0 - velocity));
  out.flight_time = l.s;
  out.evaluations = plus(evaluations, l.full);
  // zeno_map: a state below the underflow level is an accumulation point.
  fallback |= ~back & (out.w > 0.0) & (out.w < 0x1p-1022);
  return out;
}

}  // namespace chatter::detail::CHATTER_LANES_TARGET
