# SPDX-License-Identifier: MIT
autonav_module(bench
  SOURCES job.cpp queries.cpp job_list.cpp row_stats.cpp run_job.cpp summary.cpp
  DEPS autonav_app autonav_plan autonav_sim)
