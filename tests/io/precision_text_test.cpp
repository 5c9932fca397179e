#include "chatter/io/precision_text.hpp"

#include <string>

#include <gtest/gtest.h>

#include "chatter/error.hpp"

namespace chatter {
namespace {

TEST(PrecisionText, NamesTheTypesWithTheirBits) {
  EXPECT_EQ(parse_precision("--precision", "double", {}).bits, 53);
  EXPECT_EQ(parse_precision("--precision", "long-double", {}).bits, std::numeric_limits<long double>::digits);
  EXPECT_EQ(parse_precision("--precision", "quad", {}).bits, 113);
  const precision_choice m = parse_precision("--precision", "mpfr50", {});
  EXPECT_EQ(m.digits10, 50U);
  EXPECT_EQ(as_runtime_mpfr(m).name, "mpfr");
  const precision_choice d = parse_precision("--precision", "mpfr:40", {.mpfr_digits = true});
  EXPECT_EQ(d.name, "mpfr");
  EXPECT_EQ(d.digits10, 40U);
  EXPECT_TRUE(parse_precision("--precision", "auto", {.proven = true}).proven());
}

TEST(PrecisionText, FormsACommandDoesNotAllowAreErrorsThatListWhatItDoes) {
  try {
    parse_precision("--precision", "auto", {});
    FAIL();
  } catch (const error& e) {
    EXPECT_EQ(std::string(e.what()), "--precision 'auto' is not one of double, long-double, quad, mpfr50");
  }
  EXPECT_THROW(parse_precision("--precision", "mpfr:5", {.mpfr_digits = true}), error);
  EXPECT_THROW(parse_precision("--precision", "mpfr:40", {}), error);
  EXPECT_EQ(precision_help({.mpfr_digits = true, .proven = true}), "double, long-double, quad, mpfr50, mpfr:D, auto");
}

TEST(PrecisionText, PairsNeedMoreBitsHigh) {
  const auto [low, high] = parse_precision_pair("--precision", "double,quad");
  EXPECT_EQ(low.name, "double");
  EXPECT_EQ(high.name, "quad");
  EXPECT_THROW(parse_precision_pair("--precision", "quad,double"), error);
  EXPECT_THROW(parse_precision_pair("--precision", "double"), error);
}

TEST(PrecisionText, DispatchesToTheType) {
  const int bits =
      with_precision(parse_precision("p", "quad", {}), []<class Real>() { return precision_bits<Real>(); });
  EXPECT_EQ(bits, 113);
}

}  // namespace
}  // namespace chatter
