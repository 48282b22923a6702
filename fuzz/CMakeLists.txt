# SPDX-License-Identifier: MIT
# One fuzz target per file reader, fuzz/<name>_fuzz.cpp (docs/fuzzing.md). With AUTONAV_FUZZ
# (clang) each links libFuzzer; otherwise the same source links replay_main.cpp, a replayer.
# Either way CTest runs every target once on the seed corpus (fuzz/seeds.py) and on every
# finding kept in fuzz/regressions/<name>/.
set(AUTONAV_FUZZ_TARGETS pgm map_yaml carmen obstacles plan trajectory particles movingai_map
                         movingai_scen smt_response formula_header param_file extract)
set(fuzz_corpus ${CMAKE_BINARY_DIR}/fuzz/corpus)

if(NOT AUTONAV_FUZZ)
  add_library(autonav_fuzz_replay OBJECT replay_main.cpp)
endif()
add_test(NAME fuzz/seeds COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/seeds.py ${fuzz_corpus})
set_tests_properties(fuzz/seeds PROPERTIES FIXTURES_SETUP fuzz_seeds)

foreach(t ${AUTONAV_FUZZ_TARGETS})
  add_executable(${t}_fuzz ${t}_fuzz.cpp)
  target_link_libraries(${t}_fuzz PRIVATE autonav_io)
  set_target_properties(${t}_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  if(AUTONAV_FUZZ)
    target_link_options(${t}_fuzz PRIVATE -fsanitize=fuzzer)
    set(replay -runs=0)
  else()
    target_sources(${t}_fuzz PRIVATE $<TARGET_OBJECTS:autonav_fuzz_replay>)
    set(replay "")
  endif()
  # A folder appears with a target's first finding: re-run cmake after adding it.
  set(regressions "")
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
    set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
  endif()
  add_test(NAME fuzz/${t} COMMAND ${t}_fuzz ${replay} ${regressions} ${fuzz_corpus}/${t})
  set_tests_properties(fuzz/${t} PROPERTIES FIXTURES_REQUIRED fuzz_seeds)
endforeach()

# extract runs an-extract's path, from the smt stage (the model check and the plan).
target_link_libraries(extract_fuzz PRIVATE autonav_smt)

# `cmake --build B --target fuzzers` builds them all (make fuzz).
list(TRANSFORM AUTONAV_FUZZ_TARGETS APPEND _fuzz OUTPUT_VARIABLE fuzz_executables)
add_custom_target(fuzzers DEPENDS ${fuzz_executables})
