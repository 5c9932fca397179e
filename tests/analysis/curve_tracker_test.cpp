#include "chatter/analysis/curve_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "chatter/analysis/curve_crossings.hpp"

namespace chatter {
namespace {

using point = std::optional<impact_state<double>>;

double gap(const curve_point<double>& a, const curve_point<double>& b) {
  return std::hypot(b.x.tau - a.x.tau, b.x.w - a.x.w);
}

TEST(CurveTracker, ACircleIsOneBranchWithinTheStepAndAngle) {
  const double two_pi = 2 * std::acos(-1.0);
  auto circle = [&](double s) -> point {
    return impact_state<double>{0.5 + 0.3 * std::cos(two_pi * s), 0.5 + 0.3 * std::sin(two_pi * s)};
  };
  tracking_settings t;
  t.initial_points = 4;
  const tracked_curve<double> c = track_curve<double>(circle, 0.0, 1.0, {}, t);
  ASSERT_EQ(c.branches.size(), 1U);
  EXPECT_EQ(c.jumps, 0);
  const auto& b = c.branches[0];
  for (std::size_t i = 1; i < b.size(); ++i) {
    EXPECT_LE(gap(b[i - 1], b[i]), t.max_step);
    EXPECT_GT(b[i].s, b[i - 1].s);
  }
  // Perimeter 0.6 pi = 1.885 at steps between max_step / 2 and max_step.
  EXPECT_GE(c.points(), 1.885 / t.max_step);
  EXPECT_LE(c.points(), 2 * 1.885 / t.max_step + 8);
  EXPECT_LE(c.evaluations, 2 * c.points() + 8);
}

TEST(CurveTracker, ReportsTheFractionOfTheParameterTracked) {
  auto line = [](double s) -> point { return impact_state<double>{s, 0.5}; };
  tracking_settings t;
  std::vector<double> reported;
  t.progress = [&](double fraction) { reported.push_back(fraction); };
  const tracked_curve<double> c = track_curve<double>(line, 2.0, 3.0, {}, t);
  ASSERT_EQ(static_cast<std::int64_t>(reported.size()), c.points() - 1);  // every point but the first
  EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end()));
  EXPECT_GT(reported.front(), 0.0);
  EXPECT_DOUBLE_EQ(reported.back(), 1.0);
}

TEST(CurveTracker, NoiseEndsAtTheEvaluationBudgetInsteadOfRefiningForever) {
  // An image that is noise at every scale (a hash of s): every segment fails the checks, down to
  // the resolution of s, without a point being emitted; only the budget ends it.
  auto noise = [](double s) -> point {
    const double h = std::sin(s * 12345.678) * 43758.5453;
    return impact_state<double>{h - std::floor(h), 0.5};
  };
  tracking_settings t;
  t.max_evaluations = 20000;
  const tracked_curve<double> c = track_curve<double>(noise, 0.0, 1.0, {}, t);
  EXPECT_TRUE(c.truncated);
  EXPECT_LE(c.evaluations, t.max_evaluations + 2 * t.initial_points);
}

TEST(CurveTracker, AJumpSplitsTheCurveAtTheResolutionOfTheParameter) {
  auto step = [](double s) -> point { return impact_state<double>{s, s < 0.3 ? 0.2 : 0.5}; };
  const tracked_curve<double> c = track_curve<double>(step, 0.0, 1.0);
  ASSERT_EQ(c.branches.size(), 2U);
  EXPECT_EQ(c.jumps, 1);
  const double left = c.branches[0].back().s, right = c.branches[1].front().s;
  EXPECT_LT(left, 0.3);
  EXPECT_GE(right, 0.3);
  EXPECT_LE(right - left, 4 * std::numeric_limits<double>::epsilon());
}

TEST(CurveTracker, AnInfiniteSlopeIsNotAJump) {
  // Continuous with a square-root cusp, the way images behave next to a grazing state.
  auto cusp = [](double s) -> point {
    const double d = s - 0.4;
    return impact_state<double>{s, 0.5 + 0.3 * std::copysign(std::sqrt(std::abs(d)), d)};
  };
  const tracked_curve<double> c = track_curve<double>(cusp, 0.0, 1.0);
  EXPECT_EQ(c.branches.size(), 1U);
  EXPECT_EQ(c.jumps, 0);
}

