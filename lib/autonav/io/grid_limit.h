// SPDX-License-Identifier: MIT
#pragma once

#include <climits>

namespace autonav::io {

// The most cells a map reader accepts unless told otherwise (the tools' --max-cells): 2·10^9
// cells of one byte each. A header that promises more is refused before any allocation.
constexpr long long kDefaultMaxCells = 2000000000LL;

// Whether a width x height grid has at most `max_cells` cells and both sides fit an int,
// without overflowing however large the header's numbers are.
inline bool WithinCellLimit(long long width, long long height, long long max_cells) {
  return width > 0 && height > 0 && width <= INT_MAX && height <= INT_MAX &&
         width <= max_cells / height;
}

}  // namespace autonav::io
