# Examples are compiled and run as tests; docs/library.md quotes them.
add_executable(example_orbit orbit.cpp)
target_link_libraries(example_orbit PRIVATE chatter::chatter chatter_warnings)
add_test(NAME example.orbit COMMAND example_orbit)
set_tests_properties(example.orbit PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "P\\^-1 returns to tau = 0, w = 1")
