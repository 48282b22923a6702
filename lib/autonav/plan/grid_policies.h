// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "autonav/plan/grid_graph.h"

namespace autonav::plan {

inline constexpr double kSqrt2 = 1.4142135623730951;

// Heuristic policies for the grid searches: h(id) in node steps towards a fixed goal, each
// admissible and consistent for its move set (a weight > 1 trades optimality for speed). They
// decode ids of the padded layout, whose offset cancels in the differences.
class GoalDelta {
 public:
  GoalDelta(const GridGraph& graph, NodeId goal)
      : stride_(static_cast<NodeId>(graph.stride())), gx_(goal % stride_), gy_(goal / stride_) {}
  int Dx(NodeId id) const { return std::abs(static_cast<int>(id % stride_) - gx_); }
  int Dy(NodeId id) const { return std::abs(static_cast<int>(id / stride_) - gy_); }

 private:
  NodeId stride_;
  int gx_, gy_;
};

class ZeroHeuristic {
 public:
  ZeroHeuristic(const GridGraph&, NodeId) {}
  double operator()(NodeId) const { return 0; }
};

// 8-connected moves of cost 1 and sqrt(2).
class OctileHeuristic {
 public:
  OctileHeuristic(const GridGraph& graph, NodeId goal, double weight = 1)
      : delta_(graph, goal), weight_(weight) {}
  double operator()(NodeId id) const {
    int dx = delta_.Dx(id), dy = delta_.Dy(id);
    return weight_ * (std::max(dx, dy) + (kSqrt2 - 1) * std::min(dx, dy));
  }

 private:
  GoalDelta delta_;
  double weight_;
};

// 4-connected unit moves.
class ManhattanHeuristic {
 public:
  ManhattanHeuristic(const GridGraph& graph, NodeId goal, double weight = 1)
      : delta_(graph, goal), weight_(weight) {}
  double operator()(NodeId id) const { return weight_ * (delta_.Dx(id) + delta_.Dy(id)); }

 private:
  GoalDelta delta_;
  double weight_;
};

// 8-connected moves that all cost 1 (step counting).
class ChebyshevHeuristic {
 public:
  ChebyshevHeuristic(const GridGraph& graph, NodeId goal) : delta_(graph, goal) {}
  double operator()(NodeId id) const { return std::max(delta_.Dx(id), delta_.Dy(id)); }

 private:
  GoalDelta delta_;
};

// Straight-line distance, for any-angle search.
class EuclideanHeuristic {
 public:
  EuclideanHeuristic(const GridGraph& graph, NodeId goal) : delta_(graph, goal) {}
  double operator()(NodeId id) const {
    const double dx = delta_.Dx(id), dy = delta_.Dy(id);
    return std::sqrt(dx * dx + dy * dy);
  }

 private:
  GoalDelta delta_;
};

// Expansion policies: call fn(neighbour, cost) for every legal move out of a free node. The
// padded border is blocked, so no bounds checks are needed.
//
// 8-connected without corner cutting: a diagonal move needs both orthogonal neighbours free.
// `diagonal` is its cost (sqrt(2), or 1 to count steps).
class EightConnected {
 public:
  explicit EightConnected(const GridGraph& graph, double diagonal = kSqrt2)
      : free_(graph.free_data()), stride_(graph.stride()), diagonal_(diagonal) {}
  template <class Fn>
  void operator()(NodeId id, Fn&& fn) const {
    const NodeId s = static_cast<NodeId>(stride_);
    const bool e = free_[id + 1], w = free_[id - 1], n = free_[id + s], so = free_[id - s];
    if (e) fn(id + 1, 1.0);
    if (w) fn(id - 1, 1.0);
    if (n) fn(id + s, 1.0);
    if (so) fn(id - s, 1.0);
    if (e && n && free_[id + s + 1]) fn(id + s + 1, diagonal_);
    if (w && n && free_[id + s - 1]) fn(id + s - 1, diagonal_);
    if (e && so && free_[id - s + 1]) fn(id - s + 1, diagonal_);
    if (w && so && free_[id - s - 1]) fn(id - s - 1, diagonal_);
  }

 private:
  const uint8_t* free_;
  int stride_;
  double diagonal_;
};

class FourConnected {
 public:
  explicit FourConnected(const GridGraph& graph)
      : free_(graph.free_data()), stride_(graph.stride()) {}
  template <class Fn>
  void operator()(NodeId id, Fn&& fn) const {
    const NodeId s = static_cast<NodeId>(stride_);
    if (free_[id + 1]) fn(id + 1, 1.0);
    if (free_[id - 1]) fn(id - 1, 1.0);
    if (free_[id + s]) fn(id + s, 1.0);
    if (free_[id - s]) fn(id - s, 1.0);
  }

 private:
  const uint8_t* free_;
  int stride_;
};

}  // namespace autonav::plan
