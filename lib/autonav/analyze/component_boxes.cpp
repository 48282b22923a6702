// SPDX-License-Identifier: MIT
#include "autonav/analyze/component_boxes.h"

#include <algorithm>

namespace autonav::analyze {

std::vector<CellBox> ComponentBoxes::Cover(const BlockedGrid& grid) const {
  const int w = grid.width(), h = grid.height();
  std::vector<uint8_t> seen(static_cast<size_t>(w) * h, 0);
  std::vector<int> stack;
  std::vector<CellBox> boxes;
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      size_t k = static_cast<size_t>(j) * w + i;
      if (seen[k] || !grid.at(i, j)) continue;
      // Depth-first flood fill over the 8 neighbours, growing the component's box.
      CellBox box{i, j, i + 1, j + 1};
      seen[k] = 1;
      stack.push_back(static_cast<int>(k));
      while (!stack.empty()) {
        int c = stack.back();
        stack.pop_back();
        int ci = c % w, cj = c / w;
        box = box.Union({ci, cj, ci + 1, cj + 1});
        for (int dj = -1; dj <= 1; ++dj) {
          for (int di = -1; di <= 1; ++di) {
            int ni = ci + di, nj = cj + dj;
            if (ni < 0 || nj < 0 || ni >= w || nj >= h) continue;
            size_t nk = static_cast<size_t>(nj) * w + ni;
            if (seen[nk] || !grid.at(ni, nj)) continue;
            seen[nk] = 1;
            stack.push_back(static_cast<int>(nk));
          }
        }
      }
      boxes.push_back(box);
    }
  }
  return boxes;
}

}  // namespace autonav::analyze
