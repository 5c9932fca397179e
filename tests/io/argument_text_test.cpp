#include "chatter/io/argument_text.hpp"

#include <string>

#include <gtest/gtest.h>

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

TEST(ArgumentText, ValuesThatBreakARuleNameTheArgumentTheTextAndTheRule) {
  EXPECT_EQ(
      message_of([] { parse_checked<double>("--r", "1.5", parameters<double>::valid_r, "r must lie in (0, 1)"); }),
      "--r '1.5': r must lie in (0, 1)");
  EXPECT_EQ(message_of([] { parse_option<double>("kappa", "nan"); }), "kappa: 'nan' is not a finite decimal number");
  EXPECT_EQ(message_of([] {
              check_argument<double>(
                  "w[3]", "-1.0", -1.0, [](double w) { return w >= 0; }, velocity_rule);
            }),
            "w[3] '-1.0': w must be >= 0");
  EXPECT_EQ(check_argument<double>(
                "w", "2", 2.0, [](double w) { return w >= 0; }, velocity_rule),
            2.0);
  // -1e-400 breaks w >= 0 as typed, although double rounds it to -0.
  EXPECT_EQ(message_of([] { parse_velocity<double>("--w", "-1e-400"); }), "--w '-1e-400': w must be >= 0");
}

TEST(ArgumentText, WholeNumbersHaveOneRule) {
  EXPECT_EQ(whole_number_error("12", 1, 100), "");
  EXPECT_EQ(whole_number_error("012", 1, 100), "'012' is not a whole number from 1 to 100");
  EXPECT_EQ(whole_number_error("1e3", 1, 100), "'1e3' is not a whole number from 1 to 100");
  EXPECT_EQ(whole_number_error("101", 1, 100), "'101' is not a whole number from 1 to 100");
  EXPECT_EQ(whole_number_error("", 1, 100), "'' is not a whole number from 1 to 100");
  EXPECT_EQ(parse_whole("-n", "-5", -10, 10), -5);
  EXPECT_EQ(message_of([] { check_whole("n", 0, 1, 9); }), "n: '0' is not a whole number from 1 to 9");
}

TEST(ArgumentText, ChoicesAndPolicies) {
  EXPECT_EQ(parse_choice("sets", "F", {"B", "F", "BF"}), 1U);
  EXPECT_EQ(message_of([] { parse_choice("sets", "X", {"B", "F"}); }), "sets: 'X' is not one of B, F");
  EXPECT_EQ(parse_zeno_policy("zeno", "resolve"), zeno_policy::resolve);
  EXPECT_EQ(parse_zeno_policy("zeno", "stall"), zeno_policy::stall);
  EXPECT_EQ(parse_zeno_policy("zeno", "underflow"), zeno_policy::underflow);
  EXPECT_EQ(message_of([] { parse_zeno_policy("--zeno", "Stall"); }),
            "--zeno: 'Stall' is not one of resolve, stall, underflow");
}

}  // namespace
}  // namespace chatter
