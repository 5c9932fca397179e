#include "chatter/io/real_text.hpp"

#include <gtest/gtest.h>

#include "chatter/error.hpp"
#include "chatter/real_types.hpp"

namespace chatter {
namespace {

TEST(RealText, DecimalSyntax) {
  for (const char* ok : {"1", "-2.5", "+.5", "5.", "1e-300", "3.25E+4", "0"}) EXPECT_TRUE(is_decimal_syntax(ok)) << ok;
  for (const char* bad : {"", ".", "e5", "1e", "1.2.3", "nan", "inf", "0x10", "1,5", " 1", "1 ", "--1", "1e+"})
    EXPECT_FALSE(is_decimal_syntax(bad)) << bad;
}

TEST(RealText, NegativeAsTyped) {
  EXPECT_TRUE(is_negative_decimal("-1e-400"));  // rounds to -0 in double, negative all the same
  EXPECT_TRUE(is_negative_decimal("-0.0001"));
  EXPECT_TRUE(is_negative_decimal("-.5e3"));
  EXPECT_FALSE(is_negative_decimal("-0"));
  EXPECT_FALSE(is_negative_decimal("-0.000e-7"));  // the exponent's digits do not count
  EXPECT_FALSE(is_negative_decimal("1e-400"));
  EXPECT_FALSE(is_negative_decimal(""));
}

TEST(RealText, ParsesEachPrecisionFromTheText) {
  EXPECT_EQ(parse_real<double>("0.1"), 0.1);
  EXPECT_EQ(parse_real<double>("+2"), 2.0);
  EXPECT_EQ(parse_real<long double>("0.1"), 0.1L);
  // 0.1 in quad and in 50 digits is not the double 0.1: the text is parsed at that precision.
  EXPECT_NE(parse_real<quad>("0.1"), quad(0.1));
  EXPECT_LT(abs(parse_real<quad>("0.1") * 10 - 1), quad(1e-33));
  EXPECT_LT(abs(parse_real<mpfr50>("0.1") * 10 - 1), mpfr50("1e-49"));
  EXPECT_EQ(parse_real<double>("1e-320"), 1e-320);  // subnormal is a value
  EXPECT_EQ(parse_real<double>("1e-400"), 0.0);     // so is underflow to zero
}

TEST(RealText, RejectsWithTheTextInTheMessage) {
  for (const char* bad : {"nan", "inf", "abc", "1x", "1e999"}) {
    try {
      parse_real<double>(bad);
      ADD_FAILURE() << bad;
    } catch (const error& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(parse_real<quad>("1e99999"), error);
  EXPECT_THROW(parse_real<mpfr50>("nan"), error);
}

TEST(RealText, FormatsWithRoundTripDigits) {
  EXPECT_EQ(format_real(0.1), "0.10000000000000001");
  EXPECT_EQ(format_real(1.0), "1");
  EXPECT_EQ(parse_real<double>(format_real(1.0 / 3)), 1.0 / 3);
  const quad q = parse_real<quad>("1") / 3;
  EXPECT_EQ(parse_real<quad>(format_real(q)), q);
  const mpfr50 m = parse_real<mpfr50>("2") / 7;
  EXPECT_EQ(parse_real<mpfr50>(format_real(m)), m);
  EXPECT_EQ(format_real(q).size(), 38U);  // "0." and 36 digits
}

// Found by fuzz/fuzz_real_text.cpp: MPFR overflows its exponent on a huge negative exponent after
// leading zeros and returned infinity ("outside the range") for what double and quad read as 0.
TEST(RealText, FarBelowMpfrsRangeIsZeroAndFarAboveIsRefused) {
  const char* tiny = "0.0000000000001e-3240000000000000000000000000000000";
  EXPECT_EQ(parse_real<double>(tiny), 0.0);
  EXPECT_EQ(parse_real<mpfr50>(tiny), 0);
  EXPECT_TRUE(signbit(parse_real<mpfr50>("-0.001e-99999999999999999999")));
  EXPECT_EQ(parse_real<mpfr50>("1e-400000000"), 0);  // below MPFR's range: MPFR's own underflow
  EXPECT_THROW(parse_real<mpfr50>("0.0001e99999999999999999999"), error);
  EXPECT_THROW(parse_real<mpfr50>("1e400000000"), error);
  EXPECT_GT(parse_real<mpfr50>("1e300000000"), 0);  // within it
  const precision_scope<mpfr_dynamic> digits(30);
  EXPECT_EQ(parse_real<mpfr_dynamic>(tiny), 0);
}

// Found by fuzz/fuzz_real_text.cpp: MPFR's -0 must be written "-0"; "0" parses back to +0.
TEST(RealText, MinusZeroKeepsItsSignInEveryPrecision) {
  EXPECT_EQ(format_real(-0.0), "-0");
  EXPECT_EQ(format_real(-0.0L), "-0");
  EXPECT_EQ(format_real(parse_real<quad>("-0")), "-0");
  EXPECT_EQ(format_real(parse_real<mpfr50>("-0")), "-0");
  EXPECT_TRUE(signbit(parse_real<mpfr50>(format_real(parse_real<mpfr50>("-0")))));
  EXPECT_EQ(format_real(parse_real<mpfr50>("0")), "0");
}

TEST(RealText, CommonPrefixIsATruncationWithItsDigits) {
  const decimal_prefix p = common_decimal_prefix("1.2234689941404407", "1.2234689941404409");
  EXPECT_EQ(p.text, "1.223468994140440");
  EXPECT_EQ(p.digits, 16);
  EXPECT_EQ(common_decimal_prefix("0.00123", "0.00129").digits, 2);  // leading zeros do not count
  EXPECT_EQ(common_decimal_prefix("1.5", "2.5").text, "");
  EXPECT_EQ(common_decimal_prefix("1.5", "1.7").text, "1");    // no dangling point
  EXPECT_EQ(common_decimal_prefix("1e-5", "1e-6").text, "1");  // never into the exponent
}

}  // namespace
}  // namespace chatter
