// The grid parser A:B:N: its count rule holds at the boundary, whatever the number of digits.
#include "chatter/io/grid_text.hpp"

#include <gtest/gtest.h>

#include "chatter/error.hpp"
#include "chatter/real_types.hpp"

namespace chatter {
namespace {

TEST(ParseGrid, CountsUpToOneBillion) {
  EXPECT_EQ(parse_grid<double>("1:2:1000000000").n, 1000000000);
  EXPECT_EQ(parse_grid<double>("1:2:0001000").n, 1000);  // leading zeros are digits
}

TEST(ParseGrid, RejectsCountsBeyondOneBillionAndMalformedOnes) {
  for (const char* bad : {"1:2:1000000001", "1:2:9999999999", "1:2:99999999999999999999", "1:2:0", "1:2:", "1:2:+5",
                          "1:2:0x10", "1:2: 5", "1:2:5 ", "1:2:1e3"}) {
    EXPECT_THROW(parse_grid<double>(bad), error) << bad;
  }
}

TEST(ParseGrid, TheRangeRunsUpwardsAndOnePointIsOneValue) {
  EXPECT_THROW(parse_grid<double>("2:1:5"), error);
  EXPECT_THROW(parse_grid<double>("1:2:1"), error);
  const linear_grid<double> one = parse_grid<double>("1.5:1.5:1");
  EXPECT_EQ(one.n, 1);
  EXPECT_EQ(one[0], 1.5);
}

// Found by fuzz/fuzz_grid.cpp: -1e308:1e308:3 passes every rule of the syntax, yet its values are NaN and inf.
TEST(ParseGrid, RefusesARangeWhoseValuesWouldOverflow) {
  EXPECT_THROW(parse_grid<double>("-1e308:1e308:3"), error);
  EXPECT_THROW(parse_grid<double>("0:1.7e308:3"), error);  // (B - A) 2 overflows
  const linear_grid<double> wide = parse_grid<double>("-4e307:4e307:3");
  EXPECT_EQ(wide[0], -4e307);
  EXPECT_EQ(wide[1], 0.0);
  EXPECT_EQ(wide[2], 4e307);
  EXPECT_NO_THROW(parse_grid<quad>("-1e308:1e308:3"));  // quad has the range
}

}  // namespace
}  // namespace chatter