TEST(CurveTracker, AGapInTheDomainEndsBranchesAtItsEdges) {
  auto holed = [](double s) -> point {
    if (s > 0.4 && s < 0.6) return std::nullopt;
    return impact_state<double>{s, 0.5};
  };
  const tracked_curve<double> c = track_curve<double>(holed, 0.0, 1.0);
  ASSERT_EQ(c.branches.size(), 2U);
  EXPECT_EQ(c.jumps, 0);
  EXPECT_NEAR(c.branches[0].back().s, 0.4, 1e-15);
  EXPECT_NEAR(c.branches[1].front().s, 0.6, 1e-15);
}

TEST(CurveTracker, StretchesAboveTheViewAreNeitherRefinedNorDrawn) {
  auto arch = [](double s) -> point { return impact_state<double>{s, 4 * s * (1 - s) * 2}; };  // peak w = 2
  curve_view v;
  v.w_max = 1;
  const tracked_curve<double> c = track_curve<double>(arch, 0.0, 1.0, v);
  ASSERT_EQ(c.branches.size(), 2U);
  // At most the first point past the edge is kept, to carry the line to it.
  for (const auto& b : c.branches) {
    for (std::size_t i = 1; i < b.size(); ++i) EXPECT_FALSE(b[i - 1].x.w > 1 && b[i].x.w > 1);
  }
  const tracked_curve<double> whole = track_curve<double>(arch, 0.0, 1.0);
  EXPECT_GT(whole.evaluations, 2 * c.evaluations);
}

TEST(CurveTracker, TheBudgetTruncates) {
  auto line = [](double s) -> point { return impact_state<double>{s, 0}; };
  tracking_settings t;
  t.max_points = 50;
  const tracked_curve<double> c = track_curve<double>(line, 0.0, 1.0, {}, t);
  EXPECT_TRUE(c.truncated);
  EXPECT_LT(c.points(), 200);
  EXPECT_THROW(track_curve<double>(line, 1.0, 0.0), error);
}

TEST(CurveCrossings, CrossingsAreFoundOnceIncludingAcrossThePeriodBoundary) {
  // An X at (0.5, 0.5) and one at the period boundary (phase 0, w = 0.25).
  auto up = [](double s) -> point { return impact_state<double>{s, s}; };
  auto down = [](double s) -> point { return impact_state<double>{s, 1 - s}; };
  const auto a = track_curve<double>(up, 0.0, 1.0), b = track_curve<double>(down, 0.0, 1.0);
  const auto x = curve_crossings(a, b);
  ASSERT_EQ(x.size(), 1U);
  EXPECT_NEAR(x[0].phase, 0.5, 1e-12);
  EXPECT_NEAR(x[0].w, 0.5, 1e-12);
  EXPECT_NEAR(x[0].s_a, 0.5, 1e-12);
  auto wrap_a = [](double s) -> point { return impact_state<double>{s, 0.25 + (s - 1)}; };  // through (1, 0.25)
  auto wrap_b = [](double s) -> point { return impact_state<double>{s, 0.25 - (s - 1)}; };
  const auto c = track_curve<double>(wrap_a, 0.8, 1.2), d = track_curve<double>(wrap_b, 0.8, 1.2);
  const auto y = curve_crossings(c, d);
  ASSERT_EQ(y.size(), 1U);
  EXPECT_NEAR(y[0].phase < 0.5 ? y[0].phase : y[0].phase - 1, 0.0, 1e-12);
  EXPECT_NEAR(y[0].w, 0.25, 1e-12);
  auto parallel = [](double s) -> point { return impact_state<double>{s, s + 0.1}; };
  EXPECT_TRUE(curve_crossings(a, track_curve<double>(parallel, 0.0, 0.8)).empty());
}

}  // namespace
}  // namespace chatter
