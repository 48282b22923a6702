// SPDX-License-Identifier: MIT
#pragma once

#include "autonav/core/stats.h"
#include "autonav/io/bench_results.h"

namespace autonav::bench {

// The row's known fields as --stats entries (status, length, optimum, ratio, seconds, ...).
void AddRowStats(const io::ResultRow& row, core::Stats* stats);

}  // namespace autonav::bench
