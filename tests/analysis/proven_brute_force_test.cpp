// The proven brute-force diagram: on a stable period-1 orbit it proves what double records; a
// ceiling too low for a chaotic transient leaves the trajectory undecided, never wrongly
// proven; and the results do not depend on the thread count.
#include "chatter/analysis/proven_brute_force.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "chatter/io/grid_text.hpp"

namespace chatter {
namespace {

decimal_parameter value(const char* text) { return {text, text, 0, 1}; }

proven_brute_force_settings settings(std::vector<decimal_parameter> kappa, std::int64_t transient, int max_digits) {
  proven_brute_force_settings s;
  s.kappa = std::move(kappa);
  s.r = value("0.8");
  s.transient = transient;
  s.record = 6;
  s.initial_conditions = 2;
  s.ladder = {max_digits, 0};
  return s;
}

// The double diagram of the same trajectory, as brute_force<double> records it.
std::vector<diagram_point<double>> double_record(const proven_brute_force_settings& s, const char* kappa,
                                                 std::int64_t ic) {
  brute_force_settings<double> d{parse_grid<double>(std::string(kappa) + ":" + kappa + ":1"), 0.8};
  d.transient = s.transient;
  d.record = s.record;
  d.initial_conditions = s.initial_conditions;
  std::vector<diagram_point<double>> out(static_cast<std::size_t>(s.record));
  brute_force_trajectory(d, 0, ic, out.data());
  return out;
}

TEST(ProvenBruteForce, ProvesThePeriodOneOrbitThatDoubleRecords) {
  // At kappa = 1.0, r = 0.8 the period-1 orbit with flight time 1 attracts (brute_force_test):
  // the trajectory from the second start is on it after 300 impacts, w = 2 r / (1 + r).
  const proven_brute_force_settings s = settings({value("1.0")}, 300, 2000);
  const proven_trajectory p = proven_brute_force_trajectory(s, 0, 1);
  ASSERT_TRUE(p.proven) << p.reason;
  const std::vector<diagram_point<double>> d = double_record(s, "1.0", 1);
  ASSERT_EQ(p.points.size(), d.size());
  for (std::size_t n = 0; n < d.size(); ++n) {
    EXPECT_NEAR(d[n].flight_time, 1.0, 1e-9) << n;
    // The resolution is a proven bound: each value within 1e-10, the double one near it.
    EXPECT_LE(static_cast<double>(radius(p.points[n].flight_time)), 1e-10) << n;
    EXPECT_LE(static_cast<double>(radius(p.points[n].w)), 1e-10) << n;
    EXPECT_NEAR(static_cast<double>(p.points[n].flight_time), d[n].flight_time, 1e-9) << n;
    EXPECT_NEAR(static_cast<double>(p.points[n].phase), d[n].phase, 1e-9) << n;
    EXPECT_NEAR(static_cast<double>(p.points[n].w), 2 * 0.8 / 1.8, 1e-9) << n;
    EXPECT_EQ(p.points[n].what, d[n].what) << n;
  }
  EXPECT_TRUE(double_agrees(p, d, 1e-6));
}

TEST(ProvenBruteForce, TooFewDigitsForAChaoticTransientIsUndecided) {
  // kappa = 1.8 is chaotic at r = 0.8 (a few tenths of a digit lost per impact): 400 impacts
  // cannot be carried with 40 digits, so the ladder stops there with a reason, and no value.
  const proven_brute_force_settings s = settings({value("1.8")}, 400, 40);
  for (std::int64_t ic = 0; ic < 2; ++ic) {
    const proven_trajectory p = proven_brute_force_trajectory(s, 0, ic);
    EXPECT_FALSE(p.proven);
    EXPECT_EQ(p.digits, 40);
    EXPECT_TRUE(p.points.empty());
    EXPECT_NE(p.reason.find("impact"), std::string::npos) << p.reason;
    EXPECT_FALSE(double_agrees(p, double_record(s, "1.8", ic), 1e-6));
  }
}

TEST(ProvenBruteForce, SameResultsForAnyThreadCount) {
  const proven_brute_force_settings s = settings(decimal_grid("1.2", "1.9", 4), 60, 400);
  const auto none = [](std::int64_t, std::int64_t) {};
  const std::vector<proven_trajectory> one = proven_brute_force(s, sweep_workers{1, nullptr}, none);
  const std::vector<proven_trajectory> three = proven_brute_force(s, sweep_workers{3, nullptr}, none);
  ASSERT_EQ(one.size(), 8U);
  ASSERT_EQ(three.size(), 8U);
  for (std::size_t t = 0; t < one.size(); ++t) {
    EXPECT_EQ(one[t].proven, three[t].proven) << t;
    EXPECT_EQ(one[t].digits, three[t].digits) << t;
    EXPECT_EQ(one[t].reason, three[t].reason) << t;
    ASSERT_EQ(one[t].points.size(), three[t].points.size()) << t;
    for (std::size_t n = 0; n < one[t].points.size(); ++n) {
      EXPECT_EQ(midpoint_text(one[t].points[n].flight_time, 40), midpoint_text(three[t].points[n].flight_time, 40))
          << t;
      EXPECT_EQ(radius_text(one[t].points[n].w), radius_text(three[t].points[n].w)) << t;
    }
  }
}

}  // namespace
}  // namespace chatter
