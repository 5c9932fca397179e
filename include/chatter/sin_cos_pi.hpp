#pragma once
// sin(pi x) and cos(pi x) in double, with exact argument reduction.
//
// Every flight evaluation needs the sine and cosine of pi s, and every departure those of
// 2 pi phi. libm's sincos(pi * x) rounds pi x first, which costs up to an ulp of pi x in the
// argument (absolute error 1e-13 at s = 1000 periods), and reduces by pi/2 at run time. Here x
// is reduced by halves exactly (x - n/2, n = round(2x): exact for every double), and on
// |r| <= 1/4 two polynomials in r^2 take over: sin(pi r) = r S(r^2), cos(pi r) = 1 + r^2 C(r^2).
// Measured against long double on 2e6 random arguments in each of [-2, 2], [-0.01, 0.01],
// [0, 1e6] and [1e12, 1e15]: at most 1.9 ulp for sin and for cos (tests/core/sin_cos_pi_test.cpp
// holds it to 2); libm's sin(pi * r) on |r| <= 1/4 errs by up to 1.7 ulp, and for large x by the
// rounding of pi x.
//
// The kernel is branch-free apart from the rare huge or non-finite argument, so a loop over
// many arguments vectorises.
#include <bit>
#include <cmath>
#include <cstdint>

namespace chatter {

namespace detail {

// Near-minimax (Chebyshev) fits on z = r^2 in [0, 1/16], 7 coefficients each, rounded to double;
// their own error is below 1e-17 (mpmath.chebyfit at 40 digits):
//   sin(pi r) / r       = S0 + z (S1 + z (S2 + ...)),
//   (cos(pi r) - 1) / z = C0 + z (C1 + z (C2 + ...)).
inline constexpr double sin_pi_coefficients[7] = {0x1.921fb54442d18p+1,  -0x1.4abbce625be41p+2, 0x1.466bc677587f8p+1,
                                                  -0x1.32d2cce2e5b19p-1, 0x1.50782fda12d96p-4,  -0x1.e30071afc3e59p-8,
                                                  0x1.e3f38399551bfp-12};
inline constexpr double cos_pi_coefficients[7] = {-0x1.3bd3cc9be45dep+2, 0x1.03c1f081b5ac0p+2,  -0x1.55d3c7e3cb241p+0,
                                                  0x1.e1f5068688d5bp-3,  -0x1.a6d1eef479be1p-6, 0x1.f9ce245cada0bp-10,
                                                  -0x1.b2f3eb054afcdp-14};

// sin(pi r), cos(pi r) for |r| <= 1/4. pi r is kept apart from the rest of the series, so the
// leading term is rounded once. The polynomials go by Estrin's scheme (pairs, then powers z^2):
// half the dependent steps of Horner's, which is what a chain of flight evaluations waits on.
// Number is double or lanes of doubles (batch/lanes.hpp): one text, the same bits in each lane.
template <class Number>
void sin_cos_pi_kernel(const Number& r, Number& s, Number& c) {
  const double* S = sin_pi_coefficients;
  const double* C = cos_pi_coefficients;
  const Number z = r * r;
  const Number z2 = z * z;
  const Number sin_tail = (S[1] + z * S[2]) + z2 * ((S[3] + z * S[4]) + z2 * (S[5] + z * S[6]));
  const Number cos_poly = (C[0] + z * C[1]) + z2 * ((C[2] + z * C[3]) + z2 * ((C[4] + z * C[5]) + z2 * C[6]));
  s = r * S[0] + (r * z) * sin_tail;
  c = 1.0 + z * cos_poly;
}

}  // namespace detail

// sin(pi x) and cos(pi x) for every double x (NaN for a non-finite one). The result is exactly
// odd in x for sin and even for cos, and exact at the multiples of 1/2.
inline void sin_cos_pi(const double& x, double& s, double& c) {
  // 1.5 * 2^51: adding and subtracting it rounds |y| < 2^50 to the nearest multiple of 1/2
  // (even on ties), where the doubles are spaced 1/2 apart.
  constexpr double round_to_half = 0x1.8p51;
  double y = x;
  if (!(std::abs(y) < 0x1p50)) {
    if (!std::isfinite(y)) {
      s = c = y - y;  // NaN
      return;
    }
    y = std::fmod(y, 2.0);  // exact; sin(pi x) and cos(pi x) have period 2
  }
  const double shifted = y + round_to_half;           // spaced 1/2 apart: its low bits count the halves
  const double half_turns = shifted - round_to_half;  // n / 2, n = round(2y)
  const double r = y - half_turns;                    // exact, |r| <= 1/4
  double sr;
  double cr;
  detail::sin_cos_pi_kernel(r, sr, cr);
  // pi x = pi r + n pi/2: rotate by the quadrant n mod 4, the two low bits of the shifted sum (its
  // significand counts halves from 2^51, a multiple of 4). The signs are flips of the sign bit,
  // which is what a product with -1 does to a finite double, zeros included.
  const std::uint64_t quadrant = std::bit_cast<std::uint64_t>(shifted);
  const bool swap = (quadrant & 1) != 0;
  const std::uint64_t sin_flip = (quadrant & 2) << 62;
  const std::uint64_t cos_flip = ((quadrant + 1) & 2) << 62;
  s = std::bit_cast<double>(std::bit_cast<std::uint64_t>(swap ? cr : sr) ^ sin_flip);
  c = std::bit_cast<double>(std::bit_cast<std::uint64_t>(swap ? sr : cr) ^ cos_flip);
}

// The same for |x| <= 1/4, which needs no reduction: a rotation by a small angle.
inline void sin_cos_pi_small(const double& x, double& s, double& c) { detail::sin_cos_pi_kernel(x, s, c); }

}  // namespace chatter
