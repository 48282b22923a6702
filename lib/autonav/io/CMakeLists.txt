# SPDX-License-Identifier: MIT
autonav_module(io
  SOURCES files.cpp pgm.cpp map_io.cpp movingai.cpp csv.cpp obstacles_csv.cpp stats_json.cpp formula_header.cpp
          smtlib_writer.cpp
  DEPS autonav_grid yaml-cpp)
