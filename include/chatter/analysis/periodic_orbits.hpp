#pragma once
// Periodic orbits of P and their stability.
//
// The Jacobian of P at a flight step follows from implicit differentiation of the
// landing condition G(tau, w, tau') = xi(tau' - tau) = 0 (eq. 16) and of eq. (17):
//   G_tau' = xi'(s) (the relative velocity at landing), G_w = s, G_tau = 2 c(tau) s - w,
//   dtau'/dtau = -(2 c(tau) s - w) / xi'(s),   dtau'/dw = -s / xi'(s),
//   dw'/dtau = 2 r c(tau') dtau'/dtau - 2 r c(tau),   dw'/dw = 2 r c(tau') dtau'/dw - r,
// with s = tau' - tau and c the phase function.
//
// Period-1 orbits with integer flight time n (paper, section 4): w* = 2 r n / (1 + r) and
// cos 2 pi tau* = -kappa_sn(n) / kappa, kappa_sn(n) = n pi (1 - r) / (1 + r). There the
// Jacobian has determinant r^2 and trace c* (1 + r)^2 - 2 r, c* = 1 -+ sqrt(kappa^2 - kappa_sn^2)
// on the two branches. The branch with sin 2 pi tau* < 0 is stable from kappa_sn(n) up to the
// period doubling where an eigenvalue reaches -1, c* = -((1 - r)/(1 + r))^2:
//   kappa_pd(n) = sqrt(kappa_sn(n)^2 + (1 + ((1 - r)/(1 + r))^2)^2).
// (A branch counts only where its flight stays above the table before s = n: `genuine`.)
#include <array>
#include <cmath>
#include <complex>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "chatter/error.hpp"
#include "chatter/impact_map.hpp"
#include "chatter/model/phase.hpp"

namespace chatter {

template <real_number Real>
using matrix2 = std::array<std::array<Real, 2>, 2>;

template <real_number Real>
matrix2<Real> multiply(const matrix2<Real>& a, const matrix2<Real>& b) {
  matrix2<Real> c{};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) c[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j];
  }
  return c;
}

// Eigenvalues of a 2x2 matrix (complex when the discriminant is negative).
template <real_number Real>
std::array<std::complex<double>, 2> eigenvalues(const matrix2<Real>& m) {
  const double t = static_cast<double>(m[0][0] + m[1][1]);
  const double d = static_cast<double>(m[0][0] * m[1][1] - m[0][1] * m[1][0]);
  const std::complex<double> root = std::sqrt(std::complex<double>(t * t / 4 - d));
  return {t / 2 + root, t / 2 - root};
}

// The Jacobian d(tau', w') / d(tau, w) of P at x, given its step s = P(x), for a flight step
// (w > 0, or w = 0 in L, with a transversal landing). Throws for stick, rest and grazing steps,
// where P is not differentiable in this sense.
template <real_number Real>
matrix2<Real> jacobian(const impact_map<Real>& map, const impact_state<Real>& x, const step_result<Real>& s) {
  if (s.what != event::flight) throw error("jacobian: P is differentiable only at flight steps");
  const Real& kappa = map.params().kappa();
  const Real& r = map.params().r();
  const Real c0 = phase_function(kappa, x.tau);
  const Real c1 = phase_function(kappa, s.state.tau);
  const Real landing_velocity = -s.state.w / r;  // xi'(s) < 0
  const Real dt_dtau = -(2 * c0 * s.flight_time - x.w) / landing_velocity;
  const Real dt_dw = -s.flight_time / landing_velocity;
  return {{{dt_dtau, dt_dw}, {2 * r * c1 * dt_dtau - 2 * r * c0, 2 * r * c1 * dt_dw - r}}};
}

// The same from x alone (one step of P).
template <real_number Real>
matrix2<Real> jacobian(const impact_map<Real>& map, const impact_state<Real>& x) {
  return jacobian(map, x, map.forward(x));
}

template <real_number Real>
Real saddle_node_kappa(int n, const Real& r) {
  return Real(n) * pi<Real>() * (1 - r) / (1 + r);
}

template <real_number Real>
Real period_doubling_kappa(int n, const Real& r) {
  using std::sqrt;
  const Real q = (1 - r) / (1 + r);
  const Real sn = saddle_node_kappa(n, r);
  const Real a = 1 + q * q;
  return sqrt(sn * sn + a * a);
}

