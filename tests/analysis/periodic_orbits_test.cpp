#include "chatter/analysis/periodic_orbits.hpp"

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "chatter/analysis/brute_force.hpp"
#include "chatter/io/grid_text.hpp"
#include "chatter/real_types.hpp"

namespace chatter {
namespace {

TEST(PeriodicOrbits, JacobianMatchesFiniteDifferences) {
  // Central differences in quad (step 1e-12, error ~1e-24 plus rounding ~1e-22).
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double kappa : {0.8, 1.3, 2.0}) {
    const impact_map<double> map(parameters<double>(kappa, 0.8));
    const impact_map<quad> q{parameters<quad>(quad(kappa), quad(0.8))};
    int checked = 0;
    for (int i = 0; i < 60; ++i) {
      const impact_state<double> x{u(rng), 0.2 + 3 * u(rng)};
      const step_result<double> s = map.forward(x);
      if (s.what != event::flight || s.state.w < 1e-2) continue;  // away from grazing
      const matrix2<double> j = jacobian(map, x);
      const quad h("1e-12");
      auto at = [&](quad dt, quad dw) { return q.forward({quad(x.tau) + dt, quad(x.w) + dw}).state; };
      const impact_state<quad> tp = at(h, 0), tm = at(-h, 0), wp = at(0, h), wm = at(0, -h);
      const double fd[2][2] = {
          {static_cast<double>((tp.tau - tm.tau) / (2 * h)), static_cast<double>((wp.tau - wm.tau) / (2 * h))},
          {static_cast<double>((tp.w - tm.w) / (2 * h)), static_cast<double>((wp.w - wm.w) / (2 * h))}};
      for (int a = 0; a < 2; ++a) {
        for (int b = 0; b < 2; ++b) {
          EXPECT_NEAR(j[a][b], fd[a][b], 1e-8 * (1 + std::abs(fd[a][b]))) << kappa << " " << x.tau << " " << x.w;
        }
      }
      ++checked;
    }
    EXPECT_GT(checked, 30);
  }
}

TEST(PeriodicOrbits, DeterminantAndTraceAtTheIntegerFlightOrbits) {
  const double r = 0.8;
  for (int n = 1; n <= 3; ++n) {
    const double kappa = 0.5 * (saddle_node_kappa(n, r) + period_doubling_kappa(n, r));
    const impact_map<double> map(parameters<double>(kappa, r));
    for (const period_one_orbit<double>& o : period_one_orbits(map, n)) {
      if (!o.genuine) continue;
      const double det = o.jacobian[0][0] * o.jacobian[1][1] - o.jacobian[0][1] * o.jacobian[1][0];
      EXPECT_NEAR(det, r * r, 1e-10) << n;
      const double c = phase_function(kappa, o.x.tau);
      EXPECT_NEAR(o.jacobian[0][0] + o.jacobian[1][1], c * (1 + r) * (1 + r) - 2 * r, 1e-10);
      EXPECT_EQ(o.stable, o.lower_branch) << n;  // between kappa_sn and kappa_pd
    }
  }
}

TEST(PeriodicOrbits, PeriodDoublingWhereAMultiplierCrossesMinusOne) {
  const double r = 0.8;
  for (int n = 1; n <= 4; ++n) {
    const double pd = period_doubling_kappa(n, r);
    for (double side : {-1.0, 1.0}) {
      const impact_map<double> map(parameters<double>(pd + side * 1e-6, r));
      const period_one_orbit<double> o = period_one_orbits(map, n).front();
      ASSERT_TRUE(o.lower_branch);
      if (!o.genuine) continue;
      const double smallest = std::min(o.multipliers[0].real(), o.multipliers[1].real());
      if (side < 0) {
        EXPECT_GT(smallest, -1.0) << n;
      } else {
        EXPECT_LT(smallest, -1.0) << n;
      }
      EXPECT_NEAR(smallest, -1.0, 1e-4);
    }
  }
  // Reference values at r = 0.8 (closed form): kappa_sn(1) = pi / 9, kappa_pd(1) = 1.0708...
  EXPECT_NEAR(saddle_node_kappa(1, 0.8), M_PI / 9, 1e-15);
  EXPECT_NEAR(period_doubling_kappa(1, 0.8), std::sqrt(M_PI * M_PI / 81 + std::pow(1 + 1.0 / 81, 2)), 1e-15);
}

TEST(PeriodicOrbits, BruteForceStripesLieBetweenSaddleNodeAndPeriodDoubling) {
  // Where the stripe of flight time n exists in a brute-force diagram (some start ends
  // on flight time n with w = 2 r n / (1 + r)), the analysis says the stable branch
  // exists: kappa_sn(n) < kappa < kappa_pd(n). Checked inside (must find it) and just
  // beyond kappa_pd (must not), for n = 1, 2, 3, with 200 starts each (the n = 3 basin
  // is small: 40 random starts miss it at kappa = 1.29).
  const double r = 0.8;
  for (int n = 1; n <= 3; ++n) {
    const double sn = saddle_node_kappa(n, r), pd = period_doubling_kappa(n, r);
    const double w_star = 2 * r * n / (1 + r);
    for (double kappa : {sn + 0.6 * (pd - sn), sn + 0.85 * (pd - sn), pd + 0.02, pd + 0.05}) {
      brute_force_settings<double> s{parse_grid<double>(format_real(kappa) + ":" + format_real(kappa) + ":1"), r};
      s.transient = 3000;
      s.record = 4;
      s.initial_conditions = 200;
      const brute_force_diagram<double> d = brute_force(s, 2, [](std::int64_t, std::int64_t) {});
      bool found = false;
      for (const diagram_point<double>& p : d.points) {
        found = found || (std::abs(p.flight_time - n) < 1e-6 && std::abs(p.w - w_star) < 1e-6);
      }
      EXPECT_EQ(found, kappa < pd) << "n=" << n << " kappa=" << kappa << " (sn " << sn << ", pd " << pd << ")";
    }
  }
}

}  // namespace
}  // namespace chatter

