// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "autonav/core/error.h"
#include "autonav/core/geometry.h"
#include "autonav/core/stats.h"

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

  // Parses argv, runs `body`, and returns the process exit status.
  int Run(int argc, char** argv, const std::function<core::ExitCode()>& body);

  // A summary line on stderr, unless --quiet.
  void Info(const std::string& line) const;
  // "an-X: warning: ..." on stderr, unless --quiet.
  void Warn(const std::string& line) const;
  // Writes `stats` as JSON to the --stats file, when one was given.
  void WriteStats(const core::Stats& stats) const;

 private:
  std::string name_;
  CLI::App app_;
  bool quiet_ = false;
  bool verbose_ = false;
  std::string stats_path_;
};

// Splits repeatable `--param KEY=VALUE` texts into pairs; a usage error names a malformed one.
std::vector<std::pair<std::string, std::string>> ParamPairs(const std::vector<std::string>& texts);

// Parses "X,Y" given to option `option`; a usage error otherwise.
core::Vec2 ParsePoint(const std::string& text, const std::string& option);

}  // namespace autonav::app
