// SPDX-License-Identifier: MIT
// Fuzzes an-extract's whole path on a formula and a response: the input is the formula, a NUL
// byte, then the response (no NUL: all formula, an empty response). The header, the response,
// the model check (every assertion evaluated exactly, the auxiliary constants solved for) and the
// plan. A plan it gives must be made of finite way-points, and a model it accepts must account
// for every assertion.
#include <cmath>
#include <sstream>

#include "autonav/io/formula_header.h"
#include "autonav/io/smt_response.h"
#include "autonav/smt/extract.h"
#include "fuzz.h"

using namespace autonav;

namespace {

void Run(const std::string& formula, const std::string& response_text) {
  std::istringstream in(formula);
  io::FormulaHeader header = io::ReadFormulaHeader(in, "plan.smt2");
  io::SmtResponse response = io::ParseSmtResponse(response_text, "response.txt");
  smt::ExtractResult r =
      smt::ExtractCheckedPlan(formula, "plan.smt2", header, response, "response.txt");
  if (r.status != smt::ExtractStatus::kPlan) return;
  if (r.plan.points.empty()) fuzz::Finding("a plan without way-points");
  for (const core::Vec2& p : r.plan.points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) fuzz::Finding("a way-point that is not finite");
  }
  const smt::ModelCheck& c = r.check;
  if (c.held + static_cast<int>(c.undecided.size()) != c.assertions || c.completed > c.held) {
    fuzz::Finding("the model check does not account for every assertion");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string text = fuzz::Text(data, size);
  size_t nul = text.find('\0');
  std::string formula = text.substr(0, nul);
  std::string response = nul == std::string::npos ? "" : text.substr(nul + 1);
  // The documented errors for bad input, as fuzz::Expect accepts them, naming either file.
  try {
    Run(formula, response);
  } catch (const core::Error& e) {
    const std::string what = e.what();
    if (e.code() != core::ExitCode::kBadInput) {
      fuzz::Finding("exit status " + std::to_string(static_cast<int>(e.code())) +
                    " for bad input: " + what);
    }
    if (what.rfind("plan.smt2", 0) != 0 && what.rfind("response.txt", 0) != 0) {
      fuzz::Finding("the error names neither file: " + what);
    }
  }
  return 0;
}
