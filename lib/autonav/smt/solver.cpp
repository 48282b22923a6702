// SPDX-License-Identifier: MIT
// The solver registry, the an-solve entry point (run a back-end, read what it printed), the time
// limit's one conversion, and the check of what the built-in z3 may run.
#include "autonav/smt/solver.h"

#include <cstring>
#include <set>
#include <sstream>

#include "autonav/core/error.h"
#include "autonav/core/format.h"

namespace autonav::smt {
namespace {

std::string FirstLine(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) return line;
  }
  return "";
}

// Why a run that printed no answer ended, for the message.
std::string NoAnswer(const std::string& who, const SolverRun& run, const std::string& what) {
  std::string m = who + " gave no answer (exit status " + std::to_string(run.exit_status) + ")";
  std::string detail = FirstLine(run.diagnostics);
  return m + ": " + (detail.empty() ? what : detail);
}

// The answers a solver printed: the lines that are a bare sat, unsat, unknown or timeout, outside
// any parenthesis (a get-value list can span lines).
std::vector<std::string> Answers(const std::string& output) {
  static const std::set<std::string> kAnswers = {"sat", "unsat", "unknown", "timeout"};
  std::vector<std::string> answers;
  std::istringstream lines(output);
  int depth = 0;
  for (std::string line; std::getline(lines, line);) {
    size_t b = line.find_first_not_of(" \t\r"), e = line.find_last_not_of(" \t\r");
    if (depth == 0 && b != std::string::npos && kAnswers.count(line.substr(b, e - b + 1)))
      answers.push_back(line.substr(b, e - b + 1));
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      if (!quoted) depth = std::max(0, depth + (c == '(') - (c == ')'));
    }
  }
  return answers;
}

// Reads SMT-LIB text command by command, skipping what z3 4.8.12's lexer skips exactly as it
// does (checked against the executable): `;` comments up to a newline, "..." strings, where ""
// is a quote, and |...| symbols, which a `|` after a backslash does not end. Parentheses count
// outside them, never below zero (z3 skips a stray `)`).
class CommandScanner {
 public:
  explicit CommandScanner(const std::string& text) : text_(text) {}

  // Moves past the next `(` at depth 0; false at the end of the text.
  bool NextCommand() {
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (c == '"' || c == '|' || c == ';') {
        Skip();
      } else {
        if (c == '\n') ++line_;
        ++at_;
        if (c == ')') depth_ = std::max(0, depth_ - 1);
        if (c == '(' && depth_++ == 0) {
          command_line_ = line_;
          return true;
        }
      }
    }
    return false;
  }

  // The next word of the command, after blanks and comments: a symbol, a keyword, or what a
  // |quoted symbol| holds (z3 takes (|include| "f") for (include "f")); "" for anything else.
  std::string Word() {
    while (at_ < text_.size() && std::strchr(" \t\r\n;", text_[at_]) && text_[at_] != '\0') {
      if (text_[at_] == ';') {
        Skip();
      } else {
        line_ += text_[at_++] == '\n';
      }
    }
    if (at_ >= text_.size() || std::strchr("()\"", text_[at_])) return "";
    const size_t from = at_ + (text_[at_] == '|');
    if (text_[at_] == '|') {
      Skip();
      return text_.substr(from, at_ - from - (text_[at_ - 1] == '|'));
    }
    while (at_ < text_.size() && !std::strchr(" \t\r\n()\";|", text_[at_])) ++at_;
    return text_.substr(from, at_ - from);
  }

  int line() const { return command_line_; }

 private:
  // Skips the string, quoted symbol or comment that starts at at_.
  void Skip() {
    const char open = text_[at_++];
    bool escaped = false;
    for (; at_ < text_.size(); ++at_) {
      const char c = text_[at_];
      if (open == ';' && c == '\n') return;  // the newline is counted by the caller
      line_ += c == '\n';
      if (open == '"' && c == '"') {
        if (at_ + 1 < text_.size() && text_[at_ + 1] == '"') {
          ++at_;
          continue;
        }
        ++at_;
        return;
      }
      if (open == '|' && c == '|' && !escaped) {
        ++at_;
        return;
      }
      escaped = c == '\\';
    }
  }

  const std::string& text_;
  size_t at_ = 0;
  int line_ = 1;
  int depth_ = 0;
  int command_line_ = 0;
};

std::string Shown(const std::string& word) {
  return word.size() <= 40 ? word : word.substr(0, 40) + "...";
}

std::string CountWord(size_t n) {
  static const char* kWords[] = {"no", "one", "two", "three", "four", "five"};
  return n < 6 ? kWords[n] : std::to_string(n);
}

}  // namespace

Clock::time_point Deadline(Clock::time_point start, double seconds) {
  // The clock counts nanoseconds in 64 bits (292 years): anything beyond 30 years is "never".
  constexpr double kNever = 1e9;
  if (!(seconds > 0) || !(seconds < kNever)) return Clock::time_point::max();
  auto span = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  if (start > Clock::time_point::max() - span) return Clock::time_point::max();
  return start + span;
}

std::unique_ptr<Solver> MakeSolver(const std::string& name, bool own_group) {
  if (name == "z3") return MakeBuiltinZ3();
  return MakeExternalSolver(name, own_group);
}

std::vector<std::string> BuiltinSolverNames() { return {"z3"}; }

const char* StatusName(SolveStatus status) {
  switch (status) {
    case SolveStatus::kSat:
      return "sat";
    case SolveStatus::kUnsat:
      return "unsat";
    case SolveStatus::kUnknown:
      return "unknown";
    case SolveStatus::kTimeout:
      return "timeout";
    case SolveStatus::kFormulaError:
      return "error";
    case SolveStatus::kCrash:
      return "crash";
    case SolveStatus::kNotFound:
      break;
  }
  return "not-found";
}

