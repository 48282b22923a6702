# SPDX-License-Identifier: MIT
autonav_module(render SOURCES palette.cpp footer.cpp map_renderer.cpp
  DEPS autonav_grid ${OPENCV_LIBRARIES})
target_include_directories(autonav_render SYSTEM PUBLIC ${OPENCV_INCLUDE_DIR})
