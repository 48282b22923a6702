// SPDX-License-Identifier: MIT
// Fuzzes io::ReadPlan; what it reads must write and read back, as many way-points.
#include <sstream>

#include "autonav/io/obstacles_csv.h"
#include "fuzz.h"

using namespace autonav;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(fuzz::Text(data, size));
  fuzz::Expect("plan.csv", [&] {
    core::Plan plan = io::ReadPlan(in, "plan.csv");
    std::stringstream again;
    io::WritePlan(again, plan);
    if (io::ReadPlan(again, "plan.csv").points.size() != plan.points.size()) {
      fuzz::Finding("plan does not read back as written");
    }
  });
  return 0;
}
