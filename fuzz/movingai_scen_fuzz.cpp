// SPDX-License-Identifier: MIT
// Fuzzes io::ReadMovingAiScen and the map path it implies.
#include <sstream>

#include "autonav/io/movingai_scen.h"
#include "fuzz.h"

using namespace autonav;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(fuzz::Text(data, size));
  fuzz::Expect("in.scen", [&] {
    io::Scenario scenario = io::ReadMovingAiScen(in, "in.scen");
    io::ScenarioMapPath("data/in.scen", scenario);
  });
  return 0;
}
