#pragma once
// A simple root proven on enclosures (ball.hpp). Given an estimate m of a root of g, the value
// g(m) on the exact point m and the slope g' enclosed over a box X = [m - delta, m + delta],
// the interval Newton image N(X) = m - g(m) / g'(X) contained in X proves that X holds exactly
// one root of g (for every point of the balls g depends on), and N(X) encloses it (Moore's
// theorem; 0 is not in g'(X)). The box starts at twice the distance that g(m) and its radius
// put the root from m and widens a few times before the proof is given up.
#include "chatter/error.hpp"
#include "chatter/real.hpp"

namespace chatter {

// slope_on(X) encloses g' over X. lo and hi enclose the ends of the interval the root must lie
// in (a piece of the flight); X stays strictly inside them. Throws undecided (ball.hpp) where
// no box is proven.
template <real_number Real, class SlopeOn>
Real prove_simple_root(const Real& m, const Real& value_at_m, const Real& slope_at_m, const Real& lo, const Real& hi,
                       SlopeOn&& slope_on) {
  using std::abs;
  // Where g(m) puts the root at most, by the slope at m; a few ulps of m at least.
  Real delta = upper_bound(abs(value_at_m)) / abs(point_estimate(slope_at_m));
  delta = upper_bound(2 * delta + ldexp(abs(m), 4 - precision_bits<Real>()));
  const Real left = lower_bound(m - upper_bound(lo));  // m is an exact point
  const Real right = lower_bound(lower_bound(hi) - m);
  const Real room = left < right ? left : right;
  for (int attempt = 0; attempt < 4; ++attempt) {
    if (!certainly_greater(room, delta)) {
      if (attempt > 0 || !certainly_greater(room, Real(0))) break;
      delta = lower_bound(room / 2);  // a root next to the end of its piece: the largest box inside
    }
    const Real box = widen(m, delta);
    const Real slope = slope_on(box);
    if (contains_zero(slope)) break;
    const Real image = m - value_at_m / slope;
    if (contains(box, image)) return image;
    delta = upper_bound(16 * delta);
  }
  throw undecided("the first root could not be proven (interval Newton)");
}

}  // namespace chatter
