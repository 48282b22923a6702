// SPDX-License-Identifier: MIT
#include "autonav/bench/row_stats.h"

#include <utility>

namespace autonav::bench {

void AddRowStats(const io::ResultRow& r, core::Stats* stats) {
  stats->Set("map", r.map);
  stats->Set("query", r.query);
  stats->Set("planner", r.planner);
  stats->Set("repeat", static_cast<long long>(r.repeat));
  stats->Set("status", r.status);
  for (auto [key, value] : {std::pair{"length", &r.length}, std::pair{"optimum", &r.optimum},
                            std::pair{"ratio", &r.ratio}, std::pair{"seconds", &r.seconds},
                            std::pair{"setup_seconds", &r.setup_seconds}}) {
    if (*value) stats->Set(key, **value);
  }
  if (r.expanded) stats->Set("expanded", *r.expanded);
  if (r.peak_rss_kb) stats->Set("peak_rss_kb", *r.peak_rss_kb);
}

}  // namespace autonav::bench
