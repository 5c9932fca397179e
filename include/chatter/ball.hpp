#pragma once
// The ball real type: a midpoint-radius enclosure (Arb's arb_t) at a working precision chosen
// at run time, per thread. Every operation returns a ball that contains the exact result for
// every point of its arguments, so a chain of operations encloses the exact value.
//
// Decisions. A comparison of two balls is certain only when it holds for every pair of points;
// where the balls overlap it is undecided, and then the comparison operators throw
// chatter::undecided instead of guessing, so no branch of the generic algorithms can be taken
// on a wrong side. The algorithms that want to see the third answer call decide_less and
// friends (real.hpp); the solvers compare point_estimate values, which are exact points.
//
// floor and ceil are decisions too (which integer): they throw where the ball straddles one.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include <arb.h>

#include "chatter/error.hpp"
#include "chatter/real.hpp"

namespace chatter {

class ball;

template <>
struct is_enclosure<ball> {
  static constexpr bool value = true;
};

template <>
struct runtime_precision<ball> {
  static constexpr bool value = true;
  static int bits();
  static unsigned digits10();
  static void set_digits10(unsigned d);
  static void set_bits(int b);
};

class ball {
 public:
  ball() { arb_init(x_); }
  ball(int v) : ball() { arb_set_si(x_, v); }                            // NOLINT: implicit like a builtin
  ball(long v) : ball() { arb_set_si(x_, v); }                           // NOLINT
  ball(long long v) : ball() { arb_set_si(x_, static_cast<slong>(v)); }  // NOLINT
  ball(unsigned v) : ball() { arb_set_ui(x_, v); }                       // NOLINT
  ball(unsigned long v) : ball() { arb_set_ui(x_, v); }                  // NOLINT
  ball(double v) : ball() { arb_set_d(x_, v); }                          // NOLINT: exact (a double is a point)
  ball(const ball& o) : ball() { arb_set(x_, o.x_); }
  ball(ball&& o) noexcept : ball() { arb_swap(x_, o.x_); }
  ball& operator=(const ball& o) {
    if (this != &o) arb_set(x_, o.x_);
    return *this;
  }
  ball& operator=(ball&& o) noexcept {
    arb_swap(x_, o.x_);
    return *this;
  }
  ~ball() { arb_clear(x_); }

  // The decimal text enclosed at the working precision (0.8 is not the double nearest 0.8).
  static ball from_decimal(std::string_view text);
  // The exact value mid +- rad.
  static ball from_midpoint_radius(const ball& mid, const ball& rad);

  arb_ptr get() { return x_; }
  arb_srcptr get() const { return x_; }

  // The midpoint rounded to the nearest double: for figures and heuristics, never a decision.
  explicit operator double() const;
  // An exact integer ball (from floor or ceil) as an integer; throws undecided otherwise.
  explicit operator long() const;
  explicit operator long long() const { return static_cast<long long>(static_cast<long>(*this)); }

  ball& operator+=(const ball& o);
  ball& operator-=(const ball& o);
  ball& operator*=(const ball& o);
  ball& operator/=(const ball& o);

 private:
  arb_t x_;
};

ball operator+(const ball& a, const ball& b);
ball operator-(const ball& a, const ball& b);
ball operator*(const ball& a, const ball& b);
ball operator/(const ball& a, const ball& b);
ball operator-(const ball& a);

// Certain comparisons: true or false when that holds for every point, else throw undecided.
bool operator<(const ball& a, const ball& b);
bool operator>(const ball& a, const ball& b);
bool operator<=(const ball& a, const ball& b);
bool operator>=(const ball& a, const ball& b);
// Equal only when both are the same exact point; unequal when they are disjoint.
bool operator==(const ball& a, const ball& b);
inline bool operator!=(const ball& a, const ball& b) { return !(a == b); }

template <>
decision decide_less<ball>(const ball& a, const ball& b);
template <>
decision decide_equal<ball>(const ball& a, const ball& b);

// Elementary functions, found by argument-dependent lookup after `using std::sin;`.
ball sin(const ball& x);
ball cos(const ball& x);
ball asin(const ball& x);
ball sqrt(const ball& x);
ball cbrt(const ball& x);
ball log(const ball& x);
ball abs(const ball& x);
ball ldexp(const ball& x, int e);
ball floor(const ball& x);  // throws undecided where x straddles an integer
ball ceil(const ball& x);
bool isfinite(const ball& x);
void sin_cos(const ball& x, ball& s, ball& c);
void sin_cos_pi(const ball& x, ball& s, ball& c);  // sin and cos of pi x, without an enclosure of pi

template <>
ball point_estimate<ball>(const ball& x);
template <>
ball pi<ball>();
template <>
ball two_pi<ball>();
template <>
ball epsilon<ball>();

// (sin y - y) / y for |y| < 1/2: the series, summed as far as its terms matter at this y plus a
// bound on the rest (it alternates with decreasing terms), where that takes few terms; else the
// difference from sin_y. There it is as accurate as any form: y = 2 pi s carries the working
// precision's relative radius, which sin y - y keeps as an absolute one however sin y is formed.
ball sin_minus_identity_ratio(const ball& y, const ball& sin_y);

// Bounds and shape of a ball.
ball lower_bound(const ball& x);  // exact points
ball upper_bound(const ball& x);
double lower_double(const ball& x);  // the largest double at most every point of x
double upper_double(const ball& x);  // the smallest double at least every point
ball radius(const ball& x);
ball hull(const ball& a, const ball& b);       // a ball containing both
ball widen(const ball& x, const ball& error);  // x +- |error|
ball nonnegative_part(const ball& x);          // the enclosure of x intersected with [0, inf)
bool contains(const ball& outer, const ball& inner);
bool contains_zero(const ball& x);
// Bits of the midpoint that the radius leaves correct (relative accuracy; large for exact balls).
long accuracy_bits(const ball& x);

// The decimal digits of x that the radius guarantees, as "[mid +/- rad]" trimmed to them.
std::string to_decimal(const ball& x, int max_digits);
// The midpoint with `digits` significant digits and the radius with 3, apart.
std::string midpoint_text(const ball& x, int digits);
std::string radius_text(const ball& x);

}  // namespace chatter
