// SPDX-License-Identifier: MIT
// Fuzzes io::ReadSmtResponse: s-expressions, exact rationals, z3's root-obj and cvc5's
// real_algebraic_number (root isolation).
#include <sstream>

#include "autonav/io/smt_response.h"
#include "fuzz.h"

using namespace autonav;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(fuzz::Text(data, size));
  fuzz::Expect("response.txt", [&] {
    io::SmtResponse response = io::ReadSmtResponse(in, "response.txt");
    for (const io::SmtValue& v : response.values) {
      if (response.Find(v.name) != &v) fuzz::Finding("two values named " + v.name);
    }
  });
  return 0;
}
