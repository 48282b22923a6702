# SPDX-License-Identifier: MIT
include(GoogleTest)

# tests/unit/<module>_test.cpp, one GoogleTest binary each.
function(autonav_unit_test name)
  add_executable(${name} unit/${name}.cpp)
  target_link_libraries(${name} PRIVATE autonav GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE AUTONAV_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

autonav_unit_test(core_test)
autonav_unit_test(io_test)
autonav_unit_test(check_test)
autonav_unit_test(analyze_test)
autonav_unit_test(render_test)
autonav_unit_test(trajectory_csv_test)
autonav_unit_test(smt_encode_test)
autonav_unit_test(smt_response_test)
autonav_unit_test(smt_solve_test)
autonav_unit_test(plan_smt_test)
autonav_unit_test(smt_encodings_test)
autonav_unit_test(smt_model_check_test)

# Golden cases: every folder under golden/cases runs the real binaries and diffs their output.
file(GLOB golden_cases RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/golden/cases
     CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/golden/cases/*/cmd)
foreach(case_cmd ${golden_cases})
  get_filename_component(case ${case_cmd} DIRECTORY)
  add_test(NAME golden/${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden/run.sh
                   ${CMAKE_CURRENT_SOURCE_DIR}/golden/cases/${case} ${CMAKE_BINARY_DIR}/bin)
endforeach()
autonav_unit_test(plan_test)
autonav_unit_test(movingai_test)
autonav_unit_test(sim_test)
autonav_unit_test(carmen_log_test)
autonav_unit_test(eval_test)
autonav_unit_test(localize_test)
autonav_unit_test(slam_test)
autonav_unit_test(slam_sparse_test)
autonav_unit_test(slam_surface_test)
autonav_unit_test(bench_test)

# The whole loop (examples/autonomy.sh) on environment-1: explore, map, localize, plan, drive.
add_test(NAME examples/autonomy-environment-1
         COMMAND bash -c "PATH='${CMAKE_BINARY_DIR}/bin':$PATH bash '${CMAKE_SOURCE_DIR}/examples/autonomy.sh' '${CMAKE_SOURCE_DIR}/maps/environment-1.yaml' --start 1,1,0 --goal 8.5,1.5 --seed 2 --out '${CMAKE_CURRENT_BINARY_DIR}/autonomy-environment-1' && test -s '${CMAKE_CURRENT_BINARY_DIR}/autonomy-environment-1/index.html'")

# The SLAM accuracy floor on exact simulated data (see the script).
add_test(NAME slam/environment-1-exact-accuracy
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slam_accuracy.sh ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_SOURCE_DIR}/maps/environment-1.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/slam-accuracy 0.01)
# The same with noise and 5 % of echoes lost (beams reading the maximum range), mapped with
# short runs of lost echoes taken for dropouts (dropout_run, 3 by default).
add_test(NAME slam/environment-1-lost-echoes-accuracy
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slam_accuracy.sh ${CMAKE_BINARY_DIR}/bin
                 ${CMAKE_SOURCE_DIR}/maps/environment-1.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/slam-lost-echoes 0.01 --max-range-prob 0.05 --seed 1)

# The bad-input matrix (badinput/matrix.py, Python 3 stdlib): every tool x every malformed-input
# class runs the real binary and asserts the exit status, the one-line message and that no output
# is left behind. One test per tool, so that a failure names it; every-tool fails when a
# cmd/an-*.cpp has no rows.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  foreach(tool an-analyze an-bench an-check an-encode an-eval an-extract an-localize an-plan
               an-render an-sim an-slam an-solve)
    add_test(NAME badinput/${tool}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/badinput/matrix.py
                     --bin ${CMAKE_BINARY_DIR}/bin --tool ${tool})
  endforeach()
  # Hardening (hardening/test_*.py, docs/reliability.md): hostile files, faults, interruptions
  # and limits; each script asserts exit status, message, no leftovers and no surviving child.
  file(GLOB hardening_tests RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/hardening
       CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hardening/test_*.py)
  foreach(script ${hardening_tests})
    string(REGEX REPLACE "^test_(.*)\\.py$" "\\1" case ${script})
    add_test(NAME hardening/${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/hardening/${script}
                     ${CMAKE_BINARY_DIR}/bin)
  endforeach()
  add_test(NAME badinput/every-tool
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/badinput/matrix.py
                   --bin ${CMAKE_BINARY_DIR}/bin --check-tools)
  # maps/from_movingai.py: whole, cropped and drawn at several pixels per cell; bad options.
  add_test(NAME maps/from-movingai
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/from_movingai_test.py
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/from-movingai)
  # SLAM in a maze's corridors (slam_maze_accuracy.sh): at most 0.03 m.
  add_test(NAME slam/maze-accuracy
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slam_maze_accuracy.sh ${CMAKE_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/bin ${CMAKE_CURRENT_BINARY_DIR}/slam-maze 0.03)
  # SLAM on 200 real Intel scans replayed with an exact truth (slam_replay_accuracy.sh): 0.02 m.
  add_test(NAME slam/replay-accuracy
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slam_replay_accuracy.sh ${CMAKE_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/bin ${CMAKE_CURRENT_BINARY_DIR}/slam-replay 0.02)
endif()
