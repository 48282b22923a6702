# SPDX-License-Identifier: MIT
autonav_module(core SOURCES geometry.cpp format.cpp time_match.cpp parallel.cpp cleanup.cpp trajectory.cpp DEPS Threads::Threads)
