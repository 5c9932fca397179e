// The accumulation points of one orbit per policy: the pure map stops at the first, the exact
// motion passes it and meets more, and the counts are those of the orbit's own steps.
#include "chatter/analysis/accumulation_tally.hpp"

#include <gtest/gtest.h>

#include "chatter/chatter.hpp"

namespace chatter {
namespace {

accumulation_tally<double> tally(double kappa, zeno_policy policy, std::int64_t impacts) {
  const zeno_map<double> map(impact_map<double>(parameters<double>(kappa, 0.8)), policy);
  return tally_accumulations(map, impact_state<double>{0, 1}, impacts);
}

// kappa = 1.3: the orbit from (0, 1) settles on the chattering cycle of the detachment orbit
// (R = 13, period 4, proven: return-number --precision auto), one accumulation point per cycle.
TEST(TallyAccumulations, CountsTheOrbitsOwnAccumulationSteps) {
  const zeno_map<double> map(impact_map<double>(parameters<double>(1.3, 0.8)), zeno_policy::resolve);
  std::int64_t count = 0;
  iterate_periodic<double>(map, impact_state<double>{0, 1}, 3000, [&](std::int64_t, const step_result<double>& r) {
    count += r.what == event::accumulation ? 1 : 0;
  });
  const accumulation_tally<double> t = tally(1.3, zeno_policy::resolve, 3000);
  EXPECT_EQ(t.impacts, 3000);
  EXPECT_EQ(t.accumulations, count);
  EXPECT_GT(t.accumulations, 1);  // the exact motion lifts off again after each one
  EXPECT_NE(t.last, event::stuck);
}

TEST(TallyAccumulations, ThePureMapStopsAtTheFirst) {
  const accumulation_tally<double> resolve = tally(1.8, zeno_policy::resolve, 3000);
  const accumulation_tally<double> stall = tally(1.8, zeno_policy::stall, 3000);
  EXPECT_EQ(stall.accumulations, 1);
  EXPECT_EQ(stall.last, event::stuck);
  EXPECT_LT(stall.impacts, 3000);
  ASSERT_TRUE(stall.first_tau_inf && resolve.first_tau_inf);
  EXPECT_EQ(*stall.first_tau_inf, *resolve.first_tau_inf);  // the same orbit up to there
}

TEST(TallyAccumulations, CountsWhatTheGivenMapReports) {
  // The pure map P (forward_map) has no policy: it follows chattering impact by impact and
  // reports no accumulation point, where resolve meets several on the same orbit.
  const impact_map<double> map(parameters<double>(1.3, 0.8));
  const accumulation_tally<double> pure =
      tally_accumulations(forward_map<double>{map}, impact_state<double>{0.0, 1.0}, 3000);
  EXPECT_EQ(pure.accumulations, 0);
  EXPECT_FALSE(pure.first_tau_inf);
  EXPECT_GT(tally_accumulations(zeno_map<double>(map, zeno_policy::resolve), impact_state<double>{0.0, 1.0}, 3000)
                .accumulations,
            1);
}

TEST(TallyAccumulations, AnOrbitWithoutOneHasNoFirstPhase) {
  const accumulation_tally<double> t = tally(1.8, zeno_policy::resolve, 3);
  EXPECT_EQ(t.impacts, 3);
  EXPECT_EQ(t.accumulations, 0);
  EXPECT_FALSE(t.first_tau_inf);
}

TEST(TallyAccumulations, BelowLiftOffTheBallStaysAtRest) {
  const accumulation_tally<double> t = tally(0.5, zeno_policy::resolve, 1000);
  EXPECT_EQ(t.accumulations, 1);
  EXPECT_EQ(t.last, event::rest);
  EXPECT_LT(t.impacts, 1000);
}

}  // namespace
}  // namespace chatter
