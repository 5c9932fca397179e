# The documentation as tests (label docs): the console transcripts of every page, one case per
# page (docs.transcripts.README, docs.transcripts.cli, ...), the files the pages quote, and the
# Doxygen build.
file(GLOB chatter_doc_pages CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/*.md)
foreach(page ${PROJECT_SOURCE_DIR}/README.md ${chatter_doc_pages})
  get_filename_component(name ${page} NAME_WE)
  add_test(NAME docs.transcripts.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/transcripts_test.sh $<TARGET_FILE:chatter_cli> ${page}
                   $<TARGET_FILE:example_orbit>)
  set_tests_properties(docs.transcripts.${name} PROPERTIES LABELS docs TIMEOUT 60)
  if(name STREQUAL "python")
    # Its transcripts import the module from the build tree.
    if(TARGET chatter_python)
      set_tests_properties(docs.transcripts.python PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
    else()
      set_tests_properties(docs.transcripts.python PROPERTIES DISABLED ON)
    endif()
  endif()
endforeach()
add_test(NAME docs.transcripts_checker
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/transcripts_selftest.sh $<TARGET_FILE:chatter_cli>)
set_tests_properties(docs.transcripts_checker PROPERTIES LABELS docs TIMEOUT 60)
add_test(NAME docs.quotes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/quotes_test.sh ${PROJECT_SOURCE_DIR}
                                  ${PROJECT_SOURCE_DIR}/README.md ${chatter_doc_pages})
set_tests_properties(docs.quotes PROPERTIES LABELS docs TIMEOUT 60)

# The target docs exists only when Doxygen was found (docs/CMakeLists.txt); without it the test is skipped.
if(TARGET docs)
  add_test(NAME docs.doxygen
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doxygen_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                   ${PROJECT_BINARY_DIR}/docs)
else()
  add_test(NAME docs.doxygen COMMAND bash -c "echo 'doxygen is not installed (scripts/install-deps.sh installs it): skipped'; exit 77")
endif()
set_tests_properties(docs.doxygen PROPERTIES LABELS docs TIMEOUT 300 SKIP_RETURN_CODE 77)
