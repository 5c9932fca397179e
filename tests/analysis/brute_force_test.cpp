#include "chatter/analysis/brute_force.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "chatter/io/grid_text.hpp"

namespace chatter {
namespace {

brute_force_settings<double> small(zeno_policy z) {
  brute_force_settings<double> s{parse_grid<double>("0.3:2.0:40"), 0.8};
  s.transient = 300;
  s.record = 10;
  s.initial_conditions = 6;
  s.zeno = z;
  return s;
}

TEST(BruteForce, SameResultForAnyThreadCount) {
  for (zeno_policy z : {zeno_policy::resolve, zeno_policy::stall}) {
    const auto none = [](std::int64_t, std::int64_t) {};
    const brute_force_diagram<double> one = brute_force(small(z), 1, none);
    const brute_force_diagram<double> two = brute_force(small(z), 2, none);
    const brute_force_diagram<double> five = brute_force(small(z), 5, none);
    ASSERT_EQ(one.points.size(), 40U * 6 * 10);
    for (std::size_t i = 0; i < one.points.size(); ++i) {
      EXPECT_EQ(one.points[i].flight_time, two.points[i].flight_time);
      EXPECT_EQ(one.points[i].phase, five.points[i].phase);
      EXPECT_EQ(one.points[i].w, five.points[i].w);
    }
  }
}

TEST(BruteForce, InitialConditionsDependOnlyOnTheSeed) {
  const brute_force_settings<double> s = small(zeno_policy::resolve);
  brute_force_settings<double> other = s;
  other.seed = 2;
  double top = 0;
  for (std::int64_t ic = 0; ic < 50; ++ic) {
    const impact_state<double> a = brute_force_initial_condition(s, ic);
    EXPECT_EQ(a, brute_force_initial_condition(s, ic));
    EXPECT_NE(a, brute_force_initial_condition(other, ic));
    EXPECT_GE(a.tau, 0.0);
    EXPECT_LT(a.tau, 1.0);
    EXPECT_GE(a.w, 0.0);
    EXPECT_LT(a.w, 5.0);
    top = std::max(top, a.w);
  }
  EXPECT_GT(top, 4.0);  // starts high enough for the n = 4 and 5 stripes
}

TEST(BruteForce, StripeOfThePeriodOneOrbitAtIntegerFlightTime) {
  // At kappa = 1.0, r = 0.8 the period-1 orbit with flight time 1 exists
  // (kappa_sn(1) = pi (1 - r) / (1 + r) = 0.349) and attracts: some trajectory must
  // record flight times 1 to the map's precision, with w = 2 r / (1 + r).
  brute_force_settings<double> s{parse_grid<double>("1.0:1.0:1"), 0.8};
  s.transient = 2000;
  s.initial_conditions = 10;
  const brute_force_diagram<double> d = brute_force(s, 2, [](std::int64_t, std::int64_t) {});
  int on_stripe = 0;
  for (const diagram_point<double>& p : d.points) {
    if (std::abs(p.flight_time - 1.0) < 1e-9) {
      ++on_stripe;
      EXPECT_NEAR(p.w, 2 * 0.8 / 1.8, 1e-9);
    }
  }
  EXPECT_GT(on_stripe, 0);
}

TEST(BruteForce, StallEndsAtZeroFlightTime) {
  // Under stall a chattering trajectory sticks at its accumulation point: its
  // remaining points sit at zero flight time and w = 0 (the paper's line at the bottom).
  brute_force_settings<double> s = small(zeno_policy::stall);
  const brute_force_diagram<double> d = brute_force(s, 2, [](std::int64_t, std::int64_t) {});
  int stuck = 0;
  for (const diagram_point<double>& p : d.points) {
    if (p.what == event::stuck) {
      ++stuck;
      EXPECT_LT(p.flight_time, 1e-6);  // the summed tail, then zero for good
      EXPECT_EQ(p.w, 0.0);
    }
  }
  EXPECT_GT(stuck, 0);
}

TEST(Grid, ParsesAndRejects) {
  const linear_grid<double> g = parse_grid<double>("0.3:2.2:1000");
  EXPECT_EQ(g.n, 1000);
  EXPECT_EQ(g[0], 0.3);
  EXPECT_EQ(g[999], 2.2);
  for (const char* bad : {"1:0:10", "1:2:0", "1:2", "1:2:3:4", "a:2:3", "1:2:-3", "1:2:", "1:1:5", "1:2:3.5"}) {
    EXPECT_THROW(parse_grid<double>(bad), error) << bad;
  }
  EXPECT_EQ(parse_grid<double>("1.5:1.5:1").n, 1);
}

}  // namespace
}  // namespace chatter
