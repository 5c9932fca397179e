#include "chatter/analysis/chattering_entry.hpp"

#include <algorithm>

#include <gtest/gtest.h>

namespace chatter {
namespace {

TEST(EntryIndexGrid, TellsNotWithinFromUndecided) {
  // kappa = 1.8, r = 0.8. Velocities of 1e14 escape double's phase resolution (2^43 periods):
  // undecided. Low velocities that need impacts to enter are not within max_index = 0.
  const impact_map<double> map(parameters<double>(1.8, 0.8));
  const std::vector<int> far = entry_index_grid(map, 0.0, 1.0, 1e14, 2, 2, 5, 1);
  EXPECT_TRUE(std::all_of(far.begin(), far.end(), [](int c) { return c == entry_code_undecided; }));
  EXPECT_EQ(entry_code(chattering_entry(map, impact_state<double>{0.3, 6e13}, 5)), entry_code_undecided);
  const std::vector<int> low = entry_index_grid(map, 0.0, 1.0, 2.0, 8, 8, 0, 1);
  EXPECT_TRUE(std::any_of(low.begin(), low.end(), [](int c) { return c == entry_code_not_within; }));
  EXPECT_TRUE(std::none_of(low.begin(), low.end(), [](int c) { return c == entry_code_undecided; }));
  EXPECT_TRUE(std::all_of(low.begin(), low.end(), [](int c) { return c == entry_code_not_within || c == 0; }));
}

}  // namespace
}  // namespace chatter
