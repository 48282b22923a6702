// SPDX-License-Identifier: MIT
#pragma once

#include <tuple>
#include <vector>

#include "autonav/analyze/blocked_grid.h"

namespace autonav::analyze {

// Merges boxes into their bounding box while the merged box's non-blocked cells are at most
// `max_overcover` (0..1) of its area, so with 0 an exact cover stays exact and only boxes whose
// union is itself a blocked rectangle (or that contain one another) merge. Greedy and
// deterministic: the pair whose merged box has the fewest non-blocked cells (then the smallest
// area, then the lowest indices) merges first. Only boxes near each other are paired: within
// 1 + max_overcover * (longer side) cells, found through a bucket grid.
class BoxMerger {
 public:
  BoxMerger(const BlockedGrid& grid, double max_overcover);
  BoxMerger(const BoxMerger&) = delete;
  BoxMerger& operator=(const BoxMerger&) = delete;

  std::vector<CellBox> Merge(std::vector<CellBox> boxes);

 private:
  struct Candidate {
    long long free;
    long long area;
    int a;
    int b;
    // std::priority_queue pops the largest: invert so the best pair comes first.
    friend bool operator<(const Candidate& x, const Candidate& y) {
      return std::tie(y.free, y.area, y.a, y.b) < std::tie(x.free, x.area, x.a, x.b);
    }
  };

  void Add(const CellBox& box);
  // Pushes every allowed merge of box `k` with a live box, (only with later ones when
  // `later_only`).
  void Pair(int k, bool later_only);

  const BlockedGrid& grid_;
  double max_overcover_;
  int bucket_ = 32;
  int buckets_x_ = 0;
  std::vector<CellBox> boxes_;
  std::vector<uint8_t> alive_;
  std::vector<int> seen_;  // per box: the last box k that Pair() looked at it for
  std::vector<std::vector<int>> buckets_;
  std::vector<Candidate> heap_;
};

}  // namespace autonav::analyze
