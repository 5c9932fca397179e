# Optional cross-check against Siconos (Debian: libsiconos-kernel-dev, libsiconos-numerics-dev),
# built when Siconos is found. ./test installs it, so CI runs it.
find_path(SICONOS_INCLUDE_DIR siconos/kernel/SiconosKernel.hpp)
find_library(SICONOS_KERNEL_LIBRARY siconos_kernel)
find_library(SICONOS_NUMERICS_LIBRARY siconos_numerics)
if(SICONOS_INCLUDE_DIR AND SICONOS_KERNEL_LIBRARY AND SICONOS_NUMERICS_LIBRARY)
  message(STATUS "Siconos found: building the Moreau cross-check")
  add_executable(siconos_ball siconos_ball.cpp)
  target_include_directories(siconos_ball SYSTEM PRIVATE ${SICONOS_INCLUDE_DIR}/siconos ${SICONOS_INCLUDE_DIR}/siconos/kernel
                             ${SICONOS_INCLUDE_DIR}/siconos/numerics)
  target_link_libraries(siconos_ball PRIVATE ${SICONOS_KERNEL_LIBRARY} ${SICONOS_NUMERICS_LIBRARY})
  set_target_properties(siconos_ball PROPERTIES CXX_STANDARD 17)  # Siconos 4.4 headers use allocator::construct
  add_test(NAME siconos.moreau_agrees
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compare.sh $<TARGET_FILE:chatter_cli> $<TARGET_FILE:siconos_ball>)
  set_tests_properties(siconos.moreau_agrees PROPERTIES LABELS siconos)
else()
  message(STATUS "Siconos not found: the Moreau cross-check is not built")
endif()
