#pragma once
// The lambda-map of the paper's section 5 (eqs. 22-25), after Budd and Dux: near the
// detachment point (tau_D, 0) the parabola
//   P_lambda = { w = -2 pi kappa cos(2 pi tau_D) lambda (tau_D - tau)^2, tau < tau_D }
// is mapped by P onto P_f(lambda), with
//   f(lambda) = -r (1 - (1 - lambda) / (1 - Theta(lambda))^2),
//   Theta(lambda) = 3/2 - sqrt(9/4 - 3 lambda),  0 < lambda < 2/3,
// and (tau_D - tau') = (1 - Theta(lambda)) (tau_D - tau) to leading order. f has one fixed
// point lambda_inf in (0, 2/3): the invariant parabola P_inf, the start of the invariant
// manifold from (tau_D, 0).
#include <cmath>

#include "chatter/error.hpp"
#include "chatter/impact_map.hpp"
#include "chatter/real.hpp"
#include "chatter/roots/bisection.hpp"

namespace chatter {

template <real_number Real>
Real lambda_theta(const Real& lambda) {
  using std::sqrt;
  return Real(3) / 2 - sqrt(Real(9) / 4 - 3 * lambda);
}

template <real_number Real>
Real lambda_map(const Real& lambda, const Real& r) {
  if (!(lambda > Real(0) && lambda < Real(2) / 3)) throw error("lambda map: lambda must lie in (0, 2/3)");
  const Real t = Real(1) - lambda_theta(lambda);
  return -r * (Real(1) - (Real(1) - lambda) / (t * t));
}

// The fixed point of f in (0, 2/3), by bisection on the sign of f(lambda) - lambda, which is
// negative near 0 (f ~ r lambda) and grows without bound towards 2/3; to 2 ulps of the type.
template <real_number Real>
Real lambda_fixed_point(const Real& r) {
  if (!(r > Real(0) && r < Real(1))) throw error("lambda map: r must lie in (0, 1)");
  auto side = [&](const Real& lambda) {
    return lambda_map(lambda, r) - lambda < Real(0) ? bracket_side::lo : bracket_side::hi;
  };
  const bisection_result<Real> b = bisect(side, epsilon<Real>(), Real(Real(2) / 3 * (Real(1) - epsilon<Real>())),
                                          tolerance<Real>(precision_bits<Real>() - 2));
  if (!b.converged()) throw error("internal: the fixed point of the lambda map did not converge");
  return b.midpoint();
}

// The parabola's coefficient -2 pi kappa cos(2 pi tau_D) > 0 (kappa > 1).
template <real_number Real>
Real parabola_coefficient(const impact_map<Real>& map) {
  if (!map.phases().lifts_off) throw error("lambda map: needs kappa > 1 (a detachment phase)");
  return -two_pi<Real>() * map.params().kappa() * map.phases().cos_detachment;
}

// The point of P_lambda at distance d = tau_D - tau > 0 before the detachment phase.
template <real_number Real>
impact_state<Real> parabola_point(const impact_map<Real>& map, const Real& lambda, const Real& d) {
  return {map.phases().tau_d - d, parabola_coefficient(map) * lambda * d * d};
}

// lambda of the parabola through x (tau < tau_D in the same period).
template <real_number Real>
Real parabola_lambda(const impact_map<Real>& map, const impact_state<Real>& x) {
  const Real d = map.phases().tau_d - reduce_phase(x.tau);
  return x.w / (parabola_coefficient(map) * d * d);
}

}  // namespace chatter
