// SPDX-License-Identifier: MIT
#include "autonav/io/bench_results.h"

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>
#include <utility>

#include "autonav/core/error.h"
#include "autonav/core/format.h"
#include "autonav/io/csv.h"
#include "autonav/io/files.h"

namespace autonav::io {
namespace {

constexpr int kColumns = 16;

std::string Optional(const std::optional<double>& v, int decimals = 6) {
  return v ? core::FormatFixed(*v, decimals) : std::string();
}

std::string Optional(const std::optional<long long>& v) {
  return v ? std::to_string(*v) : std::string();
}

// Field parsing for one line, every error naming the column.
class RowParser {
 public:
  RowParser(const std::vector<std::string>& fields, const std::string& source, int line)
      : f_(fields), source_(source), line_(line) {}

  [[noreturn]] void Fail(const std::string& what) const {
    throw core::InputError(source_, line_, what);
  }
  // The field as a number in [min, max]: every column but the coordinates is >= 0.
  double Number(int k, double min = -HUGE_VAL, double max = HUGE_VAL) const {
    double v;
    if (!core::ParseDouble(f_[k], &v)) Fail(Name(k) + ": expected a number, got '" + f_[k] + "'");
    if (v < min || v > max) {
      Fail(Name(k) + ": expected a number from " + core::FormatFixed(min) +
           (max < HUGE_VAL ? " to " + core::FormatFixed(max) : " up") + ", got '" + f_[k] + "'");
    }
    return v;
  }
  std::optional<double> MaybeNumber(int k) const {
    return f_[k].empty() ? std::nullopt : std::optional<double>(Number(k, 0));
  }
  long long Integer(int k, double min, double max = HUGE_VAL) const {
    double v = Number(k, min, max);
    if (v != std::floor(v) || v > 9e15)
      Fail(Name(k) + ": expected a whole number, got '" + f_[k] + "'");
    return static_cast<long long>(v);
  }
  std::optional<long long> MaybeInteger(int k) const {
    return f_[k].empty() ? std::nullopt : std::optional<long long>(Integer(k, 0));
  }

 private:
  static std::string Name(int k) { return SplitCsvLine(ResultHeader())[k]; }
  const std::vector<std::string>& f_;
  const std::string& source_;
  int line_;
};

ResultRow ParseRow(const std::vector<std::string>& f, const std::string& source, int line) {
  RowParser p(f, source, line);
  if (f.size() != kColumns) {
    p.Fail("expected " + std::to_string(kColumns) + " fields (" + ResultHeader() + "), got " +
           std::to_string(f.size()));
  }
  ResultRow r;
  r.map = f[0];
  r.query = f[1];
  r.planner = f[2];
  r.repeat = static_cast<int>(p.Integer(3, 1, 1e9));
  r.start = {p.Number(4), p.Number(5)};
  r.goal = {p.Number(6), p.Number(7)};
  r.status = f[8];
  const auto& statuses = RowStatuses();
  if (std::find(statuses.begin(), statuses.end(), r.status) == statuses.end()) {
    p.Fail("status: expected ok, no-path, invalid, timeout or error, got '" + r.status + "'");
  }
  r.length = p.MaybeNumber(9);
  r.optimum = p.MaybeNumber(10);
  r.ratio = p.MaybeNumber(11);
  r.seconds = p.MaybeNumber(12);
  r.setup_seconds = p.MaybeNumber(13);
  r.expanded = p.MaybeInteger(14);
  r.peak_rss_kb = p.MaybeInteger(15);
  if (r.map.empty() || r.query.empty() || r.planner.empty()) p.Fail("empty map, query or planner");
  return r;
}

}  // namespace

const std::vector<std::string>& RowStatuses() {
  static const std::vector<std::string> statuses = {"ok", "no-path", "invalid", "timeout", "error"};
  return statuses;
}

const std::string& ResultHeader() {
  static const std::string header =
      "map,query,planner,repeat,start_x,start_y,goal_x,goal_y,status,length,optimum,ratio,"
      "seconds,setup_seconds,expanded,peak_rss_kb";
  return header;
}

std::string FormatResultRow(const ResultRow& r) {
  return r.map + "," + r.query + "," + r.planner + "," + std::to_string(r.repeat) + "," +
         core::FormatFixed(r.start.x) + "," + core::FormatFixed(r.start.y) + "," +
         core::FormatFixed(r.goal.x) + "," + core::FormatFixed(r.goal.y) + "," + r.status + "," +
         Optional(r.length) + "," + Optional(r.optimum) + "," + Optional(r.ratio) + "," +
         Optional(r.seconds, 9) + "," + Optional(r.setup_seconds, 9) + "," + Optional(r.expanded) +
         "," + Optional(r.peak_rss_kb);
}

void CheckCsvField(const std::string& what, const std::string& text) {
  bool bad = text.empty() || text.find_first_of(",\"\n\r") != std::string::npos ||
             text.front() == ' ' || text.front() == '\t' || text.front() == '#' ||
             text.back() == ' ' || text.back() == '\t';
  if (bad) {
    throw core::UsageError(what + " '" + text +
                           "' cannot be a field of the results CSV (empty, or a comma, quote, "
                           "line break, surrounding blank or a leading #)");
  }
}

std::vector<ResultRow> ReadResults(std::istream& in, const std::string& source) {
  std::vector<ResultRow> rows;
  std::string line;
  for (int n = 1; ReadLine(in, &line, source, n); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    size_t b = line.find_first_not_of(" \t");
    if (b == std::string::npos || line[b] == '#' || line == ResultHeader()) continue;
    rows.push_back(ParseRow(SplitCsvLine(line), source, n));
  }
  return rows;
}

std::vector<ResultRow> ReadResultFiles(const std::vector<std::string>& paths) {
  std::vector<ResultRow> rows;
  for (const std::string& p : paths) {
    InputFile in(p);
    for (ResultRow& r : ReadResults(in.stream(), p)) rows.push_back(std::move(r));
  }
  return rows;
}

void WriteResults(std::ostream& out, const std::vector<ResultRow>& rows) {
  out << ResultHeader() << "\n";
  for (const ResultRow& r : rows) out << FormatResultRow(r) << "\n";
}

}  // namespace autonav::io
