# SPDX-License-Identifier: MIT
find_package(Eigen3 REQUIRED NO_MODULE)

autonav_module(slam
  SOURCES probability_grid.cpp range_data.cpp range_inserter.cpp correlative_matcher.cpp
          scan_refiner.cpp branch_and_bound_matcher.cpp submaps.cpp local_slam.cpp
          pose_graph_optimizer.cpp pose_graph.cpp map_builder.cpp slam.cpp slam_params.cpp
          known_poses.cpp run.cpp map_refinement.cpp surface_model.cpp likelihood_field.cpp self_check.cpp stack_cache.cpp
  DEPS autonav_grid Eigen3::Eigen)
