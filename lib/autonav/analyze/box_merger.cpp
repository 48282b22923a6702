// SPDX-License-Identifier: MIT
#include "autonav/analyze/box_merger.h"

#include <algorithm>
#include <cmath>

namespace autonav::analyze {

BoxMerger::BoxMerger(const BlockedGrid& grid, double max_overcover)
    : grid_(grid), max_overcover_(max_overcover) {
  buckets_x_ = (grid.width() + bucket_ - 1) / bucket_;
  int buckets_y = (grid.height() + bucket_ - 1) / bucket_;
  buckets_.resize(static_cast<size_t>(buckets_x_) * buckets_y);
}

void BoxMerger::Add(const CellBox& box) {
  int k = static_cast<int>(boxes_.size());
  boxes_.push_back(box);
  alive_.push_back(1);
  seen_.push_back(-1);
  for (int by = box.j0 / bucket_; by <= (box.j1 - 1) / bucket_; ++by)
    for (int bx = box.i0 / bucket_; bx <= (box.i1 - 1) / bucket_; ++bx)
      buckets_[static_cast<size_t>(by) * buckets_x_ + bx].push_back(k);
}

void BoxMerger::Pair(int k, bool later_only) {
  const CellBox a = boxes_[k];
  int margin = 1 + static_cast<int>(max_overcover_ * std::max(a.Width(), a.Height()));
  // Boxes at most `margin` cells away: b.i0 <= a.i1 + margin, and so on.
  int i0 = std::max(a.i0 - margin, 0), j0 = std::max(a.j0 - margin, 0);
  int i1 = std::min(a.i1 + margin, grid_.width() - 1);
  int j1 = std::min(a.j1 + margin, grid_.height() - 1);
  for (int by = j0 / bucket_; by <= j1 / bucket_; ++by) {
    for (int bx = i0 / bucket_; bx <= i1 / bucket_; ++bx) {
      for (int m : buckets_[static_cast<size_t>(by) * buckets_x_ + bx]) {
        if (m == k || !alive_[m] || seen_[m] == k || (later_only && m < k)) continue;
        seen_[m] = k;
        const CellBox& b = boxes_[m];
        if (b.i1 < i0 || b.i0 > i1 || b.j1 < j0 || b.j0 > j1) continue;
        CellBox u = a.Union(b);
        long long free = grid_.FreeIn(u);
        if (static_cast<double>(free) > max_overcover_ * static_cast<double>(u.Area())) continue;
        heap_.push_back({free, u.Area(), std::min(k, m), std::max(k, m)});
        std::push_heap(heap_.begin(), heap_.end());
      }
    }
  }
}

std::vector<CellBox> BoxMerger::Merge(std::vector<CellBox> boxes) {
  for (const CellBox& b : boxes) Add(b);
  for (int k = 0; k < static_cast<int>(boxes_.size()); ++k) Pair(k, true);
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end());
    Candidate c = heap_.back();
    heap_.pop_back();
    if (!alive_[c.a] || !alive_[c.b]) continue;
    alive_[c.a] = alive_[c.b] = 0;
    Add(boxes_[c.a].Union(boxes_[c.b]));
    Pair(static_cast<int>(boxes_.size()) - 1, false);
  }
  std::vector<CellBox> out;
  for (size_t k = 0; k < boxes_.size(); ++k)
    if (alive_[k]) out.push_back(boxes_[k]);
  return out;
}

}  // namespace autonav::analyze
