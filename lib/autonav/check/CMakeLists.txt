# SPDX-License-Identifier: MIT
autonav_module(check SOURCES plan_checker.cpp DEPS autonav_grid)
