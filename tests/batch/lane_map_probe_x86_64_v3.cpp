// lane_map_probe.hpp for x86-64-v3, built as the library's unit of these lanes (tests/CMakeLists.txt).
#define CHATTER_LANES_TARGET x86_64_v3_probe
#include "batch/lane_map_probe_run.hpp"

void chatter::detail::probe_lanes_x86_64_v3(lane_probe& p) { CHATTER_LANES_TARGET::probe(p); }
