#pragma once
// Tolerances as policy objects in bits of the real type, never literals tuned
// for double: a root is accepted when its bracket or last Newton step is below
// 2^-bits of the root itself.
#include <algorithm>
#include <cmath>
#include <concepts>

#include "chatter/real.hpp"

namespace chatter {

template <real_number Real>
class tolerance {
 public:
  // Default: all but 3 bits of the type.
  tolerance() : tolerance(precision_bits<Real>() - 3) {}
  explicit tolerance(int bits) : bits_(bits), relative_(relative_for(bits)) {}

  int bits() const { return bits_; }
  const Real& relative() const { return relative_; }

  // Phases within this of a detachment or attachment phase count as that phase:
  // a few ulps of the absolute phase, at least a few ulps of one period.
  // Enclosures snap nothing: a ball that overlaps a boundary phase is undecided.
  static Real phase_snap(const Real& tau) {
    using std::abs;
    if constexpr (is_enclosure_v<Real>) return Real(0);
    return 4 * epsilon<Real>() * std::max(Real(1), Real(abs(tau)));
  }

  // Gap values within this of zero cannot be told apart from zero at this
  // precision: the rounding error of xi is relative to the size of its terms.
  // Enclosures decide the sign of a gap exactly or not at all.
  static Real gap_resolution(const Real& gap_scale) {
    if constexpr (is_enclosure_v<Real>) return Real(0);
    return 16 * epsilon<Real>() * gap_scale;
  }
  // The same with the scale computed only where it counts (not on enclosures).
  template <std::invocable GapScale>
  static Real gap_resolution(GapScale&& gap_scale) {
    if constexpr (is_enclosure_v<Real>) return Real(0);
    return gap_resolution(Real(gap_scale()));
  }

 private:
  static Real relative_for(int bits) {
    using std::ldexp;
    return ldexp(Real(1), -bits);
  }

  int bits_;
  Real relative_;
};

}  // namespace chatter
