# chatter_check_headers(target base_dir glob...): an object library TARGET that compiles every
# header matching the globs under BASE_DIR alone, twice in one translation unit, so that each
# header includes what it uses and survives a second inclusion. Links LIBRARIES for the include
# paths and usage requirements.
function(chatter_check_headers target base_dir)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "GLOBS;LIBRARIES")
  file(GLOB_RECURSE headers RELATIVE ${base_dir} CONFIGURE_DEPENDS ${arg_GLOBS})
  set(sources)
  foreach(header IN LISTS headers)
    string(MAKE_C_IDENTIFIER ${header} name)
    set(source ${CMAKE_CURRENT_BINARY_DIR}/${target}/${name}.cpp)
    file(CONFIGURE OUTPUT ${source} CONTENT "#include <${header}>\n#include <${header}>\n")
    list(APPEND sources ${source})
  endforeach()
  add_library(${target} OBJECT ${sources})
  target_link_libraries(${target} PRIVATE ${arg_LIBRARIES} chatter_warnings)
endfunction()