namespace chatter {
namespace {

TEST(PeriodicOrbits, NewtonFindsThePeriodOneOrbitAndItsMultipliers) {
  const double kappa = 1.0, r = 0.8;
  const impact_map<double> map(parameters<double>(kappa, r));
  const period_one_orbit<double> exact = period_one_orbits(map, 1).front();
  const periodic_orbit<double> o = find_periodic_orbit(map, {exact.x.tau + 0.01, exact.x.w - 0.02}, 1, 1);
  EXPECT_NEAR(o.x.tau, exact.x.tau, 1e-13);
  EXPECT_NEAR(o.x.w, exact.x.w, 1e-13);
  EXPECT_NEAR(std::abs(o.multipliers[0]), r, 1e-12);  // complex pair of modulus sqrt(det) = r
  EXPECT_LT(o.iterations, 8);
}

TEST(PeriodicOrbits, NewtonFindsAPeriodTwoOrbitWithAnIntermediateImpact) {
  // Past kappa_pd(1) the stable orbit has two impacts per two periods with flight
  // times other than 1 (the paper's Fig. 7 kind). Start Newton from where a long
  // iteration settles; the orbit it finds is stable, its flight times add up to 2.
  const double r = 0.8, kappa = period_doubling_kappa(1, r) + 0.02;
  const impact_map<double> map(parameters<double>(kappa, r));
  const period_one_orbit<double> p1 = period_one_orbits(map, 1).front();
  impact_state<double> x{p1.x.tau + 1e-3, p1.x.w};
  for (int i = 0; i < 4000; ++i) {
    x = map.forward(x).state;
    x.tau -= std::floor(x.tau);
  }
  const periodic_orbit<double> o = find_periodic_orbit(map, x, 2, 2);
  const step_result<double> first = map.forward(o.x);
  const step_result<double> second = map.forward(first.state);
  EXPECT_GT(std::abs(first.flight_time - 1.0), 1e-3);
  EXPECT_NEAR(first.flight_time + second.flight_time, 2.0, 1e-12);
  EXPECT_LT(std::abs(o.multipliers[0]), 1.0);
  EXPECT_LT(std::abs(o.multipliers[1]), 1.0);
  // The product of the multipliers is det = r^4 (each impact contracts area by r^2 on a cycle).
  EXPECT_NEAR((o.multipliers[0] * o.multipliers[1]).real(), std::pow(r, 4), 1e-10);
}

TEST(PeriodicOrbits, NewtonRefusesNonsense) {
  const impact_map<double> map(parameters<double>(1.0, 0.8));
  EXPECT_THROW(find_periodic_orbit(map, {0.3, 1.0}, 0, 1), error);
  EXPECT_THROW(find_periodic_orbit(map, {0.3, 1.0}, 1, -1), error);
}

TEST(PeriodicOrbits, NewtonNamesTheStepThatIsNoFlight) {
  // At tau = 1e300 double has no phase left: the flight cannot be resolved and escapes.
  const impact_map<double> map(parameters<double>(1.8, 0.8));
  try {
    find_periodic_orbit(map, {1e300, 1.0}, 1, 1);
    FAIL() << "no error";
  } catch (const error& e) {
    EXPECT_NE(std::string(e.what()).find("impact 1 of Newton's iterate 1 ends in escape"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace chatter
