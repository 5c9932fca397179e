#pragma once
// kappa_hat(r) enclosed on balls (design.md section 5): the bisection of threshold.hpp with
// every predicate decided on enclosures, r the decimal as typed. Both ends of the bracket are
// exact points whose sides are proven (the detachment trajectory rests before tau_D + 1 at
// `below`, and does not at `above`), so the change of side lies between them. Near kappa_hat the
// decisions need more digits; a bisection stopped by an undecided kappa (or by the resolution of
// the working precision) resumes from its last proven bracket with twice the digits, up to a
// ceiling.
#include <cstdint>
#include <tuple>
#include <vector>

#include "chatter/analysis/proven_return_number.hpp"
#include "chatter/analysis/threshold.hpp"
#include "chatter/ball.hpp"
#include "chatter/sweep/parallel.hpp"
#include "chatter/sweep/shared_sweep.hpp"
#include "chatter/sweep/wire.hpp"

namespace chatter {

struct proven_threshold {
  ball below;           // proven below kappa_hat (an exact point)
  ball above;           // proven above
  bool proven = false;  // the bracket reached the asked width with both ends decided on balls
  int digits = 0;       // working decimal digits of the last run
  int evaluations = 0;
};

constexpr auto wire_members(const proven_threshold*) {
  using T = proven_threshold;
  return std::tuple{&T::below, &T::above, &T::proven, &T::digits, &T::evaluations};
}

// A bracket of relative width 10^-target_digits (about), climbing from target_digits + 20
// working digits to at most max_digits.
proven_threshold proven_kappa_hat(const decimal_parameter& r, int target_digits, int max_digits);

// Over a list of r on the workers' threads and processes, results by index; progress(done, total) after each r.
// A chatter::error of one r is rethrown as item_error with that r's index.
template <class Progress>
std::vector<proven_threshold> proven_kappa_hat_sweep(const std::vector<decimal_parameter>& r, int target_digits,
                                                     int max_digits, const sweep_workers& workers,
                                                     Progress&& progress) {
  const auto n = static_cast<std::int64_t>(r.size());
  sweep_workers w = workers;
  if (n == 1) w.threads = 1;
  return shared_results<proven_threshold>(
      n, w,
      [&](std::int64_t i) {
        try {
          return proven_kappa_hat(r[static_cast<std::size_t>(i)], target_digits, max_digits);
        } catch (const error& e) {
          throw item_error(i, e.what());
        }
      },
      progress);
}

}  // namespace chatter
