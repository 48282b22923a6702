// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

#include "autonav/core/geometry.h"
#include "autonav/grid/map.h"
#include "autonav/sim/simulator.h"

namespace autonav::sim {

// What an exploration has seen, in two forms. Coverage, measured on the true world: the share of
// the reachable free space (the free cells 4-connected to the start cell) that some returning
// beam has crossed. Belief, what the robot knows: a coarser grid (the world's cells in
// factor x factor blocks) where a block is occupied once a beam ended in it, free once a beam
// crossed it or the robot stood on it, and unknown otherwise. The world must outlive this.
class ExploreMap : public ScanObserver {
 public:
  ExploreMap(const grid::Map& world, core::Vec2 start, double belief_resolution);

  void Seen(int i, int j) override;
  void Hit(int i, int j) override;
  // The blocks under the robot's disc at p are free (the robot stands there).
  void MarkFootprint(core::Vec2 p, double radius);

  double coverage() const {
    return reachable_ > 0 ? static_cast<double>(seen_reachable_) / reachable_ : 1.0;
  }
  long long reachable_cells() const { return reachable_; }
  long long seen_reachable_cells() const { return seen_reachable_; }
  double reachable_area() const;
  const grid::Map& belief() const { return belief_; }
  int factor() const { return factor_; }

 private:
  void FloodReachable(core::Vec2 start);

  const grid::Map& world_;
  std::vector<uint8_t> state_;  // per world cell: kReachable | kSeen
  long long reachable_ = 0;
  long long seen_reachable_ = 0;
  int factor_;
  grid::Map belief_;
};

}  // namespace autonav::sim
