#pragma once
// The two numbers that describe the system completely (paper, section 2):
// kappa = A Omega^2 / g, the table's peak acceleration in units of g, and the
// Newton restitution coefficient r.
#include <utility>

#include "chatter/error.hpp"
#include "chatter/real.hpp"

namespace chatter {

template <real_number Real>
class parameters {
 public:
  static constexpr const char* kappa_rule = "kappa must be finite and >= 0";
  static constexpr const char* r_rule = "r must be finite and lie in (0, 1)";
  static bool valid_kappa(const Real& kappa) { return is_finite(kappa) && !(kappa < Real(0)); }
  static bool valid_r(const Real& r) { return is_finite(r) && r > Real(0) && r < Real(1); }

  // Throws chatter::error unless both values follow their rule.
  parameters(Real kappa, Real r) : kappa_(std::move(kappa)), r_(std::move(r)) {
    if (!valid_kappa(kappa_)) throw error(kappa_rule);
    if (!valid_r(r_)) throw error(r_rule);
  }

  const Real& kappa() const { return kappa_; }
  const Real& r() const { return r_; }

 private:
  Real kappa_;
  Real r_;
};

}  // namespace chatter
