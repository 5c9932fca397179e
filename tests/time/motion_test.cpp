#include "chatter/time/motion.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "chatter/iterate.hpp"

namespace chatter {
namespace {

TEST(Motion, ARunBeyondItsSegmentBudgetIsRefusedAsItReachesIt) {
  // Chattering at kappa = 1.2: some 80 segments a period, so 1000 are reached within 20 periods.
  const parameters<double> p(1.2, 0.8);
  const zeno_map<double> z{impact_map<double>{p}, zeno_policy::resolve};
  motion<double> m{p, 1000};
  std::int64_t steps = 0;
  try {
    simulate_events(m, z, 0.0, 0.0, 1.0, 1e300, [&](const auto&, const auto&) { ++steps; });
    FAIL() << "the run did not stop";
  } catch (const error& e) {
    EXPECT_NE(std::string(e.what()).find("more than 1000 segments before t_end"), std::string::npos) << e.what();
  }
  EXPECT_EQ(m.segments().size(), 1000U);
  EXPECT_GT(steps, 100);
  motion<double> enough{p, 1000};
  simulate_events(enough, z, 0.0, 0.0, 1.0, 5.0, [](const auto&, const auto&) {});
  EXPECT_LT(enough.segments().size(), 1000U);
}

// kappa = 1.3, from rest: the ball lifts off at tau_D, and the detachment orbit comes back to
// chattering after R = 13 impacts and then every 4 periods (proven: return-number --precision
// auto), with an accumulation point and a contact phase each time.
TEST(Motion, TouchesTheTableExactlyAtTheImpactsAndNeverBelow) {
  const parameters<double> p(1.3, 0.8);
  const zeno_map<double> z{impact_map<double>{p}, zeno_policy::resolve};
  motion<double> m{p};
  std::vector<double> impacts;
  const simulation_counts<double> c =
      simulate_events(m, z, 0.0, 0.0, 0.0, 100.0, [&](const impact_state<double>&, const step_result<double>& s) {
        if (s.what == event::flight) impacts.push_back(s.state.tau);
      });
  EXPECT_GT(c.impacts, 100);
  EXPECT_GT(c.accumulations, 0);
  EXPECT_GE(m.end(), 100.0);
  for (const motion_segment<double>& s : m.segments()) {
    const motion_sample<double> end = m.at(s, s.t1);
    EXPECT_NEAR(end.gap, 0.0, 1e-12);  // every segment ends on the table
    for (int j = 1; j < 20; ++j) {
      const motion_sample<double> in = m.at(s, s.t0 + (s.t1 - s.t0) * j / 20);
      EXPECT_GE(in.gap, 0.0);
      EXPECT_DOUBLE_EQ(in.ball, in.gap + in.table);
    }
  }
  // The segments tile the time axis.
  for (std::size_t i = 1; i < m.segments().size(); ++i) {
    EXPECT_EQ(m.segments()[i].t0, m.segments()[i - 1].t1);
  }
}

TEST(Motion, FromAnImpactStateItFollowsTheOrbit) {
  const parameters<double> p(1.1, 0.8);
  const zeno_map<double> z{impact_map<double>{p}, zeno_policy::resolve};
  motion<double> m{p};
  std::vector<double> seen;
  simulate_events(m, z, 0.0, 0.0, 1.0, 30.0,
                  [&](const impact_state<double>&, const step_result<double>& s) { seen.push_back(s.state.tau); });
  std::vector<double> orbit;
  iterate_periodic<double>(z, {0.0, 1.0}, static_cast<std::int64_t>(seen.size()),
                           [&](std::int64_t, const step_result<double>& s) { orbit.push_back(s.state.tau); });
  EXPECT_EQ(orbit, seen);
}

TEST(Motion, ADropFromAGapLandsWhereTheGapFirstCloses) {
  // From xi0 = 0.3 at rest relative to the table: the first landing is the first
  // zero of xi0 + flight, checked on a grid.
  const parameters<double> p(1.4, 0.8);
  const impact_map<double> map{p};
  const landing<double> l = first_landing_from_gap(map, 0.0, 0.3, 0.0);
  const flight_constants<double> k(1.4);
  const flight<double> f(k, 0.0, 0.0, 1.0, 0.3);
  for (int j = 0; j < 1000; ++j) EXPECT_GT(f.at(l.s * (j + 0.5) / 1000).gap, 0.0);
  EXPECT_NEAR(f.at(l.s).gap, 0.0, 1e-14);
  EXPECT_LT(l.velocity, 0.0);
}

TEST(Motion, RestingBallBelowOneGStaysOnTheTable) {
  const parameters<double> p(0.6, 0.8);
  const zeno_map<double> z{impact_map<double>{p}, zeno_policy::resolve};
  motion<double> m{p};
  const simulation_counts<double> c = simulate_events(m, z, 0.0, 0.0, 0.0, 10.0, [](const auto&, const auto&) {});
  EXPECT_EQ(c.last, event::rest);
  for (const motion_sample<double>& s : m.sample(100, 10.0)) {
    EXPECT_EQ(s.gap, 0.0);
    EXPECT_EQ(s.velocity, 0.0);
  }
}

TEST(Motion, ReportsOnlyTheEventsUpToTheEnd) {
  const parameters<double> p(1.4, 0.8);
  const zeno_map<double> z{impact_map<double>{p}, zeno_policy::resolve};
  // Dropped from xi = 0.5 the ball lands after t = 0.5 (free fall of sqrt(0.5 / 1) periods and more):
  // a run to 0.5 is one flight and no impact.
  motion<double> short_run{p};
  int seen = 0;
  const simulation_counts<double> c =
      simulate_events(short_run, z, 0.0, 0.5, 0.0, 0.5, [&](const auto&, const auto&) { ++seen; });
  EXPECT_EQ(seen, 0);
  EXPECT_EQ(c.impacts, 0);
  EXPECT_GE(short_run.end(), 0.5);  // the motion itself still covers the run
  // Over a longer run every event reported lies within it.
  for (const double t_end : {3.0, 7.25, 40.0}) {
    motion<double> m{p};
    std::int64_t impacts = 0;
    const simulation_counts<double> counts =
        simulate_events(m, z, 0.0, 0.5, 0.0, t_end, [&](const auto&, const step_result<double>& s) {
          EXPECT_LE(s.state.tau, t_end);
          impacts += s.what == event::flight || s.what == event::grazing || s.what == event::stick;
        });
    EXPECT_EQ(counts.impacts, impacts) << t_end;
    EXPECT_GE(m.end(), t_end);
  }
}

TEST(Motion, AFallFromFarAboveIsOneJumpNotAWalkOverEveryPeriod) {
  const parameters<double> p(1.4, 0.8);
  const impact_map<double> map{p};
  // From 1e12 the fall takes about 1e6 periods: xi = 1e12 - s^2 (s in periods, g = 2 here).
  const landing<double> l = first_landing_from_gap(map, 0.0, 1e12, 0.0);
  EXPECT_NEAR(l.s, 1e6, 10.0);
  EXPECT_LT(l.evaluations, 200);
}

}  // namespace
}  // namespace chatter
