// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "autonav/core/obstacles.h"
#include "autonav/io/formula_header.h"
#include "autonav/io/smt_response.h"
#include "autonav/smt/model_check.h"

namespace autonav::smt {

enum class ExtractStatus {
  kPlan,     // sat: the way-points are in `plan`
  kUnsat,    // no path exists with header.steps moves
  kUnknown,  // the solver gave no answer; there is no plan
};

struct ExtractResult {
  ExtractStatus status = ExtractStatus::kUnknown;
  core::Plan plan;
  int dropped = 0;         // repeated way-points left out (the "stay at goal" tail)
  bool algebraic = false;  // some coordinate was irrational, rounded to the nearest double
  ModelCheck check;        // what ExtractCheckedPlan found (a sat answer only)
};

// The plan in a solver's answer to a formula that an-encode wrote: way-points x_t, y_t for
// t = 0..header.steps, each rounded to the nearest double, start first, goal last, and a
// way-point that repeats the previous one as printed (FormatFixed) dropped. Throws
// core::InputError naming `response_name` for a solver error in the response, a missing
// way-point variable, one whose value is not a real number, and one beyond the range of a
// double (no plan can hold it). It trusts the model: see ExtractCheckedPlan.
ExtractResult ExtractPlan(const io::FormulaHeader& header, const io::SmtResponse& response,
                          const std::string& response_name);

// What an-extract does: for a sat answer, CheckModel(formula_text, ...) first, so that a model
// that does not satisfy the formula (another formula's answer, a wrong one) gives no plan, then
// ExtractPlan. `header` is formula_text's (io::ReadFormulaHeader).
ExtractResult ExtractCheckedPlan(const std::string& formula_text, const std::string& formula_name,
                                 const io::FormulaHeader& header, const io::SmtResponse& response,
                                 const std::string& response_name);

}  // namespace autonav::smt
