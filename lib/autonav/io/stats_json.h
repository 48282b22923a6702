// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>

#include "autonav/core/stats.h"

namespace autonav::io {

// Writes statistics as one flat JSON object, keys in insertion order, doubles with %.9g.
void WriteStatsJson(std::ostream& out, const core::Stats& stats);

}  // namespace autonav::io
