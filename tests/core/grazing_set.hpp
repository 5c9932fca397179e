#pragma once
// Points of the grazing set B^1 = P^-1(tau_g, 0), the states whose next impact grazes at tau_g:
// seven phases tau_g spread over the lift-off set of the fourth period, each with its preimage
// under the 50-digit map rounded to double. One step of P is discontinuous there.
#include <vector>

#include <gtest/gtest.h>

#include "chatter/chatter.hpp"

namespace chatter::testing_support {

struct grazing_point {
  double tau_g;                // where the flight from `start` grazes
  impact_state<double> start;  // on B^1, to double's rounding
};

inline std::vector<grazing_point> grazing_set_points(double kappa) {
  const impact_map<mpfr50> exact(parameters<mpfr50>(mpfr50(kappa), mpfr50(0.8)));
  const phase_geometry<double> g(kappa);
  std::vector<grazing_point> points;
  for (int j = 1; j < 8; ++j) {
    const double tau_g = 3 + g.tau_d + (g.tau_a - g.tau_d) * j / 8;
    const step_result<mpfr50> b = exact.backward({mpfr50(tau_g), mpfr50(0)});
    EXPECT_EQ(b.what, event::flight) << "kappa=" << kappa << " tau_g=" << tau_g;
    points.push_back({tau_g, {static_cast<double>(b.state.tau), static_cast<double>(b.state.w)}});
  }
  return points;
}

}  // namespace chatter::testing_support
