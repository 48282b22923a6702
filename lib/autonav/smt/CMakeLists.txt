# SPDX-License-Identifier: MIT
autonav_module(smt
  SOURCES formula.cpp problem.cpp encode.cpp encoder_registry.cpp path_sections.cpp
          lra_faces_encoder.cpp nra_paper_encoder.cpp objective.cpp
          solver.cpp z3_solver.cpp external_solver.cpp extract.cpp model_check.cpp portfolio.cpp
  DEPS autonav_io ${Z3_LIBRARY} Threads::Threads)
target_include_directories(autonav_smt PUBLIC ${Z3_INCLUDE_DIR})
