# Fuzz targets (issue 8), one per input: fuzz_<name>.cpp.
#   REBAY_FUZZ=ON (clang): libFuzzer executables, run by scripts/run-fuzz.sh for a bounded time.
#   otherwise (tests on): the same targets linked with replay_main.cpp, and a ctest test
#   fuzz_replay_<name> that runs the seed corpus fuzz/corpus/<name>/ and the crash regressions
#   fuzz/regressions/<name>/ through them (also under REBAY_SANITIZE).
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${fuzz_sources})
  get_filename_component(name ${source} NAME_WE)
  string(REPLACE "fuzz_" "" short ${name})
  if(REBAY_FUZZ)
    add_executable(${name} ${source})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${name}_replay ${source} replay_main.cpp)
    set(name ${name}_replay)
    add_test(NAME fuzz_replay_${short}
             COMMAND ${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${short} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${short})
    set_tests_properties(fuzz_replay_${short} PROPERTIES TIMEOUT 300)
  endif()
  target_link_libraries(${name} PRIVATE rebay_framework rebay_warnings)
  if(short STREQUAL "case_file")
    target_link_libraries(${name} PRIVATE rebay_adaptors)  # load_case (toml++); the others need the framework only
  endif()
endforeach()
