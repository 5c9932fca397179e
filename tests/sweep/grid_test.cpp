#include "chatter/sweep/grid.hpp"

#include <cstdint>
#include <set>
#include <vector>

#include <gtest/gtest.h>

namespace chatter {
namespace {

TEST(LinearGrid, HitsBothEndsExactly) {
  const linear_grid<double> g{0.3, 2.2, 1000};
  EXPECT_EQ(g[0], 0.3);
  EXPECT_EQ(g[999], 2.2);
  EXPECT_EQ((linear_grid<double>{1.5, 1.5, 1})[0], 1.5);
}

TEST(Mix64, IsSplitMix64) {
  // The first outputs of SplitMix64 from state 0 (Vigna's reference generator: its state
  // advances by the golden gamma, which mix64 adds before mixing).
  EXPECT_EQ(mix64(0), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(mix64(0x9E3779B97F4A7C15ULL), 0x6E789E6AA1B965F4ULL);
}

TEST(Uniform01, IsInTheUnitIntervalAndDependsOnEveryIndex) {
  std::set<double> seen;
  for (std::uint64_t i = 0; i < 4; ++i)
    for (std::uint64_t j = 0; j < 4; ++j)
      for (std::uint64_t k = 0; k < 4; ++k) {
        const double u = uniform01(7, i, j, k);
        EXPECT_GE(u, 0.0);
        EXPECT_LT(u, 1.0);
        EXPECT_EQ(u, uniform01(7, i, j, k));
        seen.insert(u);
      }
  EXPECT_EQ(seen.size(), 64U);
  EXPECT_NE(uniform01(7, 0, 0, 0), uniform01(8, 0, 0, 0));
}

TEST(LinearGrid, PointsAreTheIndexedValues) {
  const linear_grid<double> g{0.5, 0.95, 4};
  const std::vector<double> p = g.points();
  ASSERT_EQ(p.size(), 4U);
  for (std::int64_t i = 0; i < g.n; ++i) EXPECT_EQ(p[static_cast<std::size_t>(i)], g[i]);
}

}  // namespace
}  // namespace chatter
