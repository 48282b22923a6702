// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "autonav/core/trajectory.h"

namespace autonav::core {

// For each of `times`, in order, the index of the pose of `poses` nearest to it in time when they
// are at most max_dt apart (plus 1 ns, so that decimal times such as 0.1 and 0.12 with max_dt
// 0.02 match), else -1. Times may step back or repeat in either list (real logs' timestamps do,
// and some Radish logs carry one time for every scan): among poses equally near in time the one
// nearest in index to the successor of the previous match wins (the first one for the first
// match), then the lower index, so that two lists of the same run pair up in sequence.
std::vector<int> MatchTimes(const std::vector<double>& times, const std::vector<TimedPose>& poses,
                            double max_dt);

}  // namespace autonav::core
