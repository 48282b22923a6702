// SPDX-License-Identifier: MIT
#include "autonav/analyze/greedy_cover.h"

#include <algorithm>
#include <cstdint>

namespace autonav::analyze {
namespace {

bool AllBlocked(const BlockedGrid& g, const CellBox& b) { return g.CountIn(b) == b.Area(); }

// Extends `box` by whole columns and rows of blocked cells until no side can move.
CellBox Maximize(const BlockedGrid& g, CellBox b) {
  for (bool grew = true; grew;) {
    grew = false;
    while (b.i1 < g.width() && AllBlocked(g, {b.i1, b.j0, b.i1 + 1, b.j1})) ++b.i1, grew = true;
    while (b.j1 < g.height() && AllBlocked(g, {b.i0, b.j1, b.i1, b.j1 + 1})) ++b.j1, grew = true;
    while (b.i0 > 0 && AllBlocked(g, {b.i0 - 1, b.j0, b.i0, b.j1})) --b.i0, grew = true;
    while (b.j0 > 0 && AllBlocked(g, {b.i0, b.j0 - 1, b.i1, b.j0})) --b.j0, grew = true;
  }
  return b;
}

// The run of blocked cells from (i, j) to the right (at most `limit`), and upward.
int RunRight(const BlockedGrid& g, int i, int j, int limit) {
  int e = i, end = std::min(g.width(), i + limit);
  while (e < end && g.at(e, j)) ++e;
  return e - i;
}
int RunUp(const BlockedGrid& g, int i, int j) {
  int e = j;
  while (e < g.height() && g.at(i, e)) ++e;
  return e - j;
}

// The candidate rectangles with lower-left corner (i, j), a blocked cell.
std::vector<CellBox> Candidates(const BlockedGrid& g, int i, int j) {
  std::vector<CellBox> out;
  int width = RunRight(g, i, j, g.width()), height = RunUp(g, i, j);
  CellBox right_up{i, j, i + width, j + 1};
  while (right_up.j1 < g.height() && AllBlocked(g, {i, right_up.j1, i + width, right_up.j1 + 1}))
    ++right_up.j1;
  CellBox up_right{i, j, i + 1, j + height};
  while (up_right.i1 < g.width() && AllBlocked(g, {up_right.i1, j, up_right.i1 + 1, j + height}))
    ++up_right.i1;
  // The staircase: for each height, the widest box; keep the largest.
  CellBox best{i, j, i + width, j + 1};
  int w = width;
  for (int h = 1; h <= height && w > 0; ++h) {
    w = RunRight(g, i, j + h - 1, w);
    CellBox b{i, j, i + w, j + h};
    if (b.Area() > best.Area()) best = b;
  }
  for (const CellBox& b : {right_up, up_right, best}) {
    CellBox m = Maximize(g, b);
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  }
  return out;
}

long long CountUncovered(const std::vector<int32_t>& count, int width, const CellBox& b) {
  long long n = 0;
  for (int j = b.j0; j < b.j1; ++j) {
    const int32_t* row = count.data() + static_cast<size_t>(j) * width;
    for (int i = b.i0; i < b.i1; ++i) n += row[i] == 0;
  }
  return n;
}

void AddCover(std::vector<int32_t>* count, int width, const CellBox& b, int delta) {
  for (int j = b.j0; j < b.j1; ++j) {
    int32_t* row = count->data() + static_cast<size_t>(j) * width;
    for (int i = b.i0; i < b.i1; ++i) row[i] += delta;
  }
}

bool CoveredTwice(const std::vector<int32_t>& count, int width, const CellBox& b) {
  for (int j = b.j0; j < b.j1; ++j) {
    const int32_t* row = count.data() + static_cast<size_t>(j) * width;
    for (int i = b.i0; i < b.i1; ++i)
      if (row[i] < 2) return false;
  }
  return true;
}

}  // namespace

std::vector<CellBox> GreedyCover::Cover(const BlockedGrid& g) const {
  const int w = g.width(), h = g.height();
  std::vector<int32_t> count(static_cast<size_t>(w) * h, 0);  // boxes covering each cell
  std::vector<CellBox> boxes;
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      if (!g.at(i, j) || count[static_cast<size_t>(j) * w + i] != 0) continue;
      CellBox chosen;
      long long chosen_new = -1;
      for (const CellBox& c : Candidates(g, i, j)) {
        long long n = CountUncovered(count, w, c);
        if (n > chosen_new || (n == chosen_new && c.Area() > chosen.Area())) {
          chosen = c;
          chosen_new = n;
        }
      }
      AddCover(&count, w, chosen, 1);
      boxes.push_back(chosen);
    }
  }
  // Later boxes often swallow the cells of earlier ones: drop those covered twice everywhere,
  // smallest first.
  std::vector<size_t> order(boxes.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return boxes[a].Area() < boxes[b].Area(); });
  std::vector<uint8_t> keep(boxes.size(), 1);
  for (size_t k : order) {
    if (CoveredTwice(count, w, boxes[k])) {
      AddCover(&count, w, boxes[k], -1);
      keep[k] = 0;
    }
  }
  std::vector<CellBox> out;
  for (size_t k = 0; k < boxes.size(); ++k)
    if (keep[k]) out.push_back(boxes[k]);
  return out;
}

}  // namespace autonav::analyze
