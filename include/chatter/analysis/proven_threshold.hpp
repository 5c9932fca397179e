#pragma once
// kappa_hat(r) enclosed on balls (design.md section 5): the bisection of threshold.hpp with
// every predicate decided on enclosures, r the decimal as typed. Both ends of the bracket are
// exact points whose sides are proven (the detachment trajectory rests before tau_D + 1 at
// `below`, and does not at `above`), so the change of side lies between them. Near kappa_hat the
// decisions need more digits; a bisection stopped by an undecided kappa resumes from its last
// proven bracket with twice the digits, up to a ceiling.
#include "chatter/analysis/proven_return_number.hpp"
#include "chatter/analysis/threshold.hpp"
#include "chatter/ball.hpp"

namespace chatter {

struct proven_threshold {
  ball below;           // proven below kappa_hat (an exact point)
  ball above;           // proven above
  bool proven = false;  // the bracket reached the asked width with both ends decided on balls
  int digits = 0;       // working decimal digits of the last run
  int evaluations = 0;
};

// A bracket of relative width 10^-target_digits (about), climbing from target_digits + 20
// working digits to at most max_digits.
proven_threshold proven_kappa_hat(const decimal_parameter& r, int target_digits, int max_digits);

}  // namespace chatter
