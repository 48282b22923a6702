// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "autonav/core/geometry.h"
#include "autonav/grid/map.h"
#include "autonav/plan/clearance.h"

namespace autonav::plan {

// How a map becomes a search grid (the grid rules of docs/planners.md).
struct GridOptions {
  double inflate = 0;          // robot disc radius in metres
  bool unknown_blocks = true;  // unknown cells count as obstacles
  int cell = 1;                // K: one node per K x K block of map cells
  int connect = 8;             // 8 (no corner cutting) or 4
};

// Node ids index a padded array with one blocked node all round, so neighbour lookups need no
// bounds checks: id = (y + 1) * stride + (x + 1).
using NodeId = uint32_t;

// The search grid of a map: a map cell is free when a disc of radius `inflate` on its centre
// clears every blocked cell square (exact, via Clearance); a node is free when all K x K map
// cells of its block are. Blocks that the map's width or height does not fill are left out. Each
// node stands for the centre of the map cell (K*x + K/2, K*y + K/2) of its block, so moves between
// neighbouring nodes run through cell centres only and stay clear. The map must outlive it.
class GridGraph {
 public:
  GridGraph(const grid::Map& map, const GridOptions& options);
  GridGraph(const GridGraph&) = delete;
  GridGraph& operator=(const GridGraph&) = delete;

  const GridOptions& options() const { return options_; }
  const grid::Map& map() const { return clearance_->map(); }
  const Clearance& clearance() const { return *clearance_; }

  int width() const { return width_; }
  int height() const { return height_; }
  int stride() const { return width_ + 2; }
  size_t padded_size() const { return free_.size(); }
  NodeId Id(int x, int y) const { return static_cast<NodeId>((y + 1) * stride() + x + 1); }
  int X(NodeId id) const { return static_cast<int>(id % stride()) - 1; }
  int Y(NodeId id) const { return static_cast<int>(id / stride()) - 1; }
  bool InBounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  bool Free(NodeId id) const { return free_[id] != 0; }
  bool Free(int x, int y) const { return InBounds(x, y) && free_[Id(x, y)] != 0; }
  const uint8_t* free_data() const { return free_.data(); }

  // The world point a node stands for, and the node whose block holds world point p (false when
  // p lies outside every block).
  core::Vec2 NodePoint(int x, int y) const;
  bool NodeAt(core::Vec2 p, int* x, int* y) const;
  // Metres between neighbouring node points (K * resolution).
  double step() const { return step_; }

  long long free_nodes() const { return free_nodes_; }
  // Directed edges between free nodes under the connectivity rule.
  long long edges() const { return edges_; }

 private:
  void Build();

  GridOptions options_;
  std::unique_ptr<Clearance> clearance_;
  int width_ = 0;
  int height_ = 0;
  double step_ = 1;
  std::vector<uint8_t> free_;
  long long free_nodes_ = 0;
  long long edges_ = 0;
};

}  // namespace autonav::plan
