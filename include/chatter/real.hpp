#pragma once
// The precision concept and the few numeric helpers every layer needs.
// Generic code calls math functions unqualified after `using std::sin;` so that
// Boost.Multiprecision types (float128, mpfr) find their own overloads.
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>

#include <boost/math/constants/constants.hpp>

#include "chatter/sin_cos_pi.hpp"

namespace chatter {

// Types whose precision is chosen at run time (MPFR with mpfr_float_backend<0>):
// std::numeric_limits is not specialised for them, and their precision is a
// default that each thread must set before it makes values (real_types.hpp
// specialises this with bits(), digits10() and set_digits10()).
template <class T>
struct runtime_precision {
  static constexpr bool value = false;
};

// Types whose values are rigorous enclosures (ball.hpp): their decisions may be undecided, and
// the algorithms replace the floating-point types' tolerances (snapping a phase to a
// boundary, calling a tiny gap zero) by proofs.
template <class T>
struct is_enclosure {
  static constexpr bool value = false;
};
template <class T>
inline constexpr bool is_enclosure_v = is_enclosure<T>::value;

template <class T>
concept real_number = (std::numeric_limits<T>::is_specialized || runtime_precision<T>::value) &&
                      !std::numeric_limits<T>::is_integer && requires(T a, T b) {
  { a + b } -> std::convertible_to<T>;
  { a* b } -> std::convertible_to<T>;
  { a / b } -> std::convertible_to<T>;
  { a < b } -> std::convertible_to<bool>;
};

// Sets the thread's precision for a run-time-precision type (no-op for the others)
// and restores the previous one at the end of the scope.
template <class Real>
class precision_scope {
 public:
  // Types that keep their precision in bits (ball.hpp) restore those exactly.
  static constexpr bool in_bits = requires { runtime_precision<Real>::set_bits(0); };
  explicit precision_scope(unsigned digits10) {
    if constexpr (runtime_precision<Real>::value) {
      if constexpr (in_bits) {
        previous_ = static_cast<unsigned>(runtime_precision<Real>::bits());
      } else {
        previous_ = runtime_precision<Real>::digits10();
      }
      if (digits10 > 0) runtime_precision<Real>::set_digits10(digits10);
    }
  }
  ~precision_scope() {
    if constexpr (runtime_precision<Real>::value) {
      if constexpr (in_bits) {
        runtime_precision<Real>::set_bits(static_cast<int>(previous_));
      } else {
        runtime_precision<Real>::set_digits10(previous_);
      }
    }
  }
  // The precision in bits, for the types that keep it so.
  struct bits {
    int value;
  };
  explicit precision_scope(bits b) requires in_bits
      : previous_(static_cast<unsigned>(runtime_precision<Real>::bits())) {
    runtime_precision<Real>::set_bits(b.value);
  }
  precision_scope(const precision_scope&) = delete;
  precision_scope& operator=(const precision_scope&) = delete;

 private:
  unsigned previous_ = 0;
};

template <real_number Real>
Real pi() {
  return boost::math::constants::pi<Real>();
}

template <real_number Real>
Real two_pi() {
  return boost::math::constants::two_pi<Real>();
}

// Bits of the significand; for run-time-precision MPFR numbers this follows the
// current default precision.
template <real_number Real>
int precision_bits() {
  if constexpr (runtime_precision<Real>::value) {
    return runtime_precision<Real>::bits();
  } else {
    return std::numeric_limits<Real>::digits;
  }
}

template <real_number Real>
Real epsilon() {
  return std::numeric_limits<Real>::epsilon();
}

// Significant decimal digits that round-trip the type (17 for double).
template <real_number Real>
int round_trip_digits() {
  if constexpr (runtime_precision<Real>::value) {
    return runtime_precision<Real>::digits10() + 3;  // as max_digits10 of the fixed MPFR types
  } else {
    return std::numeric_limits<Real>::max_digits10;
  }
}

template <real_number Real>
bool is_finite(const Real& x) {
  using boost::math::isfinite;
  using std::isfinite;
  return isfinite(x);
}

// floor(x): the whole periods of a phase. Double has a function of its own: the x86-64 baseline
// has no rounding instruction (SSE4.1's roundsd), and there std::floor inlines to about 18.
// Where the unit is built with one (the scalar map's x86-64-v3 flight), std::floor is that one.
template <real_number Real>
Real floor_of(const Real& x) {
  using std::floor;
  return floor(x);
}

// A positive phase below 2^52, the usual one, is truncated by a conversion to a whole number and
// back (exact there; truncation is the floor for x > 0). Otherwise |x| is rounded to a whole
// number by adding and subtracting 2^52 (exact below it under the default rounding to nearest,
// as in sin_cos_pi), its sign put back (-0 stays -0), and one less where that rounded up.
inline double floor_of(const double& x) {
#if defined(__SSE4_1__)
  return std::floor(x);
#else
  if (x > 0 && x < 0x1p52) return static_cast<double>(static_cast<std::int64_t>(x));
  if (!(std::abs(x) < 0x1p52)) return x;  // whole already, or not finite
  const double nearest = std::copysign((std::abs(x) + 0x1p52) - 0x1p52, x);
  return nearest > x ? nearest - 1 : nearest;
#endif
}

// The three answers of a decision. Every comparison the algorithms make is one: for the
// floating-point types the plain comparison, always decided; a ball (ball.hpp) answers
// undecided where its enclosures overlap.
enum class decision { no, yes, undecided };

template <real_number Real>
decision decide_less(const Real& a, const Real& b) {
  return a < b ? decision::yes : decision::no;
}

template <real_number Real>
decision decide_equal(const Real& a, const Real& b) {
  return a == b ? decision::yes : decision::no;
}

template <real_number Real>
bool certainly_less(const Real& a, const Real& b) {
  return decide_less(a, b) == decision::yes;
}

template <real_number Real>
bool certainly_greater(const Real& a, const Real& b) {
  return decide_less(b, a) == decision::yes;
}

// A point near x for heuristics (starting guesses, the iterates of a solver, the choice
// between two valid formulas), whose comparisons are always decided: x itself for the
// floating-point types, the midpoint of a ball. Never the basis of a decision.
template <real_number Real>
Real point_estimate(const Real& x) {
  return x;
}

// Whether a point estimate can be compared: a ball's comparisons with a non-finite one are
// undecided, while IEEE comparisons with NaN are simply false (which the solvers rely on).
template <real_number Real>
bool comparable_estimate(const Real& x) {
  if constexpr (is_enclosure_v<Real>) {
    return is_finite(x);
  } else {
    (void)x;
    return true;
  }
}

// sin and cos of one argument. GCC fuses the pair into one sincos call for the
// built-in types; the multiprecision types evaluate both.
template <real_number Real>
void sin_cos(const Real& x, Real& s, Real& c) {
  using std::cos;
  using std::sin;
  s = sin(x);
  c = cos(x);
}

// sin and cos of pi x (a ball computes it without enclosing pi first; double reduces x exactly,
// sin_cos_pi.hpp).
template <real_number Real>
void sin_cos_pi(const Real& x, Real& s, Real& c) {
  sin_cos(pi<Real>() * x, s, c);
}

// The same for |x| <= 1/4 (double skips the reduction there).
template <real_number Real>
void sin_cos_pi_small(const Real& x, Real& s, Real& c) {
  sin_cos_pi(x, s, c);
}

}  // namespace chatter
