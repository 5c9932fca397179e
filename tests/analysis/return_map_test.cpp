// The map of proven return numbers: each cell's place against kappa_hat(r)'s bracket, and the
// cells above it proven as one proven_return_number would prove them.
#include "chatter/analysis/return_map.hpp"

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

namespace chatter {
namespace {

decimal_parameter value(const char* text) { return {text, text, 0, 1}; }

proven_threshold bracket(const char* below, const char* above) {
  const precision_scope<ball> scope(30);
  return {ball::from_decimal(below), ball::from_decimal(above), true, 30, 0};
}

TEST(ReturnMap, AGridPointIsAboveBelowOrInsideTheBracket) {
  const proven_threshold t = bracket("1.25", "1.3");
  EXPECT_EQ(place_of(value("1.31"), t), threshold_place::above);
  EXPECT_EQ(place_of(value("1.2"), t), threshold_place::below);
  EXPECT_EQ(place_of(value("1.27"), t), threshold_place::inside);
  // On an end: not proven to be on either side of kappa_hat.
  EXPECT_EQ(place_of(value("1.3"), t), threshold_place::inside);
  EXPECT_EQ(place_of(value("1.25"), t), threshold_place::inside);
  // A grid point is enclosed from its decimals: 1.2 + 1 x 0.1 = 1.3 sits on the end too.
  EXPECT_EQ(place_of({"1.2", "1.4", 1, 3}, t), threshold_place::inside);
  EXPECT_EQ(place_of({"1.2", "1.4", 2, 3}, t), threshold_place::above);
}

TEST(ReturnMap, ACellShowsItsPlaceOrItsResult) {
  proven_return returned;
  returned.proven = true;
  returned.status = return_status::returned;
  proven_return none = returned;
  none.status = return_status::no_return;
  const proven_return undecided;  // not computed, or not decided
  EXPECT_EQ(cell_of(threshold_place::above, returned), map_cell::returned);
  EXPECT_EQ(cell_of(threshold_place::above, none), map_cell::no_return);
  EXPECT_EQ(cell_of(threshold_place::above, undecided), map_cell::undecided);
  EXPECT_EQ(cell_of(threshold_place::below, undecided), map_cell::below);
  EXPECT_EQ(cell_of(threshold_place::inside, undecided), map_cell::inside);
  EXPECT_EQ(to_string(map_cell::below), "below-threshold");
  EXPECT_EQ(
      cells_above({threshold_place::below, threshold_place::above, threshold_place::inside, threshold_place::above}),
      (std::vector<std::int64_t>{1, 3}));
}

// Provenance: R = 13 and 43 at kappa = 1.3 and 1.4, r = 0.8 (proven_return_number_test.cpp, quad
// against mpfr:60 converged); kappa_hat(0.8) = 1.22346... (proven_threshold_test.cpp).
TEST(ReturnMap, ProvesTheCellsAboveKappaHatAndOnlyThose) {
  return_map_settings s;
  s.r = {value("0.8")};
  s.kappa = decimal_grid("1.1", "1.4", 4);  // 1.1, 1.2, 1.3, 1.4
  s.max_return = 10000;
  const std::vector<proven_threshold> kappa_hat = return_map_thresholds(s, 2, [](std::int64_t, std::int64_t) {});
  ASSERT_EQ(kappa_hat.size(), 1U);
  std::int64_t last_done = 0, total_seen = 0;
  const return_map m = proven_return_map(s, kappa_hat, 2, [&](std::int64_t done, std::int64_t total) {
    last_done = done;
    total_seen = total;
  });
  ASSERT_EQ(m.place.size(), 4U);
  ASSERT_EQ(m.cells.size(), 4U);
  EXPECT_EQ(m.place[0], threshold_place::below);
  EXPECT_EQ(m.place[1], threshold_place::below);
  EXPECT_EQ(m.place[2], threshold_place::above);
  EXPECT_EQ(m.place[3], threshold_place::above);
  EXPECT_EQ(total_seen, 2);
  EXPECT_EQ(last_done, 2);
  EXPECT_EQ(m.cells[0].digits, 0);  // not computed
  EXPECT_EQ(m.cells[1].digits, 0);
  for (std::size_t j = 2; j < 4; ++j) {
    EXPECT_TRUE(m.cells[j].proven) << j << ": " << m.cells[j].reason;
    EXPECT_EQ(cell_of(m.place[j], m.cells[j]), map_cell::returned) << j;
  }
  EXPECT_EQ(m.cells[2].R, 13);
  EXPECT_EQ(m.cells[2].period, 4);
  EXPECT_EQ(m.cells[3].R, 43);
  EXPECT_EQ(m.cells[3].period, 15);
}

TEST(ReturnMap, TheSameMapOnAnyNumberOfThreads) {
  return_map_settings s;
  s.r = decimal_grid("0.6", "0.9", 2);
  s.kappa = decimal_grid("1.5", "1.9", 3);
  s.max_return = 100;
  auto map_on = [&](unsigned threads) {
    return proven_return_map(s, return_map_thresholds(s, threads, [](std::int64_t, std::int64_t) {}), threads,
                             [](std::int64_t, std::int64_t) {});
  };
  const return_map one = map_on(1), two = map_on(2);
  ASSERT_EQ(one.cells.size(), 6U);
  for (std::size_t c = 0; c < 6; ++c) {
    EXPECT_EQ(one.place[c], two.place[c]) << c;
    EXPECT_EQ(cell_of(one.place[c], one.cells[c]), cell_of(two.place[c], two.cells[c])) << c;
    EXPECT_EQ(one.cells[c].R, two.cells[c].R) << c;
    EXPECT_EQ(one.cells[c].digits, two.cells[c].digits) << c;
  }
}

}  // namespace
}  // namespace chatter
