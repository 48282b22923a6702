// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "autonav/plan/grid_policies.h"
#include "autonav/plan/search_space.h"

namespace autonav::plan {

struct SearchCounters {
  long long expansions = 0;  // nodes taken from the open list (bfs: from the queue)
  long long generated = 0;   // moves looked at out of expanded nodes
};

// Best-first search (A*, or Dijkstra with ZeroHeuristic) over a grid, compiled per policy pair so
// that the heuristic and the move set cost nothing at run time. Ends when the goal is *expanded*,
// so with a consistent heuristic its g is optimal; a closed node is never reopened. Returns
// whether the goal was reached; the path is space->PathTo(goal).
template <class Heuristic, class Expansion>
bool BestFirstSearch(NodeId start, NodeId goal, const Heuristic& h, const Expansion& expand,
                     size_t ids, SearchSpace* space, OpenList* open, SearchCounters* counters) {
  SearchSpace& s = *space;
  s.NewSearch(ids);
  open->Clear();
  s.Reach(start, 0, SearchSpace::kNone);
  open->Push(h(start), 0, start);
  NodeId id;
  while (open->Pop(&id)) {
    ++counters->expansions;
    if (id == goal) return true;
    const double g = s[id].g;
    expand(id, [&](NodeId next, double cost) {
      ++counters->generated;
      const double ng = g + cost;
      if (!s.Seen(next)) {
        s.Reach(next, ng, id);
        open->Push(ng + h(next), ng, next);
      } else {
        SearchSpace::Node& n = s[next];
        if (ng < n.g && !s.Closed(next)) {
          n.g = ng;
          n.parent = id;
          open->Push(ng + h(next), ng, next);
        }
      }
    });
  }
  return false;
}

// Breadth-first search in unit steps: every move costs one step, whatever its length (the
// paper's BFS). Ends when the goal is first reached, which already gives the fewest steps.
template <class Expansion>
bool BreadthFirstSearch(NodeId start, NodeId goal, const Expansion& expand, size_t ids,
                        SearchSpace* space, std::vector<NodeId>* queue, SearchCounters* counters) {
  SearchSpace& s = *space;
  s.NewSearch(ids);
  queue->clear();
  s.Reach(start, 0, SearchSpace::kNone);
  if (start == goal) return true;
  queue->push_back(start);
  for (size_t head = 0; head < queue->size(); ++head) {
    const NodeId id = (*queue)[head];
    ++counters->expansions;
    const double g = s[id].g + 1;
    bool found = false;
    expand(id, [&](NodeId next, double) {
      ++counters->generated;
      if (found || s.Seen(next)) return;
      s.Reach(next, g, id);
      if (next == goal) found = true;
      queue->push_back(next);
    });
    if (found) return true;
  }
  return false;
}

}  // namespace autonav::plan
