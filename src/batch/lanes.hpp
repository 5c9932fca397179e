#pragma once
// Lanes: lane_count doubles that every arithmetic operation treats at once, as SIMD registers
// (lane_count / width of them, independent chains for the out-of-order core), with masks for
// comparisons and selections. The registers are those of the instruction set the unit is built
// for: lane_registers_avx512.hpp (x86-64-v4) or lane_registers_avx2.hpp (x86-64-v3).
//
// Each operation rounds each lane exactly as the same scalar operation does, so a lane computes
// the scalar expression's bits as long as the expression is written in the same order (the batch
// translation units are built with -ffp-contract=off: no fused multiply-adds). Comparisons are
// IEEE's: false with a NaN, except !=.
//
// Included only by the batch translation units, inside a namespace of their instruction set
// (CHATTER_LANES_TARGET), so that no inline function here is shared with other code.
#include <cstdint>

#include "lane_model.hpp"

#ifndef CHATTER_LANES_TARGET
#error "lanes.hpp belongs to a batch translation unit, which names its instruction set"
#endif
#if defined(__AVX512F__) && defined(__AVX512DQ__)
#include "lane_registers_avx512.hpp"
#elif defined(__AVX2__)
#include "lane_registers_avx2.hpp"
#else
#error "lanes.hpp needs AVX-512 F and DQ, or AVX2"
#endif

namespace chatter::detail::CHATTER_LANES_TARGET {

namespace reg = registers;
inline constexpr int lane_registers = lane_count / reg::width;
static_assert(lane_registers * reg::width == lane_count);

struct lane_mask {
  reg::mask k[lane_registers];

  bool test(int i) const { return reg::test(k[i / reg::width], i % reg::width); }
  void set(int i, bool on) { k[i / reg::width] = reg::set(k[i / reg::width], i % reg::width, on); }
};

struct lane_double {
  reg::real r[lane_registers];

  double operator[](int i) const { return reinterpret_cast<const double*>(r)[i]; }  // vectors may alias
  double& operator[](int i) { return reinterpret_cast<double*>(r)[i]; }
};

// Whole numbers per lane (counts, quadrants).
struct lane_int {
  reg::whole r[lane_registers];

