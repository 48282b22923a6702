// SPDX-License-Identifier: MIT
// Fuzzes io::ReadPgm (P5 and P2); an image it reads must write and read back unchanged.
#include <sstream>

#include "autonav/io/pgm.h"
#include "fuzz.h"

using namespace autonav;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(fuzz::Text(data, size));
  fuzz::Expect("in.pgm", [&] {
    io::PgmImage image = io::ReadPgm(in, "in.pgm");
    std::stringstream again;
    io::WritePgm(again, image);
    io::PgmImage back = io::ReadPgm(again, "in.pgm");
    if (back.width != image.width || back.height != image.height || back.pixels != image.pixels) {
      fuzz::Finding("PGM does not read back as written");
    }
  });
  return 0;
}
