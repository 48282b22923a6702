// SPDX-License-Identifier: MIT
// Fuzzes io::ReadMovingAiMap.
#include <sstream>

#include "autonav/io/movingai.h"
#include "fuzz.h"

using namespace autonav;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(fuzz::Text(data, size));
  fuzz::Expect("in.map", [&] {
    grid::Map map = io::ReadMovingAiMap(in, "in.map");
    if (map.CellCount() != static_cast<long long>(map.cells().size())) {
      fuzz::Finding("map size disagrees with its cells");
    }
  });
  return 0;
}
