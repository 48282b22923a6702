# SPDX-License-Identifier: MIT
autonav_module(smt
  SOURCES formula.cpp problem.cpp encode.cpp encoder_registry.cpp path_sections.cpp
          lra_faces_encoder.cpp nra_paper_encoder.cpp objective.cpp
          solver.cpp z3_solver.cpp external_solver.cpp extract.cpp model_check.cpp portfolio.cpp
  DEPS autonav_io ${Z3_LIBRARY} Threads::Threads)
target_include_directories(autonav_smt PUBLIC ${Z3_INCLUDE_DIR})
# Sources of autonav_io, added from here so that io/CMakeLists.txt stays as it is (they belong in
# its SOURCES): the exact values of solver answers, and the exact arithmetic and SMT-LIB term
# evaluation that the model check (model_check.cpp) runs on them.
target_sources(autonav_io PRIVATE ../io/rational_algebraic.cpp ../io/rational_value.cpp
               ../io/rational_multipoly.cpp ../io/rational_linear.cpp ../io/rational_formula.cpp
               ../io/rational_terms.cpp)
