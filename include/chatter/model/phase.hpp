#pragma once
// The phase function c(tau) = 1 + kappa sin(2 pi tau), proportional to the
// contact force of a ball resting on the table, and the four phase sets of the
// paper's eqs. (5)-(8) with the sign conventions of design.md:
//   lift-off L: c < 0, sticking S: c > 0,
//   detachment D: c = 0 and c' < 0, attachment A: c = 0 and c' >= 0.
// D and A exist only for kappa > 1. For kappa = 1 the phase 3/4 is a double
// zero of c and counts as S.
#include <cmath>

#include "chatter/real.hpp"

namespace chatter {

enum class phase_set { lift_off, sticking, detachment, attachment };

template <real_number Real>
Real phase_function(const Real& kappa, const Real& tau) {
  using std::sin;
  return Real(1) + kappa * sin(two_pi<Real>() * tau);
}

// tau - floor(tau), in [0, 1). Exact in binary floating point.
template <real_number Real>
Real reduce_phase(const Real& tau) {
  return tau - floor_of(tau);
}

// The phases in [0, 1) where the phase function changes sign, and what follows
// from them. Built once per kappa.
template <real_number Real>
struct phase_geometry {
  explicit phase_geometry(const Real& kappa_) : kappa(kappa_), lifts_off(kappa_ > Real(1)) {
    using std::asin;
    using std::sqrt;
    if (lifts_off) {
      const Real half_offset = asin(Real(1) / kappa) / two_pi<Real>();  // in (0, 1/4)
      tau_d = Real(1) / 2 + half_offset;                                // in (1/2, 3/4)
      tau_a = Real(1) - half_offset;                                    // in (3/4, 1)
      lift_off_length = tau_a - tau_d;
      sticking_length = Real(1) - lift_off_length;
      sin_boundary = -Real(1) / kappa;
      cos_detachment = -sqrt((Real(1) - Real(1) / kappa) * (Real(1) + Real(1) / kappa));
    }
  }

  Real kappa;
  bool lifts_off;          // kappa > 1: D and A exist
  Real tau_d{};            // detachment phase
  Real tau_a{};            // attachment phase
  Real lift_off_length{};  // length of L per period: tau_a - tau_d
  Real sticking_length{};  // length of S per period
  Real sin_boundary{};     // sin(2 pi tau_d) = sin(2 pi tau_a) = -1/kappa
  Real cos_detachment{};   // cos(2 pi tau_d) = -cos(2 pi tau_a) < 0
};

// Which set the reduced phase phi in [0, 1) belongs to. Phases within
// `snap` of tau_d or tau_a (measured around the circle) count as D or A:
// the detachment phase computed in floating point must be recognised as D,
// or a ball lifting off from it would stick for one more period.
template <real_number Real>
phase_set classify(const phase_geometry<Real>& g, const Real& phi, const Real& snap) {
  using std::abs;
  if (!g.lifts_off) {
    return phase_set::sticking;
  }
  auto near = [&](const Real& p) {
    Real d = abs(phi - p);
    return d <= snap || Real(1) - d <= snap;
  };
  if (near(g.tau_d)) return phase_set::detachment;
  if (near(g.tau_a)) return phase_set::attachment;
  return (phi > g.tau_d && phi < g.tau_a) ? phase_set::lift_off : phase_set::sticking;
}

}  // namespace chatter
