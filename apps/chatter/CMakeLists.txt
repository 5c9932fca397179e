find_package(CLI11 CONFIG REQUIRED)
add_executable(chatter_cli
  main.cpp
  bifurcation_command.cpp
  cli_support.cpp
  curve_output.cpp
  discontinuity_command.cpp
  icr_command.cpp
  interrupt_cleanup.cpp
  lambda_command.cpp
  manifold_command.cpp
  map_command.cpp
  orbit_command.cpp
  periodic_command.cpp
  return_number_command.cpp
  threshold_command.cpp
  output_file.cpp
  simulate_command.cpp)
set_target_properties(chatter_cli PROPERTIES OUTPUT_NAME chatter)
find_package(Threads REQUIRED)
target_link_libraries(chatter_cli PRIVATE chatter::chatter chatter::plot chatter::hdf5 CLI11::CLI11 fmt::fmt Threads::Threads chatter_warnings)
install(TARGETS chatter_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
