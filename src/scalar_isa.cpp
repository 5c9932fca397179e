#include "chatter/scalar_isa.hpp"

#include <string>

#include "chatter/batch/lane_orbits.hpp"
#include "chatter/error.hpp"
#include "chatter/impact_map.hpp"

namespace chatter {

std::string_view to_string(scalar_isa isa) {
  switch (isa) {
    case scalar_isa::baseline:
      return "baseline";
    case scalar_isa::x86_64_v3:
      return "x86-64-v3";
  }
  return "?";
}

bool runs_scalar_isa(scalar_isa isa) {
  if (isa == scalar_isa::baseline) return true;
  return detail::x86_64_v3::built && runs_lanes(lane_isa::x86_64_v3);  // one check of the processor's level
}

namespace detail {
std::atomic<bool> scalar_map_x86_64_v3{runs_scalar_isa(scalar_isa::x86_64_v3)};
}  // namespace detail

scalar_isa scalar_map_isa() {
  return detail::scalar_map_uses_x86_64_v3() ? scalar_isa::x86_64_v3 : scalar_isa::baseline;
}

void use_scalar_map_isa(scalar_isa isa) {
  if (!runs_scalar_isa(isa)) {
    throw error("the scalar map for " + std::string(to_string(isa)) +
                " does not run here (this processor lacks it, or the library was not built for it)");
  }
  detail::scalar_map_x86_64_v3.store(isa == scalar_isa::x86_64_v3, std::memory_order_relaxed);
}

}  // namespace chatter
