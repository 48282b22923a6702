// SPDX-License-Identifier: MIT
#include "autonav/bench/job.h"

#include <string_view>

#include "autonav/core/format.h"

namespace autonav::bench {
namespace {

std::string Point(core::Vec2 p) { return core::FormatFixed(p.x) + "," + core::FormatFixed(p.y); }

bool Plain(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         std::string_view("_./:=,+@%-").find(c) != std::string_view::npos;
}

}  // namespace

std::string ShellQuote(const std::string& text) {
  bool plain = !text.empty();
  for (char c : text) plain = plain && Plain(c);
  if (plain) return text;
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

std::vector<std::string> JobArguments(const Job& job) {
  std::vector<std::string> args = {"--map=" + job.map, "--query=" + job.query, "--algo=" + job.algo,
                                   "--start=" + Point(job.start), "--goal=" + Point(job.goal)};
  if (job.optimum) args.push_back("--optimum=" + core::FormatFixed(*job.optimum));
  if (job.inflate != 0) args.push_back("--inflate=" + core::FormatFixed(job.inflate));
  if (job.max_step != 0) args.push_back("--max-step=" + core::FormatFixed(job.max_step));
  if (job.repeat != 1) args.push_back("--repeat=" + std::to_string(job.repeat));
  for (const auto& [key, value] : job.params) args.push_back("--param=" + key + "=" + value);
  if (job.max_cells != io::kDefaultMaxCells) {
    args.push_back("--max-cells=" + std::to_string(job.max_cells));
  }
  if (job.no_time) args.push_back("--no-time");
  return args;
}

std::string JobLine(const Job& job, const std::string& exe) {
  std::string line = ShellQuote(exe) + " run";
  for (const std::string& a : JobArguments(job)) line += " " + ShellQuote(a);
  return line;
}

}  // namespace autonav::bench
