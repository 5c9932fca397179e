#pragma once
// Newton's (or Halley's) method kept inside a bracket that always holds the root: a step that
// leaves the bracket or does not halve the previous one is replaced by
// bisection (geometric while the bracket spans more than a factor 4 and lies
// above zero, so a root near 1e-300 in [1e-300, 1] costs a few dozen steps at
// worst, not a thousand). The caller orients the function: value > 0 left of the
// root, value <= 0 right of it.
//
// The solver proposes and never decides: it works on point estimates (real.hpp), so on balls
// its comparisons are between exact points and its result is an estimate that the caller
// proves (interval_newton.hpp).
#include <cmath>
#include <limits>

#include "chatter/real.hpp"
#include "chatter/roots/bisection.hpp"
#include "chatter/roots/tolerance.hpp"

namespace chatter {

// What one evaluation tells the solver. With a second derivative the step is
// Halley's (cubic convergence); without one (zero) it is Newton's. `stop` ends
// the search at once (the caller learned what it needed from this point).
template <real_number Real>
struct newton_sample {
  Real value;
  Real derivative;
  Real second_derivative = Real(0);
  Real third_derivative = Real(0);  // sharpens the convergence test of Halley's step
  bool stop = false;
  // Bounds how far the second and third derivatives drift over a step (0: not known).
  Real fourth_derivative = Real(0);
};

template <real_number Real>
struct root_bracket {
  Real root;    // best estimate
  Real lo;      // value > 0 here (or the initial lower end)
  Real hi;      // value <= 0 here (or the initial upper end)
  Real last_x;  // where the last evaluation was made
  int evaluations = 0;
  bool stopped = false;  // ended by the sample's stop flag
  root_stop reason = root_stop::budget;

  // Whether root is the root to the tolerance (or to the type's resolution).
  bool converged() const {
    return reason != root_stop::budget && reason != root_stop::sampled && reason != root_stop::undecided;
  }
};

template <real_number Real, class Evaluate>
root_bracket<Real> bracketed_newton(Evaluate&& evaluate, Real lo, Real hi, Real x, const tolerance<Real>& tol) {
  using std::abs;
  auto point = [](const Real& v) { return point_estimate(v); };
  const Real rel = point(tol.relative());
  auto bisect = [](const Real& a, const Real& b) { return bracket_midpoint(a, b, bisection_midpoint::geometric); };
  lo = point(lo);
  hi = point(hi);
  x = point(x);
  if (!comparable_estimate(x) || !(x > lo && x < hi)) x = bisect(lo, hi);
  Real previous_step = point(2 * (hi - lo));
  root_bracket<Real> out{x, lo, hi, x, 0, false};
  const int max_evaluations = root_search_budget(tol.bits());
  while (out.evaluations < max_evaluations) {
    const newton_sample<Real> sample = evaluate(x);
    const newton_sample<Real> f{point(sample.value),
                                point(sample.derivative),
                                point(sample.second_derivative),
                                point(sample.third_derivative),
                                sample.stop,
                                point(sample.fourth_derivative)};
    ++out.evaluations;
    out.last_x = x;
    if (f.stop) {
      out.root = x;
      out.stopped = true;
      out.reason = root_stop::sampled;
      break;
    }
    if (f.value == Real(0)) {
      out.root = out.lo = out.hi = x;
      out.reason = root_stop::exact;
      break;
    }
    (f.value > Real(0) ? out.lo : out.hi) = x;
    // Halley's step where it corrects Newton's by at most a factor 2, else Newton's. Near
    // an extremum (f' -> 0) Halley's step tends to 2 f'/f'', towards the extremum, not a
    // root: accepting it there converges onto the top of a flight (F^k near A shows it).
    const Real newton_sq = point(f.derivative * f.derivative);
    const Real halley = point(2 * newton_sq - f.value * f.second_derivative);
    bool use_halley = comparable_estimate(halley) && halley > Real(0) && halley <= point(4 * newton_sq);
    Real next = point(use_halley ? Real(x - 2 * f.value * f.derivative / halley) : Real(x - f.value / f.derivative));
    if constexpr (std::numeric_limits<Real>::has_denorm == std::denorm_present) {
      if (newton_sq < std::numeric_limits<Real>::min()) {
        // f'^2 and f f' underflow where the values are subnormal (a flight of w = 1e-314), and
        // Halley's step rounds to 0: form it from Newton's, divided by 1 - newton f'' / 2 f'.
        const Real newton = f.value / f.derivative;
        const Real correction = Real(1) - newton * f.second_derivative / (2 * f.derivative);
        use_halley = f.second_derivative != Real(0) && correction > Real(0) && correction <= Real(2);
        next = use_halley ? Real(x - newton / correction) : Real(x - newton);
      }
    }
    Real step = point(abs(next - x));
    // Converged when the error left after this step is below the tolerance, which
    // saves the evaluation that would only confirm it. Once the step is small the
    // error laws hold: Newton's e' = (f''/2f') e^2, Halley's
    // e' = ((f''/2f')^2 - f'''/6f') e^3, with e ~ step. Halley's constant is taken
    // as the sum of the magnitudes (where the two terms cancel, higher orders
    // take over) and a factor 4 covers the constants drifting over the step.
    // The constants are those at x, drifted over the step by the next derivative: where f'''
    // vanishes at x (a flight's phase with cos = 0) Halley's constant at x alone is 1e5 times
    // too small, and would accept a landing after 1e4 periods 2.5e-8 off.
    bool error_law_met = false;
    if (f.second_derivative != Real(0) && step <= point(abs(x) / 1024)) {
      const Real third = point(abs(f.third_derivative) + abs(f.fourth_derivative) * step);
      const Real second = point(abs(f.second_derivative) + third * step);
      const Real c2 = point(second / abs(2 * f.derivative));
      const Real left =
          use_halley ? Real((c2 * c2 + third / abs(6 * f.derivative)) * step * step * step) : Real(c2 * step * step);
      error_law_met = comparable_estimate(left) && point(4 * left) <= point(rel * abs(next));
    }
    if (is_finite(next) && (step <= point(rel * abs(x)) || (error_law_met && next >= out.lo && next <= out.hi))) {
      out.root = next;
      out.reason = root_stop::converged;
      break;
    }
    if (!is_finite(next) || !(next > out.lo && next < out.hi) || !(step <= point(previous_step / 2))) {
      next = bisect(out.lo, out.hi);
      step = point(abs(next - x));
    }
    previous_step = step;
    out.root = next;
    if (point(out.hi - out.lo) <= point(rel * abs(out.hi))) {
      out.reason = root_stop::bracketed;
      break;
    }
    if (next == x) {
      out.reason = root_stop::resolution;
      break;
    }
    x = next;
  }
  return out;
}

}  // namespace chatter