  std::int64_t operator[](int i) const { return reinterpret_cast<const std::int64_t*>(r)[i]; }
};

// Applies an operation to each register (or pair, or triple of registers) of the arguments.
#define CHATTER_LANES_EACH(type, member, expression)                     \
  type out;                                                              \
  for (int j = 0; j < lane_registers; ++j) out.member[j] = (expression); \
  return out

inline lane_double splat(double x) { CHATTER_LANES_EACH(lane_double, r, reg::splat(x)); }
inline lane_int splat_int(std::int64_t x) { CHATTER_LANES_EACH(lane_int, r, reg::splat_whole(x)); }
inline lane_mask splat_mask(bool on) { CHATTER_LANES_EACH(lane_mask, k, reg::splat_mask(on)); }
inline lane_double load(const lane_values& values) {
  CHATTER_LANES_EACH(lane_double, r, reg::load(values.v + std::ptrdiff_t{reg::width} * j));
}
inline lane_mask load(const lane_flags& flags) {
  lane_mask m = splat_mask(false);
  for (int i = 0; i < lane_count; ++i) m.set(i, flags.v[i]);
  return m;
}

inline lane_double operator+(const lane_double& a, const lane_double& b) {
  CHATTER_LANES_EACH(lane_double, r, reg::add(a.r[j], b.r[j]));
}
inline lane_double operator-(const lane_double& a, const lane_double& b) {
  CHATTER_LANES_EACH(lane_double, r, reg::sub(a.r[j], b.r[j]));
}
inline lane_double operator*(const lane_double& a, const lane_double& b) {
  CHATTER_LANES_EACH(lane_double, r, reg::mul(a.r[j], b.r[j]));
}
inline lane_double operator/(const lane_double& a, const lane_double& b) {
  CHATTER_LANES_EACH(lane_double, r, reg::div(a.r[j], b.r[j]));
}
inline lane_double operator-(const lane_double& a) {  // the sign flipped, as scalar negation
  CHATTER_LANES_EACH(lane_double, r, reg::bit_xor(a.r[j], reg::splat(-0.0)));
}
inline lane_double operator+(const lane_double& a, double b) { return a + splat(b); }
inline lane_double operator+(double a, const lane_double& b) { return splat(a) + b; }
inline lane_double operator-(const lane_double& a, double b) { return a - splat(b); }
inline lane_double operator-(double a, const lane_double& b) { return splat(a) - b; }
inline lane_double operator*(const lane_double& a, double b) { return a * splat(b); }
inline lane_double operator*(double a, const lane_double& b) { return splat(a) * b; }
inline lane_double operator/(const lane_double& a, double b) { return a / splat(b); }
inline lane_double operator/(double a, const lane_double& b) { return splat(a) / b; }

#define CHATTER_LANES_COMPARE(op, predicate)                                             \
  inline lane_mask operator op(const lane_double& a, const lane_double& b) {             \
    CHATTER_LANES_EACH(lane_mask, k, reg::compare<predicate>(a.r[j], b.r[j]));           \
  }                                                                                      \
  inline lane_mask operator op(const lane_double& a, double b) { return a op splat(b); } \
  inline lane_mask operator op(double a, const lane_double& b) { return splat(a) op b; }
CHATTER_LANES_COMPARE(<, _CMP_LT_OQ)
CHATTER_LANES_COMPARE(<=, _CMP_LE_OQ)
CHATTER_LANES_COMPARE(>, _CMP_GT_OQ)
CHATTER_LANES_COMPARE(>=, _CMP_GE_OQ)
CHATTER_LANES_COMPARE(==, _CMP_EQ_OQ)
CHATTER_LANES_COMPARE(!=, _CMP_NEQ_UQ)
#undef CHATTER_LANES_COMPARE

inline lane_mask operator&(const lane_mask& a, const lane_mask& b) {
  CHATTER_LANES_EACH(lane_mask, k, reg::mask_and(a.k[j], b.k[j]));
}
inline lane_mask operator|(const lane_mask& a, const lane_mask& b) {
  CHATTER_LANES_EACH(lane_mask, k, reg::mask_or(a.k[j], b.k[j]));
}
inline lane_mask operator^(const lane_mask& a, const lane_mask& b) {
  CHATTER_LANES_EACH(lane_mask, k, reg::mask_xor(a.k[j], b.k[j]));
}
inline lane_mask& operator&=(lane_mask& a, const lane_mask& b) { return a = a & b; }
inline lane_mask& operator|=(lane_mask& a, const lane_mask& b) { return a = a | b; }
inline lane_mask& operator^=(lane_mask& a, const lane_mask& b) { return a = a ^ b; }
inline lane_mask operator~(const lane_mask& a) { CHATTER_LANES_EACH(lane_mask, k, reg::mask_not(a.k[j])); }
inline lane_mask operator!=(const lane_mask& a, const lane_mask& b) { return a ^ b; }

inline bool any(const lane_mask& m) {
  bool on = false;
  for (int j = 0; j < lane_registers; ++j) on = on || reg::any(m.k[j]);
  return on;
}

inline lane_double select(const lane_mask& m, const lane_double& yes, const lane_double& no) {
  CHATTER_LANES_EACH(lane_double, r, reg::select(m.k[j], yes.r[j], no.r[j]));
}
inline lane_mask select(const lane_mask& m, const lane_mask& yes, const lane_mask& no) {
  CHATTER_LANES_EACH(lane_mask, k, reg::select(m.k[j], yes.k[j], no.k[j]));
}

// Integers: a + 1 on the lanes of m; the lanes of a below, above or unequal to b.
inline lane_int plus_one(const lane_int& a, const lane_mask& m) {
  CHATTER_LANES_EACH(lane_int, r, reg::plus_one(a.r[j], m.k[j]));
}
inline lane_int minus_one(const lane_int& a, const lane_mask& m) {
  CHATTER_LANES_EACH(lane_int, r, reg::minus_one(a.r[j], m.k[j]));
}
inline lane_mask greater(const lane_int& a, std::int64_t b) {
  CHATTER_LANES_EACH(lane_mask, k, reg::greater(a.r[j], reg::splat_whole(b)));
}
// The lanes whose bits `bit` of a are set.
inline lane_mask has_bit(const lane_int& a, std::int64_t bit) {
  CHATTER_LANES_EACH(lane_mask, k, reg::has_bit(a.r[j], reg::splat_whole(bit)));
}
inline lane_int plus(const lane_int& a, const lane_int& b) {
  CHATTER_LANES_EACH(lane_int, r, reg::add(a.r[j], b.r[j]));
}
inline lane_int plus(const lane_int& a, std::int64_t b) { return plus(a, splat_int(b)); }
// Whole numbers of magnitude at most 2^51, as integers.
inline lane_int whole_to_int(const lane_double& x) { CHATTER_LANES_EACH(lane_int, r, reg::whole_to_int(x.r[j])); }

inline lane_double abs(const lane_double& x) {
  CHATTER_LANES_EACH(lane_double, r, reg::and_not(reg::splat(-0.0), x.r[j]));  // clears the sign bit
}
inline lane_double floor(const lane_double& x) { CHATTER_LANES_EACH(lane_double, r, reg::floor(x.r[j])); }
// For arguments >= 0 (callers select a harmless value for the lanes that do not use the root).
inline lane_double sqrt(const lane_double& x) { CHATTER_LANES_EACH(lane_double, r, reg::sqrt(x.r[j])); }

inline lane_mask is_finite(const lane_double& x) { return abs(x) <= 1.7976931348623157e308; }

inline lane_double max(const lane_double& a, const lane_double& b) { return select(a < b, b, a); }  // as std::max
inline lane_double min(const lane_double& a, const lane_double& b) { return select(b < a, b, a); }  // as std::min

#undef CHATTER_LANES_EACH

}  // namespace chatter::detail::CHATTER_LANES_TARGET
