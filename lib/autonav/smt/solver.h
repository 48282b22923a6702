// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "autonav/io/smt_response.h"

namespace autonav::smt {

// How one solver run ended, and everything it printed, before the output is read as an answer.
struct SolverRun {
  enum class End { kExited, kSignaled, kTimedOut, kNotFound, kCannotRun };
  End end = End::kExited;
  int exit_status = 0;      // kExited
  int signal = 0;           // kSignaled
  std::string output;       // stdout: the response text
  std::string diagnostics;  // stderr, or why the program could not be started
  double seconds = 0;       // wall-clock time of the run
};

// A solver back-end: runs one SMT-LIB formula and returns what a solver process would print
// on stdout. Implementations: the built-in z3 (its C API, in this process) and any external
// command.
class Solver {
 public:
  virtual ~Solver() = default;
  // For messages and --stats: "z3" for the built-in, the command line otherwise.
  virtual std::string name() const = 0;
  // `path` names the formula ("-" when it came from stdin) and `text` is its content;
  // `timeout` in seconds, <= 0 for none.
  virtual SolverRun Run(const std::string& path, const std::string& text, double timeout) = 0;
};

// The built-in z3: Z3_eval_smtlib2_string on the formula text gives exactly the text that a
// `z3 file.smt2` process prints. The timeout interrupts z3 from a watchdog thread
// (Z3_interrupt); z3's own `timeout` parameter is not used, because in z3 4.8.12 its timer
// can deadlock (seen here: `z3 -t:2000` on a hard QF_NIA query hangs for good).
std::unique_ptr<Solver> MakeBuiltinZ3();

// The built-in z3 kept open over several queries of one formula: `prefix` (declarations and
// assertions, no check-sat) is read by the first Run, and every Run evaluates its `commands`
// (e.g. "(check-sat-assuming (within_7))" and a get-value) in the same context, which keeps what
// z3 learnt from the earlier queries. Prints exactly what a z3 process reading prefix and all the
// commands so far would print for these commands. After a run that timed out the context may be
// unusable: start a new session.
class Z3Session {
 public:
  explicit Z3Session(std::string prefix);
  ~Z3Session();
  Z3Session(const Z3Session&) = delete;
  Z3Session& operator=(const Z3Session&) = delete;
  SolverRun Run(const std::string& commands, double timeout);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Any command that reads an SMT-LIB file. The command is split into words on blanks ('...'
// and "..." group words, nothing is expanded, no shell runs). A `{}` word is replaced by the
// formula's path; otherwise the path is appended as the last argument, unless the command
// has the word `-in` (z3 reading stdin). stdin is the formula file in any case. The program
// runs in its own process group; on timeout the group gets SIGTERM, then SIGKILL after 1 s.
std::unique_ptr<Solver> MakeExternalSolver(const std::string& command);

// The registry: "z3" is the built-in z3; every other name is run as an external command
// ("z3 -in", "cvc5", "cvc5 --tlimit-per=5000", "yices-smt2 {}", ...).
std::unique_ptr<Solver> MakeSolver(const std::string& name);
// The names with a built-in back-end, for --help.
std::vector<std::string> BuiltinSolverNames();

// The words of an external command, as MakeExternalSolver splits them; throws
// core::UsageError on an unterminated quote or an empty command.
std::vector<std::string> SplitCommand(const std::string& command);

// Options of an-solve, the one entry point below.
struct SolveOptions {
  std::string solver = "z3";
  double timeout = 0;  // seconds; 0 = no limit
};

enum class SolveStatus {
  kSat,           // a model: the response holds the values
  kUnsat,         // no model exists
  kUnknown,       // the solver gave up
  kTimeout,       // stopped at the time limit without an answer
  kFormulaError,  // the solver printed (error ...): the formula is at fault
  kCrash,         // killed by a signal, or exited without a readable answer
  kNotFound,      // the solver program does not exist or cannot be run
};

// "sat", "unsat", "unknown", "timeout", "error", "crash", "not-found".
const char* StatusName(SolveStatus status);

struct SolveResult {
  SolveStatus status = SolveStatus::kUnknown;
  std::string response;  // the solver's output; the response file for kSat and kUnsat
  std::string message;   // for the failures: what happened, one line
  std::string solver;    // the back-end's name
  double seconds = 0;
};

// Runs the formula (`text`, read from `path`) on the chosen solver and classifies its answer.
// Only a bad --solver command line throws (core::UsageError); everything a solver does is a
// status.
SolveResult Solve(const SolveOptions& options, const std::string& path, const std::string& text);

// Classifies one finished run of `solver` under `timeout` (exposed for tests).
SolveResult Classify(const std::string& solver, const SolverRun& run, double timeout);

}  // namespace autonav::smt
