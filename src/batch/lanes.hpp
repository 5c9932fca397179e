#pragma once
// Lanes: a fixed number of doubles that every arithmetic operation treats at once (GCC's vector
// extensions, which the compiler maps onto the widest SIMD registers the target has), and the
// few element-wise helpers the batched map needs beyond +, -, *, / and comparisons.
//
// A comparison of two lane_doubles gives a lane_mask: all bits set where it holds, 0 where not
// (NaN compares false, as in scalar code). Each operation rounds each lane exactly as the same
// scalar operation does, so a lane computes the scalar expression's bits as long as the
// expression is written in the same order (and the compiler does not contract a * b + c into a
// fused multiply-add: the batch translation units are built with -ffp-contract=off).
//
// Included only by the batch translation units, inside a namespace of their instruction set
// (CHATTER_LANES_TARGET), so that no inline function here is shared with other code.
#include <cmath>
#include <cstdint>
#include <cstring>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "lane_model.hpp"

#ifndef CHATTER_LANES_TARGET
#error "lanes.hpp belongs to a batch translation unit, which names its instruction set"
#endif

namespace chatter::detail::CHATTER_LANES_TARGET {

inline lane_double splat(double x) {
  lane_double v;
  for (int i = 0; i < lane_count; ++i) v[i] = x;
  return v;
}

inline lane_mask splat_mask(bool b) {
  lane_mask m;
  for (int i = 0; i < lane_count; ++i) m[i] = b ? -1 : 0;
  return m;
}

inline lane_double select(const lane_mask& m, const lane_double& yes, const lane_double& no) { return m ? yes : no; }
inline lane_mask select(const lane_mask& m, const lane_mask& yes, const lane_mask& no) { return m ? yes : no; }

inline bool any(const lane_mask& m) {
  std::int64_t bits = 0;
  for (int i = 0; i < lane_count; ++i) bits |= m[i];
  return bits != 0;
}

inline lane_double abs(const lane_double& x) {
  const lane_mask magnitude = (lane_mask)x & INT64_MAX;  // clears the sign bit
  return (lane_double)magnitude;
}

#if defined(__AVX512F__)
// f on each 512-bit register of x.
template <class Function>
lane_double per_register(const lane_double& x, Function&& f) {
  static_assert(lane_count % 8 == 0);
  lane_double r;
  for (int i = 0; i < lane_count; i += 8) {
    __m512d part;
    std::memcpy(&part, reinterpret_cast<const double*>(&x) + i, sizeof part);
    part = f(part);
    std::memcpy(reinterpret_cast<double*>(&r) + i, &part, sizeof part);
  }
  return r;
}
#endif

inline lane_double floor(const lane_double& x) {
#if defined(__AVX512F__)
  return per_register(
      x, [](__m512d p) { return _mm512_mask_roundscale_pd(p, 0xff, p, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC); });
#else
  lane_double r{};
  for (int i = 0; i < lane_count; ++i) r[i] = std::floor(x[i]);
  return r;
#endif
}

// For arguments >= 0 (callers select a harmless value for the lanes that do not use the root).
inline lane_double sqrt(const lane_double& x) {
#if defined(__AVX512F__)
  return per_register(x, [](__m512d p) { return _mm512_mask_sqrt_pd(p, 0xff, p); });
#else
  lane_double r{};
  for (int i = 0; i < lane_count; ++i) r[i] = __builtin_sqrt(x[i]);
  return r;
#endif
}

inline lane_mask is_finite(const lane_double& x) { return abs(x) <= splat(1.7976931348623157e308); }

inline lane_double max(const lane_double& a, const lane_double& b) { return a < b ? b : a; }  // as std::max
inline lane_double min(const lane_double& a, const lane_double& b) { return b < a ? b : a; }  // as std::min

}  // namespace chatter::detail::CHATTER_LANES_TARGET
