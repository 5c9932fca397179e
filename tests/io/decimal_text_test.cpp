#include "chatter/io/decimal_text.hpp"

#include <string>

#include <gtest/gtest.h>

#include "chatter/io/argument_text.hpp"
#include "chatter/model/parameters.hpp"

namespace chatter {
namespace {

std::string message_of(auto&& f) {
  try {
    f();
  } catch (const error& e) {
    return e.what();
  }
  return "no error";
}

TEST(DecimalText, AValueIsKeptAsTyped) {
  const decimal_parameter k = parse_decimal_value("kappa", "1.30", valid_kappa_enclosure, "");
  EXPECT_EQ(k.first, "1.30");
  EXPECT_EQ(k.last, "1.30");
  EXPECT_EQ(k.count, 1);
}

TEST(DecimalText, AGridIsItsPoints) {
  const auto g = parse_decimal_values("--kappa", "1.3:1.5:3", true, lifts_off_enclosure, lift_off_rule);
  ASSERT_EQ(g.size(), 3U);
  EXPECT_EQ(g[2].index, 2);
  EXPECT_EQ(g[2].first, "1.3");
  EXPECT_EQ(g[2].last, "1.5");
}

TEST(DecimalText, ErrorsNameTheArgumentAsGiven) {
  EXPECT_EQ(message_of([] { parse_decimal_value("kappa", "1.2.3", valid_kappa_enclosure, ""); }),
            "kappa: '1.2.3' is not a finite decimal number");
  EXPECT_EQ(message_of([] { parse_decimal_value("--r", "1", valid_r_enclosure, parameters<double>::r_rule); }),
            "--r '1': r must be finite and lie in (0, 1)");
  EXPECT_EQ(message_of([] { parse_decimal_value("kappa", "1.3:1.5:3", lifts_off_enclosure, lift_off_rule); }),
            "kappa: '1.3:1.5:3' is not a finite decimal number");
  EXPECT_EQ(message_of([] { parse_decimal_values("kappa", "1.5:1.3:3", true, lifts_off_enclosure, lift_off_rule); }),
            "kappa: '1.5:1.3:3': the range must run upwards, A < B");
  EXPECT_EQ(message_of([] { parse_decimal_value("w", "-1", valid_velocity_enclosure, velocity_rule); }),
            "w '-1': w must be >= 0");
  // 1 + 10^-30 is told apart from 1.
  EXPECT_EQ(message_of([] {
              parse_decimal_value("kappa", "1.000000000000000000000000000001", lifts_off_enclosure, lift_off_rule);
            }),
            "no error");
}

TEST(DecimalText, TheRulesOfTheProvenRuns) {
  EXPECT_EQ(message_of([] { check_proven_orbit("n", 100001, "zeno", zeno_policy::resolve, "precision"); }),
            "n 100001: at most 100000 impacts with precision auto");
  EXPECT_EQ(message_of([] { check_proven_orbit("-n", 3, "--zeno", zeno_policy::underflow, "--precision"); }),
            "--zeno underflow: a floating-point artefact, not available with --precision auto");
  EXPECT_EQ(message_of([] { check_proven_threshold_digits("digits", 30, "max_digits", 40); }),
            "digits 30: needs at least 50 working digits, more than max_digits 40");
  EXPECT_EQ(ladder_limit_rule("precision"), "the ladder's limit needs precision auto");
}

}  // namespace
}  // namespace chatter
