# SPDX-License-Identifier: MIT
autonav_module(io
  SOURCES files.cpp pgm.cpp map_io.cpp movingai.cpp csv.cpp obstacles_csv.cpp stats_json.cpp formula_header.cpp
          smtlib_writer.cpp trajectory_csv.cpp param_file.cpp
          rational.cpp rational_poly.cpp smt_response.cpp movingai_scen.cpp carmen_log.cpp scan_log.cpp
          particles_csv.cpp bench_results.cpp pairs_file.cpp
          rational_algebraic.cpp rational_value.cpp rational_multipoly.cpp rational_linear.cpp
          rational_formula.cpp rational_terms.cpp
  DEPS autonav_grid yaml-cpp ${GMPXX_LIBRARY} ${GMP_LIBRARY})
target_include_directories(autonav_io PUBLIC ${GMPXX_INCLUDE_DIR})
