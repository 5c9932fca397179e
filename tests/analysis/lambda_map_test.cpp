#include "chatter/analysis/lambda_map.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "chatter/real_types.hpp"

namespace chatter {
namespace {

TEST(LambdaMap, ClosedFormProperties) {
  for (double r : {0.05, 0.3, 0.8, 0.95}) {
    const double inf = lambda_fixed_point(r);
    EXPECT_GT(inf, 0.0);
    EXPECT_LT(inf, 2.0 / 3);
    EXPECT_NEAR(lambda_map(inf, r), inf, 1e-12) << r;
    EXPECT_NEAR(lambda_map(1e-6, r) / 1e-6, r, 1e-5);  // f(lambda) = r lambda + O(lambda^2)
    // 0 < f(lambda) < lambda below the fixed point (paper: chattering within the ICR).
    for (double l = 0.01; l < inf; l += 0.01) {
      EXPECT_GT(lambda_map(l, r), 0.0);
      EXPECT_LT(lambda_map(l, r), l);
    }
  }
  EXPECT_THROW(lambda_map(0.7, 0.8), error);
  EXPECT_THROW(lambda_fixed_point(1.0), error);
  // 50 digits: the fixed point to 1e-45.
  const mpfr50 inf50 = lambda_fixed_point(mpfr50("0.8"));
  EXPECT_LT(abs(lambda_map(inf50, mpfr50("0.8")) - inf50), mpfr50("1e-45"));
  EXPECT_NEAR(static_cast<double>(inf50), lambda_fixed_point(0.8), 1e-14);
}

TEST(LambdaMap, ParabolasMapOntoParabolasAsTheyShrink) {
  // Reference: the exact map P. Points of P_lambda at distance d before tau_D land on a
  // parabola whose lambda' tends to f(lambda) as d -> 0, with error O(d), and
  // (tau_D - tau') / d tends to 1 - Theta(lambda).
  for (double kappa : {1.2, 1.4, 2.0}) {
    const impact_map<double> map(parameters<double>(kappa, 0.8));
    for (double lambda : {0.1, 0.3, 0.5}) {
      double previous = 1;
      for (double d : {1e-3, 1e-4, 1e-5}) {
        const step_result<double> s = map.forward(parabola_point(map, lambda, d));
        ASSERT_EQ(s.what, event::flight);
        const double error = std::abs(parabola_lambda(map, s.state) - lambda_map(lambda, 0.8));
        EXPECT_LT(error, 60 * d) << kappa << " " << lambda << " " << d;  // measured up to 37 d (kappa 1.2, lambda 0.5)
        EXPECT_LT(error, 0.2 * previous) << "first-order convergence";
        previous = error;
        const double shrink = (map.phases().tau_d - (s.state.tau - std::floor(s.state.tau))) / d;
        EXPECT_NEAR(shrink, 1 - lambda_theta(lambda), 50 * d);
      }
    }
  }
}

TEST(LambdaMap, TheInvariantParabolaIsInvariant) {
  const impact_map<double> map(parameters<double>(1.4, 0.8));
  const double inf = lambda_fixed_point(0.8);
  for (double d : {1e-4, 1e-5}) {
    const step_result<double> s = map.forward(parabola_point(map, inf, d));
    EXPECT_NEAR(parabola_lambda(map, s.state), inf, 30 * d);
  }
}

}  // namespace
}  // namespace chatter
