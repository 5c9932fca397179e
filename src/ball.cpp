#include "chatter/ball.hpp"

#include <cmath>
#include <memory>

#include <flint/flint.h>

#include "chatter/error.hpp"

namespace chatter {

namespace {

// The working precision of this thread, in bits: 128 until a precision_scope sets it.
thread_local slong working_bits = 128;

slong prec() { return working_bits; }

struct arb_string_deleter {
  void operator()(char* p) const { flint_free(p); }
};

std::string take_string(char* p) {
  const std::unique_ptr<char, arb_string_deleter> owner(p);
  return std::string(p);
}

}  // namespace

int runtime_precision<ball>::bits() { return static_cast<int>(working_bits); }
// Decimal digits that the bits carry (3.32 bits a digit).
unsigned runtime_precision<ball>::digits10() {
  return static_cast<unsigned>(static_cast<double>(working_bits) * 0.30102999566398120);
}
void runtime_precision<ball>::set_digits10(unsigned d) {
  set_bits(static_cast<int>(std::ceil(static_cast<double>(d) * 3.3219280948873623)) + 16);
}
void runtime_precision<ball>::set_bits(int b) { working_bits = b < 16 ? 16 : b; }

ball ball::from_decimal(std::string_view text) {
  ball out;
  const std::string copy(text);
  if (arb_set_str(out.x_, copy.c_str(), prec()) != 0) throw error("'" + copy + "' is not a decimal number");
  return out;
}

ball ball::from_midpoint_radius(const ball& mid, const ball& rad) {
  ball out(mid);
  arb_add_error(out.x_, rad.x_);
  return out;
}

ball::operator double() const { return arf_get_d(arb_midref(x_), ARF_RND_NEAR); }

ball::operator long() const {
  if (!arb_is_exact(x_) || !arb_is_int(x_)) throw undecided("an integer from a ball that is not an exact integer");
  return arf_get_si(arb_midref(x_), ARF_RND_NEAR);
}

ball& ball::operator+=(const ball& o) {
  arb_add(x_, x_, o.x_, prec());
  return *this;
}
ball& ball::operator-=(const ball& o) {
  arb_sub(x_, x_, o.x_, prec());
  return *this;
}
ball& ball::operator*=(const ball& o) {
  arb_mul(x_, x_, o.x_, prec());
  return *this;
}
ball& ball::operator/=(const ball& o) {
  arb_div(x_, x_, o.x_, prec());
  return *this;
}

ball operator+(const ball& a, const ball& b) {
  ball out;
  arb_add(out.get(), a.get(), b.get(), prec());
  return out;
}
ball operator-(const ball& a, const ball& b) {
  ball out;
  arb_sub(out.get(), a.get(), b.get(), prec());
  return out;
}
ball operator*(const ball& a, const ball& b) {
  ball out;
  arb_mul(out.get(), a.get(), b.get(), prec());
  return out;
}
ball operator/(const ball& a, const ball& b) {
  ball out;
  arb_div(out.get(), a.get(), b.get(), prec());
  return out;
}
ball operator-(const ball& a) {
  ball out;
  arb_neg(out.get(), a.get());
  return out;
}

template <>
decision decide_less<ball>(const ball& a, const ball& b) {
  if (arb_lt(a.get(), b.get())) return decision::yes;
  if (arb_ge(a.get(), b.get())) return decision::no;
  return decision::undecided;
}

template <>
decision decide_equal<ball>(const ball& a, const ball& b) {
  if (arb_eq(a.get(), b.get())) return decision::yes;
  if (arb_ne(a.get(), b.get())) return decision::no;
  return decision::undecided;
}

namespace {

bool decided(decision d, const char* what) {
  if (d == decision::undecided) throw undecided(what);
  return d == decision::yes;
}

}  // namespace

bool operator<(const ball& a, const ball& b) { return decided(decide_less(a, b), "a comparison of overlapping balls"); }
bool operator>(const ball& a, const ball& b) { return decided(decide_less(b, a), "a comparison of overlapping balls"); }
bool operator<=(const ball& a, const ball& b) {
  return !decided(decide_less(b, a), "a comparison of overlapping balls");
}
bool operator>=(const ball& a, const ball& b) {
  return !decided(decide_less(a, b), "a comparison of overlapping balls");
}
bool operator==(const ball& a, const ball& b) {
  return decided(decide_equal(a, b), "an equality of overlapping balls");
}

namespace {

// f(out, x, prec) of Arb's elementary functions as a value.
template <class ArbFunction>
ball unary(ArbFunction f, const ball& x) {
  ball out;
  f(out.get(), x.get(), prec());
  return out;
}

}  // namespace

ball sin(const ball& x) { return unary(arb_sin, x); }
ball cos(const ball& x) { return unary(arb_cos, x); }
ball asin(const ball& x) { return unary(arb_asin, x); }
ball sqrt(const ball& x) { return unary(arb_sqrt, x); }
ball cbrt(const ball& x) {
  return unary([](arb_ptr z, arb_srcptr y, slong p) { arb_root_ui(z, y, 3, p); }, x);
}
ball log(const ball& x) { return unary(arb_log, x); }
ball abs(const ball& x) {
  ball out;
  arb_abs(out.get(), x.get());
  return out;
}
ball ldexp(const ball& x, int e) {
  ball out;
  arb_mul_2exp_si(out.get(), x.get(), e);
  return out;
}

namespace {

// The integer that every point of x rounds to under `round`, or undecided.
ball integer_part(const ball& x, arf_rnd_t direction, const char* what) {
  if (!arb_is_finite(x.get())) throw undecided(what);
  arf_t lo, hi;
  arf_init(lo);
  arf_init(hi);
  arb_get_lbound_arf(lo, x.get(), prec());
  arb_get_ubound_arf(hi, x.get(), prec());
  if (direction == ARF_RND_FLOOR) {
    arf_floor(lo, lo);
    arf_floor(hi, hi);
  } else {
    arf_ceil(lo, lo);
    arf_ceil(hi, hi);
  }
  const bool same = arf_equal(lo, hi) != 0;
  ball out;
  arb_set_arf(out.get(), lo);
  arf_clear(lo);
  arf_clear(hi);
  if (!same) throw undecided(what);
  return out;
}

}  // namespace

ball floor(const ball& x) { return integer_part(x, ARF_RND_FLOOR, "floor of a ball that straddles an integer"); }
ball ceil(const ball& x) { return integer_part(x, ARF_RND_CEIL, "ceil of a ball that straddles an integer"); }

bool isfinite(const ball& x) { return arb_is_finite(x.get()) != 0; }

void sin_cos(const ball& x, ball& s, ball& c) { arb_sin_cos(s.get(), c.get(), x.get(), prec()); }
void sin_cos_pi(const ball& x, ball& s, ball& c) { arb_sin_cos_pi(s.get(), c.get(), x.get(), prec()); }

template <>
ball point_estimate<ball>(const ball& x) {
  ball out;
  arb_get_mid_arb(out.get(), x.get());
  return out;
}

template <>
ball pi<ball>() {
  ball out;
  arb_const_pi(out.get(), prec());
  return out;
}

template <>
ball two_pi<ball>() {
  ball out = pi<ball>();
  arb_mul_2exp_si(out.get(), out.get(), 1);
  return out;
}

template <>
ball epsilon<ball>() {
  ball out(1);
  arb_mul_2exp_si(out.get(), out.get(), 1 - prec());
  return out;
}

ball sin_minus_identity_ratio(const ball& y, const ball& sin_y) {
  // Each term of the series gains the bits of 1 / y^2.
  const double magnitude = std::fabs(static_cast<double>(y));
  const double gained = magnitude > 0 ? -2.0 * std::log2(magnitude) : 1e9;
  if (gained * 24 < static_cast<double>(prec())) return (sin_y - y) / y;
  const ball y2 = y * y;
  const ball negligible = point_estimate(y2) * epsilon<ball>() / 64;
  ball term = -y2 / 6;
  ball sum = term;
  for (int k = 2;; ++k) {
    term *= -y2 / ball((2 * k) * (2 * k + 1));
    if (certainly_less(abs(point_estimate(term)), negligible)) return widen(sum, term);
    sum += term;
  }
}

namespace {

// An end of x as an exact ball.
ball end_point(const ball& x, void (*end)(arf_t, const arb_t, slong)) {
  ball out;
  arf_t a;
  arf_init(a);
  end(a, x.get(), prec());
  arb_set_arf(out.get(), a);
  arf_clear(a);
  return out;
}

}  // namespace

ball lower_bound(const ball& x) { return end_point(x, arb_get_lbound_arf); }
ball upper_bound(const ball& x) { return end_point(x, arb_get_ubound_arf); }

double lower_double(const ball& x) {
  const ball end = lower_bound(x);
  return arf_get_d(arb_midref(end.get()), ARF_RND_FLOOR);
}

double upper_double(const ball& x) {
  const ball end = upper_bound(x);
  return arf_get_d(arb_midref(end.get()), ARF_RND_CEIL);
}

ball radius(const ball& x) {
  ball out;
  arb_get_rad_arb(out.get(), x.get());
  return out;
}

ball hull(const ball& a, const ball& b) {
  ball out;
  arb_union(out.get(), a.get(), b.get(), prec());
  return out;
}

ball widen(const ball& x, const ball& error) {
  ball out(x);
  ball e = abs(error);
  arb_add_error(out.get(), e.get());
  return out;
}

ball nonnegative_part(const ball& x) {
  ball out;
  arb_nonnegative_part(out.get(), x.get());
  return out;
}

bool contains(const ball& outer, const ball& inner) { return arb_contains(outer.get(), inner.get()) != 0; }
bool contains_zero(const ball& x) { return arb_contains_zero(x.get()) != 0; }
long accuracy_bits(const ball& x) { return arb_rel_accuracy_bits(x.get()); }

std::string to_decimal(const ball& x, int max_digits) { return take_string(arb_get_str(x.get(), max_digits, 0)); }

std::string midpoint_text(const ball& x, int digits) {
  return take_string(arb_get_str(x.get(), digits, ARB_STR_NO_RADIUS));
}

std::string radius_text(const ball& x) {
  ball rad = radius(x);
  return take_string(arb_get_str(rad.get(), 3, ARB_STR_NO_RADIUS));
}

}  // namespace chatter
