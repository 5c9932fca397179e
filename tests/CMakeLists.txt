find_package(GTest REQUIRED)
include(GoogleTest)

# One folder and one executable per folder of the library: tests/X/ holds X_tests, the tests
# of include/chatter/X/ (tests/core/: the headers directly in include/chatter/), one
# NAME_test.cpp per header NAME.hpp.
function(chatter_test folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  add_executable(${folder}_tests ${sources})
  target_link_libraries(${folder}_tests PRIVATE chatter::chatter GTest::gtest_main chatter_warnings ${ARGN})
  target_include_directories(${folder}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${folder}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

find_package(Threads REQUIRED)
chatter_test(core)
chatter_test(model)
chatter_test(roots)
chatter_test(time)
chatter_test(analysis Threads::Threads)
chatter_test(sweep Threads::Threads)
chatter_test(batch Threads::Threads)
# The lanes' kernels on each instruction set, built as the library's units of the lanes are.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  foreach(level 3 4)
    chatter_lane_unit(batch_tests batch/lane_map_probe_x86_64_v${level}.cpp ${level})
  endforeach()
  target_include_directories(batch_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/batch)
  target_compile_definitions(batch_tests PRIVATE CHATTER_HAVE_LANE_PROBES)
endif()
chatter_test(io chatter::hdf5)
chatter_test(plot chatter::plot)

# The command-line contract, one ctest case per class (tests/cli/NAME_test.sh is cli.NAME).
foreach(name bad_input options outputs limits progress write_error interrupt version
             map orbit simulate bifurcation periodic figures lambda curves icr return_number proven help
             divergence classify accumulations run_manifest return_map)
  add_test(NAME cli.${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/${name}_test.sh $<TARGET_FILE:chatter_cli>)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endforeach()
# The sweeps on MPI ranks, where the CLI was built with MPI and mpirun is there.
if(TARGET chatter_mpi AND MPIEXEC_EXECUTABLE)
  add_test(NAME cli.mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/mpi_test.sh $<TARGET_FILE:chatter_cli> ${MPIEXEC_EXECUTABLE})
  set_tests_properties(cli.mpi PROPERTIES LABELS "cli;mpi" TIMEOUT 600)
endif()
add_test(NAME consumer.find_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/consumer_test.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 ${CMAKE_CXX_COMPILER})
set_tests_properties(consumer.find_package PROPERTIES LABELS consumer)
add_subdirectory(siconos)
# Formatting drift (.clang-format) fails the tests, not only CI.
add_test(NAME style.format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
set_tests_properties(style.format PROPERTIES LABELS style)
add_subdirectory(docs)
# The Python module (python/), one ctest case per test file, against the CLI.
if(TARGET chatter_python)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file ${python_tests})
    get_filename_component(name ${file} NAME_WE)
    string(REGEX REPLACE "^test_" "" name ${name})
    add_test(NAME python.${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.${name} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CHATTER_CLI=$<TARGET_FILE:chatter_cli>")
  endforeach()
  # The examples that draw figures: each writes its PNG into a temporary folder, checked there.
  add_test(NAME python.example.fig5
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/check_example.py
                   ${PROJECT_SOURCE_DIR}/examples/python/fig5_brute_force.py 1000 600)
  set_tests_properties(python.example.fig5 PROPERTIES LABELS python TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
endif()
# The units built for wider instruction sets than the baseline keep their vector code to themselves.
add_test(NAME isa_symbols COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/isa_symbols_test.sh $<TARGET_FILE:chatter>)
