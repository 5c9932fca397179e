// The intervals between successive events, counted per multiple of the resolution.
#include "chatter/analysis/event_intervals.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace chatter {
namespace {

using counts = std::map<std::int64_t, std::int64_t>;

TEST(IntervalCounts, FewerThanTwoTimesHaveNoInterval) {
  EXPECT_TRUE(interval_counts(std::vector<double>{}, 0.1).empty());
  EXPECT_TRUE(interval_counts(std::vector<double>{3.5}, 0.1).empty());
}

TEST(IntervalCounts, APeriodicMotionRepeatsOneInterval) {
  // 15 periods between accumulation points, as the exact motion at kappa = 1.4, to rounding.
  const std::vector<double> times{0.7, 15.7, 30.7000001, 45.6999999};
  EXPECT_EQ(interval_counts(times, 0.1), (counts{{150, 3}}));
}

TEST(IntervalCounts, EachIntervalIsRoundedToTheNearestMultiple) {
  const std::vector<double> times{0, 14.96, 30.02, 42.5};  // 14.96, 15.06, 12.48
  EXPECT_EQ(interval_counts(times, 0.1), (counts{{125, 1}, {150, 1}, {151, 1}}));
  EXPECT_EQ(interval_counts(times, 1.0), (counts{{12, 1}, {15, 2}}));
}

}  // namespace
}  // namespace chatter
