# SPDX-License-Identifier: MIT
autonav_module(app SOURCES tool.cpp DEPS autonav_io)
