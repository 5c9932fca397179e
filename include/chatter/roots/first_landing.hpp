#pragma once
// The first landing of a flight: the smallest s > 0 with xi(s) = 0, guaranteed.
//
// xi'' = -2 c(tau + s) keeps its sign between consecutive zeros of c, so the
// flight splits into pieces on which xi is concave (c > 0, sticking phases) or
// convex (c < 0, lift-off phases). Walking the pieces in order with xi > 0 at the
// start of each one:
//  - concave piece: a root exists iff xi <= 0 at its end, and then exactly one;
//  - convex piece: none if xi' >= 0 at its start; one if xi <= 0 at its end;
//    otherwise the sign of the minimum decides (none, a grazing touch, or two
//    roots of which we want the first). The tangents at the two ends bound the
//    minimum from below, so most pieces are settled without a search.
// No sampling grid is involved, so a thin grazing excursion cannot be skipped.
//
// On enclosures (ball.hpp) every step of the walk is decided on balls or the flight is
// undecided (the exception chatter::undecided): the signs at the piece ends, the tangent bounds
// of convex pieces (which hold on the whole piece by convexity), and the root, found by the
// same solver on point estimates and then proven by interval Newton inside its piece, where the
// piece logic makes it the only one. A flight whose minimum cannot be told from zero (grazing
// or nearly) is undecided.
// The walk ends before duration_bound(), past which xi < 0 for certain, and
// jumps over the pieces where a lower bound of xi is positive.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "chatter/error.hpp"
#include "chatter/model/departure.hpp"
#include "chatter/model/flight.hpp"
#include "chatter/real.hpp"
#include "chatter/roots/bracketed_newton.hpp"
#include "chatter/roots/interval_newton.hpp"
#include "chatter/roots/tolerance.hpp"

namespace chatter {

template <real_number Real>
struct landing {
  Real s;           // flight time
  Real velocity;    // xi'(s) <= 0, the relative velocity just before the impact
  bool grazing;     // the flight ends tangentially: xi(s) = xi'(s) = 0
  int evaluations;  // flight evaluations (one sincos each) spent
};

namespace detail {

// What the solver sees of the flight at x: xi and its derivatives, or on the first piece
// (from_start) those of g = xi / s: g' = (xi' - g) / s, g'' = (xi'' - 2 g') / s,
// g''' = (xi''' - 3 g'') / s. xi'''' = -4 pi^2 (xi'' + 2) (flight.hpp) bounds the drift of the
// second and third derivatives over a step. slope_only: value and slope, where Newton's step and
// its proof need no more.
template <real_number Real>
newton_sample<Real> landing_sample(const flight<Real>& f, const flight_point<Real>& p, const Real& x, bool from_start,
                                   bool slope_only = false) {
  auto fourth = [&] { return Real(-f.constants().four_pi_sq * (p.acceleration + 2)); };
  if (from_start) {
    // 1 / s overflows for s below 1 / max (subnormal flight times in double): then divide, or
    // g' is infinite, Newton's step zero, and the first point tried passes for the root.
    const Real inverse = Real(1) / x;
    const bool finite_inverse = is_finite(inverse);
    auto over_s = [&](const Real& v) { return finite_inverse ? Real(v * inverse) : Real(v / x); };
    const Real slope = over_s(p.velocity - p.gap_rate);
    if (slope_only) return newton_sample<Real>{p.gap_rate, slope};
    const Real curvature = over_s(p.acceleration - 2 * slope);
    const Real third = over_s(p.jerk - 3 * curvature);
    return newton_sample<Real>{p.gap_rate, slope, curvature, third, false, over_s(fourth() - 4 * third)};
  }
  return newton_sample<Real>{p.gap, p.velocity, p.acceleration, p.jerk, false, fourth()};
}

// Floating point: the evaluations of a landing search. Each is carried from the last full one
// where that lies within a Taylor step (flight::near), so the last steps of a converging search
// need no sincos; `full` counts the others. The first one is full: asking near_enough of the
// empty full_one would only say no.
template <real_number Real>
struct landing_evaluations {
  const flight<Real>& f;
  bool from_start;
  flight_point<Real> full_one{};  // the last full evaluation
  flight_point<Real> last{};      // the last evaluation, full or carried
  int full = 0;

