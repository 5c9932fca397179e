#pragma once
// Lanes: lane_count doubles that every arithmetic operation treats at once, as AVX-512 registers
// (lane_registers of them, independent chains for the out-of-order core), with AVX-512's own
// mask registers for comparisons and selections.
//
// Each operation rounds each lane exactly as the same scalar operation does, so a lane computes
// the scalar expression's bits as long as the expression is written in the same order (the batch
// translation units are built with -ffp-contract=off: no fused multiply-adds). Comparisons are
// IEEE's: false with a NaN, except !=.
//
// Included only by the batch translation units, inside a namespace of their instruction set
// (CHATTER_LANES_TARGET), so that no inline function here is shared with other code.
#include <cstdint>

#include <immintrin.h>

#include "lane_model.hpp"

#ifndef CHATTER_LANES_TARGET
#error "lanes.hpp belongs to a batch translation unit, which names its instruction set"
#endif
#ifndef __AVX512DQ__
#error "lanes.hpp needs AVX-512 F and DQ"
#endif

namespace chatter::detail::CHATTER_LANES_TARGET {

inline constexpr int lane_registers = lane_count / 8;
static_assert(lane_registers * 8 == lane_count);

struct lane_mask {
  __mmask8 k[lane_registers];

  bool test(int i) const { return ((k[i / 8] >> (i % 8)) & 1) != 0; }
  void set(int i, bool on) {
    const auto bit = static_cast<__mmask8>(1U << (i % 8));
    k[i / 8] = static_cast<__mmask8>(on ? (k[i / 8] | bit) : (k[i / 8] & ~bit));
  }
};

struct lane_double {
  __m512d r[lane_registers];

  double operator[](int i) const { return reinterpret_cast<const double*>(r)[i]; }  // __m512d may alias
  double& operator[](int i) { return reinterpret_cast<double*>(r)[i]; }
};

// Whole numbers per lane (counts, quadrants).
struct lane_int {
  __m512i r[lane_registers];

