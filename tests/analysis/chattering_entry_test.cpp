#include "chatter/analysis/chattering_entry.hpp"

#include <algorithm>
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "chatter/counted_map.hpp"
#include "chatter/real_types.hpp"

namespace chatter {
namespace {

static_assert(zeno_dynamics<zeno_map<double>, double>);
static_assert(zeno_dynamics<zeno_map<quad>, quad>);
static_assert(zeno_dynamics<counted_zeno_map<double>, double>);
static_assert(!zeno_dynamics<impact_map<double>, double>);  // no policy: the pure map never ends a chattering
static_assert(!zeno_dynamics<zeno_map<double>, quad>);

zeno_map<double> dynamics(double kappa, zeno_policy policy) {
  return {impact_map<double>(parameters<double>(kappa, 0.8)), policy};
}

TEST(EntryIndexGrid, TellsNotWithinFromUndecided) {
  // kappa = 1.8, r = 0.8. Velocities of 1e14 escape double's phase resolution (2^43 periods):
  // undecided. Low velocities that need impacts to enter are not within max_index = 0.
  const zeno_map<double> map = dynamics(1.8, zeno_policy::resolve);
  const std::vector<int> far = entry_index_grid(map, 0.0, 1.0, 1e14, 2, 2, 5, 1);
  EXPECT_TRUE(std::all_of(far.begin(), far.end(), [](int c) { return c == entry_code_undecided; }));
  EXPECT_EQ(entry_code(chattering_entry(map, impact_state<double>{0.3, 6e13}, 5)), entry_code_undecided);
  const std::vector<int> low = entry_index_grid(map, 0.0, 1.0, 2.0, 8, 8, 0, 1);
  EXPECT_TRUE(std::any_of(low.begin(), low.end(), [](int c) { return c == entry_code_not_within; }));
  EXPECT_TRUE(std::none_of(low.begin(), low.end(), [](int c) { return c == entry_code_undecided; }));
  EXPECT_TRUE(std::all_of(low.begin(), low.end(), [](int c) { return c == entry_code_not_within || c == 0; }));
}

TEST(ChatteringEntry, IteratesTheCallersDynamics) {
  // Every step the entry takes is a step of the map it is given: the explicit impacts, then
  // the one that ends in the accumulation point.
  std::int64_t steps = 0;
  const zeno_map<double> map = dynamics(1.4, zeno_policy::resolve);
  const counted_zeno_map<double> counted{&map, &steps};
  const chattering_entry_result<double> e = chattering_entry(counted, {0.0, 0.05}, 5);
  ASSERT_EQ(e.status, entry_status::entered);
  EXPECT_GT(e.impacts, 10);
  EXPECT_EQ(steps, e.impacts + 1);
  const chattering_entry_result<double> plain = chattering_entry(dynamics(1.4, zeno_policy::resolve), {0.0, 0.05}, 5);
  EXPECT_EQ(plain.index, e.index);
  EXPECT_EQ(plain.tau_inf, e.tau_inf);
}

TEST(ChatteringEntry, StallEndsWhereResolveRestsWithTheSameEntry) {
  // Both policies sum the same tail: the same entry, index, tau_inf and impacts; the orbit ends
  // stuck at tau_inf under stall and accumulates there under resolve.
  int entered = 0;
  for (double kappa : {1.4, 1.8}) {
    for (int i = 0; i < 12; ++i) {
      const impact_state<double> x{i / 12.0, 0.05 + 0.1 * i};
      const chattering_entry_result<double> r = chattering_entry(dynamics(kappa, zeno_policy::resolve), x, 50);
      const chattering_entry_result<double> s = chattering_entry(dynamics(kappa, zeno_policy::stall), x, 50);
      EXPECT_EQ(s.status, r.status) << kappa << " " << i;
      EXPECT_EQ(s.index, r.index) << kappa << " " << i;
      EXPECT_EQ(s.tau_inf, r.tau_inf) << kappa << " " << i;
      EXPECT_EQ(s.impacts, r.impacts) << kappa << " " << i;
      if (r.status == entry_status::entered && r.last == event::accumulation) {
        EXPECT_EQ(s.last, event::stuck) << kappa << " " << i;
        ++entered;
      }
    }
  }
  EXPECT_GE(entered, 3);  // 5 of the 24 states here
  const zeno_map<double> resolve = dynamics(1.4, zeno_policy::resolve);
  const zeno_map<double> stall = dynamics(1.4, zeno_policy::stall);
  EXPECT_EQ(entry_index_grid(stall, 0.0, 1.0, 1.0, 6, 6, 2, 1), entry_index_grid(resolve, 0.0, 1.0, 1.0, 6, 6, 2, 1));
}

TEST(ChatteringEntry, UnderflowIsRefusedByName) {
  // Under underflow there is no accumulation point to decide at, only the impact where w underflows.
  const zeno_map<double> underflow = dynamics(1.4, zeno_policy::underflow);
  try {
    chattering_entry(underflow, {0.0, 0.05}, 5);
    FAIL() << "no error";
  } catch (const error& e) {
    EXPECT_NE(std::string(e.what()).find("chattering entry: needs accumulation points: zeno policy resolve or stall"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(entry_index_grid(underflow, 0.0, 1.0, 1.0, 2, 2, 0, 1), error);
}

}  // namespace
}  // namespace chatter