  newton_sample<Real> operator()(const Real& x) {
    if (full > 0 && f.near_enough(full_one, Real(x - full_one.s))) {
      last = f.near(full_one, Real(x - full_one.s));
    } else {
      last = full_one = f.at(x);
      ++full;
    }
    return landing_sample(f, last, x, from_start);
  }

  // The landing at the root r that the search converged to. The root lies within a converged
  // step of the last evaluation: carrying xi' over that step is as accurate as a new evaluation.
  landing<Real> at_root(const root_bracket<Real>& r, int evaluations) const {
    Real v = f.velocity_after(last, Real(r.root - last.s));
    if (v > Real(0)) v = Real(0);
    return {r.root, v, false, evaluations + full};
  }
};

// Root of xi in (lo, hi] given xi > 0 just after lo and xi(hi) <= 0, the only one there. On the
// first piece (from_start) it solves xi(s)/s = 0 on (0, hi], which removes the trivial root; lo
// then only bounds the search.
template <real_number Real>
landing<Real> solve_landing(const flight<Real>& f, Real lo, Real hi, bool from_start, Real guess,
                            const tolerance<Real>& tol, int evaluations) {
  if constexpr (is_enclosure_v<Real>) {
    auto sample = [&](const flight_point<Real>& p, const Real& x, bool slope_only = false) {
      return landing_sample(f, p, x, from_start, slope_only);
    };
    auto evaluate = [&](const Real& x) { return sample(f.at(x), x); };
    const Real piece_start = from_start ? Real(0) : lo;
    // The proof from an estimate m, and xi' at the root by the mean value form h(m) + h'(X) (root - m)
    // of h = xi' - xi / s (flight_point::root_velocity), h' = xi'' - h / s. The estimate needs only
    // half the working bits: the interval Newton step from it squares its error, times g'' / g'.
    // For the same reason the slope over the box, which multiplies only m's error, needs only the
    // other half. Where g'' / g' is large (a flight that nearly grazes) the enclosure comes out
    // wider than the radii of the flight's data force; then one more Newton step at the working
    // precision, from the values at m already in hand, and the proof again.
    const int bits = precision_bits<Real>();
    const int target = bits / 2 + 8;
    using bits_scope = precision_scope<Real>;
    using in_bits = typename precision_scope<Real>::bits;
    auto prove_from = [&](Real m, int spent) -> landing<Real> {
      for (bool refined = false;; refined = true) {
        const flight_point<Real> at_m = f.at(m, 1);
        const newton_sample<Real> g = sample(at_m, m, true);
        flight_point<Real> on_box{};
        const Real root = prove_simple_root(m, g.value, g.derivative, piece_start, hi, [&](const Real& box) {
          const bits_scope half(in_bits{std::min(bits, bits - target + 48)});
          on_box = f.at(box, 2);
          return sample(on_box, box, true).derivative;
        });
        spent += 2;
        using std::abs;
        const Real forced = radius(g.value) / abs(point_estimate(g.derivative));
        if (!refined && certainly_greater(radius(root), Real(4 * forced + ldexp(abs(m), 8 - bits)))) {
          m = point_estimate(Real(m - point_estimate(g.value) / point_estimate(g.derivative)));
          continue;
        }
        const Real v = at_m.root_velocity + (on_box.acceleration - on_box.root_velocity / on_box.s) * (root - m);
        return {root, -nonnegative_part(-v), false, evaluations + spent};  // xi' <= 0 at a first root
      }
    };
    // The estimate at 20 digits, then Newton steps at doubling precision (each doubles its bits)
    // up to the target, so that only the proof is paid at the working precision. The goals are
    // the target halved, so that the last step lands on it rather than past it.
    constexpr int start_bits = 48;
    if (bits > 4 * start_bits) {
      try {
        Real m;
        int spent = 0;
        {
          const precision_scope<Real> low(20);
          const root_bracket<Real> r = bracketed_newton(evaluate, lo, hi, guess, tolerance<Real>(start_bits));
          m = r.root;
          spent = r.evaluations;
        }
        int steps = 0;
        while ((start_bits << steps) < target) ++steps;
        while (steps-- > 0) {
          const int goal = (target + (1 << steps) - 1) >> steps;  // at most twice the bits before
          const bits_scope step(in_bits{std::min(bits, goal + 32)});
          const newton_sample<Real> g = sample(f.at(m, 1), m, true);
          m = point_estimate(Real(m - g.value / g.derivative));
          ++spent;
        }
        return prove_from(m, spent);
      } catch (const undecided&) {
        // A root the cheap estimate missed (a near-double root, say): the full search below.
      }
    }
    const root_bracket<Real> r = bracketed_newton(evaluate, lo, hi, guess, tolerance<Real>(target));
    return prove_from(point_estimate(r.root), r.evaluations);
  } else {
    landing_evaluations<Real> search{f, from_start};
    const root_bracket<Real> r = bracketed_newton(search, lo, hi, guess, tol);
    if (!r.converged()) throw error("internal: the landing search spent its evaluations without converging");
    return search.at_root(r, evaluations);
  }
}

// Floating point: the root of a short flight on its concave first piece (0, hi] without first
// looking at hi, from an estimate well inside it. g = xi / s decreases there (xi is concave and
// xi(0) = 0), so a point with g <= 0 puts the piece's only root before it, and a root converged
// to from the left is the piece's root when it lies clear of hi. Otherwise (the flight lands
// later) there is no landing, and `evaluations` counts what was spent.
template <real_number Real>
std::optional<landing<Real>> short_landing(const flight<Real>& f, const Real& lo, const Real& hi, const Real& guess,
                                           const tolerance<Real>& tol, int& evaluations) {
  landing_evaluations<Real> search{f, true};
  const root_bracket<Real> r = bracketed_newton(search, lo, hi, guess, tol);
  if (r.converged() && (r.hi < hi || r.root < hi - hi / 1024)) return search.at_root(r, evaluations);
  evaluations += search.full;
  return std::nullopt;
}

// A starting point for the root in (a, b) from what the ends already tell: the values, slopes and
// second derivatives of xi there (the second derivatives vanish at a piece's ends, the zeros of
// c), through their quintic Hermite interpolant, solved by Newton's method from the tangent root
// at b. On a concave piece that converges from the right; three steps reach the interpolant's own
// accuracy, about 2e-3 of a period on the long flights of kappa = 1.1 (the cubic through values
// and slopes alone: 1.5e-2), from where Halley's step lands within 1e-7 and the next one meets the
// root. The solver's bracket keeps it safe.
template <real_number Real>
Real hermite_guess(const Real& a, const Real& gap_a, const Real& velocity_a, const Real& curvature_a, const Real& b,
                   const Real& gap_b, const Real& velocity_b, const Real& curvature_b) {
  auto point = [](const Real& v) { return point_estimate(v); };
  const precision_scope<Real> guess_only(is_enclosure_v<Real> ? 20U : 0U);  // 0: unchanged
  const Real h = point(b - a);
  // p(t) = gap_a + t m0 + t^2 q0 / 2 + t^3 c3 + t^4 c4 + t^5 c5 on t in [0, 1].
  const Real m0 = point(h * velocity_a);
  const Real m1 = point(h * velocity_b);
  const Real q0 = point(h * h * curvature_a);
  const Real q1 = point(h * h * curvature_b);
  const Real r0 = point(gap_b - gap_a - m0 - q0 / 2);
  const Real r1 = point(m1 - m0 - q0);
  const Real r2 = point(q1 - q0);
  const Real c2 = point(q0 / 2);
  const Real c3 = point(10 * r0 - 4 * r1 + r2 / 2);
  const Real c4 = point(-15 * r0 + 7 * r1 - r2);
  const Real c5 = point(6 * r0 - 3 * r1 + r2 / 2);
  const Real tangent = point(Real(1) - gap_b / m1);
  Real t = tangent;
  for (int step = 0; step < 3; ++step) {
    const Real p = point(gap_a + t * (m0 + t * (c2 + t * (c3 + t * (c4 + t * c5)))));
    const Real dp = point(m0 + t * (2 * c2 + t * (3 * c3 + t * (4 * c4 + t * 5 * c5))));
    if (!(dp < Real(0))) break;
    t = point(t - p / dp);
  }
  if (!comparable_estimate(t) || !(t > Real(0) && t < Real(1))) t = tangent;
  return point(a) + t * h;
}

// The first root, if any, on a convex piece (a, b] that starts downwards and ends upwards above
// zero, where the tangents at its ends do not clear zero: the minimum is searched for until it is
// seen below zero (the root is then left of it), cleared by a tangent, or touching zero (a
// grazing landing). Nothing where the piece holds no root. A function of its own, out of line:
// inlined, its closures would be built on every flight's way through the walk.
template <real_number Real>
[[gnu::noinline]] std::optional<landing<Real>> landing_near_minimum(const flight<Real>& f, const Real& a,
                                                                    const Real& velocity_a, const Real& b,
                                                                    const flight_point<Real>& fb,
                                                                    const Real& resolution, const tolerance<Real>& tol,
                                                                    int& evaluations) {
  Real min_lo = a;
  Real min_hi = b;
  bool crosses = false;
  flight_point<Real> at_min{};
  // The tangent at x bounds xi from below on the whole piece (convexity); on floating
  // point it is taken at the far end of the minimum's bracket, on balls (whose bracket
  // is heuristic) at both ends of the piece.
  auto clears = [&](const Real& x) {
    if constexpr (is_enclosure_v<Real>) {
      return certainly_greater(Real(at_min.gap + at_min.velocity * (a - x)), Real(0)) &&
             certainly_greater(Real(at_min.gap + at_min.velocity * (b - x)), Real(0));
    } else {
      const Real end = at_min.velocity < Real(0) ? min_hi : min_lo;
      return at_min.gap + at_min.velocity * (end - x) > resolution;
    }
  };
  auto evaluate = [&](const Real& x) {
    at_min = f.at(x, 2);
    if (point_estimate(at_min.velocity) < Real(0)) {
      min_lo = x;
    } else {
      min_hi = x;
    }
    crosses = certainly_less(at_min.gap, Real(-resolution));
    const bool clear = clears(x);
    // Orientation for the solver: -xi' is positive left of the minimum.
    return newton_sample<Real>{-at_min.velocity, -at_min.acceleration, Real(0), Real(0), crosses || clear};
  };
  const Real guess = point_estimate(Real(a - velocity_a * (b - a) / (fb.velocity - velocity_a)));
  const root_bracket<Real> minimum = [&] {
    if constexpr (is_enclosure_v<Real>) {
      // Its decisions hold at any precision: try 20 digits first, the working ones
      // only if those do not decide (a flight that nearly grazes).
      const precision_scope<Real> low(20);
      const root_bracket<Real> cheap = bracketed_newton(evaluate, a, b, guess, tolerance<Real>(48));
      if (cheap.stopped) return cheap;
      evaluations += cheap.evaluations;
    }
    return bracketed_newton(evaluate, a, b, guess, is_enclosure_v<Real> ? tolerance<Real>() : tol);
  }();
  evaluations += minimum.evaluations;
  // (On enclosures a minimum not separated from zero is undecided below, converged or not.)
  if (!is_enclosure_v<Real> && !minimum.stopped && !minimum.converged()) {
    throw error("internal: the search for the gap's minimum spent its evaluations without converging");
  }
  if (crosses) {
    // Near the minimum xi is a parabola: start Newton at its left root, not at
    // a, from where Newton creeps linearly towards a near-double root.
    using std::sqrt;
    const Real guess_root = point_estimate(Real(at_min.s - sqrt(-2 * at_min.gap / at_min.acceleration)));
    return solve_landing(f, a, at_min.s, false, guess_root, tol, evaluations);
  }
  if constexpr (is_enclosure_v<Real>) {
    if (!minimum.stopped) throw undecided("a grazing flight: the gap's minimum is not separated from zero");
  }
  if (!minimum.stopped && !(at_min.gap > resolution)) {
    // The minimum touches zero within what this precision resolves.
    return landing<Real>{minimum.root, Real(0), true, evaluations};
  }
  return std::nullopt;
}

}  // namespace detail

template <real_number Real>
landing<Real> first_landing(const flight<Real>& f, const convexity_schedule<Real>& pieces, const tolerance<Real>& tol) {
  using std::max;
  using std::min;
  const Real v0 = f.initial_velocity();
  const Real& kappa = f.constants().kappa;
  const Real s_end = f.duration_bound() * (1 + 16 * epsilon<Real>());
  int evaluations = 0;

  Real a(0);
  Real gap_a = f.initial_gap();
  // From an impact s = 0 is a trivial root, divided out on the first piece.
  const bool from_impact = !(gap_a > Real(0));
  Real velocity_a = v0;
  // Piece j = 2 m + (odd ? 1 : 0) ends at first_end + m (+ the length of the second
  // piece if odd): computed, not accumulated, so long flights keep their phases.
  Real m(0);
  bool odd = false;
  const Real second_length = pieces.starts_concave ? pieces.convex_length : pieces.concave_length;
  auto piece_end = [&](const Real& m_, bool odd_) {
    return odd_ ? Real(pieces.first_end + m_ + second_length) : Real(pieces.first_end + m_);
  };
  bool concave = pieces.single_piece || pieces.starts_concave;
  Real b = pieces.single_piece ? s_end : pieces.first_end;
  // Above the table xi(s) >= gap0 + s (p - s) - K2 (1 + sin theta) > 0 for s in (far_lo, far_hi),
  // with p = v - (kappa / pi) cos theta, K2 = kappa / (2 pi^2) and theta the start phase
  // (xi = gap0 + s (p - s) + K2 (sin(theta + 2 pi s) - sin theta)): the walk may jump over every
  // piece there. A flight of two or three periods then walks only its last pieces; a backward
  // orbit, which gains a factor 1 / r in velocity per impact, has flights of thousands of periods;
  // a ball dropped from high up falls for sqrt(gap0) periods. The drift term keeps its sign: with
  // cos theta < 0 and a large kappa the ball rises for about kappa / pi periods even from w = 0.
  // Found where the walk first asks, at its first piece end: short flights land before.
  Real far_lo(0);
  Real far_hi(0);
  bool far_known = false;
  auto find_far_bound = [&] {
    if (far_known) return;
    far_known = true;
    using std::sqrt;
    const flight_constants<Real>& k = f.constants();
    const Real& gap0 = f.initial_gap();
    const Real p = v0 - k.kappa_over_pi * f.cos_start();
    // Balls look for a jump only in far flights: each comparison on the way is a decision, which
    // a wide ball may leave open, and an undecided step costs a climb in precision.
    const bool worth_it = !is_enclosure_v<Real> || certainly_greater(p, Real(8)) || certainly_greater(gap0, Real(16));
    if (!worth_it) return;
    const Real disc = p * p + 4 * (gap0 - k.kappa_over_two_pi_sq * (1 + f.sin_start()));
    if (certainly_greater(disc, Real(0))) {
      far_lo = max(Real(0), Real((p - sqrt(disc)) / 2));
      far_hi = (p + sqrt(disc)) / 2;
    }
  };
  // The last piece end below a time: piece j = 2 m (+ 1 if odd).
  struct piece_target {
    bool known = false;
    Real m;
    bool odd;
    Real end;
  };
  auto jump_target = [&](const Real& limit) {
    const Real room = point_estimate(Real(limit - pieces.first_end));
    Real m_even = floor_of(room);
    Real m_odd = floor_of(Real(room - second_length));
    if (!(piece_end(m_even, false) < limit)) m_even -= 1;
    if (!(piece_end(m_odd, true) < limit)) m_odd -= 1;
    const bool jump_odd = piece_end(m_odd, true) > piece_end(m_even, false);
    const Real m_jump = jump_odd ? m_odd : m_even;
    return piece_target{true, m_jump, jump_odd, piece_end(m_jump, jump_odd)};
  };
  piece_target jump{};
  // Every piece is one evaluation; a flight that would need more than this many (it spans more
  // periods than the jump below can skip) ends in an error instead of a walk without end.
  constexpr std::int64_t max_pieces = 10000000;
  std::int64_t pieces_walked = 0;
  // Before the piece (a, b] is walked: jump to the last piece end below far_hi instead, if that
  // lies past b. Nothing up to it can be a root: xi > 0 on (far_lo, far_hi), and on (a, far_lo]
  // too where a < far_lo < b and xi rises from a (xi(a) > 0, or xi(a) = 0 and xi'(a) > 0) on a
  // piece that is concave (xi lies above its chord from a to a point past far_lo) or convex
  // upwards (xi' grows from xi'(a) > 0). So the first piece of a flight need not be looked at.
  // The target is found once per flight.
  auto jump_over_far_pieces = [&] {
    // Balls look from the second piece on: a flight that lands in its first one would pay the
    // bound's ball operations for nothing.
    if (is_enclosure_v<Real> && pieces_walked == 0) return false;
    find_far_bound();
    // Past far_hi (no bound, or the jump made) first: the cheapest test, and the usual answer.
    if (!certainly_greater(far_hi, a)) return false;
    const bool rises_from_a = certainly_greater(velocity_a, Real(0)) || (concave && certainly_greater(gap_a, Real(0)));
    const bool clear_from_a = certainly_greater(a, far_lo) || (certainly_greater(b, far_lo) && rises_from_a);
    if (!clear_from_a) return false;
    if (!jump.known) jump = jump_target(far_hi);
    if (!certainly_greater(jump.end, b)) return false;
    const bool ends_concave = jump.odd != pieces.starts_concave;
    const flight_point<Real> fj = f.at_known_phase(
        jump.end, pieces.sin_boundary, ends_concave ? pieces.cos_concave_end : Real(-pieces.cos_concave_end), 1);
    ++evaluations;
    a = jump.end;
    gap_a = fj.gap;
    velocity_a = fj.velocity;
    m = jump.m;
    odd = jump.odd;
    far_hi = a;  // done: the pieces from here on are walked
    return true;
  };
  // A lower end for the root in (0, b] of a concave first piece.
  auto first_piece_lo = [&](const Real& b_) {
    // xi >= v s - (1 + kappa) s^2 everywhere, so the first root is past v / (1 + kappa).
    Real lo = min(point_estimate(Real(v0 / (1 + kappa))), point_estimate(Real(b_ / 2)));
    if constexpr (std::numeric_limits<Real>::has_denorm == std::denorm_present) {
      // Near the smallest subnormal v0 / (1 + kappa) rounds to 0, and bisection from 0 halves
      // its way down from b: hundreds of steps, and no root (w = 4.9e-324 would land after 4e-96).
      if (!(lo > Real(0))) lo = std::numeric_limits<Real>::denorm_min();
    }
    return lo;
  };
  // Flights shorter than about 1 / (4 pi) periods (v / c(tau) is the parabola's landing): there
  // the Taylor estimate is all but the root.
  const Real short_estimate =
      from_impact && concave && v0 < f.constants().short_flight_velocity * (1 + kappa * f.sin_start())
          ? f.short_flight_estimate()
          : Real(0);
  // The root in (0, b] of a concave first piece, solved as xi(s)/s = 0. Inlined: called out of
  // line, its closure would be built on every flight (16 instructions an impact).
  auto solve_from_start = [&](const Real& b_, const Real& fallback_guess) __attribute__((always_inline)) {
    Real guess = short_estimate;
    if (!(guess > Real(0) && guess < b_)) {
      const Real c0 = point_estimate(Real(Real(1) + kappa * f.sin_start()));
      guess = c0 > Real(0) ? Real(v0 / c0) : fallback_guess;
    }
    return detail::solve_landing(f, first_piece_lo(b_), b_, true, guess, tol, evaluations);
  };
  // A short flight (chattering) lands well inside its first piece: solved without looking at the
  // piece's end first. Enclosures prove the root inside a piece whose ends they have decided.
  if constexpr (!is_enclosure_v<Real>) {
    if (!pieces.single_piece && short_estimate > Real(0) && short_estimate < b / 2) {
      if (auto l = detail::short_landing(f, first_piece_lo(b), b, short_estimate, tol, evaluations)) return *l;
    }
  }
  for (;;) {
    // A single piece (kappa <= 1) ends at s_end itself: b is that ball, which a ball comparison
    // could not tell from itself.
    const bool last_piece = pieces.single_piece || !(b < s_end);
    if (last_piece) {
      b = s_end;
      // xi(s_end) < 0 by the bound: the root is in (a, s_end] and, on a concave piece or
      // a convex one that starts downwards, it is the only one there. No need to look.
      if (concave) {
        if (a == Real(0) && from_impact) return solve_from_start(b, Real(b / 2));
        const Real guess = point_estimate(velocity_a) < Real(0) ? Real(a - gap_a / velocity_a) : Real((a + b) / 2);
        return detail::solve_landing(f, a, b, false, guess, tol, evaluations);
      }
      if (velocity_a < Real(0)) return detail::solve_landing(f, a, b, false, a, tol, evaluations);
    }
    if (!last_piece && jump_over_far_pieces()) {
      // a is now the last piece end below far_hi: on to the piece after it.
    } else if (b > a) {
      const flight_point<Real> fb =
          last_piece ? f.at(b, 1)
                     : f.at_known_phase(b, pieces.sin_boundary,
                                        concave ? pieces.cos_concave_end : Real(-pieces.cos_concave_end), 1);
      ++evaluations;
      if (concave) {
        if (fb.gap <= Real(0)) {
          if (a == Real(0) && from_impact) return solve_from_start(b, b);
          // xi'' = -2 c vanishes at the piece ends; at the start of a flight it is -2 c(tau).
          const Real curvature_a = a == Real(0) ? Real(-2 * (1 + kappa * f.sin_start())) : Real(0);
          const Real guess = detail::hermite_guess(a, gap_a, velocity_a, curvature_a, b, fb.gap, fb.velocity, Real(0));
          return detail::solve_landing(f, a, b, false, guess, tol, evaluations);
        }
      } else if (velocity_a < Real(0)) {
        if (fb.gap <= Real(0)) {
          return detail::solve_landing(f, a, b, false, a, tol, evaluations);
        }
        if (fb.velocity > Real(0)) {
          // Interior minimum. The tangents at a and b meet above zero: no root.
          const Real x_t = (fb.gap - gap_a + velocity_a * a - fb.velocity * b) / (velocity_a - fb.velocity);
          const Real resolution = tolerance<Real>::gap_resolution([&] { return f.gap_scale(b); });
          const Real tangent_floor = gap_a + velocity_a * (x_t - a);
          if (!certainly_greater(tangent_floor, resolution)) {
            if (auto l = detail::landing_near_minimum(f, a, velocity_a, b, fb, resolution, tol, evaluations)) {
              return *l;
            }
          }
        }
      }
      a = b;
      gap_a = fb.gap;
      velocity_a = fb.velocity;
    }
    if (last_piece) {
      throw error("internal: no landing found before the flight's duration bound");
    }
    // On to the next piece.
    if (odd) m += 1;
    odd = !odd;
    concave = odd != pieces.starts_concave;
    b = piece_end(m, odd);
    if (!(b > a)) throw error("internal: the flight's pieces are below the resolution of the real type");
    if (++pieces_walked > max_pieces) {
      throw error("a flight of more than 5e6 excitation periods: beyond the landing search's budget");
    }
  }
}

}  // namespace chatter