template <real_number Real>
struct period_one_orbit {
  int n;                 // flight time, in periods
  bool lower_branch;     // sin 2 pi tau* < 0: the branch that is stable up to kappa_pd(n)
  impact_state<Real> x;  // tau* in [0, 1), w*
  matrix2<Real> jacobian;
  std::array<std::complex<double>, 2> multipliers;
  bool stable;   // both multipliers inside the unit circle
  bool genuine;  // P(x) = x + (n, 0): the flight does not touch the table before s = n
};

// Both period-1 orbits with flight time n, if kappa >= kappa_sn(n).
template <real_number Real>
std::vector<period_one_orbit<Real>> period_one_orbits(const impact_map<Real>& map, int n) {
  using std::abs;
  using std::acos;
  const Real& kappa = map.params().kappa();
  const Real& r = map.params().r();
  std::vector<period_one_orbit<Real>> out;
  if (!(kappa > Real(0)) || saddle_node_kappa(n, r) > kappa) return out;
  const Real angle = acos(-saddle_node_kappa(n, r) / kappa);  // in [pi/2, pi]
  const Real w = 2 * r * Real(n) / (1 + r);
  for (bool lower : {true, false}) {
    // lower branch: theta in (pi, 3 pi/2], sin < 0; upper: theta = angle, sin >= 0.
    const Real theta = lower ? Real(two_pi<Real>() - angle) : angle;
    const impact_state<Real> x{theta / two_pi<Real>(), w};
    period_one_orbit<Real> o{n, lower, x, {}, {}, false, false};
    const step_result<Real> s = map.forward(x);
    o.genuine =
        s.what == event::flight && abs(s.state.tau - (x.tau + Real(n))) < Real(1e-9) && abs(s.state.w - w) < Real(1e-9);
    if (o.genuine) {
      o.jacobian = jacobian(map, x);
      o.multipliers = eigenvalues(o.jacobian);
      o.stable = std::abs(o.multipliers[0]) < 1 && std::abs(o.multipliers[1]) < 1;
    }
    out.push_back(o);
  }
  return out;
}

}  // namespace chatter

namespace chatter {

template <real_number Real>
struct periodic_orbit {
  impact_state<Real> x;                             // one point of the orbit
  int impacts;                                      // p: impacts per period
  std::int64_t periods;                             // m: excitation periods per period of the orbit
  matrix2<Real> monodromy;                          // Jacobian of P^p at x
  std::array<std::complex<double>, 2> multipliers;  // Floquet multipliers
  Real residual;                                    // |P^p(x) - x - (m, 0)|
  int iterations;
};

// Newton's method for an orbit with p impacts in m excitation periods, P^p(x) = x + (m, 0),
// from a nearby start (a point of a brute-force diagram, say). Every step must be a
// flight (the Jacobian is the product of the steps'). Throws chatter::error if it does
// not converge within 50 iterations.
template <real_number Real>
periodic_orbit<Real> find_periodic_orbit(const impact_map<Real>& map, impact_state<Real> x, int p, std::int64_t m) {
  using std::abs;
  if (p < 1 || m < 0) throw error("periodic orbit: p >= 1 impacts in m >= 0 periods");
  const Real tolerance = 64 * epsilon<Real>() * Real(1 + m);
  for (int it = 1; it <= 50; ++it) {
    matrix2<Real> product{{{Real(1), Real(0)}, {Real(0), Real(1)}}};
    impact_state<Real> y = x;
    for (int k = 0; k < p; ++k) {
      const step_result<Real> step = map.forward(y);
      if (step.what != event::flight) {
        throw error("periodic orbit: impact " + std::to_string(k + 1) + " of Newton's iterate " + std::to_string(it) +
                    " ends in " + std::string(to_string(step.what)) +
                    ", not in a flight; the method needs p flights (start nearer the orbit)");
      }
      product = multiply(jacobian(map, y, step), product);
      y = step.state;
    }
    const Real f0 = y.tau - x.tau - Real(m);
    const Real f1 = y.w - x.w;
    const Real residual = abs(f0) + abs(f1);
    if (residual <= tolerance) return {x, p, m, product, eigenvalues(product), residual, it};
    // (J - I) dx = -F
    const Real a = product[0][0] - 1, b = product[0][1], c = product[1][0], d = product[1][1] - 1;
    const Real det = a * d - b * c;
    if (det == Real(0)) throw error("periodic orbit: singular Newton step (a multiplier equals 1)");
    x.tau -= (d * f0 - b * f1) / det;
    x.w -= (a * f1 - c * f0) / det;
    if (!(x.w > Real(0))) throw error("periodic orbit: Newton left the region w > 0");
  }
  throw error("periodic orbit: Newton's method did not converge in 50 iterations");
}

}  // namespace chatter
