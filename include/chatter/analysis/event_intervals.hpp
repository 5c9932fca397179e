#pragma once
// The times between successive events of one kind (accumulation points of the exact motion,
// contact phases of Moreau's scheme): the paper's Fig. 2 paradox in numbers. A periodic motion
// with repeated chattering repeats one interval; an irregular one spreads over many.
#include <cmath>
#include <cstdint>
#include <map>
#include <span>

namespace chatter {

// The intervals t[i+1] - t[i], each rounded to the nearest multiple of `resolution` (> 0), as
// a count per multiple: key k stands for k * resolution. Fewer than two times: no interval.
inline std::map<std::int64_t, std::int64_t> interval_counts(std::span<const double> times, double resolution) {
  std::map<std::int64_t, std::int64_t> counts;
  for (std::size_t i = 1; i < times.size(); ++i) ++counts[std::llround((times[i] - times[i - 1]) / resolution)];
  return counts;
}

}  // namespace chatter
