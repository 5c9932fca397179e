// floor_of against std::floor, bit for bit (the sign of a zero included): the double version
// truncates positive values below 2^52 through a 64-bit integer and rounds the others by adding
// 2^52, so the edges are the ties, the values just below and above a whole number, zeros,
// subnormals, the widths of 32-bit integers and the magnitudes at and past 2^52.
#include "chatter/real.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace {

// Equal bits, or both NaN.
bool same_floor(double x) {
  const double got = chatter::floor_of(x);
  const double want = std::floor(x);
  if (std::isnan(want)) return std::isnan(got);
  return std::bit_cast<std::uint64_t>(got) == std::bit_cast<std::uint64_t>(want);
}

TEST(FloorOf, EdgesAreStdFloorBitForBit) {
  using limits = std::numeric_limits<double>;
  std::vector<double> edges{0.0,
                            0.25,
                            0.5,
                            0.75,
                            1.0,
                            1.5,
                            2.5,
                            3.5,
                            0x1p31 + 0.5,
                            0x1p32 - 0.5,
                            0x1p52 - 0.5,
                            0x1p52 - 1.5,
                            0x1p52,
                            0x1p52 + 1,
                            0x1p53,
                            0x1p53 + 2,
                            0x1p80,
                            limits::denorm_min(),
                            limits::min(),
                            limits::epsilon(),
                            limits::max(),
                            limits::infinity(),
                            limits::quiet_NaN()};
  for (int k = 1; k < 70; ++k) {
    const double whole = std::ldexp(1.0, k / 2) + k;
    edges.push_back(whole);
    edges.push_back(std::nextafter(whole, 0.0));
    edges.push_back(std::nextafter(whole, limits::infinity()));
  }
  for (const double x : std::vector<double>(edges)) edges.push_back(-x);
  for (const double x : edges) EXPECT_TRUE(same_floor(x)) << x;
}

TEST(FloorOf, RandomDoublesAreStdFloorBitForBit) {
  std::mt19937_64 bits(20261221);
  std::uniform_real_distribution<double> uniform(-1e6, 1e6);
  int wrong = 0;
  for (int i = 0; i < 1000000; ++i) {
    const double any = std::bit_cast<double>(bits());  // every exponent, NaNs and infinities too
    const double phase = uniform(bits);                // the phases an orbit reduces
    const double near_whole = std::nextafter(std::round(phase), (i & 1) != 0 ? 1e7 : -1e7);
    wrong += !same_floor(any) + !same_floor(phase) + !same_floor(near_whole);
  }
  EXPECT_EQ(wrong, 0);
}

TEST(FloorOf, OtherTypesUseTheirFloor) {
  for (const long double x : {-2.5L, -0.0L, 0.75L, 1e30L}) {
    EXPECT_EQ(chatter::floor_of(x), std::floor(x));
    EXPECT_EQ(std::signbit(chatter::floor_of(x)), std::signbit(std::floor(x)));
  }
}

}  // namespace
