// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>

namespace autonav::core {

// Seconds of monotonic time since `start`, for the per-stage timings of --stats.
inline double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace autonav::core
