# SPDX-License-Identifier: MIT
autonav_module(smt
  SOURCES formula.cpp problem.cpp encode.cpp encoder_registry.cpp path_sections.cpp
          lra_faces_encoder.cpp nra_paper_encoder.cpp
  DEPS autonav_io ${Z3_LIBRARY})
