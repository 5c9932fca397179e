#pragma once
// One register of lanes on AVX-512 (x86-64-v4): eight doubles, and a mask register for the
// results of comparisons. The operations lanes.hpp builds its lanes from.
#include <cstdint>

#include <immintrin.h>

#ifndef __AVX512DQ__
#error "lane_registers_avx512.hpp needs AVX-512 F and DQ"
#endif

namespace chatter::detail::CHATTER_LANES_TARGET::registers {

inline constexpr int width = 8;
using real = __m512d;
using whole = __m512i;
using mask = __mmask8;

inline real splat(double x) { return _mm512_set1_pd(x); }
inline whole splat_whole(std::int64_t x) { return _mm512_set1_epi64(x); }
inline mask splat_mask(bool on) { return on ? 0xff : 0; }
inline real load(const double* v) { return _mm512_load_pd(v); }
inline real add(real a, real b) { return _mm512_add_pd(a, b); }
inline real sub(real a, real b) { return _mm512_sub_pd(a, b); }
inline real mul(real a, real b) { return _mm512_mul_pd(a, b); }
inline real div(real a, real b) { return _mm512_div_pd(a, b); }
inline real bit_xor(real a, real b) { return _mm512_xor_pd(a, b); }
inline real and_not(real a, real b) { return _mm512_andnot_pd(a, b); }  // ~a & b
template <int predicate>
mask compare(real a, real b) {
  return _mm512_cmp_pd_mask(a, b, predicate);
}

inline bool test(mask m, int i) { return ((m >> i) & 1) != 0; }
inline mask set(mask m, int i, bool on) {
  const auto bit = static_cast<mask>(1U << i);
  return static_cast<mask>(on ? (m | bit) : (m & ~bit));
}
inline mask mask_and(mask a, mask b) { return static_cast<mask>(a & b); }
inline mask mask_or(mask a, mask b) { return static_cast<mask>(a | b); }
inline mask mask_xor(mask a, mask b) { return static_cast<mask>(a ^ b); }
inline mask mask_not(mask a) { return static_cast<mask>(~a); }
inline bool any(mask m) { return m != 0; }
inline real select(mask m, real yes, real no) { return _mm512_mask_blend_pd(m, no, yes); }
inline mask select(mask m, mask yes, mask no) { return static_cast<mask>((m & yes) | (~m & no)); }

inline whole add(whole a, whole b) { return _mm512_add_epi64(a, b); }
inline whole plus_one(whole a, mask m) { return _mm512_mask_add_epi64(a, m, a, _mm512_set1_epi64(1)); }
inline whole minus_one(whole a, mask m) { return _mm512_mask_sub_epi64(a, m, a, _mm512_set1_epi64(1)); }
inline mask greater(whole a, whole b) { return _mm512_cmpgt_epi64_mask(a, b); }
inline mask has_bit(whole a, whole bit) { return _mm512_test_epi64_mask(a, bit); }
// Whole numbers of magnitude at most 2^51, to integers.
inline whole whole_to_int(real x) { return _mm512_cvttpd_epi64(x); }

// (The masked forms: GCC 12's unmasked ones read an uninitialised register.)
inline real floor(real x) { return _mm512_mask_roundscale_pd(x, 0xff, x, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC); }
inline real sqrt(real x) { return _mm512_mask_sqrt_pd(x, 0xff, x); }

}  // namespace chatter::detail::CHATTER_LANES_TARGET::registers
