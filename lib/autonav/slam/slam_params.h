// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "autonav/slam/slam.h"

namespace autonav::slam {

// Sets one tuning parameter by name (`--param NAME=VALUE`); a core::UsageError names an unknown
// parameter or a value that is not a number in range.
void SetSlamParam(SlamOptions* options, const std::string& name, const std::string& value);

// One line per parameter: name, default and meaning, for --help.
std::string SlamParamHelp();

}  // namespace autonav::slam
