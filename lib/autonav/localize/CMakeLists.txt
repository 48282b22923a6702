# SPDX-License-Identifier: MIT
autonav_module(localize
  SOURCES localize_options.cpp motion_model.cpp distance_field.cpp scan_beams.cpp
          sensor_model.cpp kld.cpp particle_filter.cpp alias_search.cpp localizer.cpp
  DEPS autonav_sim)
