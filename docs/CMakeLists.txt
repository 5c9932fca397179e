# The API reference with Doxygen (target docs, output in the build tree's docs/html/), defined
# only when Doxygen is installed; tests/docs/ builds it as the test docs.doxygen.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(docs
    COMMAND ${CMAKE_COMMAND} -E remove -f ${CMAKE_CURRENT_BINARY_DIR}/doxygen-warnings.log
    COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    COMMENT "Doxygen: ${CMAKE_CURRENT_BINARY_DIR}/html/index.html (warnings: doxygen-warnings.log)"
    VERBATIM)
endif()
