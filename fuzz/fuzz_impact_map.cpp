// P and P^-1 in double on arbitrary bit patterns: the input's first 32 bytes are kappa, r, tau
// and w as raw doubles. Parameters the constructor rejects (chatter::error) and states with
// w < 0 or non-finite values (which must be rejected the same way) end the input. Otherwise
// both steps must return one of their valid events with a consistent state, w >= 0 and finite,
// a bounded number of evaluations, and P^-1(P(x)) = x (and P(P^-1(x)) = x) where both steps are
// flights, within what the conditioning of the map allows (see round_trip below).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>

#include "chatter/error.hpp"
#include "chatter/impact_map.hpp"
#include "chatter/io/real_text.hpp"
#include "chatter/model/flight.hpp"
#include "fuzz_check.hpp"

namespace {

using namespace chatter;
using fuzz::check;
using real = long double;  // for the error model only

constexpr double eps = std::numeric_limits<double>::epsilon();
// Rounding is relative down to the normal range and absolute below it: fl(x) = x (1 + d) + e with
// |d| <= eps / 2, |e| <= denorm_min / 2. With r or w near the bottom of the range (r w subnormal)
// the absolute part dominates: w1 = 1e-317 keeps about 21 bits.
constexpr double tiny = std::numeric_limits<double>::denorm_min();

// Work bound: a flight walks O(sqrt(kappa)) convexity pieces beyond what the far-flight jump
// skips, so kappa is capped where one step costs at most some 10^5 evaluations; a walk that
// grows like kappa instead (as it once did) still exceeds libFuzzer's timeout well below it.
constexpr double max_kappa = 1e9;

std::string describe(double kappa, double r, const impact_state<double>& x) {
  return "kappa=" + format_real(kappa) + " r=" + format_real(r) + " tau=" + format_real(x.tau) +
         " w=" + format_real(x.w);
}

// The most flight evaluations one step may spend: the solver's few dozen plus two per period
// of the part of the flight that the far-flight bound cannot skip (at most about
// 3 sqrt(kappa) / pi periods).
double evaluation_bound(double kappa) { return 200 + 8 * std::sqrt(kappa); }

void check_step(const impact_map<double>& map, const impact_state<double>& x, const step_result<double>& st,
                direction d, const std::string& where) {
  const bool forward = d == direction::forward;
  const std::string what = where + (forward ? " forward: " : " backward: ") + std::string(to_string(st.what)) +
                           " to tau=" + format_real(st.state.tau) + " w=" + format_real(st.state.w);
  switch (st.what) {
    case event::flight:
    case event::grazing:
      break;
    case event::stick:
      check(forward, what + ": stick backward");
      check(x.w == 0, what + ": stick from w > 0");
      check(map.phases().lifts_off, what + ": stick without lift-off (kappa <= 1)");
      break;
    case event::rest:
      check(x.w == 0, what + ": rest from w > 0");
      if (forward) check(!map.phases().lifts_off, what + ": forward rest although kappa > 1");
      break;
    case event::escape:
      break;
    default:
      fuzz::fail(what + ": not an event of the impact map (" + std::to_string(static_cast<int>(st.what)) + ")");
  }
  if (st.what == event::rest || st.what == event::escape) {
    check(st.state.tau == x.tau && st.state.w == x.w, what + ": the state changed");
    check(st.flight_time == 0, what + ": a flight time without a flight");
    return;
  }
  check(std::isfinite(st.state.tau) && std::isfinite(st.state.w), what + ": a state that is not finite");
  check(st.state.w >= 0, what + ": w < 0");
  check(!std::signbit(st.state.w), what + ": w = -0");
  if (st.what == event::grazing) check(st.state.w == 0, what + ": grazing with w > 0");
  check(std::isfinite(st.flight_time) && st.flight_time > 0, what + ": flight time " + format_real(st.flight_time));
  check(st.evaluations > 0 && st.evaluations <= evaluation_bound(map.params().kappa()),
        what + ": " + std::to_string(st.evaluations) + " evaluations");
  // The new phase is the start (the lift-off phase after a stick) plus the flight time,
  // rounded once; time runs forward in P and backward in P^-1.
  const double start = st.what == event::stick ? st.state.tau - st.flight_time : x.tau;
  const double expected = forward ? start + st.flight_time : start - st.flight_time;
  check(std::abs(st.state.tau - expected) <= 2 * eps * std::abs(st.state.tau), what + ": tau != start + flight time");
  // The lift-off phase comes back from tau' - flight time only to tau''s rounding (a flight of 3e7
  // periods at kappa 1e8 from just before tau_D, which lies 1e-9 past the landing).
  if (st.what == event::stick) {
    check(start >= x.tau - 2 * eps * std::abs(st.state.tau), what + ": lifts off before it landed");
  }
  check(forward ? st.state.tau >= x.tau : st.state.tau <= x.tau, what + ": time runs the wrong way");
}

// The first-order error of a round trip, for a flight F from (tau0, w0) to (tau1, w1) after
// s = tau1 - tau0 with landing velocity u = w1 / r:
// - each step's root is accurate to 2^-(digits - 3) relative (the default tolerance) plus the
//   rounding of xi, 16 eps times its terms' size G (tolerance::gap_resolution), divided by the
//   velocity at that root: e_s = 2^-50 s + 16 eps G / velocity;
// - the new phase rounds once (eps |tau|), the new velocity carries xi'' e_s and the rounding of
//   xi' (eps times its terms' size); every rounding adds the absolute part `tiny` as well;
// - the second step carries the first one's error through the Jacobian of its own map:
//   J = d(tau1, w1) / d(tau0, w0) of P by implicit differentiation of xi(s; tau0, w0) = 0,
//   with A = d xi / d tau0 = 2 pi K2 (cos theta1 - cos theta0 + 2 pi s sin theta0):
//     d tau1 / d tau0 = 1 + A / u,  d tau1 / d w0 = s / u,
//     d w1 / d tau0 = -r (xi''(s) A / u + d xi' / d tau0),  d w1 / d w0 = -r (xi''(s) s / u + 1),
//   and its inverse for P^-1.
// P then P^-1 (from x = start): |J^-1| e_end + e_start. P^-1 then P (from x = end): |J| e_start + e_end.
// Near a grazing landing u -> 0 and the bound grows like 1 / u: that is the map's conditioning,
// the reason tests/core/impact_map_test.cpp skips landings below 1e-3. The check allows `safety`
// times the first-order estimate.
constexpr real safety = 8;
constexpr real pi = 3.141592653589793238462643383279502884L;

struct error_pair {
  real tau;
  real w;
};

struct flight_errors {
  bool conditioned = false;  // false: the bound is infinite (a landing at zero velocity, det J = 0)
  real s{}, k2{}, v_size{}, kappa{}, r{};
  error_pair at_start{}, at_end{};  // each step's own error in the state it returns
  real j11{}, j12{}, j21{}, j22{}, det{};
};

flight_errors errors_of_flight(double kappa, double r, double tau0, double w0, double tau1, double w1) {
  flight_errors e;
  const real s = static_cast<real>(tau1) - static_cast<real>(tau0);
  const real u = static_cast<real>(w1) / r;
  const real k = kappa;
  const real k2 = k / (2 * pi * pi);
  const real theta0 = 2 * pi * (static_cast<real>(tau0) - std::floor(static_cast<real>(tau0)));
  const real y = 2 * pi * s;
  const real theta1 = theta0 + y;
  e.s = s;
  e.k2 = k2;
  e.kappa = k;
  e.r = r;
  e.v_size = std::max<real>(w0, u) + 2 * s + 2 * k / pi;
  if (!(u > 0) || !(w0 > 0) || !(s > 0)) return e;
  const real a = k2 * 2 * pi * (std::cos(theta1) - std::cos(theta0) + y * std::sin(theta0));
  const real xi2_end = -2 * (1 + k * std::sin(theta1));
  const real xi2_start = -2 * (1 + k * std::sin(theta0));
  e.j11 = 1 + a / u;
  e.j12 = s / u;
  e.j21 = -r * (xi2_end * a / u + 2 * k * (std::sin(theta0) - std::sin(theta1)));
  e.j22 = -r * (xi2_end * s / u + 1);
  e.det = e.j11 * e.j22 - e.j12 * e.j21;
  const real g_from_start = w0 * s + s * s + k2 * (2 + y);
  const real g_from_end = u * s + s * s + k2 * (2 + y);
  const real rel = std::ldexp(1.0L, -50);
  const real es_end = rel * s + 16 * eps * g_from_start / u + tiny;   // P's root, landing at the end
  const real es_start = rel * s + 16 * eps * g_from_end / w0 + tiny;  // P^-1's root, landing at the start
  e.at_end = {es_end + eps * std::abs(static_cast<real>(tau1)) + tiny,
              r * (std::abs(xi2_end) * es_end + eps * e.v_size) + eps * w1 + tiny};
  e.at_start = {es_start + eps * std::abs(static_cast<real>(tau0)) + tiny,
                std::abs(xi2_start) * es_start + eps * e.v_size + eps * w0 + tiny};
  e.conditioned = std::isfinite(e.det) && e.det != 0;
  return e;
}

error_pair finite_or_infinite(error_pair b) {
  const real inf = std::numeric_limits<real>::infinity();
  if (std::isnan(b.tau)) b.tau = inf;
  if (std::isnan(b.w)) b.w = inf;
  return b;
}

// The first-order bound leaves out how the slope xi'' of the landing velocity changes across the
// phase error de itself: where de is not small (a far flight, whose landing phase depends on the
// start phase through a huge derivative) xi'' varies by up to |xi'''| de <= 4 pi kappa de, which
// adds 2 pi kappa de^2 to the velocity (times r after P). Example: kappa = 5715584, r = 3.2e-5;
// P^-1 from (0, 1) flies 1.85e6 periods, rounding its phase to double moves P's landing by 0.008
// periods, over which xi'' grows from -2 to -6e5 and w by 0.08.
real second_order_velocity(const flight_errors& e, real tau_error, real factor) {
  return factor * 2 * pi * e.kappa * tau_error * tau_error;
}

// P then P^-1: the error on the start.
error_pair back_to_start(const flight_errors& e) {
  const real inf = std::numeric_limits<real>::infinity();
  if (!e.conditioned) return {inf, inf};
  const real i11 = std::abs(e.j22 / e.det), i12 = std::abs(e.j12 / e.det);
  const real i21 = std::abs(e.j21 / e.det), i22 = std::abs(e.j11 / e.det);
  const real tau = i11 * e.at_end.tau + i12 * e.at_end.w + e.at_start.tau;
  const real w = i21 * e.at_end.tau + i22 * e.at_end.w + e.at_start.w + second_order_velocity(e, tau, 1);
  return finite_or_infinite({safety * tau, safety * w});
}

// P^-1 then P: the error on the end.
error_pair back_to_end(const flight_errors& e) {
  const real inf = std::numeric_limits<real>::infinity();
  if (!e.conditioned) return {inf, inf};
  const real tau = std::abs(e.j11) * e.at_start.tau + std::abs(e.j12) * e.at_start.w + e.at_end.tau;
  const real w = std::abs(e.j21) * e.at_start.tau + std::abs(e.j22) * e.at_start.w + e.at_end.w +
                 second_order_velocity(e, tau, e.r);
  return finite_or_infinite({safety * tau, safety * w});
}

// xi after time t of the flight from phase tau with velocity v (design.md's formula).
real gap_after(real tau, real v, real t, real k2) {
  const real theta = 2 * pi * (tau - std::floor(tau));
  const real y = 2 * pi * t;
  return v * t - t * t + k2 * (std::sin(theta + y) - std::sin(theta) - y * std::cos(theta));
}

// The second step returned `got` instead of `want`. Beyond the bound, the one mismatch the map
// allows is a touch: the flight between the two passes within the first step's error of the
// table at the state the second step landed on, which that error may turn into an impact (the
// discontinuity at grazing, paper's sets B^k and F^k). gap_from_want is the flight's gap there,
// evaluated from the exact end `want`; far_error the first step's error at the other end (in phase
// and in the flight's velocity there), d the time from the touch to that end, velocity the speed
// of the flight at `want`.
void explain_mismatch(const std::string& story, const flight_errors& e, real t, real d, real gap, real velocity,
                      const error_pair& far_error, const std::string& which) {
  const real g_scale = velocity * t + t * t + e.k2 * (2 + 2 * pi * t);
  const real resolution = 16 * eps * g_scale;
  const real moved = (e.v_size + e.k2 * 2 * pi * (2 + 2 * pi * d)) * far_error.tau + d * far_error.w;
  check(gap >= -safety * resolution, story + ": " + which + " skipped an impact: the flight is " +
                                         format_real(static_cast<double>(-gap)) +
                                         " below the table at the second step's landing (resolution " +
                                         format_real(static_cast<double>(resolution)) + ")");
  check(gap <= safety * (resolution + moved),
        story +
            ": the round trip misses by more than the map's conditioning allows, and the flight does not touch "
            "the table where the second step landed (gap " +
            format_real(static_cast<double>(gap)) + ", allowed " +
            format_real(static_cast<double>(safety * (resolution + moved))) + ")");
}

// The second step landed beyond the state x it should have returned to, past it by time t (t < 0
// back before x for P^-1, t > 0 after x for P): the flight through x (phase tau, relative velocity
// v there), continued past x, dips below the table on the way, and the first step's error at the
// far end (far_error) may lift it above: then the impact at x is lost and the next root is taken.
// The gap is 0 at x itself, so a flight that only grazes x (w tiny for the forcing) passes; one that
// crosses the table there steeply dips deep beyond it and does not.
void explain_dip(const std::string& story, const flight_errors& e, real tau, real v, real t,
                 const error_pair& far_error) {
  real dip = 0;
  real at = 0;
  auto sample = [&](real s) {
    const real g = gap_after(tau, v, s, e.k2);
    if (g < dip) {
      dip = g;
      at = s;
    }
  };
  // Evenly over the span, and geometrically towards x, where a fast arrival on a steeply convex
  // piece dips for a tiny time only.
  constexpr int samples = 4096;
  for (int i = 1; i < samples; ++i) sample(t * i / samples);
  for (int k = 13; k < 80; ++k) sample(std::ldexp(t, -k));
  const real past = std::abs(at);
  const real d = e.s + past;  // from the far end, which lies on the other side of x
  const real g_scale = std::abs(v) * past + past * past + e.k2 * (2 + 2 * pi * past);
  const real resolution = 16 * eps * g_scale;
  const real moved = (e.v_size + e.k2 * 2 * pi * (2 + 2 * pi * d)) * far_error.tau + d * far_error.w;
  check(-dip <= safety * (resolution + moved),
        story + ": lands beyond x, and the flight through x dips " + format_real(static_cast<double>(-dip)) +
            " below the table in between, more than the first step's error lifts it (" +
            format_real(static_cast<double>(safety * (resolution + moved))) + ")");
}

std::string round_trip_story(const std::string& where, const char* path, const impact_state<double>& mid,
                             const impact_state<double>& got, const error_pair& b) {
  return where + " " + path + " via tau=" + format_real(mid.tau) + " w=" + format_real(mid.w) +
         " returns tau=" + format_real(got.tau) + " w=" + format_real(got.w) + " (bound tau " +
         format_real(static_cast<double>(b.tau)) + ", w " + format_real(static_cast<double>(b.w)) + ")";
}

bool within(const impact_state<double>& got, const impact_state<double>& want, const error_pair& b) {
  return std::abs(static_cast<real>(got.tau) - want.tau) <= b.tau && std::abs(static_cast<real>(got.w) - want.w) <= b.w;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  double v[4] = {0, 0, 0, 0};
  std::memcpy(v, data, std::min(size, sizeof v));
  const double kappa = v[0];
  const double r = v[1];
  const impact_state<double> x{v[2], v[3]};
  const bool valid = parameters<double>::valid_kappa(kappa) && parameters<double>::valid_r(r);
  std::optional<impact_map<double>> map;
  try {
    map.emplace(parameters<double>(kappa, r));
  } catch (const error&) {
    check(!valid, "parameters rejected although valid: kappa=" + format_real(kappa) + " r=" + format_real(r));
    return 0;
  }
  check(valid, "parameters accepted although invalid: kappa=" + format_real(kappa) + " r=" + format_real(r));
  if (kappa > max_kappa) return 0;
  const std::string where = describe(kappa, r, x);
  if (!std::isfinite(x.tau) || !std::isfinite(x.w) || x.w < 0) {
    for (const direction d : {direction::forward, direction::backward}) {
      bool rejected = false;
      try {
        (void)map->step(x, d);
      } catch (const error&) {
        rejected = true;
      }
      check(rejected, where + ": a broken state is not rejected");
    }
    return 0;
  }
  const step_result<double> f = map->forward(x);
  check_step(*map, x, f, direction::forward, where);
  const step_result<double> b = map->backward(x);
  check_step(*map, x, b, direction::backward, where);

  // P then P^-1: the flight runs from x to y = P(x).
  if (f.what == event::flight) {
    const impact_state<double>& y = f.state;
    const step_result<double> back = map->backward(y);
    check_step(*map, y, back, direction::backward, where + " then P(x)");
    if (back.what == event::flight) {
      const flight_errors e = errors_of_flight(kappa, r, x.tau, x.w, y.tau, y.w);
      const error_pair bound = back_to_start(e);
      if (!within(back.state, x, bound)) {
        const std::string story = round_trip_story(where, "P^-1(P(x))", y, back.state, bound);
        const real t = static_cast<real>(back.state.tau) - x.tau;
        if (t < 0) {
          // Landed before x: the second step's flight passed x's phase above the table. The flight
          // through x, continued back before it, must dip below the table between the two landings
          // by no more than the first step's error can lift it (a near-double root just before an
          // impact on a steeply convex piece).
          explain_dip(story, e, x.tau, x.w, t, {e.at_end.tau, e.at_end.w / r});
        } else {
          // Landed after x: a touch of the flight from x at t.
          check(t < e.s, story + ": misses x without a touch between x and P(x)");
          explain_mismatch(story, e, t, e.s - t, gap_after(x.tau, x.w, t, e.k2), x.w, {e.at_end.tau, e.at_end.w / r},
                           "P");
        }
      }
    }
  }
  // P^-1 then P: the flight runs from z = P^-1(x) to x.
  if (b.what == event::flight) {
    const impact_state<double>& z = b.state;
    const step_result<double> again = map->forward(z);
    check_step(*map, z, again, direction::forward, where + " then P^-1(x)");
    if (again.what == event::flight) {
      const flight_errors e = errors_of_flight(kappa, r, z.tau, z.w, x.tau, x.w);
      const error_pair bound = back_to_end(e);
      if (!within(again.state, x, bound)) {
        const std::string story = round_trip_story(where, "P(P^-1(x))", z, again.state, bound);
        // Landed before x: a touch of the backward flight from x after backward time t, which is
        // the forward flight from the reflected phase 1/2 - tau with velocity w / r.
        const real t = static_cast<real>(x.tau) - again.state.tau;
        if (t < 0) {
          // Landed after x: the flight from z passed x's phase above the table (it arrives at x
          // with relative velocity -w / r).
          explain_dip(story, e, x.tau, -x.w / r, -t, e.at_start);
        } else {
          check(t < e.s, story + ": misses x without a touch between P^-1(x) and x");
          explain_mismatch(story, e, t, e.s - t, gap_after(0.5L - x.tau, x.w / r, t, e.k2), x.w / r, e.at_start,
                           "P^-1");
        }
      }
    }
  }
  return 0;
}
