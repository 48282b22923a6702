// SPDX-License-Identifier: MIT
#pragma once

#include <stdexcept>
#include <string>

namespace autonav::core {

// Process exit status, the one table every tool uses (DESIGN.md).
enum class ExitCode : int {
  kSuccess = 0,   // the tool did its job and the answer is positive
  kNegative = 1,  // a valid negative answer: no path, plan collides, unsat
  kBadInput = 2,  // bad usage or bad input (files, values, missing programs)
  kNoAnswer = 3,  // solver unknown, timeout, crash or resource limit
};

// Base of every error the library throws. `what()` is the full message without the tool prefix.
class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

// Bad input data: names the file and, when known (> 0), the line.
class InputError : public Error {
 public:
  InputError(const std::string& file, int line, const std::string& what)
      : Error(ExitCode::kBadInput, Format(file, line, what)) {}

  static std::string Format(const std::string& file, int line, const std::string& what) {
    std::string where = file.empty() ? std::string("<input>") : file;
    if (line > 0) where += ":" + std::to_string(line);
    return where + ": " + what;
  }
};

// Bad command-line usage or parameter values.
class UsageError : public Error {
 public:
  explicit UsageError(const std::string& what) : Error(ExitCode::kBadInput, what) {}
};

// A file that cannot be opened, read or written.
class IoError : public Error {
 public:
  IoError(const std::string& file, const std::string& what)
      : Error(ExitCode::kBadInput, InputError::Format(file, 0, what)) {}
};

// A solver that gave no usable answer (unknown, timeout, crash).
class SolverError : public Error {
 public:
  explicit SolverError(const std::string& what) : Error(ExitCode::kNoAnswer, what) {}
};

}  // namespace autonav::core
