cmake_minimum_required(VERSION 3.25)
project(chatter VERSION 0.1.0 DESCRIPTION "Exact nonsmooth dynamics of the harmonically excited bouncing ball" LANGUAGES CXX)

# Options default on only when chatter is the top-level project (CLI11's convention).
set(chatter_top_level ${PROJECT_IS_TOP_LEVEL})
option(CHATTER_BUILD_APPS "Build the chatter command-line program" ${chatter_top_level})
option(CHATTER_BUILD_TESTS "Build the tests" ${chatter_top_level})
option(CHATTER_BUILD_BENCH "Build the benchmarks" ${chatter_top_level})
option(CHATTER_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
# libFuzzer targets (fuzz/, scripts/fuzz.sh): everything is built with ASan and UBSan and the
# coverage instrumentation libFuzzer needs, the library included, so it needs clang.
option(CHATTER_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
# AddressSanitizer and UndefinedBehaviorSanitizer on everything that links chatter (the
# `sanitize` preset); any undefined behaviour ends the program, so a test that meets it fails.
option(CHATTER_SANITIZE "Build with ASan and UBSan" OFF)
# The Python module (python/): built where pybind11 and an interpreter with numpy are found.
option(CHATTER_PYTHON "Build the Python module chatter (pybind11)" ${chatter_top_level})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS ON)  # gnu++20: __float128 for Boost.Multiprecision's float128
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(Boost 1.74 REQUIRED)
find_package(MPFR REQUIRED)
find_package(Quadmath REQUIRED)
find_package(fmt REQUIRED)
find_package(Arb REQUIRED)

if(CHATTER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CHATTER_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for libFuzzer on every object; the sanitizers come with chatter::sanitizers.
  add_compile_options(-fsanitize=fuzzer-no-link -g)
endif()

# The sanitizers' flags are usage requirements of the library, exported with it: a program that
# links an instrumented libchatter (a find_package consumer included) is instrumented and linked
# with the sanitizers' runtime too.
add_library(chatter_sanitizers INTERFACE)
set_target_properties(chatter_sanitizers PROPERTIES EXPORT_NAME sanitizers)
if(CHATTER_SANITIZE OR CHATTER_FUZZ)
  target_compile_options(chatter_sanitizers INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=undefined
                         -fno-omit-frame-pointer)
  target_link_options(chatter_sanitizers INTERFACE -fsanitize=address,undefined)
endif()

add_library(chatter_warnings INTERFACE)
# -Wno-restrict: GCC 12 warns inside Boost.Multiprecision's string formatting, a known false positive.
target_compile_options(chatter_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
                       $<$<BOOL:${CHATTER_WARNINGS_AS_ERRORS}>:-Werror>)

add_library(chatter
  src/instantiate_double.cpp
  src/instantiate_double_x86_64_v3.cpp
  src/scalar_isa.cpp
  src/instantiate_long_double.cpp
  src/instantiate_quad.cpp
  src/instantiate_mpfr50.cpp
  src/instantiate_mpfr_dynamic.cpp
  src/instantiate_ball.cpp
  src/ball.cpp
  src/analysis/proven_return_number.cpp
  src/analysis/proven_threshold.cpp
  src/analysis/proven_orbit.cpp
  src/analysis/return_map.cpp
  src/analysis/proven_brute_force.cpp
  src/io/argument_text.cpp
  src/io/curve_text.cpp
  src/io/decimal_text.cpp
  src/io/units_text.cpp
  src/io/precision_text.cpp
  src/io/real_text.cpp
  src/io/state_text.cpp
  src/sweep/wire.cpp
  src/sweep/thread_caches.cpp
  src/batch/lane_support.cpp)
add_library(chatter::chatter ALIAS chatter)
# The SIMD lanes of sweeps in double: one unit built for x86-64-v4 (AVX-512) and one for x86-64-v3
# (AVX2), the widest the processor runs chosen at run time. No contraction into fused
# multiply-adds: each lane must round as the scalar map, built for the baseline, does. GCC inlines
# the lanes' functions whole only with larger limits (on AVX2 every operation is two registers):
# 10 to 30 % faster there, measured with bench_impact_map's lanes_of_orbit.
# chatter_lane_unit adds one such unit to a target (the tests' probes of the lanes use it too).
function(chatter_lane_unit target source level)
  target_sources(${target} PRIVATE ${source})
  set_source_files_properties(${source} PROPERTIES COMPILE_OPTIONS
    "-march=x86-64-v${level};-ffp-contract=off;-Wno-psabi;$<$<CXX_COMPILER_ID:GNU>:--param=max-inline-insns-single=2000;--param=inline-unit-growth=400;--param=large-function-growth=1000>")
endfunction()
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  foreach(level 3 4)
    chatter_lane_unit(chatter src/batch/lane_orbits_x86_64_v${level}.cpp ${level})
  endforeach()
  # The scalar map's steps for x86-64-v3 (scalar_isa.hpp), with GCC only: its flatten inlines
  # the whole step into the unit's own functions, where clang's (14) inlines one level and leaves
  # the rest as functions the linker may share with the baseline's code. Elsewhere the same
  # source builds for the baseline and is never chosen.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set_source_files_properties(src/instantiate_double_x86_64_v3.cpp PROPERTIES COMPILE_OPTIONS
      "-march=x86-64-v3;-ffp-contract=off")
  endif()
  set_source_files_properties(src/batch/lane_support.cpp PROPERTIES
    COMPILE_DEFINITIONS CHATTER_HAVE_LANES_X86_64)
endif()
target_include_directories(chatter PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(chatter PUBLIC cxx_std_20)
# The Python module is a shared object that links the library in: position-independent code,
# without the interposition that would keep the compiler from inlining across the library.
if(CHATTER_PYTHON)
  set_target_properties(chatter PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(chatter PRIVATE -fno-semantic-interposition)
endif()
target_link_libraries(chatter PUBLIC Boost::headers Arb::Arb MPFR::MPFR Quadmath::Quadmath chatter_sanitizers PRIVATE fmt::fmt $<BUILD_INTERFACE:chatter_warnings>)

if(CHATTER_BUILD_APPS OR CHATTER_BUILD_TESTS)
  add_subdirectory(plot)
  # HDF5 output of large diagrams (Debian: libhdf5-dev); only the CLI and its tests link it.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
  add_library(chatter_hdf5 src/io/diagram_hdf5.cpp src/io/return_map_hdf5.cpp)
  add_library(chatter::hdf5 ALIAS chatter_hdf5)
  set_target_properties(chatter_hdf5 PROPERTIES EXPORT_NAME hdf5)
  target_link_libraries(chatter_hdf5 PUBLIC chatter::chatter PRIVATE PkgConfig::HDF5 $<BUILD_INTERFACE:chatter_warnings>)
  # Installed as the component hdf5: find_package(chatter COMPONENTS hdf5) gives chatter::hdf5.
  install(TARGETS chatter_hdf5 EXPORT chatterHdf5Targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES include/chatter/io/diagram_hdf5.hpp include/chatter/io/return_map_hdf5.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/chatter/io)
  install(EXPORT chatterHdf5Targets NAMESPACE chatter:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chatter)
  # The CLI's sweeps across MPI ranks (Debian: libopenmpi-dev, openmpi-bin); without MPI the CLI
  # runs as one process.
  option(CHATTER_MPI "Share the CLI's sweeps among MPI ranks where MPI is found" ON)
  if(CHATTER_MPI)
    find_package(MPI COMPONENTS CXX)
    if(MPI_CXX_FOUND)
      add_library(chatter_mpi src/sweep/mpi_team.cpp)
      target_link_libraries(chatter_mpi PUBLIC chatter::chatter MPI::MPI_CXX PRIVATE $<BUILD_INTERFACE:chatter_warnings>)
    else()
      message(STATUS "chatter: no MPI (Debian libopenmpi-dev); the CLI runs as one process")
    endif()
  endif()
endif()
option(CHATTER_CHECK_HEADERS "Compile every public header alone (each includes what it uses)" OFF)
if(CHATTER_CHECK_HEADERS)
  include(HeaderCheck)
  chatter_check_headers(chatter_header_check ${PROJECT_SOURCE_DIR}/include
                        GLOBS ${PROJECT_SOURCE_DIR}/include/chatter/*.hpp LIBRARIES chatter::chatter)
  if(TARGET chatter_plot)
    chatter_check_headers(chatter_plot_header_check ${PROJECT_SOURCE_DIR}/plot/include
                          GLOBS ${PROJECT_SOURCE_DIR}/plot/include/chatter/*.hpp LIBRARIES chatter::plot)
  endif()
endif()
if(CHATTER_BUILD_APPS)
  add_subdirectory(apps/chatter)
endif()
if(CHATTER_PYTHON)
  add_subdirectory(python)
endif()
# The API reference (target docs) when Doxygen is found; before the tests, which build it.
if(PROJECT_IS_TOP_LEVEL)
  add_subdirectory(docs)
endif()
if(CHATTER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(examples)
endif()
if(CHATTER_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(CHATTER_FUZZ OR CHATTER_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()

# Install and export, so that find_package(chatter) works for consumers.
include(CMakePackageConfigHelpers)
install(TARGETS chatter chatter_sanitizers EXPORT chatterTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The library's headers; the HDF5 formats' come with their library, the component hdf5 (above).
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN diagram_hdf5.hpp EXCLUDE
        PATTERN return_map_hdf5.hpp EXCLUDE)
install(FILES cmake/FindArb.cmake cmake/FindMPFR.cmake cmake/FindQuadmath.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chatter)
install(EXPORT chatterTargets NAMESPACE chatter:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chatter)
configure_package_config_file(cmake/chatterConfig.cmake.in ${PROJECT_BINARY_DIR}/chatterConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chatter)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/chatterConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/chatterConfig.cmake ${PROJECT_BINARY_DIR}/chatterConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chatter)
