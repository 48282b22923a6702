// SPDX-License-Identifier: MIT
#include "autonav/analyze/blocked_grid.h"

#include <algorithm>
#include <tuple>

namespace autonav::analyze {

CellBox CellBox::Union(const CellBox& o) const {
  return {std::min(i0, o.i0), std::min(j0, o.j0), std::max(i1, o.i1), std::max(j1, o.j1)};
}

bool operator<(const CellBox& a, const CellBox& b) {
  return std::tie(a.j0, a.i0, a.j1, a.i1) < std::tie(b.j0, b.i0, b.j1, b.i1);
}

BlockedGrid::BlockedGrid(const grid::Map& map, bool unknown_blocks)
    : width_(map.width()), height_(map.height()) {
  blocked_.resize(static_cast<size_t>(map.CellCount()));
  const auto& cells = map.cells();
  for (size_t k = 0; k < cells.size(); ++k) {
    grid::Cell c = cells[k];
    blocked_[k] = c == grid::Cell::kOccupied || (unknown_blocks && c == grid::Cell::kUnknown);
  }
  BuildSums();
}

BlockedGrid::BlockedGrid(int width, int height, std::vector<uint8_t> blocked)
    : width_(width), height_(height), blocked_(std::move(blocked)) {
  blocked_.resize(static_cast<size_t>(width) * height);
  BuildSums();
}

void BlockedGrid::BuildSums() {
  const size_t stride = width_ + 1;
  sums_.assign(stride * (height_ + 1), 0);
  for (int j = 0; j < height_; ++j) {
    long long row = 0;
    for (int i = 0; i < width_; ++i) {
      row += at(i, j) ? 1 : 0;
      sums_[(j + 1) * stride + i + 1] = sums_[j * stride + i + 1] + row;
    }
  }
}

long long BlockedGrid::CountIn(const CellBox& b) const {
  return Sum(b.i1, b.j1) - Sum(b.i0, b.j1) - Sum(b.i1, b.j0) + Sum(b.i0, b.j0);
}

}  // namespace autonav::analyze
