// The threshold kappa_hat(r) (paper, sections 3 and 6).
//
// Reference: kappa_hat(0.8) = 1.2234689941404407631062244688067778300699786840(47), r the
// exact decimal 0.8, by kappa_hat<mpfr50>(mpfr50("0.8")) (this library, a bracket of width
// 7e-52). kappa_hat<quad>(quad("0.8")) gives [1.22346899414044076310622446880676426,
// 1.22346899414044076310622446880678891]: the two agree to 32 digits. With r the double
// nearest 0.8 (0.8 + 4.4e-17) the threshold moves to 1.22346899414044071484...: the digits
// beyond the 16th belong to r's representation. The paper's kappa_hat ~ 1.225 is read off
// its Fig. 4.
#include "chatter/analysis/threshold.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "chatter/analysis/lambda_map.hpp"
#include "chatter/chatter.hpp"

namespace chatter {
namespace {

const char* const reference_08 = "1.22346899414044076310622446880677783";

TEST(Threshold, QuadBracketContainsTheMpfrValue) {
  const threshold_bracket<quad> b = kappa_hat<quad>(quad("0.8"), 90);  // 27 digits
  const quad ref(reference_08);
  EXPECT_EQ(b.reason, root_stop::bracketed);
  EXPECT_LT(b.below, ref);
  EXPECT_GT(b.above, ref);
  EXPECT_LT(b.above - b.below, quad("1e-26"));
}

TEST(Threshold, DoubleAgreesWithQuadToItsPrecision) {
  const threshold_bracket<double> b = kappa_hat<double>(0.8);
  const double ref = static_cast<double>(quad(reference_08));
  EXPECT_LE(b.below, ref);
  EXPECT_GE(b.above, ref);
  EXPECT_LT(b.above - b.below, 1e-13);
}

TEST(Threshold, PredicateOnBothSides) {
  const quad ref(reference_08);
  for (const char* offset : {"1e-20", "1e-12", "1e-6", "1e-3"}) {
    EXPECT_EQ(detachment_side(quad(ref - quad(offset)), quad("0.8")), threshold_side::below) << offset;
    EXPECT_EQ(detachment_side(quad(ref + quad(offset)), quad("0.8")), threshold_side::above) << offset;
  }
  // The paper's estimate 1.225 is just above the threshold; its Fig. 13 value 1.2 below.
  EXPECT_EQ(detachment_side(1.225, 0.8), threshold_side::above);
  EXPECT_EQ(detachment_side(1.2, 0.8), threshold_side::below);
  EXPECT_THROW(detachment_side(1.0, 0.8), error);
}

TEST(Threshold, PredicateIsMonotoneNearTheThreshold) {
  // Fine grids around kappa_hat at three scales: one change of side each.
  const double ref = static_cast<double>(quad(reference_08));
  for (double half : {1e-2, 1e-6, 1e-10}) {
    int changes = 0;
    threshold_side previous = threshold_side::below;
    for (int i = 0; i <= 200; ++i) {
      const double kappa = ref - half + 2 * half * i / 200;
      const threshold_side s = detachment_side(kappa, 0.8);
      ASSERT_NE(s, threshold_side::undecided) << kappa;
      if (s != previous) ++changes;
      previous = s;
    }
    EXPECT_EQ(changes, 1) << half;
    EXPECT_EQ(previous, threshold_side::above);
  }
}

TEST(Threshold, LambdaRunsOffTheInvariantParabola) {
  // Near the threshold the late impacts before tau_D + 1 lie near the invariant parabola;
  // lambda falls below lambda_inf just below kappa_hat and rises above it just above.
  const quad ref(reference_08);
  const quad lambda_inf = lambda_fixed_point(quad("0.8"));
  for (int sign : {-1, 1}) {
    const impact_map<quad> map{parameters<quad>(quad(ref + sign * quad("1e-15")), quad("0.8"))};
    const quad tau_d = map.phases().tau_d;
    quad closest = 1, lambda = 0;
    iterate_periodic<quad>(zeno_map<quad>{map, zeno_policy::resolve}, {tau_d, quad(0)}, 2000,
                           [&](std::int64_t, const step_result<quad>& s) {
                             if (s.what != event::flight || s.state.tau > tau_d + 1) return false;
                             const quad d = tau_d + 1 - s.state.tau;
                             if (d < quad("1e-4") && d < closest) {
                               closest = d;
                               lambda = parabola_lambda(map, s.state);
                             }
                             return true;
                           });
    EXPECT_LT(closest, quad("1e-6")) << sign;  // it came close to (tau_D + 1, 0)
    if (sign < 0) {
      EXPECT_LT(lambda, lambda_inf);
    } else {
      EXPECT_GT(lambda, lambda_inf);
    }
  }
}

TEST(Threshold, CurveEnds) {
  // Both ends of the curve in double against kappa_hat<quad> (60-bit brackets
  // [2.7442046892666514326, 2.7442046892666514345] and [1.0627755867345551185, 1.0627755867345551194]).
  EXPECT_NEAR(kappa_hat<double>(0.05).estimate(), 2.7442046892666514, 1e-13);
  EXPECT_NEAR(kappa_hat<double>(0.95).estimate(), 1.0627755867345551, 1e-13);
  EXPECT_THROW(kappa_hat<double>(1.0), error);
}

TEST(Threshold, BelowTheScansStartItLooksNearerOne) {
  // kappa_hat(0.99) = 1.01549588006478186778539380145893 (kappa_hat<quad>) lies below the scan's
  // first point 1 + 1/64; the scan halves the distance to 1 and brackets it there.
  const threshold_bracket<double> b = kappa_hat<double>(0.99);
  EXPECT_LT(b.above, 1 + 1.0 / 64);
  EXPECT_NEAR(b.estimate(), 1.0154958800647819, 1e-13);
  EXPECT_EQ(detachment_side(b.below, 0.99), threshold_side::below);
  EXPECT_EQ(detachment_side(b.above, 0.99), threshold_side::above);
}

TEST(Threshold, ReportsTheBisectionsProgress) {
  std::vector<double> reported;
  const threshold_bracket<double> b = kappa_hat<double>(0.8, 0, {}, [&](double f) { reported.push_back(f); });
  EXPECT_EQ(b.estimate(), kappa_hat<double>(0.8).estimate());
  ASSERT_GT(reported.size(), 30U);
  EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end()));
  EXPECT_GT(reported.back(), 0.9);
  EXPECT_LE(reported.back(), 1.05);
}

