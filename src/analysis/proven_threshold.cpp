#include "chatter/analysis/proven_threshold.hpp"

#include <algorithm>
#include <cmath>

namespace chatter {

proven_threshold proven_kappa_hat(const decimal_parameter& r, int target_digits, int max_digits) {
  const int bits = static_cast<int>(std::ceil(target_digits * 3.3219280948873623)) + 4;
  int digits = std::min(max_digits, target_digits + 20);
  threshold_bracket<ball> b{ball(0), ball(0)};
  bool started = false;
  for (;;) {
    const precision_scope<ball> scope(static_cast<unsigned>(digits));
    const ball r_ball = r.enclose();
    if (!started) {
      b = kappa_hat<ball>(r_ball, bits);
      started = true;
    } else {
      b = refine_kappa_hat(r_ball, b, bits);
    }
    // An undecided kappa, or a bracket the working precision resolves no further, needs more digits.
    const bool more_digits = b.undecided() || b.reason == root_stop::resolution;
    if (!more_digits || digits >= max_digits) break;
    digits = std::min(max_digits, 2 * digits);
  }
  return {b.below, b.above, b.reached_width(), digits, b.evaluations};
}

}  // namespace chatter
