// SPDX-License-Identifier: MIT
#include "autonav/bench/summary.h"

#include <algorithm>
#include <map>
#include <ostream>
#include <set>
#include <tuple>
#include <utility>

#include "autonav/core/error.h"
#include "autonav/core/format.h"

namespace autonav::bench {
namespace {

using Key = std::pair<std::string, std::string>;  // (map, query) or (map, planner)

// One query of one planner: its repeats taken together.
struct QueryResult {
  bool solved = true;
  std::optional<double> seconds, setup_seconds, length, expanded, optimum;
};

QueryResult Combine(const std::vector<const io::ResultRow*>& rows) {
  QueryResult q;
  std::vector<double> seconds, setup, length, expanded;
  for (const io::ResultRow* r : rows) {
    q.solved = q.solved && r->status == "ok";
    if (r->seconds) seconds.push_back(*r->seconds);
    if (r->setup_seconds) setup.push_back(*r->setup_seconds);
    if (r->length) length.push_back(*r->length);
    if (r->expanded) expanded.push_back(static_cast<double>(*r->expanded));
    if (r->optimum) q.optimum = r->optimum;
  }
  q.seconds = Median(seconds);
  q.setup_seconds = Median(setup);
  q.length = Median(length);
  q.expanded = Median(expanded);
  return q;
}

std::optional<double> Ratio(double length, std::optional<double> reference) {
  if (!reference) return std::nullopt;
  if (*reference > 0) return length / *reference;
  if (*reference == 0 && length == 0) return 1.0;
  return std::nullopt;
}

// The reference planner's length per (map, query).
std::map<Key, double> ReferenceLengths(
    const std::map<std::tuple<std::string, std::string, std::string>,
                   std::vector<const io::ResultRow*>>& groups,
    const std::string& reference) {
  std::map<Key, double> lengths;
  std::set<std::string> planners;
  for (const auto& [key, rows] : groups) {
    const auto& [map, planner, query] = key;
    planners.insert(planner);
    if (planner != reference) continue;
    QueryResult q = Combine(rows);
    if (q.solved && q.length) lengths[{map, query}] = *q.length;
  }
  if (!planners.count(reference)) {
    std::string names;
    for (const std::string& p : planners) names += (names.empty() ? "" : ", ") + p;
    throw core::UsageError("--reference " + reference +
                           ": no rows of that planner (the rows have " +
                           (names.empty() ? "none" : names) + "; or use optimum)");
  }
  return lengths;
}

std::string Cell(const std::optional<double>& v, double scale, int decimals) {
  return v ? core::FormatFixed(*v * scale, decimals) : "-";
}

}  // namespace

std::optional<double> Median(std::vector<double> v) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<SummaryLine> Summarize(const std::vector<io::ResultRow>& rows,
                                   const std::string& reference) {
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<const io::ResultRow*>>
      groups;  // (map, planner, query) -> its repeats
  std::map<Key, long long> peak_rss;
  for (const io::ResultRow& r : rows) {
    groups[{r.map, r.planner, r.query}].push_back(&r);
    if (r.peak_rss_kb) {
      long long& m = peak_rss[{r.map, r.planner}];
      m = std::max(m, *r.peak_rss_kb);
    }
  }
  std::map<Key, double> ref_lengths;
  if (reference != "optimum") ref_lengths = ReferenceLengths(groups, reference);

  struct Values {
    int solved = 0, queries = 0;
    std::vector<double> seconds, setup, ratio, expanded;
  };
  std::map<Key, Values> per_planner;
  for (const auto& [key, group] : groups) {
    const auto& [map, planner, query] = key;
    QueryResult q = Combine(group);
    Values& v = per_planner[{map, planner}];
    ++v.queries;
    if (!q.solved) continue;
    ++v.solved;
    if (q.seconds) v.seconds.push_back(*q.seconds);
    if (q.setup_seconds) v.setup.push_back(*q.setup_seconds);
    if (q.expanded) v.expanded.push_back(*q.expanded);
    std::optional<double> ref = q.optimum;
    if (reference != "optimum") {
      auto it = ref_lengths.find({map, query});
      ref = it == ref_lengths.end() ? std::nullopt : std::optional<double>(it->second);
    }
    if (q.length) {
      if (auto r = Ratio(*q.length, ref)) v.ratio.push_back(*r);
    }
  }
  std::vector<SummaryLine> lines;
  for (const auto& [key, v] : per_planner) {
    SummaryLine l;
    l.map = key.first;
    l.planner = key.second;
    l.solved = v.solved;
    l.queries = v.queries;
    l.median_seconds = Median(v.seconds);
    l.median_setup_seconds = Median(v.setup);
    l.median_ratio = Median(v.ratio);
    if (!v.ratio.empty()) l.max_ratio = *std::max_element(v.ratio.begin(), v.ratio.end());
    l.median_expanded = Median(v.expanded);
    if (auto it = peak_rss.find(key); it != peak_rss.end()) l.max_peak_rss_kb = it->second;
    lines.push_back(l);
  }
  return lines;
}

void WriteSummary(std::ostream& out, const std::vector<SummaryLine>& lines,
                  const std::string& reference) {
  out << "| map | planner | solved | median ms | median setup ms | median / " << reference
      << " | max / " << reference << " | median expanded | peak RSS kB |\n";
  out << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const SummaryLine& l : lines) {
    out << "| " << l.map << " | " << l.planner << " | " << l.solved << "/" << l.queries << " | "
        << Cell(l.median_seconds, 1e3, 3) << " | " << Cell(l.median_setup_seconds, 1e3, 3) << " | "
        << Cell(l.median_ratio, 1, 4) << " | " << Cell(l.max_ratio, 1, 4) << " | "
        << Cell(l.median_expanded, 1, 1) << " | "
        << (l.max_peak_rss_kb ? std::to_string(*l.max_peak_rss_kb) : "-") << " |\n";
  }
}

}  // namespace autonav::bench
