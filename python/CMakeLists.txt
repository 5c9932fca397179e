# The Python module `chatter`: a pybind11 binding over the library, importable from
# ${PROJECT_BINARY_DIR}/python (put that folder on PYTHONPATH) and installed into the
# interpreter's site-packages by `cmake --install`. Built against Python3_EXECUTABLE, which must
# have numpy (Debian's /usr/bin/python3 with python3-numpy; the presets name it).
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  message(STATUS "chatter: no Python 3 interpreter with development files; the Python module is not built")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE chatter_numpy_missing
                OUTPUT_QUIET ERROR_QUIET)
if(chatter_numpy_missing)
  message(STATUS "chatter: ${Python3_EXECUTABLE} has no numpy; the Python module is not built "
                 "(configure with -DPython3_EXECUTABLE=/usr/bin/python3)")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE ${Python3_EXECUTABLE})
find_package(pybind11 CONFIG)
if(NOT pybind11_FOUND)
  message(STATUS "chatter: no pybind11 (Debian pybind11-dev); the Python module is not built")
  return()
endif()

set(package_dir ${PROJECT_BINARY_DIR}/python/chatter)
pybind11_add_module(chatter_python MODULE
  src/module.cpp
  src/convert.cpp
  src/batch.cpp
  src/decimal_arguments.cpp
  src/map_bindings.cpp
  src/orbit_bindings.cpp
  src/threshold_bindings.cpp
  src/return_number_bindings.cpp
  src/lambda_bindings.cpp
  src/simulate_bindings.cpp
  src/bifurcation_bindings.cpp
  src/curve_columns.cpp
  src/periodic_bindings.cpp
  src/manifold_bindings.cpp
  src/discontinuity_bindings.cpp
  src/icr_bindings.cpp)
set_target_properties(chatter_python PROPERTIES OUTPUT_NAME _chatter LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_include_directories(chatter_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
target_link_libraries(chatter_python PRIVATE chatter::chatter Threads::Threads chatter_warnings)

# The pure-Python part of the package next to the module, so that the build tree imports.
set(package_files __init__.py __init__.pyi py.typed)
foreach(f ${package_files})
  configure_file(chatter/${f} ${package_dir}/${f} COPYONLY)
endforeach()

# The interpreter's site-packages relative to its prefix (Debian: lib/python3.X/dist-packages
# under /usr/local), under CMAKE_INSTALL_PREFIX.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
          "import os, sys, sysconfig; p = sysconfig.get_path('platlib'); base = '/usr/local' if p.startswith('/usr/local/') else sys.prefix; print(os.path.relpath(p, base))"
  OUTPUT_VARIABLE chatter_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(CHATTER_PYTHON_INSTALL_DIR ${chatter_site} CACHE STRING "Where cmake --install puts the Python package (relative to the prefix)")
install(TARGETS chatter_python LIBRARY DESTINATION ${CHATTER_PYTHON_INSTALL_DIR}/chatter COMPONENT python)
list(TRANSFORM package_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/chatter/ OUTPUT_VARIABLE package_sources)
install(FILES ${package_sources} DESTINATION ${CHATTER_PYTHON_INSTALL_DIR}/chatter COMPONENT python)
set(CHATTER_PYTHON_BUILT ON PARENT_SCOPE)
