#pragma once
// The lanes' sine and cosine and floor (src/batch/lane_map.hpp, lanes.hpp) on lane_count
// arguments from memory, for lane_map_test.cpp: built once per instruction set
// (lane_map_probe_x86_64_v3.cpp, ..._v4.cpp), called only where the processor runs it.
#include "lane_model.hpp"

namespace chatter::detail {

struct lane_probe {
  lane_values x;
  lane_values sin_pi;
  lane_values cos_pi;
  lane_values floor;
  lane_flags outside;  // |x| >= 2^50 or not finite: sin_pi and cos_pi meaningless
};

void probe_lanes_x86_64_v3(lane_probe& p);
void probe_lanes_x86_64_v4(lane_probe& p);

}  // namespace chatter::detail
