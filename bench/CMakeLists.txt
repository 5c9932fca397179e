find_package(benchmark REQUIRED)
add_executable(bench_impact_map bench_impact_map.cpp)
target_link_libraries(bench_impact_map PRIVATE chatter::chatter benchmark::benchmark chatter_warnings)
