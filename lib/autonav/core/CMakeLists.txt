# SPDX-License-Identifier: MIT
autonav_module(core SOURCES geometry.cpp format.cpp DEPS Threads::Threads)
