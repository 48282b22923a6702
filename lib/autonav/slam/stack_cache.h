// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <future>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "autonav/slam/branch_and_bound_matcher.h"
#include "autonav/slam/probability_grid.h"

namespace autonav::slam {

// The branch-and-bound pyramids of finished submaps, built when a submap is first searched and
// kept while they fit in `budget` bytes, the least recently used dropped first. A pyramid costs a
// byte per known cell and level (seven), more than its submap's grid: all of a long log's at once
// were most of an-slam's memory (Intel 128 MB, ACES 175 MB). Searches gather near the robot, so a
// pyramid dropped is seldom needed again; when it is, it is rebuilt the same, so results never
// depend on the budget. Safe to use from several threads.
class StackCache {
 public:
  StackCache(int depth, size_t budget);

  // The pyramid of submap `id` (whose grid is `grid`), built if it is not held.
  std::shared_ptr<const PrecomputationStack> Get(int id, const ProbabilityGrid& grid);

  // Drops every pyramid held (they are rebuilt if searched again).
  void Clear();
  size_t bytes() const;
  long long builds() const;
  double build_seconds() const;

 private:
  int depth_;
  size_t budget_;
  mutable std::mutex mutex_;
  using Stack = std::shared_ptr<const PrecomputationStack>;
  struct Entry {
    int id;
    std::shared_future<Stack> stack;  // ready once built; a second asker waits for the first
    size_t bytes = 0;                 // 0 while it is being built
  };
  // Most recently used first.
  std::list<Entry> held_;
  std::map<int, decltype(held_)::iterator> index_;
  size_t bytes_ = 0;
  long long builds_ = 0;
  double build_seconds_ = 0;
};

}  // namespace autonav::slam
