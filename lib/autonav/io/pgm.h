// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "autonav/io/grid_limit.h"

namespace autonav::io {

// An 8-bit grey image, row 0 at the top as in the file.
struct PgmImage {
  int width = 0;
  int height = 0;
  int maxval = 255;
  std::vector<uint8_t> pixels;  // row-major, width * height
};

// Reads binary (P5) or ASCII (P2) PGM with maxval <= 255. Errors name `source` and the header
// line. Refuses images of more than `max_cells` pixels before allocating, and allocates only as
// the pixel data arrives.
PgmImage ReadPgm(std::istream& in, const std::string& source,
                 long long max_cells = kDefaultMaxCells);
// Writes binary P5 with maxval 255.
void WritePgm(std::ostream& out, const PgmImage& image);

}  // namespace autonav::io
