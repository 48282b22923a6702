// SPDX-License-Identifier: MIT
// an-extract: turns a solver's response to an autonav formula into a plan CSV.
#include <algorithm>
#include <iostream>
#include <sstream>

#include "autonav/app/checks.h"
#include "autonav/app/tool.h"
#include "autonav/io/files.h"
#include "autonav/io/formula_header.h"
#include "autonav/io/obstacles_csv.h"
#include "autonav/io/smt_response.h"
#include "autonav/smt/extract.h"

using autonav::core::ExitCode;
namespace smt = autonav::smt;

int main(int argc, char** argv) {
  autonav::app::Tool tool(
      "an-extract",
      "Read the way-points x_0 y_0 ... x_M y_M from a solver's response to a formula written by\n"
      "an-encode (M comes from the formula's '; autonav:' header) and write them as a plan:\n"
      "start first, goal last, the repeated goal way-points dropped. Values may be decimals,\n"
      "fractions, z3 root-obj or cvc5 real_algebraic_number; they are read exactly and rounded\n"
      "to the nearest double last.\n"
      "A sat answer is checked first: every assertion of the formula is evaluated on the model\n"
      "in exact arithmetic (constants the response leaves out, such as an encoding's auxiliary\n"
      "ones, must admit some values). A value for a name the formula does not declare, a\n"
      "missing one, a value beyond the range of a double or a violated assertion (named by its\n"
      "label) is bad input: exit 2, no plan. An assertion that cannot be decided exactly\n"
      "(irrational values in an equality of several of them) is reported in a warning.",
      "  an-extract plan.smt2 response.txt -o plan.csv\n"
      "  z3 plan.smt2 | an-extract plan.smt2 - -o plan.csv\n",
      "unsat: no path exists with the formula's number of steps",
      "the solver answered unknown: there is no plan");
  auto& app = tool.app();
  std::string formula_path, response_path, output_path = "-";
  app.add_option("formula", formula_path, "The formula the solver answered")->required();
  app.add_option("response", response_path, "The solver's output; - for stdin")->required();
  double max_input_mb = 256;
  app.add_option("--max-input-mb", max_input_mb,
                 "Refuse a formula or a response larger than this many MiB")
      ->capture_default_str()
      ->check(autonav::app::Above(0));
  app.add_option("-o,--output", output_path, "Plan CSV (i,x,y); - for stdout")
      ->capture_default_str();

  return tool.Run(argc, argv, [&] {
    tool.CheckPaths({{"the formula", formula_path}, {"the response", response_path}},
                    {{"-o", output_path}});
    if (formula_path == "-" && response_path == "-") {
      throw autonav::core::UsageError("the formula and the response cannot both be stdin");
    }
    // Read once each (stdin cannot be read twice), and no further than the limit: /dev/zero as
    // either file was read until the memory ran out. The string moves between the streams.
    const size_t max_bytes = autonav::io::MebibytesToBytes(max_input_mb);
    const std::string formula_name = autonav::io::InputName(formula_path);
    const std::string response_name = autonav::io::InputName(response_path);
    std::istringstream header_in(autonav::io::ReadAll(formula_path, max_bytes, "--max-input-mb"));
    autonav::io::FormulaHeader header = autonav::io::ReadFormulaHeader(header_in, formula_name);
    const std::string formula_text = std::move(header_in).str();
    autonav::io::SmtResponse response = autonav::io::ParseSmtResponse(
        autonav::io::ReadAll(response_path, max_bytes, "--max-input-mb"), response_name);
    smt::ExtractResult result =
        smt::ExtractCheckedPlan(formula_text, formula_name, header, response, response_name);
    const smt::ModelCheck& check = result.check;
    if (!check.undecided.empty()) {
      tool.Warn(response_name + ": " + std::to_string(check.undecided.size()) + " of " +
                std::to_string(check.assertions) +
                " assertions not decided exactly, taken on the solver's word (first: " +
                check.undecided.front() + ")");
    }
    if (tool.verbose() && response.answer == autonav::io::SmtAnswer::kSat) {
      tool.Info("model check: " + std::to_string(check.held) + " of " +
                std::to_string(check.assertions) + " assertions hold exactly (" +
                std::to_string(check.completed) +
                " for some values of constants the response leaves out)");
    }

    autonav::core::Stats stats;
    stats.Set("answer", std::string(autonav::io::AnswerName(response.answer)));
    stats.Set("steps", static_cast<long long>(header.steps));
    stats.Set("waypoints", static_cast<long long>(result.plan.points.size()));
    stats.Set("dropped", static_cast<long long>(result.dropped));
    stats.Set("algebraic", result.algebraic);
    stats.Set("assertions", static_cast<long long>(check.assertions));
    stats.Set("assertions_held", static_cast<long long>(check.held));
    stats.Set("assertions_undecided", static_cast<long long>(check.undecided.size()));
    tool.WriteStats(stats);
    if (result.status == smt::ExtractStatus::kUnknown) {
      throw autonav::core::SolverError(response_name +
                                       ": the solver answered unknown: there is no plan");
    }
    if (result.status == smt::ExtractStatus::kUnsat) {
      std::cerr << "an-extract: unsat: no path exists with " << header.steps << " steps\n";
      return ExitCode::kNegative;
    }
    autonav::io::OutputFile out(output_path);
    autonav::io::WritePlan(out.stream(), result.plan);
    out.Commit();
    tool.Info(std::to_string(result.plan.points.size()) + " way-points (" +
              std::to_string(result.dropped) + " repeated dropped" +
              (result.algebraic ? ", irrational coordinates rounded" : "") + ") -> " +
              (output_path == "-" ? "stdout" : output_path));
    return ExitCode::kSuccess;
  });
}