  std::int64_t operator[](int i) const { return reinterpret_cast<const std::int64_t*>(r)[i]; }
};

// Applies f to each register (or pair, or triple of registers) of the arguments.
#define CHATTER_LANES_EACH(type, expression)                        \
  type out;                                                         \
  for (int j = 0; j < lane_registers; ++j) out.r[j] = (expression); \
  return out

inline lane_double splat(double x) { CHATTER_LANES_EACH(lane_double, _mm512_set1_pd(x)); }
inline lane_int splat_int(std::int64_t x) { CHATTER_LANES_EACH(lane_int, _mm512_set1_epi64(x)); }
inline lane_mask splat_mask(bool on) {
  lane_mask m;
  for (int j = 0; j < lane_registers; ++j) m.k[j] = on ? 0xff : 0;
  return m;
}
inline lane_double load(const lane_values& values) {
  CHATTER_LANES_EACH(lane_double, _mm512_load_pd(values.v + std::ptrdiff_t{8} * j));
}
inline lane_mask load(const lane_flags& flags) {
  lane_mask m = splat_mask(false);
  for (int i = 0; i < lane_count; ++i) m.set(i, flags.v[i]);
  return m;
}

inline lane_double operator+(const lane_double& a, const lane_double& b) {
  CHATTER_LANES_EACH(lane_double, _mm512_add_pd(a.r[j], b.r[j]));
}
inline lane_double operator-(const lane_double& a, const lane_double& b) {
  CHATTER_LANES_EACH(lane_double, _mm512_sub_pd(a.r[j], b.r[j]));
}
inline lane_double operator*(const lane_double& a, const lane_double& b) {
  CHATTER_LANES_EACH(lane_double, _mm512_mul_pd(a.r[j], b.r[j]));
}
inline lane_double operator/(const lane_double& a, const lane_double& b) {
  CHATTER_LANES_EACH(lane_double, _mm512_div_pd(a.r[j], b.r[j]));
}
inline lane_double operator-(const lane_double& a) {  // the sign flipped, as scalar negation
  CHATTER_LANES_EACH(lane_double, _mm512_xor_pd(a.r[j], _mm512_set1_pd(-0.0)));
}
inline lane_double operator+(const lane_double& a, double b) { return a + splat(b); }
inline lane_double operator+(double a, const lane_double& b) { return splat(a) + b; }
inline lane_double operator-(const lane_double& a, double b) { return a - splat(b); }
inline lane_double operator-(double a, const lane_double& b) { return splat(a) - b; }
inline lane_double operator*(const lane_double& a, double b) { return a * splat(b); }
inline lane_double operator*(double a, const lane_double& b) { return splat(a) * b; }
inline lane_double operator/(const lane_double& a, double b) { return a / splat(b); }
inline lane_double operator/(double a, const lane_double& b) { return splat(a) / b; }

#define CHATTER_LANES_COMPARE(op, predicate)                                                         \
  inline lane_mask operator op(const lane_double& a, const lane_double& b) {                         \
    lane_mask m;                                                                                     \
    for (int j = 0; j < lane_registers; ++j) m.k[j] = _mm512_cmp_pd_mask(a.r[j], b.r[j], predicate); \
    return m;                                                                                        \
  }                                                                                                  \
  inline lane_mask operator op(const lane_double& a, double b) { return a op splat(b); }             \
  inline lane_mask operator op(double a, const lane_double& b) { return splat(a) op b; }
CHATTER_LANES_COMPARE(<, _CMP_LT_OQ)
CHATTER_LANES_COMPARE(<=, _CMP_LE_OQ)
CHATTER_LANES_COMPARE(>, _CMP_GT_OQ)
CHATTER_LANES_COMPARE(>=, _CMP_GE_OQ)
CHATTER_LANES_COMPARE(==, _CMP_EQ_OQ)
CHATTER_LANES_COMPARE(!=, _CMP_NEQ_UQ)
#undef CHATTER_LANES_COMPARE

#define CHATTER_LANES_MASK_OP(op, expression)                                            \
  inline lane_mask operator op(const lane_mask& a, const lane_mask& b) {                 \
    lane_mask m;                                                                         \
    for (int j = 0; j < lane_registers; ++j) m.k[j] = static_cast<__mmask8>(expression); \
    return m;                                                                            \
  }                                                                                      \
  inline lane_mask& operator op##=(lane_mask& a, const lane_mask& b) { return a = a op b; }
CHATTER_LANES_MASK_OP(&, a.k[j] & b.k[j])
CHATTER_LANES_MASK_OP(|, a.k[j] | b.k[j])
CHATTER_LANES_MASK_OP(^, a.k[j] ^ b.k[j])
#undef CHATTER_LANES_MASK_OP
inline lane_mask operator~(const lane_mask& a) {
  lane_mask m;
  for (int j = 0; j < lane_registers; ++j) m.k[j] = static_cast<__mmask8>(~a.k[j]);
  return m;
}
inline lane_mask operator!=(const lane_mask& a, const lane_mask& b) { return a ^ b; }

inline bool any(const lane_mask& m) {
  unsigned bits = 0;
  for (int j = 0; j < lane_registers; ++j) bits |= m.k[j];
  return bits != 0;
}

inline lane_double select(const lane_mask& m, const lane_double& yes, const lane_double& no) {
  CHATTER_LANES_EACH(lane_double, _mm512_mask_blend_pd(m.k[j], no.r[j], yes.r[j]));
}
inline lane_mask select(const lane_mask& m, const lane_mask& yes, const lane_mask& no) {
  lane_mask out;
  for (int j = 0; j < lane_registers; ++j) out.k[j] = static_cast<__mmask8>((m.k[j] & yes.k[j]) | (~m.k[j] & no.k[j]));
  return out;
}

// Integers: a + 1 on the lanes of m; the lanes of a below, above or unequal to b.
inline lane_int plus_one(const lane_int& a, const lane_mask& m) {
  CHATTER_LANES_EACH(lane_int, _mm512_mask_add_epi64(a.r[j], m.k[j], a.r[j], _mm512_set1_epi64(1)));
}
inline lane_int minus_one(const lane_int& a, const lane_mask& m) {
  CHATTER_LANES_EACH(lane_int, _mm512_mask_sub_epi64(a.r[j], m.k[j], a.r[j], _mm512_set1_epi64(1)));
}
inline lane_mask greater(const lane_int& a, std::int64_t b) {
  lane_mask m;
  for (int j = 0; j < lane_registers; ++j) m.k[j] = _mm512_cmpgt_epi64_mask(a.r[j], _mm512_set1_epi64(b));
  return m;
}
// The lanes whose bits `bit` of a are set.
inline lane_mask has_bit(const lane_int& a, std::int64_t bit) {
  lane_mask m;
  for (int j = 0; j < lane_registers; ++j) m.k[j] = _mm512_test_epi64_mask(a.r[j], _mm512_set1_epi64(bit));
  return m;
}
inline lane_int plus(const lane_int& a, const lane_int& b) {
  CHATTER_LANES_EACH(lane_int, _mm512_add_epi64(a.r[j], b.r[j]));
}
inline lane_int plus(const lane_int& a, std::int64_t b) {
  CHATTER_LANES_EACH(lane_int, _mm512_add_epi64(a.r[j], _mm512_set1_epi64(b)));
}
// Truncation toward zero, as static_cast<std::int64_t>.
inline lane_int to_int(const lane_double& x) { CHATTER_LANES_EACH(lane_int, _mm512_cvttpd_epi64(x.r[j])); }

inline lane_double abs(const lane_double& x) {
  CHATTER_LANES_EACH(lane_double, _mm512_andnot_pd(_mm512_set1_pd(-0.0), x.r[j]));  // clears the sign bit
}
inline lane_double floor(const lane_double& x) {
  CHATTER_LANES_EACH(lane_double,
                     _mm512_mask_roundscale_pd(x.r[j], 0xff, x.r[j], _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC));
}
// For arguments >= 0 (callers select a harmless value for the lanes that do not use the root).
inline lane_double sqrt(const lane_double& x) {
  CHATTER_LANES_EACH(lane_double, _mm512_mask_sqrt_pd(x.r[j], 0xff, x.r[j]));
}

inline lane_mask is_finite(const lane_double& x) { return abs(x) <= 1.7976931348623157e308; }

inline lane_double max(const lane_double& a, const lane_double& b) { return select(a < b, b, a); }  // as std::max
inline lane_double min(const lane_double& a, const lane_double& b) { return select(b < a, b, a); }  // as std::min

#undef CHATTER_LANES_EACH

}  // namespace chatter::detail::CHATTER_LANES_TARGET
