// The proven return number: the values the two-precision check finds converged (return_number.hpp)
// are proven on balls, a precision too low for the transient is undecided (never a wrong proven
// value), and the ladder climbs to a deciding precision.
#include "chatter/analysis/proven_return_number.hpp"

#include <gtest/gtest.h>

namespace chatter {
namespace {

const decimal_parameter r08{"0.8", "0.8", 0, 1};

decimal_parameter value(const char* text) { return {text, text, 0, 1}; }

// Provenance: quad against mpfr:60 converge at these kappa with R = 33, 13, 43 and periods 7, 4, 15
// (return_number_test.cpp; the CLI's return-number --precision quad,mpfr:60).
TEST(ProvenReturnNumber, ProvesTheConvergedValues) {
  struct expected {
    const char* kappa;
    std::int64_t R;
    std::int64_t period;
  };
  for (const expected& e : {expected{"1.28", 33, 7}, expected{"1.3", 13, 4}, expected{"1.4", 43, 15}}) {
    const proven_return p = proven_return_number(value(e.kappa), r08, 10000, {});
    EXPECT_TRUE(p.proven) << e.kappa << ": " << p.reason;
    EXPECT_EQ(p.status, return_status::returned) << e.kappa;
    EXPECT_EQ(p.R, e.R) << e.kappa;
    EXPECT_EQ(p.period, e.period) << e.kappa;
    // tau_inf is enclosed tightly and lies in the period before the lift-off that repeats.
    EXPECT_LT(static_cast<double>(radius(p.tau_inf)), 1e-20) << e.kappa;
    EXPECT_GT(static_cast<double>(p.tau_inf), static_cast<double>(e.period) - 1) << e.kappa;
    EXPECT_LT(static_cast<double>(p.tau_inf), static_cast<double>(e.period) + 1) << e.kappa;
  }
}

TEST(ProvenReturnNumber, TooFewDigitsAreUndecidedNeverWrong) {
  // kappa = 1.4 needs about 50 digits for its 43 chaotic impacts; 20 digits cannot carry them.
  const proven_return low = proven_return_number_at(value("1.4"), r08, 10000, 20);
  EXPECT_FALSE(low.proven);
  EXPECT_EQ(low.status, return_status::undecided);
  EXPECT_FALSE(low.reason.empty());
  // The ladder from the same too-low rung climbs until it decides, and finds the same R.
  const proven_return climbed = proven_return_number(value("1.4"), r08, 10000, {20000, 20});
  EXPECT_TRUE(climbed.proven) << climbed.reason;
  EXPECT_EQ(climbed.R, 43);
  EXPECT_GT(climbed.runs, 1);
  EXPECT_GT(climbed.digits, 20);
}

TEST(ProvenReturnNumber, NoReturnWithinASmallBoundIsProven) {
  // R = 43 > R_max = 10: proven no-return, decided on the first 11 impacts.
  const proven_return p = proven_return_number(value("1.4"), r08, 10, {});
  EXPECT_TRUE(p.proven) << p.reason;
  EXPECT_EQ(p.status, return_status::no_return);
}

TEST(ProvenReturnNumber, TheCeilingStopsTheLadder) {
  const proven_return p = proven_return_number(value("1.4"), r08, 10000, {25, 20});
  EXPECT_FALSE(p.proven);
  EXPECT_EQ(p.digits, 25);
}

TEST(ProvenReturnNumber, AFailedRunThatLostItsDigitsSizesTheNextRung) {
  // 6032 digits lost at impact 8624 (0.696 a digit per impact): R_max = 10^4 impacts need about
  // 7000, so the next rung asks 1.15 times that rate over 10002 impacts, not twice 6032.
  proven_return failed;
  failed.digits = 6032;
  failed.impacts = 8624;
  const int next = next_rung_digits(failed, 10000);
  EXPECT_LT(next, 2 * failed.digits);
  EXPECT_GE(next, 30 + static_cast<int>(1.15 * (6032 - 30) / 8624.0 * 10002));
  // Early in a long transient the rate says more than twice: then twice, the ladder's step.
  failed.digits = 100;
  failed.impacts = 100;
  EXPECT_EQ(next_rung_digits(failed, 10000), 200);
  // A run that went (nearly) the whole way: a quarter more at least.
  failed.digits = 8000;
  failed.impacts = 10002;
  EXPECT_EQ(next_rung_digits(failed, 10000), 10000);
  failed.impacts = 0;
  EXPECT_EQ(next_rung_digits(failed, 10000), 16000);
}

TEST(ProvenReturnNumber, ANoReturnInDoubleStartsWithDigitsForAllOfRMax) {
  // Provenance: return-number --kappa 1.25:2:2000 --precision double: no return at grid point 10
  // (and a true no-return, proven at about 8000 digits).
  const decimal_parameter no_return{"1.25", "2", 10, 2000};
  EXPECT_EQ(estimated_start_digits(no_return, r08, 10000), 30 + 7502);
  // A return in double at R starts at 0.6 digits per impact of it: R = 43 at kappa = 1.4.
  EXPECT_EQ(estimated_start_digits(value("1.4"), r08, 10000), 30 + 26);
}

TEST(DecimalParameter, GridPointsAreEnclosedFromTheDecimals) {
  const std::vector<decimal_parameter> g = decimal_grid("1.25", "2", 4);
  ASSERT_EQ(g.size(), 4U);
  const precision_scope<ball> scope(40);
  EXPECT_TRUE(contains(g[1].enclose(), ball::from_decimal("1.5")));
  EXPECT_TRUE(contains(g[3].enclose(), ball::from_decimal("2")));
  EXPECT_DOUBLE_EQ(g[2].estimate(), 1.75);
}

}  // namespace
}  // namespace chatter
