// SPDX-License-Identifier: MIT
// Fuzzes io::ReadFormulaHeader; a header it reads must format and read back.
#include <sstream>

#include "autonav/io/formula_header.h"
#include "fuzz.h"

using namespace autonav;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(fuzz::Text(data, size));
  fuzz::Expect("plan.smt2", [&] {
    io::FormulaHeader header = io::ReadFormulaHeader(in, "plan.smt2");
    std::istringstream again(io::FormatFormulaHeader(header) + "\n");
    io::FormulaHeader back = io::ReadFormulaHeader(again, "plan.smt2");
    if (back.steps != header.steps || back.encoding != header.encoding ||
        back.obstacles != header.obstacles) {
      fuzz::Finding("formula header does not read back as formatted");
    }
  });
  return 0;
}
