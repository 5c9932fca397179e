# Figures with Cairo (Debian: libcairo2-dev). Only the CLI and the figure tests link it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(chatter_plot src/figure.cpp)
add_library(chatter::plot ALIAS chatter_plot)
target_include_directories(chatter_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(chatter_plot PUBLIC PkgConfig::CAIRO PRIVATE chatter::chatter fmt::fmt chatter_warnings)
