#include "chatter/model/parameters.hpp"

#include <limits>

#include <gtest/gtest.h>

namespace chatter {
namespace {

TEST(Parameters, AcceptsThePapersValues) {
  const parameters<double> p(1.1, 0.8);
  EXPECT_EQ(p.kappa(), 1.1);
  EXPECT_EQ(p.r(), 0.8);
  EXPECT_NO_THROW(parameters<double>(0.0, 0.5));  // a table at rest is allowed
}

TEST(Parameters, RejectsEachBrokenRule) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(parameters<double>(-0.1, 0.8), error);
  EXPECT_THROW(parameters<double>(nan, 0.8), error);
  EXPECT_THROW(parameters<double>(inf, 0.8), error);
  EXPECT_THROW(parameters<double>(1.0, 0.0), error);
  EXPECT_THROW(parameters<double>(1.0, 1.0), error);
  EXPECT_THROW(parameters<double>(1.0, nan), error);
  EXPECT_THROW(parameters<double>(1.0, -0.5), error);
}

}  // namespace
}  // namespace chatter
