#pragma once
// The precision concept and the few numeric helpers every layer needs.
// Generic code calls math functions unqualified after `using std::sin;` so that
// Boost.Multiprecision types (float128, mpfr) find their own overloads.
#include <cmath>
#include <concepts>
#include <limits>

#include <boost/math/constants/constants.hpp>

namespace chatter {

// Types whose precision is chosen at run time (MPFR with mpfr_float_backend<0>):
// std::numeric_limits is not specialised for them, and their precision is a
// default that each thread must set before it makes values (real_types.hpp
// specialises this with bits(), digits10() and set_digits10()).
template <class T>
struct runtime_precision {
  static constexpr bool value = false;
};

template <class T>
concept real_number = (std::numeric_limits<T>::is_specialized || runtime_precision<T>::value) &&
                      !std::numeric_limits<T>::is_integer &&
                      requires(T a, T b) {
                        { a + b } -> std::convertible_to<T>;
                        { a * b } -> std::convertible_to<T>;
                        { a / b } -> std::convertible_to<T>;
                        { a < b } -> std::convertible_to<bool>;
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
  using std::isfinite;
  using boost::math::isfinite;
  return isfinite(x);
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

}  // namespace chatter
