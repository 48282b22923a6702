// SPDX-License-Identifier: MIT
// an-solve: runs an SMT-LIB formula on the built-in z3 or any solver command.
#include <algorithm>
#include <iostream>
#include <optional>
#include <sstream>

#include "autonav/app/checks.h"
#include "autonav/app/tool.h"
#include "autonav/core/format.h"
#include "autonav/io/files.h"
#include "autonav/io/formula_header.h"
#include "autonav/smt/objective.h"
#include "autonav/smt/portfolio.h"
#include "autonav/smt/solver.h"

using autonav::core::ExitCode;
namespace smt = autonav::smt;

namespace {

// The largest formula read unless --max-formula-mb says otherwise. z3 needs 60-170 bytes of
// memory per byte of formula (measured here: a 15 MB formula parses in 0.9 GB and is solved in
// 2.5 GB), so a formula beyond 256 MiB could not be solved on most machines.
constexpr double kDefaultMaxFormulaMb = 256;

// M from the formula's `; autonav:` header, when it has a valid one.
std::optional<int> Steps(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  try {
    return autonav::io::ReadFormulaHeader(in, name).steps;
  } catch (const autonav::core::InputError&) {
    return std::nullopt;
  }
}

}  // namespace

int main(int argc, char** argv) {
  autonav::app::Tool tool(
      "an-solve",
      "Solve an SMT-LIB formula and write the solver's response (sat or unsat, then the values\n"
      "of the way-points) for an-extract. The default solver is the built-in z3, which prints\n"
      "exactly what a `z3 plan.smt2` process prints. Any other --solver is a command: the\n"
      "formula's path is appended to it (or replaces a {} word; not added when the command has\n"
      "-in), and stdin is the formula. The response file is written only for sat or unsat.\n"
      "The built-in z3 runs in a child process, killed at --timeout (parsing included), that can\n"
      "open no file, and it refuses a formula with a command or option that could read or write\n"
      "one ((include ...), (set-option :regular-output-channel ...), z3's own parameters): only\n"
      "SMT-LIB 2.6's commands and standard options and z3's optimisation commands run. An\n"
      "external solver gets the formula as it is, as when run by hand.",
      "  an-solve plan.smt2 -o response.txt\n"
      "  an-solve plan.smt2 -o response.txt --solver cvc5 --timeout 60\n"
      "  an-solve plan.smt2 --solver 'z3 -in' | an-extract plan.smt2 - -o plan.csv\n",
      "unsat: no path exists with the formula's number of steps",
      "the solver answered unknown, timed out, crashed or printed no answer");
  auto& app = tool.app();
  std::string formula_path, output_path = "-";
  smt::SolveOptions options;
  app.add_option("formula", formula_path, "SMT-LIB formula (from an-encode); - for stdin")
      ->required();
  app.add_option("-o,--output", output_path, "Response file; - for stdout")->capture_default_str();
  app.add_option("--solver", options.solver,
                 "z3 (built-in), or a solver command such as 'z3 -in', cvc5, 'yices-smt2 {}'")
      ->capture_default_str();
  std::string portfolio;
  app.add_option("--portfolio", portfolio,
                 "Solvers to run in parallel, separated by commas, e.g. z3,cvc5: the first sat "
                 "or unsat answer wins and the others are stopped");
  app.add_option("--timeout", options.timeout,
                 "Time limit in seconds over the whole run, parsing included; 0 or inf for none")
      ->capture_default_str()
      ->check(autonav::app::TimeLimit());
  double max_formula_mb = kDefaultMaxFormulaMb;
  app.add_option("--max-formula-mb", max_formula_mb,
                 "Largest formula read, in MiB: a larger one (or /dev/zero) is refused once this "
                 "much is read")
      ->capture_default_str()
      ->check(autonav::app::Above(0));

  return tool.Run(argc, argv, [&] {
    tool.CheckPaths({{"the formula", formula_path}}, {{"-o", output_path}});
    std::string text = autonav::io::ReadAll(
        formula_path, autonav::io::MebibytesToBytes(max_formula_mb), "--max-formula-mb");
    const std::string name = autonav::io::InputName(formula_path);
    if (!smt::HasCheckSat(text)) {
      throw autonav::core::InputError(name, 0,
                                      "no (check-sat) command: nothing for a solver to "
                                      "answer (an empty or cut-off formula?)");
    }
    std::vector<std::string> solvers = {options.solver};
    if (!portfolio.empty()) {
      if (app.count("--solver")) {
        throw autonav::core::UsageError("--solver and --portfolio conflict");
      }
      solvers = smt::ParsePortfolio(portfolio);
    }
    if (smt::HasObjective(text)) {
      std::vector<std::string> omt;
      for (const std::string& s : solvers) {
        if (smt::SupportsObjectives(s)) {
          omt.push_back(s);
        } else if (solvers.size() > 1) {
          tool.Warn("leaving out '" + s + "': it has no (minimize ...) (OMT), which " + name +
                    " needs");
        }
      }
      if (omt.empty()) {
        throw autonav::core::UsageError(
            name + " asks for an optimum ((minimize ...), from an-encode --objective length), " +
            "which only z3 solves (OMT); solver '" + solvers.front() +
            "' would reject it: use --solver z3 or 'z3 -in', or encode without --objective");
      }
      solvers = omt;
    }
    smt::SolveResult result =
        portfolio.empty() ? smt::Solve(options, formula_path, text)
                          : smt::SolvePortfolio(solvers, options.timeout, formula_path, text);

    autonav::core::Stats stats;
    stats.Set("solver", result.solver);
    stats.Set("answer", std::string(smt::StatusName(result.status)));
    stats.Set("seconds", result.seconds);
    stats.Set("timeout", options.timeout);
    tool.WriteStats(stats);
    switch (result.status) {
      case smt::SolveStatus::kSat:
      case smt::SolveStatus::kUnsat:
        break;
      case smt::SolveStatus::kFormulaError:
        throw autonav::core::InputError(name, 0, result.message);
      case smt::SolveStatus::kNotFound:
        throw autonav::core::UsageError(result.message);
      case smt::SolveStatus::kUnknown:
      case smt::SolveStatus::kTimeout:
      case smt::SolveStatus::kCrash:
        throw autonav::core::SolverError(result.message);
    }
    autonav::io::OutputFile out(output_path);
    out.stream() << result.response;
    out.Commit();
    if (tool.verbose()) {
      tool.Info(result.solver + ": " + autonav::core::FormatFixed(result.seconds, 3) + " s");
    }
    if (result.status == smt::SolveStatus::kUnsat) {
      std::optional<int> steps = Steps(text, name);
      std::cerr << "an-solve: unsat: no path exists"
                << (steps ? " with " + std::to_string(*steps) + " steps" : "") << "\n";
      return ExitCode::kNegative;
    }
    tool.Info("sat (" + result.solver + ") -> " + (output_path == "-" ? "stdout" : output_path));
    return ExitCode::kSuccess;
  });
}
