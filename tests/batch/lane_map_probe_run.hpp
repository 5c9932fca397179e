#pragma once
// The probe of lane_map_probe.hpp, for the instruction set of the unit that includes it
// (CHATTER_LANES_TARGET, lane_map_probe_x86_64_v3.cpp and ..._v4.cpp).
#include "batch/lane_map_probe.hpp"
#include "lane_map.hpp"

namespace chatter::detail::CHATTER_LANES_TARGET {

inline void probe(lane_probe& p) {
  const lane_double x = load(p.x);
  lane_double s;
  lane_double c;
  lane_mask outside = splat_mask(false);
  sin_cos_pi(x, s, c, outside);
  const lane_double f = floor(x);
  for (int i = 0; i < lane_count; ++i) {
    p.sin_pi.v[i] = s[i];
    p.cos_pi.v[i] = c[i];
    p.floor.v[i] = f[i];
    p.outside.v[i] = outside.test(i);
  }
}

}  // namespace chatter::detail::CHATTER_LANES_TARGET
