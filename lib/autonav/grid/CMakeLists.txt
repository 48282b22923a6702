# SPDX-License-Identifier: MIT
autonav_module(grid SOURCES map.cpp DEPS autonav_core)
