find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per layer keeps rebuilds small; each mirrors a folder of include/chatter.
function(chatter_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE chatter::chatter GTest::gtest_main chatter_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

chatter_test(model_tests model/phase_test.cpp model/flight_test.cpp model/parameters_test.cpp)
chatter_test(roots_tests roots/bracketed_newton_test.cpp roots/first_landing_test.cpp)
chatter_test(impact_map_tests impact_map_test.cpp impact_map_precision_test.cpp iterate_test.cpp impact_map_ball_test.cpp)
chatter_test(ball_tests ball_test.cpp)
chatter_test(accumulation_tests accumulation_test.cpp)
chatter_test(time_tests time/moreau_test.cpp time/motion_test.cpp)
chatter_test(analysis_tests analysis_brute_force_test.cpp analysis_periodic_orbits_test.cpp analysis_lambda_map_test.cpp)
find_package(Threads REQUIRED)
target_link_libraries(analysis_tests PRIVATE Threads::Threads)
chatter_test(analysis_return_tests analysis_return_number_test.cpp analysis_threshold_test.cpp
             analysis/proven_return_number_test.cpp analysis/proven_threshold_test.cpp
             analysis/proven_orbit_test.cpp)
target_link_libraries(analysis_return_tests PRIVATE Threads::Threads)
chatter_test(io_tests io/real_text_test.cpp io/state_text_test.cpp)
chatter_test(sweep_tests sweep/grid_test.cpp)

# The command-line contract, one ctest case per class (tests/cli/NAME_test.sh is cli.NAME).
foreach(name bad_input options outputs limits progress write_error interrupt version
             map orbit simulate bifurcation periodic figures lambda curves icr return_number proven help)
  add_test(NAME cli.${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/${name}_test.sh $<TARGET_FILE:chatter_cli>)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endforeach()
add_test(NAME consumer.find_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/consumer_test.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 ${CMAKE_CXX_COMPILER})
set_tests_properties(consumer.find_package PROPERTIES LABELS consumer)
add_subdirectory(siconos)
chatter_test(plot_tests plot/figure_test.cpp)
target_link_libraries(plot_tests PRIVATE chatter::plot)
chatter_test(hdf5_tests io/diagram_hdf5_test.cpp)
target_link_libraries(hdf5_tests PRIVATE chatter::hdf5)
chatter_test(manifold_tests analysis/curve_tracker_test.cpp analysis/invariant_manifold_test.cpp
             analysis/discontinuity_sets_test.cpp analysis/chattering_region_border_test.cpp)
