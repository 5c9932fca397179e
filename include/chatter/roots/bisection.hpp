#pragma once
// Bisection of a bracket on a predicate: side(x) says which end's side x lies on (or that it
// cannot tell), and the bracket [lo, hi] is halved until it is narrower than the tolerance,
// the type resolves no point strictly inside it, the predicate is undecided, or the budget is
// spent. The returned bracket is always one whose ends the predicate decided (or the initial
// ends), so a caller that stops early still holds a valid bracket, and `reason` says why.
//
// The points tried are point estimates (real.hpp): on balls they are exact points, so the
// bracket's ends are exact and the predicate's decisions at them are about those points.
#include <algorithm>
#include <cmath>
#include <functional>

#include "chatter/real.hpp"
#include "chatter/roots/tolerance.hpp"

namespace chatter {

// Why a root search ended (bisection and bracketed Newton alike).
enum class root_stop {
  converged,   // the last step, or the error it leaves, is below the tolerance
  bracketed,   // the bracket is narrower than the tolerance
  exact,       // a value of exactly zero
  resolution,  // the next point rounds onto the bracket's end: the type resolves no more
  sampled,     // the sample's stop flag (the caller learned what it needed)
  undecided,   // the predicate could not tell the side of a point
  budget,      // the evaluations ran out before any of the above: not converged
};

// Which end of the bracket a point belongs with.
enum class bracket_side { lo, hi, undecided };

enum class bisection_midpoint {
  arithmetic,  // (a + b) / 2
  geometric,   // sqrt(a b) while the bracket lies above 0 and spans more than a factor 4
};

// The point that halves [a, b]: geometric where asked and it makes the bracket's ratio, not its
// width, shrink (a root near 1e-300 in [1e-300, 1] then costs dozens of halvings, not a thousand).
template <real_number Real>
Real bracket_midpoint(const Real& a, const Real& b, bisection_midpoint m = bisection_midpoint::arithmetic) {
  using std::sqrt;
  if (m == bisection_midpoint::geometric && a > Real(0) && b > 4 * a) return point_estimate(Real(sqrt(a) * sqrt(b)));
  return point_estimate(Real((a + b) / 2));
}

// The evaluations a search to `bits` may spend before it counts as not converged.
inline int root_search_budget(int bits) { return 4 * bits + 64; }

template <real_number Real>
struct bisection_result {
  Real lo;  // side(lo) == lo (or the initial lower end)
  Real hi;  // side(hi) == hi (or the initial upper end)
  int evaluations = 0;
  root_stop reason = root_stop::budget;

  // Whether the bracket is as narrow as asked or as the type allows.
  bool converged() const { return reason == root_stop::bracketed || reason == root_stop::resolution; }
  Real midpoint() const { return (lo + hi) / 2; }
};

struct bisection_settings {
  bisection_midpoint midpoint = bisection_midpoint::arithmetic;
  int max_evaluations = 0;                    // 0: root_search_budget of the tolerance's bits
  std::function<void(double)> progress = {};  // optional: the fraction of the expected halvings done
};

// Halves [lo, hi] (lo < hi) until hi - lo <= 2^-bits max(|lo|, |hi|).
template <real_number Real, class Side>
bisection_result<Real> bisect(Side&& side, const Real& lo, const Real& hi, const tolerance<Real>& tol,
                              const bisection_settings& settings = {}) {
  using std::abs;
  auto point = [](const Real& v) { return point_estimate(v); };
  const Real rel = point(tol.relative());
  bisection_result<Real> out{point(lo), point(hi), 0, root_stop::budget};
  auto scale = [&] {
    const Real a = point(abs(out.lo));
    const Real b = point(abs(out.hi));
    return a > b ? a : b;
  };
  const int budget = settings.max_evaluations > 0 ? settings.max_evaluations : root_search_budget(tol.bits());
  double halvings = 1;
  if (settings.progress) {
    const double ratio = static_cast<double>(point(Real((out.hi - out.lo) / scale())));
    halvings = std::max(1.0, std::log2(ratio) + tol.bits());
  }
  for (;;) {
    if (point(out.hi - out.lo) <= point(rel * scale())) {
      out.reason = root_stop::bracketed;
      break;
    }
    if (out.evaluations >= budget) break;
    const Real mid = bracket_midpoint(out.lo, out.hi, settings.midpoint);
    if (!(mid > out.lo && mid < out.hi)) {
      out.reason = root_stop::resolution;
      break;
    }
    ++out.evaluations;
    const bracket_side s = side(mid);
    if (s == bracket_side::undecided) {
      out.reason = root_stop::undecided;
      break;
    }
    (s == bracket_side::lo ? out.lo : out.hi) = mid;
    if (settings.progress) settings.progress(out.evaluations / halvings);
  }
  return out;
}

}  // namespace chatter
