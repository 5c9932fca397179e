#include "chatter/roots/bracketed_newton.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "chatter/real_types.hpp"

namespace chatter {
namespace {

TEST(BracketedNewton, FindsASimpleRootToTheTolerance) {
  // f(x) = 2 - x^2, positive left of sqrt(2).
  auto f = [](double x) { return newton_sample<double>{2 - x * x, -2 * x}; };
  const tolerance<double> tol;
  const root_bracket<double> r = bracketed_newton<double>(f, 0.0, 4.0, 4.0, tol);
  EXPECT_NEAR(r.root, std::sqrt(2.0), 4 * tol.relative());
  EXPECT_LE(r.lo, r.root);
  EXPECT_GE(r.hi, r.root);
  EXPECT_LT(r.evaluations, 12);
}

TEST(BracketedNewton, HalleyNeedsFewerStepsThanNewton) {
  auto newton = [](double x) { return newton_sample<double>{std::exp(-x) - 0.001, -std::exp(-x)}; };
  auto halley = [](double x) { return newton_sample<double>{std::exp(-x) - 0.001, -std::exp(-x), std::exp(-x)}; };
  const root_bracket<double> n = bracketed_newton<double>(newton, 0.0, 20.0, 3.0, tolerance<double>{});
  const root_bracket<double> h = bracketed_newton<double>(halley, 0.0, 20.0, 3.0, tolerance<double>{});
  EXPECT_NEAR(h.root, std::log(1000.0), 1e-14);
  EXPECT_NEAR(n.root, std::log(1000.0), 1e-14);
  EXPECT_LT(h.evaluations, n.evaluations);
}

TEST(BracketedNewton, ReachesTinyRootsInFewSteps) {
  // Root 1e-280 in [1e-300, 1] with a misleading derivative: geometric bisection
  // keeps the cost at dozens of evaluations where arithmetic bisection needs ~900.
  auto f = [](double x) { return newton_sample<double>{std::log(1e-280 / x), 1.0}; };
  const root_bracket<double> r = bracketed_newton<double>(f, 1e-300, 1.0, 0.5, tolerance<double>{});
  EXPECT_NEAR(r.root / 1e-280, 1.0, 1e-13);
  EXPECT_LT(r.evaluations, 120);
}

TEST(BracketedNewton, HalleysStepSurvivesSubnormalValues) {
  // f = x0^2 - x^2 with x0 = 1e-157: f is subnormal near the root, and f f' (1e-471) underflows.
  // Formed from those products Halley's step rounded to 0 and the start passed for the root.
  const double x0 = 1e-157;
  auto f = [&](double x) { return newton_sample<double>{x0 * x0 - x * x, -2 * x, -2}; };
  const root_bracket<double> r = bracketed_newton<double>(f, 1e-160, 1.0, 0.8e-157, tolerance<double>{});
  // x0^2 = 1e-314 keeps 33 bits as a subnormal, so does the root.
  EXPECT_NEAR(r.root, x0, 1e-9 * x0);
}

TEST(BracketedNewton, SaysWhyItStopped) {
  auto sqrt2 = [](double x) { return newton_sample<double>{2 - x * x, -2 * x}; };
  const root_bracket<double> c = bracketed_newton<double>(sqrt2, 0.0, 4.0, 1.0, tolerance<double>{});
  EXPECT_EQ(c.reason, root_stop::converged);
  EXPECT_TRUE(c.converged());
  auto line = [](double x) { return newton_sample<double>{0.5 - x, -1}; };
  EXPECT_EQ(bracketed_newton<double>(line, 0.0, 1.0, 0.5, tolerance<double>{}).reason, root_stop::exact);
  // A step (no root, a sign change at 1/3) with a useless slope: only bisection gets there.
  auto step = [](double x) { return newton_sample<double>{x < 1.0 / 3 ? 1.0 : -1.0, -1e-300}; };
  const root_bracket<double> b = bracketed_newton<double>(step, 0.0, 1.0, 0.9, tolerance<double>(20));
  EXPECT_EQ(b.reason, root_stop::bracketed);
  EXPECT_NEAR(b.root, 1.0 / 3, 1e-5);
  // Asked for 200 bits, double runs out of resolution first.
  const root_bracket<double> res = bracketed_newton<double>(step, 0.0, 1.0, 0.9, tolerance<double>(200));
  EXPECT_EQ(res.reason, root_stop::resolution);
  EXPECT_TRUE(res.converged());
  auto stop = [](double x) { return newton_sample<double>{1 - x, -1, 0, 0, true}; };
  const root_bracket<double> s = bracketed_newton<double>(stop, 0.0, 2.0, 0.5, tolerance<double>{});
  EXPECT_EQ(s.reason, root_stop::sampled);
  EXPECT_FALSE(s.converged());
}

TEST(BracketedNewton, WorksInFiftyDigits) {
  auto f = [](const mpfr50& x) { return newton_sample<mpfr50>{2 - x * x, -2 * x}; };
  const tolerance<mpfr50> tol;
  const root_bracket<mpfr50> r = bracketed_newton<mpfr50>(f, mpfr50(0), mpfr50(4), mpfr50(1), tol);
  EXPECT_LT(abs(r.root - sqrt(mpfr50(2))), mpfr50("1e-48"));
}

TEST(BracketedNewton, StopsWhenTheSampleSaysSo) {
  int calls = 0;
  auto f = [&](double x) {
    ++calls;
    return newton_sample<double>{1 - x, -1.0, 0.0, 0.0, true};
  };
  const root_bracket<double> r = bracketed_newton<double>(f, 0.0, 2.0, 0.5, tolerance<double>{});
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(r.last_x, 0.5);
}

}  // namespace
}  // namespace chatter
