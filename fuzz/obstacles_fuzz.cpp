// SPDX-License-Identifier: MIT
// Fuzzes io::ReadObstacles; what it reads must write and read back, as many rectangles.
#include <sstream>

#include "autonav/io/obstacles_csv.h"
#include "fuzz.h"

using namespace autonav;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(fuzz::Text(data, size));
  fuzz::Expect("obstacles.csv", [&] {
    core::Obstacles obstacles = io::ReadObstacles(in, "obstacles.csv");
    std::stringstream again;
    io::WriteObstacles(again, obstacles);
    core::Obstacles back = io::ReadObstacles(again, "obstacles.csv");
    if (back.rects.size() != obstacles.rects.size() ||
        back.comments.size() != obstacles.comments.size()) {
      fuzz::Finding("obstacles do not read back as written");
    }
  });
  return 0;
}
