# Fuzz targets, one file each defining LLVMFuzzerTestOneInput.
# - CHATTER_FUZZ (clang): libFuzzer executables fuzz_<target> (scripts/fuzz.sh runs them).
# - CHATTER_BUILD_TESTS (any compiler): fuzz_replay_<target>, the same target with a plain main
#   that runs every file of fuzz/corpus/<target>/, one ctest case each (fuzz.replay.<target>).
set(chatter_fuzz_targets state_text real_text grid impact_map)

if(CHATTER_FUZZ)
  foreach(t IN LISTS chatter_fuzz_targets)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE chatter::chatter)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

if(CHATTER_BUILD_TESTS)
  foreach(t IN LISTS chatter_fuzz_targets)
    add_executable(fuzz_replay_${t} replay_main.cpp fuzz_${t}.cpp)
    target_link_libraries(fuzz_replay_${t} PRIVATE chatter::chatter chatter_warnings)
    add_test(NAME fuzz.replay.${t} COMMAND fuzz_replay_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
    set_tests_properties(fuzz.replay.${t} PROPERTIES LABELS fuzz)
  endforeach()
endif()
