// The three kinds of a brute-force window, by the rules the Figs. 4/5 table uses: zero flight
// time, a period of at most max_period impacts, or scattered.
#include "chatter/analysis/window_classification.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace chatter {
namespace {

window_kind kind(const std::vector<double>& flight_times, const window_rules& rules = {}) {
  return classify_window<double>(flight_times, rules);
}

TEST(ClassifyWindow, AllFlightTimesAtMostTheToleranceAreZero) {
  EXPECT_EQ(kind(std::vector<double>(10, 0.0)), window_kind::zero_flight_time);
  EXPECT_EQ(kind({0, 1e-7, 1e-6, 0, 0}), window_kind::zero_flight_time);
  // One flight above the tolerance is not zero flight time, and no period of at most 5 fits.
  EXPECT_EQ(kind({0, 0, 2e-6, 0, 0, 0, 0, 0, 0, 0}), window_kind::scattered);
}

TEST(ClassifyWindow, ShortPeriodsArePeriodic) {
  EXPECT_EQ(kind(std::vector<double>(10, 1.0)), window_kind::periodic);
  EXPECT_EQ(kind({1, 2, 1, 2, 1, 2, 1, 2, 1, 2}), window_kind::periodic);
  EXPECT_EQ(kind({0.5, 0.25, 3, 0.5, 0.25, 3, 0.5, 0.25, 3, 0.5}), window_kind::periodic);
  EXPECT_EQ(kind({1, 1 + 5e-7, 1, 1 - 5e-7, 1, 1, 1, 1, 1, 1}), window_kind::periodic);  // within 1e-6
}

TEST(ClassifyWindow, ThePeriodIsBoundedByMaxPeriod) {
  const std::vector<double> six{1, 2, 3, 4, 5, 6, 1, 2, 3, 4};
  EXPECT_EQ(kind(six), window_kind::scattered);
  EXPECT_EQ(kind(six, {.max_period = 6}), window_kind::periodic);
}

TEST(ClassifyWindow, ScatteredWhenNoPeriodFits) {
  EXPECT_EQ(kind({0.1, 0.7, 0.3, 1.9, 0.2, 0.8, 0.4, 1.1, 0.6, 0.9}), window_kind::scattered);
  EXPECT_EQ(kind({1, 1, 1, 1, 1, 1, 1, 1, 1, 1 + 2e-6}), window_kind::scattered);
}

TEST(ClassifyWindow, AWindowOfOneFlightHasNoPeriod) {
  EXPECT_EQ(kind({0.5}), window_kind::scattered);
  EXPECT_EQ(kind({0}), window_kind::zero_flight_time);
}

TEST(WindowTally, CountsAndPercentages) {
  window_tally t;
  EXPECT_EQ(t.total(), 0);
  EXPECT_EQ(t.percent(t.periodic), 0.0);
  for (window_kind k :
       {window_kind::scattered, window_kind::scattered, window_kind::periodic, window_kind::zero_flight_time})
    t.add(k);
  EXPECT_EQ(t.total(), 4);
  EXPECT_EQ(t.percent(t.scattered), 50.0);
  EXPECT_EQ(t.percent(t.periodic), 25.0);
  EXPECT_EQ(t.percent(t.zero_flight_time), 25.0);
}

}  // namespace
}  // namespace chatter
