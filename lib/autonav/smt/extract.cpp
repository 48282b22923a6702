// SPDX-License-Identifier: MIT
#include "autonav/smt/extract.h"

#include <cmath>

#include "autonav/core/error.h"
#include "autonav/core/format.h"

namespace autonav::smt {
namespace {

double Coordinate(const io::SmtResponse& response, const std::string& name, int steps,
                  const std::string& source, bool* algebraic) {
  const io::SmtValue* v = response.Find(name);
  if (!v) {
    throw core::InputError(source, 0,
                           "no value for '" + name + "' (the formula has " + std::to_string(steps) +
                               " steps: x_0 y_0 ... x_" + std::to_string(steps) + " y_" +
                               std::to_string(steps) + ")");
  }
  if (!v->number) throw core::InputError(source, v->line, "'" + name + "' is not a real number");
  if (!std::isfinite(*v->number)) {
    throw core::InputError(
        source, v->line,
        "'" + name + "' is " + v->text + ", beyond the range of a double: no plan can hold it");
  }
  *algebraic = *algebraic || v->algebraic;
  return *v->number;
}

bool SameAsPrinted(core::Vec2 a, core::Vec2 b) {
  return core::FormatFixed(a.x) == core::FormatFixed(b.x) &&
         core::FormatFixed(a.y) == core::FormatFixed(b.y);
}

}  // namespace

ExtractResult ExtractPlan(const io::FormulaHeader& header, const io::SmtResponse& response,
                          const std::string& response_name) {
  ExtractResult result;
  switch (response.answer) {
    case io::SmtAnswer::kError:
      throw core::InputError(response_name, response.error_line,
                             "the solver reported an error: " + response.error);
    case io::SmtAnswer::kUnsat:
      result.status = ExtractStatus::kUnsat;
      return result;
    case io::SmtAnswer::kUnknown:
      result.status = ExtractStatus::kUnknown;
      return result;
    case io::SmtAnswer::kSat:
      break;
  }
  result.status = ExtractStatus::kPlan;
  for (int t = 0; t <= header.steps; ++t) {
    std::string index = std::to_string(t);
    core::Vec2 p{
        Coordinate(response, "x_" + index, header.steps, response_name, &result.algebraic),
        Coordinate(response, "y_" + index, header.steps, response_name, &result.algebraic)};
    if (!result.plan.points.empty() && SameAsPrinted(result.plan.points.back(), p)) {
      ++result.dropped;
      continue;
    }
    result.plan.points.push_back(p);
  }
  return result;
}

ExtractResult ExtractCheckedPlan(const std::string& formula_text, const std::string& formula_name,
                                 const io::FormulaHeader& header, const io::SmtResponse& response,
                                 const std::string& response_name) {
  ModelCheck check;
  if (response.answer == io::SmtAnswer::kSat) {
    check = CheckModel(formula_text, formula_name, response, response_name);
  }
  ExtractResult result = ExtractPlan(header, response, response_name);
  result.check = std::move(check);
  return result;
}

}  // namespace autonav::smt
