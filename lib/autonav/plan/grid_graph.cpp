// SPDX-License-Identifier: MIT
#include "autonav/plan/grid_graph.h"

#include <cmath>

#include "autonav/core/error.h"

namespace autonav::plan {

GridGraph::GridGraph(const grid::Map& map, const GridOptions& options) : options_(options) {
  if (options.cell < 1) throw core::UsageError("--cell must be a positive integer");
  if (options.connect != 4 && options.connect != 8)
    throw core::UsageError("--connect must be 4 or 8");
  if (!(options.inflate >= 0)) throw core::UsageError("--inflate must be >= 0");
  // The cap leaves room for the exact segment tests of Clearance (radius + one cell).
  clearance_ = std::make_unique<Clearance>(map, options.unknown_blocks,
                                           options.inflate + 2 * map.resolution());
  width_ = map.width() / options.cell;
  height_ = map.height() / options.cell;
  step_ = options.cell * map.resolution();
  Build();
}

void GridGraph::Build() {
  const int k = options_.cell;
  free_.assign(static_cast<size_t>(width_ + 2) * (height_ + 2), 0);
  // Cell level first: whether a disc on each cell centre clears the obstacles.
  const grid::Map& m = map();
  std::vector<uint8_t> cell_free(static_cast<size_t>(m.CellCount()));
  for (int j = 0; j < m.height(); ++j) {
    for (int i = 0; i < m.width(); ++i) {
      cell_free[static_cast<size_t>(j) * m.width() + i] =
          clearance_->CentreClear(i, j, options_.inflate);
    }
  }
  free_nodes_ = 0;
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      bool all = true;
      for (int j = y * k; all && j < (y + 1) * k; ++j) {
        for (int i = x * k; all && i < (x + 1) * k; ++i) {
          all = cell_free[static_cast<size_t>(j) * m.width() + i] != 0;
        }
      }
      free_[Id(x, y)] = all;
      free_nodes_ += all;
    }
  }
  edges_ = 0;
  const int s = stride();
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      NodeId id = Id(x, y);
      if (!free_[id]) continue;
      bool e = free_[id + 1], w = free_[id - 1], n = free_[id + s], so = free_[id - s];
      edges_ += e + w + n + so;
      if (options_.connect == 8) {
        edges_ += (e && n && free_[id + s + 1]) + (w && n && free_[id + s - 1]) +
                  (e && so && free_[id - s + 1]) + (w && so && free_[id - s - 1]);
      }
    }
  }
}

core::Vec2 GridGraph::NodePoint(int x, int y) const {
  const int k = options_.cell;
  return map().CellCenter(k * x + k / 2, k * y + k / 2);
}

bool GridGraph::NodeAt(core::Vec2 p, int* x, int* y) const {
  int i, j;
  map().WorldToCell(p, &i, &j);
  if (!map().InBounds(i, j)) return false;
  *x = i / options_.cell;
  *y = j / options_.cell;
  return InBounds(*x, *y);
}

}  // namespace autonav::plan
