// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "autonav/core/error.h"
#include "autonav/core/geometry.h"
#include "autonav/core/stats.h"
#include "autonav/io/files.h"
#include "autonav/io/grid_limit.h"

namespace autonav::app {

// What every an-* executable shares: the CLI11 app with -q/-v/--stats/--version, the help
// footer with examples and the exit-status table, and the one place that turns errors into
// `an-X: error: ...` and an exit code.
class Tool {
 public:
  // `exit1` and `exit3` say what exit status 1 and 3 mean for this tool ("" when unused).
  Tool(std::string name, std::string description, std::string examples, std::string exit1 = "",
       std::string exit3 = "");

  CLI::App& app() { return app_; }
  const std::string& name() const { return name_; }
  bool quiet() const { return quiet_; }
  bool verbose() const { return verbose_; }

  // Registers --max-cells on `app` (the tool's own by default; a subcommand that reads maps):
  // the largest map, in cells, that the tool reads. A map whose header promises more is
  // refused before anything is allocated. Pass max_cells() to io::ReadMap.
  void AddMapLimit(CLI::App* app = nullptr);
  long long max_cells() const { return max_cells_; }

  // Parses argv, runs `body`, and returns the process exit status.
  int Run(int argc, char** argv, const std::function<core::ExitCode()>& body);

  // Refuses, before any work, outputs that are one file or that overwrite an input
  // (io::CheckDistinctPaths); --stats is added to `outputs`.
  void CheckPaths(const std::vector<io::NamedPath>& inputs,
                  std::vector<io::NamedPath> outputs) const;

  // A summary line on stderr, unless --quiet.
  void Info(const std::string& line) const;
  // "an-X: warning: ..." on stderr, unless --quiet.
  void Warn(const std::string& line) const;
  // Writes `stats` as JSON to the --stats file, when one was given (the last call wins). Run()
  // opens the file before the body, so that a path that cannot be written fails first, and
  // commits it when the run ends with status 0, 1 or 3 (an answer, or none from the solver):
  // after bad input or usage (2) no statistics are left behind, as no other output is.
  void WriteStats(const core::Stats& stats) const;

 private:
  void CommitStats();

  std::string name_;
  CLI::App app_;
  bool quiet_ = false;
  bool verbose_ = false;
  std::string stats_path_;
  std::optional<io::OutputFile> stats_out_;
  mutable std::string stats_json_;  // WriteStats is a report on a const Tool
  mutable bool stats_written_ = false;
  long long max_cells_ = io::kDefaultMaxCells;
};

// `message` as one printable line: control characters (a CR or NUL quoted from a bad file) and
// bytes that are not UTF-8 (from a binary one) become C escapes such as \r, \x0f and \x89, and
// a message longer than 1000 characters is cut.
std::string OneLine(const std::string& message);

// Splits repeatable `--param KEY=VALUE` texts into pairs; a usage error names a malformed one.
std::vector<std::pair<std::string, std::string>> ParamPairs(const std::vector<std::string>& texts);

// Parses "X,Y" given to option `option`; a usage error otherwise.
core::Vec2 ParsePoint(const std::string& text, const std::string& option);

}  // namespace autonav::app
