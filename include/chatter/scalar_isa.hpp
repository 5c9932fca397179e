#pragma once
// The instruction set that impact_map<double> computes its steps with. On x86-64 with GCC the
// steps are built twice, for the baseline and for x86-64-v3 (AVX2), both without fused
// multiply-adds, so that the two give the same bits; the second takes fewer instructions
// (three-operand forms, rounding in one instruction) and is chosen where the processor runs it.
#include <atomic>
#include <string_view>

namespace chatter {

enum class scalar_isa { baseline, x86_64_v3 };
std::string_view to_string(scalar_isa isa);

// Whether isa runs here: built (x86-64-v3: with GCC on x86-64) and run by this processor (as
// batch/lane_orbits.hpp's runs_lanes).
bool runs_scalar_isa(scalar_isa isa);
// The instruction set impact_map<double> uses now: the widest this processor runs, unless
// use_scalar_map_isa chose another.
scalar_isa scalar_map_isa();
// Makes impact_map<double> use isa from now on, in every thread (chatter::error if it does not
// run here): for tests and benchmarks, as the results do not depend on it.
void use_scalar_map_isa(scalar_isa isa);

namespace detail {
// Read on every step; false (the baseline) until the library's start-up has checked the processor.
extern std::atomic<bool> scalar_map_x86_64_v3;
inline bool scalar_map_uses_x86_64_v3() { return scalar_map_x86_64_v3.load(std::memory_order_relaxed); }
}  // namespace detail

}  // namespace chatter
