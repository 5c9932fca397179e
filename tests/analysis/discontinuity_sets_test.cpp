#include "chatter/analysis/discontinuity_sets.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "chatter/analysis/curve_crossings.hpp"
#include "chatter/iterate.hpp"

namespace chatter {
namespace {

curve_view view(double w_max) {
  curve_view v;
  v.w_max = w_max;
  v.w_span = w_max;
  return v;
}

std::size_t crossings_between_families(const impact_map<double>& map, int k_max, double w_max) {
  std::vector<tracked_curve<double>> b, f;
  for (int k = 1; k <= k_max; ++k) {
    b.push_back(discontinuity_set(map, direction::backward, k, view(w_max)));
    f.push_back(discontinuity_set(map, direction::forward, k, view(w_max)));
  }
  std::size_t n = 0;
  for (const auto& bk : b)
    for (const auto& fk : f) n += curve_crossings(bk, fk, w_max).size();
  return n;
}

TEST(DiscontinuitySets, Fig13BelowKappaHatTheFamiliesDoNotMeet) {
  const impact_map<double> map(parameters<double>(1.2, 0.8));
  EXPECT_EQ(crossings_between_families(map, 10, 0.5), 0U);
}

TEST(DiscontinuitySets, Fig14AboveKappaHatTheyCross) {
  // The count of `chatter discontinuity --kappa 1.25 --r 0.8 --k 10` (docs/results.md, Fig. 14):
  // B^j and F^k, j, k <= 10, in the view w <= 0.5 with the default tracking.
  const impact_map<double> map(parameters<double>(1.25, 0.8));
  EXPECT_EQ(crossings_between_families(map, 10, 0.5), 58U);
}

TEST(DiscontinuitySets, PointsOfBkGrazeAfterKImpacts) {
  // B^k = P^-k(zero-velocity line): P^k of its points lands tangentially at (s, 0). P^k is
  // discontinuous right there, so a state rounded to the curve may fly over instead; of
  // it and its neighbours 1e-9 below and above in w, one must land next to (s, 0), with
  // w ~ sqrt(1e-9) at most (the landing velocity of a near-graze grows like a square root).
  const impact_map<double> map(parameters<double>(1.8, 0.8));
  for (int k = 1; k <= 3; ++k) {
    const tracked_curve<double> b = discontinuity_set(map, direction::backward, k, view(2));
    int checked = 0;
    for (const auto& branch : b.branches) {
      for (std::size_t i = 0; i < branch.size(); i += 53) {
        double best = INFINITY;
        for (double f : {1 - 1e-9, 1.0, 1 + 1e-9}) {
          const impact_state<double> x = power(map, {branch[i].x.tau, branch[i].x.w * f}, k);
          if (std::abs(x.tau - branch[i].s) < 1e-3) best = std::min(best, x.w);
        }
        EXPECT_LT(best, 1e-3) << "k " << k << " s " << branch[i].s;
        ++checked;
      }
    }
    EXPECT_GT(checked, 5);
  }
}

TEST(DiscontinuitySets, FkRunsFromTheAttachmentPointToPkOfTheDetachmentPoint) {
  // Paper, section 6: F^k emanates from (tau_A, 0), and P^k(tau_D, 0) is its other end.
  const impact_map<double> map(parameters<double>(1.2, 0.8));
  for (int k = 1; k <= 4; ++k) {
    const tracked_curve<double> f = discontinuity_set(map, direction::forward, k, view(0.5));
    const impact_state<double> near_d = f.branches.front().front().x;
    const impact_state<double> pk_d = power(map, {map.phases().tau_d, 0.0}, k);
    EXPECT_NEAR(near_d.tau, pk_d.tau, 1e-6) << k;
    EXPECT_NEAR(near_d.w, pk_d.w, 1e-6) << k;
    const impact_state<double> near_a = f.branches.back().back().x;
    EXPECT_NEAR(near_a.tau, map.phases().tau_a, 1e-6) << k;
    EXPECT_LT(near_a.w, 1e-12) << k;
  }
}

TEST(DiscontinuitySets, BkEmanatesFromTheDetachmentPoint) {
  const impact_map<double> map(parameters<double>(1.2, 0.8));
  for (int k = 1; k <= 4; ++k) {
    const impact_state<double> x = discontinuity_set(map, direction::backward, k, view(0.5)).branches.front().front().x;
    EXPECT_NEAR(x.tau - std::floor(x.tau), map.phases().tau_d, 1e-6) << k;
    EXPECT_LT(x.w, 1e-10) << k;
  }
}

TEST(DiscontinuitySets, FlightsFromRestJustBeforeAttachmentStayShort) {
  // Regression: from (tau_A - d, 0) the ball lifts off and lands after 3 d (the local
  // cubic xi = |c0| s^2 - pi kappa cos(2 pi tau_A) s^3 / 3 with |c0| = 2 pi kappa cos(2 pi tau_A) d).
  // At d = 8.4e-12 an unguarded Halley step converges onto the top of that flight, whose zero
  // landing velocity makes the next step a stick and grows false branches of F^k at P^k(D).
  const impact_map<double> map(parameters<double>(1.2, 0.8));
  for (double d : {1e-6, 1e-9, 8.40106e-12}) {
    const step_result<double> s = map.forward({map.phases().tau_a - d, 0.0});
    EXPECT_EQ(s.what, event::flight) << d;
    EXPECT_NEAR(s.flight_time / (3 * d), 1.0, 1e-3) << d;
    EXPECT_GT(s.state.w, 0.0) << d;
    EXPECT_FALSE(std::signbit(s.state.w));
  }
}

// Every point of every branch, in order.
std::vector<impact_state<double>> points_of(const tracked_curve<double>& c) {
  std::vector<impact_state<double>> out;
  for (const auto& branch : c.branches)
    for (const curve_point<double>& p : branch) out.push_back(p.x);
  return out;
}

TEST(DiscontinuitySets, TheFamilyHoldsEachCurveAsTrackedAlone) {
  const impact_map<double> map(parameters<double>(2.0, 0.8));
  discontinuity_request request;
  request.backward = 3;
  request.forward = 2;
  request.manifold_levels = 10;
  request.view = view(1.5);
  std::int64_t last_done = 0, total = 0;
  const discontinuity_family<double> sets = discontinuity_sets(map, request, 2, [&](std::int64_t d, std::int64_t t) {
    EXPECT_EQ(d, last_done + 1);
    last_done = d;
    total = t;
  });
  EXPECT_EQ(total, 6);
  EXPECT_EQ(last_done, 6);
  ASSERT_EQ(sets.backward.size(), 3U);
  ASSERT_EQ(sets.forward.size(), 2U);
  ASSERT_TRUE(sets.manifold.has_value());
  for (int k = 1; k <= 3; ++k) {
    EXPECT_EQ(points_of(sets.backward[k - 1]), points_of(discontinuity_set(map, direction::backward, k, view(1.5))))
        << k;
  }
  for (int k = 1; k <= 2; ++k) {
    EXPECT_EQ(points_of(sets.forward[k - 1]), points_of(discontinuity_set(map, direction::forward, k, view(1.5)))) << k;
  }
  manifold_settings<double> m;
  m.levels = 10;
  m.view = view(1.5);
  EXPECT_EQ(points_of(*sets.manifold), points_of(invariant_manifold(map, m)));
  EXPECT_FALSE(points_of(*sets.manifold).empty());
}

TEST(DiscontinuitySets, TheFamilyTracksOnlyWhatIsAsked) {
  const impact_map<double> map(parameters<double>(2.0, 0.8));
  discontinuity_request request;
  request.forward = 1;
  const discontinuity_family<double> sets = discontinuity_sets(map, request, 1, [](std::int64_t, std::int64_t) {});
  EXPECT_TRUE(sets.backward.empty());
  EXPECT_EQ(sets.forward.size(), 1U);
  EXPECT_FALSE(sets.manifold.has_value());
  request.backward = -1;
  EXPECT_THROW(discontinuity_sets(map, request, 1, [](std::int64_t, std::int64_t) {}), error);
}

}  // namespace
}  // namespace chatter
