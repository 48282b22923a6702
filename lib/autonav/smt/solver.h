// SPDX-License-Identifier: MIT
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "autonav/io/smt_response.h"

namespace autonav::smt {

using Clock = std::chrono::steady_clock;

// The moment `seconds` after `start`, saturating: no limit (0, a negative value, infinity or NaN)
// and a limit beyond the clock's range (1e19 s) are Clock::time_point::max(), "never". Every
// time limit of the solver layer goes through here, so that no sum can overflow.
Clock::time_point Deadline(Clock::time_point start, double seconds);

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
// on stdout. Implementations: the built-in z3 (its C API, in a child process) and any external
// command.
class Solver {
 public:
  virtual ~Solver() = default;
  // For messages and --stats: "z3" for the built-in, the command line otherwise.
  virtual std::string name() const = 0;
  // `path` names the formula ("-" when it came from stdin) and `text` is its content;
  // `timeout` in seconds, <= 0 or infinite for none (Deadline).
  virtual SolverRun Run(const std::string& path, const std::string& text, double timeout) = 0;
};

// The built-in z3: Z3_eval_smtlib2_string on the formula text gives exactly the text that a
// `z3 file.smt2` process prints. It runs in a forked child (smt::Worker) that its parent kills at
// the time limit: Z3_interrupt is lost when it comes before check-sat starts (while z3 parses),
// and z3's own `timeout` parameter can deadlock in 4.8.12 (`z3 -t:2000` on a hard QF_NIA query
// hangs for good). The child may open no file (a seccomp filter), and the formula is checked
// first (CheckBuiltinFormula): Run throws core::InputError for a refused one.
std::unique_ptr<Solver> MakeBuiltinZ3();

// The built-in z3 kept open over several queries of one formula: `prefix` (declarations and
// assertions, no check-sat) is read by the first Run, and every Run evaluates its `commands`
// (e.g. "(check-sat-assuming (within_7))" and a get-value) in the same context, which keeps what
// z3 learnt from the earlier queries. Prints exactly what a z3 process reading prefix and all the
// commands so far would print for these commands. The context lives in a child process, killed
// at a run's time limit (parsing the prefix included); the Run after a run that timed out or
// crashed starts a new context from the prefix.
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

// Refuses what the built-in z3 must not run, since it runs with the user's rights: z3 honours
// (set-option :regular-output-channel "/any/file") and :diagnostic-output-channel, (include
// "file"), (get-proof-graph) and parameters such as :sat.drat.file or :trace, which read or write
// files. Allowed: the commands of SMT-LIB 2.6 and z3's optimisation commands (minimize, maximize,
// assert-soft, get-objectives); in set-option, the standard options but the two output channels.
// Throws core::InputError naming `source` and the line of the first refused command. An external
// solver gets the formula as it is: running it is running that program by hand.
void CheckBuiltinFormula(const std::string& text, const std::string& source);

// Any command that reads an SMT-LIB file. The command is split into words on blanks ('...'
// and "..." group words, nothing is expanded, no shell runs). A `{}` word is replaced by the
// formula's path; otherwise the path is appended as the last argument, unless the command
// has the word `-in` (z3 reading stdin). stdin is the formula file in any case. The program
// dies with this process (PR_SET_PDEATHSIG) and is registered with core::RegisterChild. With
// `own_group` it runs in a process group of its own, and the whole group is killed when it ends
// (what it left running) or at the time limit (SIGTERM, SIGKILL 0.1 s later). Without, it stays
// in this process's group and only the program is killed: for a portfolio member, whose parent
// kills the member's group.
std::unique_ptr<Solver> MakeExternalSolver(const std::string& command, bool own_group = true);

// The registry: "z3" is the built-in z3; every other name is run as an external command
// ("z3 -in", "cvc5", "cvc5 --tlimit-per=5000", "yices-smt2 {}", ...).
std::unique_ptr<Solver> MakeSolver(const std::string& name, bool own_group = true);
// The names with a built-in back-end, for --help.
std::vector<std::string> BuiltinSolverNames();

// The words of an external command, as MakeExternalSolver splits them; throws
// core::UsageError on an unterminated quote or an empty command.
std::vector<std::string> SplitCommand(const std::string& command);

// The formula as a file an external solver can open: `path` itself, or for "-" (stdin) a copy
// in $TMPDIR (autonav-formula.XXXXXX.smt2), registered with core::RegisterTemp so that an
// interrupted run removes it, and removed with this object.
class FormulaFile {
 public:
  FormulaFile(const std::string& path, const std::string& text);
  ~FormulaFile();
  FormulaFile(const FormulaFile&) = delete;
  FormulaFile& operator=(const FormulaFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  bool copy_ = false;
  int slot_ = -1;
};

// Options of an-solve, the one entry point below.
struct SolveOptions {
  std::string solver = "z3";
  double timeout = 0;     // seconds; 0 or infinite = no limit
  bool own_group = true;  // MakeExternalSolver's; false in a portfolio member
};

enum class SolveStatus {
  kSat,           // a model: the response holds the values
  kUnsat,         // no model exists
  kUnknown,       // the solver gave up
  kTimeout,       // stopped at the time limit without an answer
  kFormulaError,  // the solver printed (error ...), or answered twice: the formula is at fault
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
// Only a bad --solver command line (core::UsageError) and a formula the built-in z3 refuses
// (core::InputError, CheckBuiltinFormula) throw; everything a solver does is a status.
SolveResult Solve(const SolveOptions& options, const std::string& path, const std::string& text);

// Classifies one finished run of `solver` under `timeout` (exposed for tests). A run stopped at
// the time limit is never an answer, whatever it printed before (a `sat` without its values).
SolveResult Classify(const std::string& solver, const SolverRun& run, double timeout);

}  // namespace autonav::smt
