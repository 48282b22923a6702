// SPDX-License-Identifier: MIT
// Fuzzes io::ReadParams (the YAML parameter files of an-sim --params).
#include <sstream>

#include "autonav/io/param_file.h"
#include "fuzz.h"

using namespace autonav;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(fuzz::Text(data, size));
  fuzz::Expect("params.yaml", [&] { io::ReadParams(in, "params.yaml"); });
  return 0;
}
