// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <vector>

#include <sys/mman.h>

#include "autonav/plan/grid_graph.h"

namespace autonav::plan {

// Per-node search memory that lives across queries. A node's record counts only when its stamp
// carries the current generation, so starting a search is one increment, not a clear: a query
// costs the nodes it touches, not the size of the map. 16 bytes a node.
class SearchSpace {
 public:
  static constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

  struct Node {
    double g;
    NodeId parent;
    uint32_t stamp;  // 2 * generation, + 1 once expanded (closed)
  };

  // Sizes the arrays for `n` ids and starts a new search.
  void NewSearch(size_t n) {
    if (size_ < n) Allocate(n);
    if (++generation_ >= (1u << 31)) {  // about to wrap: forget every old record once
      for (size_t k = 0; k < size_; ++k) nodes_[k].stamp = 0;
      generation_ = 1;
    }
    open_stamp_ = 2 * generation_;
  }
  bool Seen(NodeId id) const { return (nodes_[id].stamp | 1) == (open_stamp_ | 1); }
  bool Closed(NodeId id) const { return nodes_[id].stamp == open_stamp_ + 1; }
  void Close(NodeId id) { nodes_[id].stamp = open_stamp_ + 1; }
  // Makes `id` part of this search with cost g and parent, open.
  void Reach(NodeId id, double g, NodeId parent) { nodes_[id] = Node{g, parent, open_stamp_}; }
  Node& operator[](NodeId id) { return nodes_[id]; }
  const Node& operator[](NodeId id) const { return nodes_[id]; }

  // The ids from the start to `goal` along parent links.
  std::vector<NodeId> PathTo(NodeId goal) const;

 private:
  // Jumps and long searches touch nodes all over the map, so the array asks for huge pages:
  // one TLB entry then covers 2 MB of it.
  void Allocate(size_t n);
  struct FreeNodes {
    void operator()(Node* p) const { std::free(p); }
  };
  std::unique_ptr<Node[], FreeNodes> nodes_;
  size_t size_ = 0;
  uint32_t generation_ = 0;
  uint32_t open_stamp_ = 0;
};

// The open list: a 4-ary min-heap keyed by f, ties broken towards larger g (deeper nodes first,
// which saves many expansions on open ground), in front of it a stack of entries that tie with
// the current minimum. A lowered key is pushed again (lazy deletion):
// the best entry of a node comes out first, and Pop() skips the later, stale ones because their
// node is closed by then. No per-node heap positions to keep, so sifting touches only the heap.
class OpenList {
 public:
  explicit OpenList(SearchSpace* space) : space_(space) {}
  void Clear() {
    heap_.clear();
    stack_.clear();
    floor_ = -std::numeric_limits<double>::infinity();
  }

  void Push(double f, double g, NodeId id) {
    if (f == floor_) {  // ties with the best: no need to sift it into the heap
      stack_.push_back({f, static_cast<float>(g), id});
      return;
    }
    heap_.push_back({f, static_cast<float>(g), id});
    SiftUp(heap_.size() - 1);
  }
  // Takes the best open node and closes it; false when there is none.
  bool Pop(NodeId* id) {
    while (true) {
      NodeId top;
      if (!stack_.empty() && (heap_.empty() || heap_.front().f >= floor_)) {
        top = stack_.back().id;
        stack_.pop_back();
      } else if (!stack_.empty()) {
        // Something better than the floor came in (an inconsistent heuristic, such as weighted
        // A*, or rounding): the stack goes back into the heap.
        for (const Entry& e : stack_) {
          heap_.push_back(e);
          SiftUp(heap_.size() - 1);
        }
        stack_.clear();
        continue;
      } else if (!heap_.empty()) {
        top = heap_.front().id;
        floor_ = heap_.front().f;
        const Entry last = heap_.back();
        heap_.pop_back();
        if (!heap_.empty()) SiftDown(last);
      } else {
        return false;
      }
      if (space_->Closed(top)) continue;
      space_->Close(top);
      *id = top;
      return true;
    }
  }

 private:
  // 16 bytes: g only breaks ties between equal f, so single precision is enough for it.
  struct Entry {
    double f;
    float g;
    NodeId id;
  };
  static constexpr size_t kArity = 4;  // a 4-ary heap: half the depth of a binary one
  static bool Before(const Entry& a, const Entry& b) {
    return a.f < b.f || (a.f == b.f && a.g > b.g);
  }
  void SiftUp(size_t k) {
    const Entry e = heap_[k];
    while (k > 0) {
      size_t parent = (k - 1) / kArity;
      if (!Before(e, heap_[parent])) break;
      heap_[k] = heap_[parent];
      k = parent;
    }
    heap_[k] = e;
  }
  // Fills the hole at the root with `e`.
  void SiftDown(const Entry& e) {
    const size_t n = heap_.size();
    size_t k = 0;
    while (true) {
      const size_t first = kArity * k + 1;
      if (first >= n) break;
      size_t best = first;
      const size_t end = std::min(first + kArity, n);
      for (size_t c = first + 1; c < end; ++c) {
        if (Before(heap_[c], heap_[best])) best = c;
      }
      if (!Before(heap_[best], e)) break;
      heap_[k] = heap_[best];
      k = best;
    }
    heap_[k] = e;
  }

  SearchSpace* space_;
  std::vector<Entry> heap_;
  // Entries whose f equals that of the last heap minimum, newest first: with a consistent
  // heuristic most successors tie with their parent's f (every step straight at the goal), and
  // these skip the heap altogether.
  std::vector<Entry> stack_;
  double floor_ = -std::numeric_limits<double>::infinity();
};

inline void SearchSpace::Allocate(size_t n) {
  constexpr size_t kHuge = size_t{2} << 20;
  const size_t bytes = (n * sizeof(Node) + kHuge - 1) / kHuge * kHuge;
  Node* p = static_cast<Node*>(std::aligned_alloc(kHuge, bytes));
  if (p == nullptr) throw std::bad_alloc();
  madvise(p, bytes, MADV_HUGEPAGE);  // a hint; without it the pages are just small
  for (size_t k = 0; k < n; ++k) p[k] = Node{0, kNone, 0};
  nodes_.reset(p);
  size_ = n;
  generation_ = 0;
}

inline std::vector<NodeId> SearchSpace::PathTo(NodeId goal) const {
  std::vector<NodeId> path;
  for (NodeId id = goal; id != kNone; id = nodes_[id].parent) path.push_back(id);
  return {path.rbegin(), path.rend()};
}

}  // namespace autonav::plan
