// SPDX-License-Identifier: MIT
#include "autonav/core/time_match.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <tuple>

namespace autonav::core {
namespace {
// Slack on max_dt so that times written in decimal compare as the user reads them.
constexpr double kTimeSlack = 1e-9;
}  // namespace

std::vector<int> MatchTimes(const std::vector<double>& times, const std::vector<TimedPose>& poses,
                            double max_dt) {
  // The poses are searched through an index sorted by time; equal times keep their order.
  std::vector<int> order(poses.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return poses[a].t < poses[b].t; });
  const double window = max_dt + kTimeSlack;
  std::vector<int> matches;
  matches.reserve(times.size());
  int expected = 0;  // the index after the previous match
  for (const double t : times) {
    auto it = std::lower_bound(order.begin(), order.end(), t - window,
                               [&](int j, double v) { return poses[j].t < v; });
    int best = -1;
    std::tuple<double, int, int> best_key;
    for (; it != order.end() && poses[*it].t <= t + window; ++it) {
      std::tuple<double, int, int> key{std::fabs(poses[*it].t - t), std::abs(*it - expected), *it};
      if (best < 0 || key < best_key) {
        best = *it;
        best_key = key;
      }
    }
    matches.push_back(best);
    if (best >= 0) expected = best + 1;
  }
  return matches;
}

}  // namespace autonav::core
