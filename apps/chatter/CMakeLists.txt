find_package(CLI11 CONFIG REQUIRED)
# The version and git commit, regenerated at every build (cmake/write_build_info.cmake).
set(build_info_cpp ${CMAKE_CURRENT_BINARY_DIR}/build_info_generated.cpp)
add_custom_target(chatter_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${build_info_cpp} -DVERSION=${PROJECT_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_build_info.cmake
  BYPRODUCTS ${build_info_cpp}
  COMMENT "" VERBATIM)
add_executable(chatter_cli
  main.cpp
  build_info.cpp
  ${build_info_cpp}
  accumulations_command.cpp
  bifurcation_command.cpp
  classify_command.cpp
  options.cpp
  curve_output.cpp
  discontinuity_command.cpp
  divergence_command.cpp
  icr_command.cpp
  interrupt_cleanup.cpp
  lambda_command.cpp
  manifold_command.cpp
  map_command.cpp
  orbit_command.cpp
  periodic_command.cpp
  return_map_command.cpp
  return_number_command.cpp
  threshold_command.cpp
  output_file.cpp
  run_team.cpp
  simulate_command.cpp)
set_target_properties(chatter_cli PROPERTIES OUTPUT_NAME chatter)
target_include_directories(chatter_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(chatter_cli chatter_build_info)
find_package(Threads REQUIRED)
target_link_libraries(chatter_cli PRIVATE chatter::chatter chatter::plot chatter::hdf5 CLI11::CLI11 fmt::fmt Threads::Threads chatter_warnings)
if(TARGET chatter_mpi)
  target_link_libraries(chatter_cli PRIVATE chatter_mpi)
  target_compile_definitions(chatter_cli PRIVATE CHATTER_WITH_MPI)
endif()
install(TARGETS chatter_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
