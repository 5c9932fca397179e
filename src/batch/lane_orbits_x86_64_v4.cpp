// The lanes' run of many orbits, built for x86-64-v4 (AVX-512), with contractions into fused
// multiply-adds off (CMakeLists.txt): each lane rounds as the scalar map does.
#define CHATTER_LANES_TARGET x86_64_v4
#include "lane_orbits_run.hpp"

namespace chatter::detail {

void lane_orbits_x86_64_v4(std::int64_t count, const lane_orbit* orbits, const lane_orbit_outputs& out) {
  CHATTER_LANES_TARGET::run(count, orbits, out);
}

}  // namespace chatter::detail
