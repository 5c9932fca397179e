// sin(pi x) and cos(pi x) in double against long double libm (64-bit significand), with the
// reference argument reduced exactly, so that only its 2^-64 rounding of pi r is left.
#include "chatter/sin_cos_pi.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace {

// The error of `value` in units in the last place of the double nearest the reference.
double ulps(double value, long double reference) {
  const double nearest = static_cast<double>(reference);
  if (nearest == 0.0) return value == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  const double ulp = std::ldexp(1.0, std::max(std::ilogb(nearest) - 52, -1074));
  return static_cast<double>(std::fabs(static_cast<long double>(value) - reference) / ulp);
}

struct worst {
  double sin = 0;
  double cos = 0;
};

// sin(pi x) and cos(pi x) in long double, reduced exactly to |r| <= 1/4 first: there the
// reference keeps its relative accuracy near the zeros, where pi x rounded would not.
void reference(double x, long double& s, long double& c) {
  const long double pi = 3.141592653589793238462643383279502884L;
  const long double y = std::fmod(static_cast<long double>(x), 2.0L);  // exact
  const long double n = std::nearbyint(2 * y);
  const long double r = y - n / 2;  // exact
  const long double sr = std::sin(pi * r);
  const long double cr = std::cos(pi * r);
  const int quadrant = static_cast<int>(n) & 3;
  const long double rotated_s[4] = {sr, cr, -sr, -cr};
  const long double rotated_c[4] = {cr, -sr, -cr, sr};
  s = rotated_s[quadrant];
  c = rotated_c[quadrant];
}

worst worst_over(double lo, double hi, int count, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> uniform(lo, hi);
  worst w;
  for (int i = 0; i < count; ++i) {
    const double x = uniform(random);
    double s = 0;
    double c = 0;
    chatter::sin_cos_pi(x, s, c);
    long double rs = 0;
    long double rc = 0;
    reference(x, rs, rc);
    w.sin = std::max(w.sin, ulps(s, rs));
    w.cos = std::max(w.cos, ulps(c, rc));
  }
  return w;
}

TEST(SinCosPi, WithinTwoUlpsOverThePeriodAndFar) {
  for (const auto& [lo, hi] :
       {std::pair{-2.0, 2.0}, std::pair{-0.01, 0.01}, std::pair{0.0, 1e6}, std::pair{1e12, 1e15}}) {
    const worst w = worst_over(lo, hi, 100000, 7);
    EXPECT_LE(w.sin, 2.0) << "x in [" << lo << ", " << hi << "]";
    EXPECT_LE(w.cos, 2.0) << "x in [" << lo << ", " << hi << "]";
  }
}

TEST(SinCosPi, ExactAtHalfIntegersAndSymmetric) {
  const double sines[4] = {0, 1, 0, -1};  // x = 0, 1/2, 1, 3/2
  for (int k = -8; k <= 8; ++k) {
    double s = 0;
    double c = 0;
    chatter::sin_cos_pi(k / 2.0, s, c);
    EXPECT_EQ(s, sines[((k % 4) + 4) % 4]) << k;
    EXPECT_EQ(c, sines[((k + 1) % 4 + 4) % 4]) << k;
  }
  for (const double x : {0.1, 0.3, 0.49, 0.75, 1.3, 123.456, 3e9}) {
    double s1 = 0;
    double c1 = 0;
    double s2 = 0;
    double c2 = 0;
    chatter::sin_cos_pi(x, s1, c1);
    chatter::sin_cos_pi(-x, s2, c2);
    EXPECT_EQ(s1, -s2) << x;
    EXPECT_EQ(c1, c2) << x;
  }
}

TEST(SinCosPi, TinyHugeAndNonFinite) {
  double s = 0;
  double c = 0;
  const long double pi = 3.141592653589793238462643383279502884L;
  for (const double x : {1e-300, 5e-324, 1e-20}) {
    chatter::sin_cos_pi(x, s, c);
    EXPECT_LE(ulps(s, pi * x), 2.0) << x;  // sin(pi x) = pi x to far below an ulp
    EXPECT_EQ(c, 1.0) << x;
  }
  chatter::sin_cos_pi(0x1p60 + 0x1p8, s, c);  // an even integer
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  chatter::sin_cos_pi(0x1p52 + 1, s, c);  // an odd integer
  EXPECT_EQ(c, -1.0);
  for (const double x : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::quiet_NaN()}) {
    chatter::sin_cos_pi(x, s, c);
    EXPECT_TRUE(std::isnan(s) && std::isnan(c)) << x;
  }
}

}  // namespace
