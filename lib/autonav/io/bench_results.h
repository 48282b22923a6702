// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "autonav/core/geometry.h"

namespace autonav::io {

// One an-bench job's result, one row of the results CSV (docs/bench.md):
// map,query,planner,repeat,start_x,start_y,goal_x,goal_y,status,length,optimum,ratio,seconds,
// setup_seconds,expanded,peak_rss_kb. Status is ok, no-path, invalid (the planner refused the
// start or goal), timeout (the solver gave no answer in time) or error. Empty fields are
// unknown: no length without a path, no optimum outside MovingAI scenarios, no times with
// --no-time, no expansions from smt.
struct ResultRow {
  std::string map;
  std::string query;
  std::string planner;
  int repeat = 1;
  core::Vec2 start;
  core::Vec2 goal;
  std::string status;
  std::optional<double> length;         // metres
  std::optional<double> optimum;        // metres
  std::optional<double> ratio;          // length / optimum
  std::optional<double> seconds;        // the search
  std::optional<double> setup_seconds;  // building what it searches (grid, rectangles)
  std::optional<long long> expanded;
  std::optional<long long> peak_rss_kb;  // of the job's process
};

// The statuses a row may have, in order: ok, no-path, invalid, timeout, error.
const std::vector<std::string>& RowStatuses();

// The header line (no newline). Rows never carry it: `an-bench header`, merge and summary do.
const std::string& ResultHeader();

// The row as one CSV line without a newline: numbers as core::FormatFixed, 6 decimals (times 9:
// nanoseconds).
std::string FormatResultRow(const ResultRow& row);

// Throws core::UsageError when `text` cannot be a field of the CSV: a comma, a quote, a line
// break, surrounding blanks, a leading '#', or empty. `what` names it ("map path").
void CheckCsvField(const std::string& what, const std::string& text);

// Reads result rows: header lines anywhere (so concatenated merged files read), blank lines and
// '#' comments are skipped. A malformed row is a core::InputError naming the source and line.
std::vector<ResultRow> ReadResults(std::istream& in, const std::string& source);
std::vector<ResultRow> ReadResultFiles(const std::vector<std::string>& paths);

// The header, then every row.
void WriteResults(std::ostream& out, const std::vector<ResultRow>& rows);

}  // namespace autonav::io
