# SPDX-License-Identifier: MIT
# zlib inflates the .gz CARMEN logs that io/carmen_log.cpp reads; io's source list is shared, so
# its zlib dependency is declared here, beside the module that brought it in.
find_package(ZLIB REQUIRED)
target_link_libraries(autonav_io PUBLIC ZLIB::ZLIB)

autonav_module(sim
  SOURCES random.cpp ray_caster.cpp lidar.cpp odometry.cpp world.cpp simulator.cpp
          explore_map.cpp pure_pursuit.cpp explore_policy.cpp random_walk_policy.cpp
          frontier_policy.cpp explore.cpp follow.cpp corrupt.cpp sim_options.cpp
  DEPS autonav_plan)
