#include "chatter/model/phase.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "chatter/real_types.hpp"

namespace chatter {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

TEST(PhaseGeometry, DetachmentAndAttachmentAreTheZerosOfThePhaseFunction) {
  for (double kappa : {1.0001, 1.1, 1.225, 1.8, 4.0, 100.0}) {
    const phase_geometry<double> g(kappa);
    ASSERT_TRUE(g.lifts_off);
    EXPECT_GT(g.tau_d, 0.5);
    EXPECT_LT(g.tau_d, 0.75);
    EXPECT_GT(g.tau_a, 0.75);
    EXPECT_LT(g.tau_a, 1.0);
    // c = 0 at both: the residual is a few ulps of kappa (sin near -1/kappa).
    EXPECT_NEAR(phase_function(kappa, g.tau_d), 0.0, 8 * eps * kappa);
    EXPECT_NEAR(phase_function(kappa, g.tau_a), 0.0, 8 * eps * kappa);
    // c' < 0 at D (cos < 0), c' > 0 at A.
    EXPECT_LT(std::cos(2 * M_PI * g.tau_d), 0.0);
    EXPECT_GT(std::cos(2 * M_PI * g.tau_a), 0.0);
    EXPECT_NEAR(g.cos_detachment, std::cos(2 * M_PI * g.tau_d), 8 * eps);
    EXPECT_NEAR(g.tau_d + g.tau_a, 1.5, 4 * eps);  // symmetric about 3/4
  }
}

TEST(PhaseGeometry, KappaAtMostOneNeverLiftsOff) {
  for (double kappa : {0.0, 0.5, 1.0}) {
    const phase_geometry<double> g(kappa);
    EXPECT_FALSE(g.lifts_off);
    // 3/4 is the double zero of c at kappa = 1: it counts as sticking.
    EXPECT_EQ(classify(g, 0.75, 4 * eps), phase_set::sticking);
  }
}

TEST(PhaseGeometry, ClassifiesTheFourSets) {
  const phase_geometry<double> g(1.5);
  const double snap = 4 * eps;
  EXPECT_EQ(classify(g, 0.25, snap), phase_set::sticking);
  EXPECT_EQ(classify(g, 0.75, snap), phase_set::lift_off);
  EXPECT_EQ(classify(g, g.tau_d, snap), phase_set::detachment);
  EXPECT_EQ(classify(g, g.tau_a, snap), phase_set::attachment);
  // Within the snap of D counts as D from either side; beyond it, by the sign of c.
  EXPECT_EQ(classify(g, g.tau_d - 2 * eps, snap), phase_set::detachment);
  EXPECT_EQ(classify(g, g.tau_d + 2 * eps, snap), phase_set::detachment);
  EXPECT_EQ(classify(g, g.tau_d - 1e-9, snap), phase_set::sticking);
  EXPECT_EQ(classify(g, g.tau_d + 1e-9, snap), phase_set::lift_off);
  EXPECT_EQ(classify(g, g.tau_a + 1e-9, snap), phase_set::sticking);
}

TEST(PhaseGeometry, MatchesTheClosedFormInHighPrecision) {
  // tau_D = 1/2 + asin(1/kappa) / (2 pi) (design.md; erratum of the paper's section 3).
  const mpfr50 kappa("1.225");
  const phase_geometry<mpfr50> g(kappa);
  const mpfr50 expected = mpfr50(0.5) + asin(1 / kappa) / (2 * boost::math::constants::pi<mpfr50>());
  EXPECT_LT(abs(g.tau_d - expected), mpfr50("1e-48"));
  EXPECT_LT(abs(phase_function(kappa, g.tau_d)), mpfr50("1e-48"));
}

TEST(ReducePhase, IsExactAndInTheUnitInterval) {
  EXPECT_EQ(reduce_phase(3.25), 0.25);
  EXPECT_EQ(reduce_phase(-0.25), 0.75);
  EXPECT_EQ(reduce_phase(7.0), 0.0);
}

}  // namespace
}  // namespace chatter
