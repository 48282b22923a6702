// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "autonav/io/bench_results.h"

namespace autonav::bench {

// One line of `an-bench summary`: one planner on one map. The repeats of a query count as one
// query: solved when every repeat is ok, its time the median of theirs. Times, ratios and
// expansions are over the solved queries.
struct SummaryLine {
  std::string map;
  std::string planner;
  int solved = 0;
  int queries = 0;
  std::optional<double> median_seconds;
  std::optional<double> median_setup_seconds;
  std::optional<double> median_ratio;  // length / reference
  std::optional<double> max_ratio;
  std::optional<double> median_expanded;
  std::optional<long long> max_peak_rss_kb;
};

// Summarises rows per (map, planner), sorted by map then planner. The ratio's reference is
// "optimum" (the optimum column: MovingAI's published lengths) or a planner's name (its length
// on the same map and query, e.g. visgraph's exact Euclidean optimum); a query without a
// reference length has no ratio. An unknown planner name is a core::UsageError.
std::vector<SummaryLine> Summarize(const std::vector<io::ResultRow>& rows,
                                   const std::string& reference = "optimum");

// A Markdown table: map | planner | solved | median ms | median setup ms | median ratio |
// max ratio | median expanded | peak RSS kB; "-" where a value is unknown.
void WriteSummary(std::ostream& out, const std::vector<SummaryLine>& lines,
                  const std::string& reference = "optimum");

// The median (the mean of the middle two for an even count); nullopt when `values` is empty.
std::optional<double> Median(std::vector<double> values);

}  // namespace autonav::bench
