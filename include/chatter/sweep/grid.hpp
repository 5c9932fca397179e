#pragma once
// Parameter grids and reproducible per-point randomness.
#include <cstdint>
#include <vector>

#include "chatter/real.hpp"

namespace chatter {

// n evenly spaced values from first to last, both included (n = 1: first only).
template <real_number Real>
struct linear_grid {
  Real first;
  Real last;
  std::int64_t n;

  Real operator[](std::int64_t i) const {
    if (n == 1) return first;
    return first + (last - first) * Real(i) / Real(n - 1);
  }
  std::vector<Real> points() const {
    std::vector<Real> out;
    out.reserve(static_cast<std::size_t>(n));
    for (std::int64_t i = 0; i < n; ++i) out.push_back((*this)[i]);
    return out;
  }
};

// SplitMix64: a well-mixed 64-bit value from a seed and indices, so every grid
// point draws the same numbers whatever the thread that computes it.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

// A uniform double in [0, 1) from (seed, i, j, k).
inline double uniform01(std::uint64_t seed, std::uint64_t i, std::uint64_t j, std::uint64_t k) {
  const std::uint64_t h = mix64(mix64(mix64(seed ^ mix64(i)) ^ j) ^ (k * 0xD1B54A32D192ED03ULL));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

}  // namespace chatter
