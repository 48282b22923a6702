# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.22)
project(autonav VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)
# Fuzzing (docs/fuzzing.md, `make fuzz`): everything under ASan and UBSan with libFuzzer's
# coverage; fuzz/ then builds fuzzers instead of regression replayers. Needs clang.
option(AUTONAV_FUZZ "Build fuzz/ as libFuzzer targets, everything with ASan/UBSan (clang)" OFF)
if(AUTONAV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "AUTONAV_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fsanitize=fuzzer-no-link -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(GTest REQUIRED)
find_package(CLI11 CONFIG QUIET)
find_path(Z3_INCLUDE_DIR z3++.h REQUIRED)
find_library(Z3_LIBRARY z3 REQUIRED)
find_path(GMPXX_INCLUDE_DIR gmpxx.h REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)
find_library(GMPXX_LIBRARY gmpxx REQUIRED)
# Only the three OpenCV modules we use; Debian's full libopencv-dev drags in a GUI stack.
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(m core imgproc imgcodecs)
  find_library(OPENCV_${m}_LIBRARY opencv_${m} REQUIRED)
  list(APPEND OPENCV_LIBRARIES ${OPENCV_${m}_LIBRARY})
endforeach()

add_compile_definitions(AUTONAV_VERSION="${PROJECT_VERSION}")
include_directories(${CMAKE_SOURCE_DIR}/lib)

# One static library per stage; `autonav` links them all.
function(autonav_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(autonav_${name} STATIC ${M_SOURCES})
  target_link_libraries(autonav_${name} PUBLIC ${M_DEPS})
  set_property(GLOBAL APPEND PROPERTY AUTONAV_MODULES autonav_${name})
endfunction()

# One executable per verb, cmd/<name>.cpp, linked against the whole library.
function(autonav_tool name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE autonav)
endfunction()

add_subdirectory(lib/autonav)
add_subdirectory(cmd)

enable_testing()
add_subdirectory(tests)
add_subdirectory(fuzz)
