#pragma once
// What a brute-force diagram shows in its window of recorded impacts (paper, section 4): a
// trajectory at zero flight time (it sits in an accumulation point), on a short periodic motion,
// or scattered (the "dark region" of the paper's Figs. 4 and 5). The paper's contrast between
// 1000 and 10000 transient impacts is a statement about these shares, so they are computed
// here, from the recorded flight times alone, the same way for every diagram.
#include <cstdint>
#include <span>

#include "chatter/real.hpp"

namespace chatter {

enum class window_kind { zero_flight_time, periodic, scattered };

struct window_rules {
  double zero = 1e-6;       // a flight time at most this is an accumulation point's
  int max_period = 5;       // periods 1..max_period (in impacts) are tried
  double tolerance = 1e-6;  // flight times n and n + p agree within this
};

// Zero flight time if every recorded flight time is at most rules.zero; else periodic if for
// some p < window length, p <= max_period, every flight time agrees with the one p impacts
// later; else scattered. A window of one impact has no period to test.
template <real_number Real>
window_kind classify_window(std::span<const Real> flight_times, const window_rules& rules = {}) {
  using std::abs;
  bool zero = true;
  for (const Real& t : flight_times) zero = zero && !(t > Real(rules.zero));
  if (zero) return window_kind::zero_flight_time;
  const std::size_t size = flight_times.size();
  for (std::size_t p = 1; p <= static_cast<std::size_t>(rules.max_period) && p < size; ++p) {
    bool repeats = true;
    for (std::size_t n = 0; n + p < size && repeats; ++n) {
      repeats = !(abs(flight_times[n] - flight_times[n + p]) > Real(rules.tolerance));
    }
    if (repeats) return window_kind::periodic;
  }
  return window_kind::scattered;
}

// Trajectories counted by kind.
struct window_tally {
  std::int64_t zero_flight_time = 0;
  std::int64_t periodic = 0;
  std::int64_t scattered = 0;

  void add(window_kind k) {
    if (k == window_kind::zero_flight_time) ++zero_flight_time;
    if (k == window_kind::periodic) ++periodic;
    if (k == window_kind::scattered) ++scattered;
  }
  std::int64_t total() const { return zero_flight_time + periodic + scattered; }
  // Share of the trajectories in percent (0 for an empty tally).
  double percent(std::int64_t count) const {
    return total() == 0 ? 0.0 : 100.0 * static_cast<double>(count) / static_cast<double>(total());
  }
};

}  // namespace chatter
