// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "autonav/plan/grid_graph.h"

namespace autonav::plan {

// Per-node search memory that lives across queries. A node's record counts only when its
// generation matches the current search, so starting a search is one increment, not a clear:
// a query costs the nodes it touches, not the size of the map.
class SearchSpace {
 public:
  static constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
  static constexpr uint32_t kClosed = kNone - 1;  // heap_index of an expanded node

  struct Node {
    double g;
    NodeId parent;
    uint32_t generation;
    uint32_t heap_index;  // position in the open list, kClosed once expanded
  };

  // Sizes the arrays for `n` ids and starts a new search.
  void NewSearch(size_t n) {
    if (nodes_.size() < n) nodes_.resize(n, Node{0, kNone, 0, kNone});
    if (++generation_ == 0) {  // wrapped: forget every old record once
      for (Node& node : nodes_) node.generation = 0;
      generation_ = 1;
    }
  }
  bool Seen(NodeId id) const { return nodes_[id].generation == generation_; }
  // Makes `id` part of this search with cost g and parent, not yet in the open list.
  Node& Reach(NodeId id, double g, NodeId parent) {
    nodes_[id] = Node{g, parent, generation_, kNone};
    return nodes_[id];
  }
  Node& operator[](NodeId id) { return nodes_[id]; }
  const Node& operator[](NodeId id) const { return nodes_[id]; }

  // The ids from the start to `goal` along parent links.
  std::vector<NodeId> PathTo(NodeId goal) const;

 private:
  std::vector<Node> nodes_;
  uint32_t generation_ = 0;
};

// A binary min-heap of open nodes keyed by f, ties broken towards larger g (deeper nodes first,
// which saves many expansions on open ground), with decrease-key through the heap_index that
// SearchSpace keeps per node.
class OpenList {
 public:
  struct Entry {
    double f;
    double g;
    NodeId id;
  };

  explicit OpenList(SearchSpace* space) : space_(space) {}
  void Clear() { heap_.clear(); }
  bool Empty() const { return heap_.empty(); }
  size_t Size() const { return heap_.size(); }

  void Push(double f, double g, NodeId id) {
    heap_.push_back({f, g, id});
    SiftUp(heap_.size() - 1);
  }
  // Lowers the key of an open node.
  void Decrease(NodeId id, double f, double g) {
    size_t k = (*space_)[id].heap_index;
    heap_[k].f = f;
    heap_[k].g = g;
    SiftUp(k);
  }
  // Removes the best entry and marks its node closed.
  Entry Pop() {
    Entry top = heap_.front();
    (*space_)[top.id].heap_index = SearchSpace::kClosed;
    Entry last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      heap_[0] = last;
      SiftDown(0);
    }
    return top;
  }

 private:
  static bool Before(const Entry& a, const Entry& b) {
    return a.f < b.f || (a.f == b.f && a.g > b.g);
  }
  void Place(size_t k, const Entry& e) {
    heap_[k] = e;
    (*space_)[e.id].heap_index = static_cast<uint32_t>(k);
  }
  void SiftUp(size_t k) {
    Entry e = heap_[k];
    while (k > 0) {
      size_t parent = (k - 1) / 2;
      if (!Before(e, heap_[parent])) break;
      Place(k, heap_[parent]);
      k = parent;
    }
    Place(k, e);
  }
  void SiftDown(size_t k) {
    Entry e = heap_[k];
    const size_t n = heap_.size();
    while (true) {
      size_t child = 2 * k + 1;
      if (child >= n) break;
      if (child + 1 < n && Before(heap_[child + 1], heap_[child])) ++child;
      if (!Before(heap_[child], e)) break;
      Place(k, heap_[child]);
      k = child;
    }
    Place(k, e);
  }

  SearchSpace* space_;
  std::vector<Entry> heap_;
};

inline std::vector<NodeId> SearchSpace::PathTo(NodeId goal) const {
  std::vector<NodeId> path;
  for (NodeId id = goal; id != kNone; id = nodes_[id].parent) path.push_back(id);
  return {path.rbegin(), path.rend()};
}

}  // namespace autonav::plan
