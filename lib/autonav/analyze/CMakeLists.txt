# SPDX-License-Identifier: MIT
autonav_module(analyze
  SOURCES blocked_grid.cpp component_boxes.cpp greedy_cover.cpp cover_method.cpp box_merger.cpp
          map_analyzer.cpp
  DEPS autonav_grid)