TEST(Threshold, TheSweepGivesEachROneByOnesBracket) {
  const std::vector<double> r{0.5, 0.7, 0.9};
  std::vector<std::int64_t> done;
  const std::vector<threshold_bracket<double>> sweep =
      kappa_hat_sweep<double>(r, 40, 17, 2, [&](std::int64_t d, std::int64_t total) {
        EXPECT_EQ(total, 3);
        done.push_back(d);
      });
  ASSERT_EQ(sweep.size(), 3U);
  EXPECT_EQ(done, (std::vector<std::int64_t>{1, 2, 3}));
  for (std::size_t i = 0; i < r.size(); ++i) {
    const threshold_bracket<double> one = kappa_hat<double>(r[i], 40);
    EXPECT_EQ(sweep[i].below, one.below) << i;
    EXPECT_EQ(sweep[i].above, one.above) << i;
    EXPECT_EQ(sweep[i].evaluations, one.evaluations) << i;
  }
}

TEST(Threshold, TheSweepSaysWhichRFailed) {
  const std::vector<double> r{0.8, 0.9999999999999999};
  try {
    kappa_hat_sweep<double>(r, 20, 17, 1, [](std::int64_t, std::int64_t) {});
    FAIL() << "no error";
  } catch (const item_error& e) {
    EXPECT_EQ(e.index(), 1);
    EXPECT_NE(std::string(e.what()).find("undecided"), std::string::npos) << e.what();
  }
}

TEST(Threshold, BeyondTheTypesBitsTheBisectionEndsAtItsResolution) {
  // 60 bits asked of double: the bracket ends as two adjacent doubles, and says it is not the width asked.
  const threshold_bracket<double> b = kappa_hat<double>(0.8, 60);
  EXPECT_EQ(b.reason, root_stop::resolution);
  EXPECT_FALSE(b.reached_width());
  EXPECT_EQ(std::nextafter(b.below, 2.0), b.above);
}

TEST(Threshold, AnUndecidedKappaStopsTheBisectionWithTheLastProvenBracket) {
  // Balls of 20 digits decide the predicate to about 10^-12 of kappa_hat (the orbit next to it
  // loses digits at every impact); asked for 2^-80, the bisection meets a kappa they cannot
  // decide and keeps the last proven bracket.
  const precision_scope<ball> scope(20U);
  const threshold_bracket<ball> b = kappa_hat<ball>(ball::from_decimal("0.8"), 80);
  EXPECT_TRUE(b.undecided());
  EXPECT_FALSE(b.reached_width());
  const ball ref = ball::from_decimal(reference_08);
  EXPECT_TRUE(certainly_less(b.below, ref));
  EXPECT_TRUE(certainly_greater(b.above, ref));
  EXPECT_EQ(detachment_side(b.below, ball::from_decimal("0.8")), threshold_side::below);
  EXPECT_EQ(detachment_side(b.above, ball::from_decimal("0.8")), threshold_side::above);
}

TEST(Threshold, BitsForDigitsStayWithinWhatTheTypeSupports) {
  EXPECT_EQ(threshold_bits<double>("--digits", 0, "double"), 45);
  EXPECT_EQ(threshold_bits<double>("--digits", 10, "double"), 38);
  try {
    threshold_bits<double>("--digits", 30, "double");
    FAIL();
  } catch (const error& e) {
    EXPECT_EQ(std::string(e.what()), "--digits 30: double supports about 13 significant digits here");
  }
}

TEST(Threshold, AnUndecidedKappaIsNamed) {
  // At r = 1 - 1e-16 the chattering outlasts the impact budget at every kappa the scan tries.
  try {
    kappa_hat<double>(0.9999999999999999);
    FAIL() << "no error";
  } catch (const error& e) {
    EXPECT_NE(std::string(e.what()).find("kappa = 1.0000"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("undecided"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace chatter
