#include "chatter/analysis/chattering_region_border.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "chatter/analysis/chattering_entry.hpp"
#include "chatter/analysis/chattering_region.hpp"
#include "chatter/analysis/threshold.hpp"
#include "chatter/real_types.hpp"

namespace chatter {
namespace {

TEST(ChatteringRegion, Fig10ItsBorderRunsFromTauDBackToTauC) {
  const impact_map<double> map(parameters<double>(1.4, 0.8));
  const auto icr = find_chattering_region(map);
  ASSERT_TRUE(icr.has_value());
  EXPECT_NEAR(icr->tau_c, -0.2503, 1e-3);  // measured here: in the lift-off phase one period before tau_D
  // tau_C bisected on the dynamics: double agrees with quad far beyond the tracked arc's last
  // point (5e-7 off in double).
  const auto icr_quad = find_chattering_region(impact_map<quad>(parameters<quad>(quad(1.4), quad(0.8))));
  ASSERT_TRUE(icr_quad.has_value());
  EXPECT_NEAR(icr->tau_c, static_cast<double>(icr_quad->tau_c), 1e-12);
  EXPECT_GT(icr->area(), 0.05);
  EXPECT_LT(icr->area(), 0.2);
  // Below kappa_hat there is none: the manifold does not come back to w = 0.
  EXPECT_FALSE(find_chattering_region(impact_map<double>(parameters<double>(1.1, 0.8)), 45).has_value());
}

TEST(ChatteringRegion, ItAppearsAtKappaHat) {
  // Two independent computations of the same threshold: the manifold's arc first comes back to
  // the zero-velocity line within one period (geometry, the curve tracker) exactly where the
  // detachment trajectory stops resting before tau_D + 1 (dynamics, bisection: 1.2234689941404).
  // They agree to 1e-5 relative; at 1e-7 the arc spans all but a sliver of the period and meets
  // the zero line next to (tau_D - 1, 0), where the tracker's resolution decides.
  const double k = kappa_hat(0.8).estimate();
  for (double e : {1e-4, 1e-5}) {
    EXPECT_TRUE(find_chattering_region(impact_map<double>(parameters<double>(k * (1 + e), 0.8))).has_value()) << e;
    EXPECT_FALSE(find_chattering_region(impact_map<double>(parameters<double>(k * (1 - e), 0.8))).has_value()) << e;
  }
  // The same for other r (the default search depth follows r: 900 levels at r = 0.95).
  for (double r : {0.3, 0.95}) {
    const double kr = kappa_hat(r).estimate();
    EXPECT_TRUE(find_chattering_region(impact_map<double>(parameters<double>(kr * (1 + 1e-3), r))).has_value()) << r;
    EXPECT_FALSE(find_chattering_region(impact_map<double>(parameters<double>(kr * (1 - 1e-3), r))).has_value()) << r;
  }
}

TEST(ChatteringRegion, TheShapeAgreesWithTheDynamics) {
  // Paper: "any trajectory evolving from the ICR directly experiences chattering ... within
  // the same period of excitation". On a grid of states clear of the border, membership of
  // the tracked shape and the dynamic test (chattering_region.hpp) agree.
  const impact_map<double> map(parameters<double>(1.4, 0.8));
  const auto icr = find_chattering_region(map);
  const zeno_map<double> exact(map, zeno_policy::resolve);
  ASSERT_TRUE(icr.has_value());
  int inside = 0, outside = 0;
  for (int i = 0; i < 40; ++i) {
    for (int j = 1; j <= 15; ++j) {
      const impact_state<double> x{icr->tau_c + (i + 0.5) / 40, 0.02 * j};
      // Skip states within 0.01 in w of the arc, where the shape's resolution decides.
      const impact_state<double> up{x.tau, x.w + 0.01}, down{x.tau, x.w - 0.01};
      const bool shape = icr->contains(x);
      if (shape != icr->contains(up) || shape != icr->contains(down)) continue;
      EXPECT_EQ(shape, chatters_before_detachment(exact, x, 100000).in_region()) << x.tau << " " << x.w;
      (shape ? inside : outside) += 1;
    }
  }
  EXPECT_GT(inside, 50);
  EXPECT_GT(outside, 50);
}

TEST(ChatteringRegion, JustInsideChattersJustOutsideDoesNot) {
  // States 1e-6 (relative) below the arc come to rest before the next detachment; states as
  // much above it do not (they run past tau_D along the invariant parabola and fly off).
  const impact_map<double> map(parameters<double>(1.4, 0.8));
  const auto icr = find_chattering_region(map);
  const zeno_map<double> exact(map, zeno_policy::resolve);
  ASSERT_TRUE(icr.has_value());
  const std::size_t n = icr->arc.size();
  int checked = 0;
  for (std::size_t i = n / 10; i < n - n / 10; i += n / 25) {
    const impact_state<double> p = icr->arc[i];
    if (p.w < 1e-3) continue;
    EXPECT_TRUE(chatters_before_detachment(exact, {p.tau, p.w * (1 - 1e-6)}, 100000).in_region()) << i;
    EXPECT_FALSE(chatters_before_detachment(exact, {p.tau, p.w * (1 + 1e-6)}, 100000).in_region()) << i;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(ChatteringRegion, Fig11EntryIndices) {
  // Index 0 is the ICR itself; a state one impact before a state of the ICR has index 1.
  const impact_map<double> map(parameters<double>(1.4, 0.8));
  const auto icr = find_chattering_region(map);
  const zeno_map<double> exact(map, zeno_policy::resolve);
  ASSERT_TRUE(icr.has_value());
  const impact_state<double> in{icr->tau_c + 0.5, 0.01};
  ASSERT_TRUE(icr->contains(in));
  EXPECT_EQ(chattering_entry(exact, in, 5).index, 0);
  // Backwards from a state of the ICR (earlier impacts of the same chattering) until the
  // first state outside: it is one impact before the ICR.
  impact_state<double> before = in;
  for (int n = 0; n < 500 && chatters_before_detachment(exact, before, 100000).in_region(); ++n) {
    before = map.backward(before).state;
  }
  ASSERT_FALSE(chatters_before_detachment(exact, before, 100000).in_region());
  const chattering_entry_result<double> e = chattering_entry(exact, before, 5);
  EXPECT_EQ(e.status, entry_status::entered);
  EXPECT_EQ(e.index, 1);
  EXPECT_EQ(chattering_entry(exact, before, 0).status, entry_status::not_within);
  // The grid version, on a coarse grid: the ICR's cells have index 0, some cells index 1 or 2.
  const std::vector<int> grid = entry_index_grid(exact, -0.3, 0.7, 1.0, 40, 20, 2, 2);
  int counts[3] = {0, 0, 0};
  for (int v : grid) {
    if (v >= 0) counts[v] += 1;
  }
  EXPECT_GT(counts[0], 20);
  EXPECT_GT(counts[1], 0);
  EXPECT_GT(counts[2], 0);
}

}  // namespace
}  // namespace chatter