SolveResult Classify(const std::string& solver, const SolverRun& run, double timeout) {
  SolveResult r;
  r.solver = solver;
  r.seconds = run.seconds;
  r.response = run.output;
  const std::string who = "solver '" + solver + "'";
  switch (run.end) {
    case SolverRun::End::kNotFound:
      r.status = SolveStatus::kNotFound;
      r.message = who + " not found";
      return r;
    case SolverRun::End::kCannotRun:
      r.status = SolveStatus::kNotFound;
      r.message = who + " cannot be run: " + run.diagnostics;
      return r;
    case SolverRun::End::kSignaled:
      r.status = SolveStatus::kCrash;
      r.message = who + " crashed: killed by signal " + std::to_string(run.signal) + " (" +
                  strsignal(run.signal) + ")";
      return r;
    case SolverRun::End::kExited:
    case SolverRun::End::kTimedOut:
      break;
  }
  const std::vector<std::string> answers = Answers(run.output);
  io::SmtResponse response;
  std::string unreadable;
  try {
    response = io::ParseSmtResponse(run.output, "output");
  } catch (const core::InputError& e) {
    unreadable = e.what();
  }
  if (unreadable.empty() && response.answer == io::SmtAnswer::kError) {
    r.status = SolveStatus::kFormulaError;
    r.message = solver + ": " + response.error;
    return r;
  }
  if (run.end == SolverRun::End::kTimedOut) {
    // What it printed before the limit is not an answer: a `sat` may still lack its values.
    const std::string limit = core::FormatFixed(timeout, 3) + " s";
    r.status = SolveStatus::kTimeout;
    r.message = answers.empty()
                    ? who + " timed out after " + limit
                    : who + " was cut off at the time limit (" + limit + ") after it printed '" +
                          answers.back() + "': no whole answer";
    return r;
  }
  if (answers.size() > 1) {
    std::string list;
    for (const std::string& a : answers) list += (list.empty() ? "" : ", ") + a;
    r.status = SolveStatus::kFormulaError;
    r.message = who + " printed " + CountWord(answers.size()) + " answers (" + list +
                "): the formula must have one check-sat";
    return r;
  }
  if (!unreadable.empty()) {
    r.status = SolveStatus::kCrash;
    r.message = NoAnswer(who, run, unreadable);
    return r;
  }
  switch (response.answer) {
    case io::SmtAnswer::kSat:
      r.status = SolveStatus::kSat;
      break;
    case io::SmtAnswer::kUnsat:
      r.status = SolveStatus::kUnsat;
      break;
    case io::SmtAnswer::kError:  // handled above
    case io::SmtAnswer::kUnknown:
      r.status = response.reason == "timeout" ? SolveStatus::kTimeout : SolveStatus::kUnknown;
      r.message = response.reason == "timeout" ? who + " stopped at its own time limit ('timeout')"
                                               : who + " answered unknown";
      break;
  }
  return r;
}

void CheckBuiltinFormula(const std::string& text, const std::string& source) {
  // An allowlist: whatever z3 adds later is refused until someone looks at it.
  static const std::set<std::string> kCommands = {
      "assert", "check-sat", "check-sat-assuming", "declare-const", "declare-datatype",
      "declare-datatypes", "declare-fun", "declare-sort", "define-fun", "define-fun-rec",
      "define-funs-rec", "define-sort", "echo", "exit", "get-assertions", "get-assignment",
      "get-info", "get-model", "get-option", "get-proof", "get-unsat-assumptions", "get-unsat-core",
      "get-value", "pop", "push", "reset", "reset-assertions", "set-info", "set-logic",
      "set-option",
      // z3's optimisation (an-encode --objective length)
      "minimize", "maximize", "assert-soft", "get-objectives"};
  static const std::set<std::string> kOptions = {":global-declarations",
                                                 ":interactive-mode",
                                                 ":print-success",
                                                 ":produce-assertions",
                                                 ":produce-assignments",
                                                 ":produce-models",
                                                 ":produce-proofs",
                                                 ":produce-unsat-assumptions",
                                                 ":produce-unsat-cores",
                                                 ":random-seed",
                                                 ":reproducible-resource-limit",
                                                 ":verbosity"};
  const std::string external = "; an external solver (--solver 'z3 -in') runs it as it is";
  CommandScanner scan(text);
  while (scan.NextCommand()) {
    const std::string name = scan.Word();
    if (name.empty()) continue;  // not a command at all: z3 reports it
    if (!kCommands.count(name)) {
      throw core::InputError(source, scan.line(),
                             "(" + Shown(name) +
                                 " ...) is refused: the built-in z3 runs the SMT-LIB 2.6 commands "
                                 "and z3's optimisation only, none that reads or writes a file" +
                                 external);
    }
    if (name != "set-option") continue;
    const std::string option = scan.Word();
    if (!kOptions.count(option)) {
      throw core::InputError(source, scan.line(),
                             "(set-option " + Shown(option) +
                                 " ...) is refused: the built-in z3 takes the standard SMT-LIB "
                                 "options only, and not the output channels (a file to write)" +
                                 external);
    }
  }
}

SolveResult Solve(const SolveOptions& options, const std::string& path, const std::string& text) {
  std::unique_ptr<Solver> solver = MakeSolver(options.solver, options.own_group);
  SolverRun run = solver->Run(path, text, options.timeout);
  return Classify(solver->name(), run, options.timeout);
}

}  // namespace autonav::smt
