#pragma once
// One register of lanes on AVX2 (x86-64-v3): four doubles, and for the results of comparisons a
// register of the same width whose lanes are all ones or all zeros. The operations lanes.hpp
// builds its lanes from.
#include <cstdint>

#include <immintrin.h>

#ifndef __AVX2__
#error "lane_registers_avx2.hpp needs AVX2"
#endif

namespace chatter::detail::CHATTER_LANES_TARGET::registers {

inline constexpr int width = 4;
using real = __m256d;
using whole = __m256i;
using mask = __m256d;

inline real splat(double x) { return _mm256_set1_pd(x); }
inline whole splat_whole(std::int64_t x) { return _mm256_set1_epi64x(x); }
inline mask splat_mask(bool on) { return _mm256_castsi256_pd(_mm256_set1_epi64x(on ? -1 : 0)); }
inline real load(const double* v) { return _mm256_load_pd(v); }
inline real add(real a, real b) { return _mm256_add_pd(a, b); }
inline real sub(real a, real b) { return _mm256_sub_pd(a, b); }
inline real mul(real a, real b) { return _mm256_mul_pd(a, b); }
inline real div(real a, real b) { return _mm256_div_pd(a, b); }
inline real bit_xor(real a, real b) { return _mm256_xor_pd(a, b); }
inline real and_not(real a, real b) { return _mm256_andnot_pd(a, b); }  // ~a & b
template <int predicate>
mask compare(real a, real b) {
  return _mm256_cmp_pd(a, b, predicate);
}

inline bool test(mask m, int i) { return ((_mm256_movemask_pd(m) >> i) & 1) != 0; }
inline mask set(mask m, int i, bool on) {
  alignas(32) std::int64_t v[width];
  _mm256_store_si256(reinterpret_cast<__m256i*>(v), _mm256_castpd_si256(m));
  v[i] = on ? -1 : 0;
  return _mm256_castsi256_pd(_mm256_load_si256(reinterpret_cast<const __m256i*>(v)));
}
inline mask mask_and(mask a, mask b) { return _mm256_and_pd(a, b); }
inline mask mask_or(mask a, mask b) { return _mm256_or_pd(a, b); }
inline mask mask_xor(mask a, mask b) { return _mm256_xor_pd(a, b); }
inline mask mask_not(mask a) { return _mm256_xor_pd(a, splat_mask(true)); }
inline bool any(mask m) { return _mm256_movemask_pd(m) != 0; }
inline real select(mask m, real yes, real no) { return _mm256_blendv_pd(no, yes, m); }

// A mask's lanes as integers are -1 (on) or 0.
inline whole add(whole a, whole b) { return _mm256_add_epi64(a, b); }
inline whole plus_one(whole a, mask m) { return _mm256_sub_epi64(a, _mm256_castpd_si256(m)); }
inline whole minus_one(whole a, mask m) { return _mm256_add_epi64(a, _mm256_castpd_si256(m)); }
inline mask greater(whole a, whole b) { return _mm256_castsi256_pd(_mm256_cmpgt_epi64(a, b)); }
inline mask has_bit(whole a, whole bit) {
  const __m256i clear = _mm256_cmpeq_epi64(_mm256_and_si256(a, bit), _mm256_setzero_si256());
  return mask_not(_mm256_castsi256_pd(clear));
}
// Whole numbers of magnitude at most 2^51, to integers: x + 1.5 * 2^52 is exact, in [2^52, 2^53],
// where consecutive doubles are consecutive integers with consecutive bits, so its bits less those
// of 1.5 * 2^52 are x (AVX2 has no conversion of doubles to 64-bit integers).
inline whole whole_to_int(real x) {
  const real shift = _mm256_set1_pd(0x1.8p52);
  return _mm256_sub_epi64(_mm256_castpd_si256(_mm256_add_pd(x, shift)), _mm256_castpd_si256(shift));
}

inline real floor(real x) { return _mm256_round_pd(x, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC); }
inline real sqrt(real x) { return _mm256_sqrt_pd(x); }

}  // namespace chatter::detail::CHATTER_LANES_TARGET::registers
