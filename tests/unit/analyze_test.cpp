// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "autonav/analyze/box_merger.h"
#include "autonav/analyze/component_boxes.h"
#include "autonav/analyze/greedy_cover.h"
#include "autonav/analyze/map_analyzer.h"
#include "autonav/core/error.h"
#include "autonav/io/map_io.h"

namespace autonav::analyze {
namespace {

// A grid from rows of text, the first line at the top: '#' blocked, anything else free.
BlockedGrid FromText(const std::vector<std::string>& rows) {
  int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  std::vector<uint8_t> cells(static_cast<size_t>(w) * h);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) cells[j * w + i] = rows[h - 1 - j][i] == '#';
  return BlockedGrid(w, h, cells);
}

BlockedGrid Random(std::mt19937* rng, int w, int h, double density) {
  std::bernoulli_distribution blocked(density);
  std::vector<uint8_t> cells(static_cast<size_t>(w) * h);
  for (auto& c : cells) c = blocked(*rng);
  return BlockedGrid(w, h, cells);
}

// How many boxes cover each cell.
std::vector<int> Coverage(const BlockedGrid& g, const std::vector<CellBox>& boxes) {
  std::vector<int> n(static_cast<size_t>(g.width()) * g.height(), 0);
  for (const CellBox& b : boxes) {
    EXPECT_TRUE(b.i0 >= 0 && b.j0 >= 0 && b.i1 <= g.width() && b.j1 <= g.height() && b.i0 < b.i1 &&
                b.j0 < b.j1);
    for (int j = b.j0; j < b.j1; ++j)
      for (int i = b.i0; i < b.i1; ++i) ++n[j * g.width() + i];
  }
  return n;
}

// Every blocked cell covered; with `exact`, no free cell covered.
void ExpectCover(const BlockedGrid& g, const std::vector<CellBox>& boxes, bool exact) {
  std::vector<int> n = Coverage(g, boxes);
  for (int j = 0; j < g.height(); ++j) {
    for (int i = 0; i < g.width(); ++i) {
      int c = n[j * g.width() + i];
      if (g.at(i, j)) {
        EXPECT_GT(c, 0) << "blocked cell " << i << "," << j << " uncovered";
      } else if (exact) {
        EXPECT_EQ(c, 0) << "free cell " << i << "," << j << " covered";
      }
    }
  }
}

TEST(GreedyCoverTest, ExactOnRandomGrids) {
  std::mt19937 rng(7);
  for (int round = 0; round < 200; ++round) {
    int w = 1 + round % 23, h = 1 + (round * 7) % 19;
    BlockedGrid g = Random(&rng, w, h, 0.2 + 0.6 * (round % 5) / 4.0);
    std::vector<CellBox> boxes = GreedyCover().Cover(g);
    ExpectCover(g, boxes, true);
    // Merging with max_overcover 0 keeps it exact and never adds boxes.
    std::vector<CellBox> merged = BoxMerger(g, 0).Merge(boxes);
    ExpectCover(g, merged, true);
    EXPECT_LE(merged.size(), boxes.size());
  }
}

TEST(GreedyCoverTest, FewBoxesForSimpleShapes) {
  EXPECT_EQ(GreedyCover().Cover(FromText({"....", ".##.", ".##.", "...."})).size(), 1u);
  EXPECT_EQ(GreedyCover().Cover(FromText({"#...", "#...", "####"})).size(), 2u);  // L
  EXPECT_EQ(GreedyCover().Cover(FromText({".#.", "###", ".#."})).size(), 2u);     // plus
  EXPECT_EQ(GreedyCover().Cover(FromText({"####", "#..#", "####"})).size(), 4u);  // ring
  EXPECT_TRUE(GreedyCover().Cover(FromText({"...", "..."})).empty());
  std::vector<CellBox> full = GreedyCover().Cover(FromText({"###", "###"}));
  ASSERT_EQ(full.size(), 1u);
  EXPECT_EQ(full[0], (CellBox{0, 0, 3, 2}));
}

TEST(ComponentBoxesTest, OneBoxPerEightConnectedComponent) {
  BlockedGrid g = FromText({
      "#.....",
      ".#..##",
      "....#.",
      "##....",
  });
  std::vector<CellBox> boxes = ComponentBoxes().Cover(g);
  std::sort(boxes.begin(), boxes.end());
  // The diagonal pair at the top left is one component; so is the hook at the right.
  ASSERT_EQ(boxes.size(), 3u);
  EXPECT_EQ(boxes[0], (CellBox{0, 0, 2, 1}));
  EXPECT_EQ(boxes[1], (CellBox{4, 1, 6, 3}));
  EXPECT_EQ(boxes[2], (CellBox{0, 2, 2, 4}));
  ExpectCover(g, boxes, false);
}

TEST(BoxMergerTest, RespectsTheOvercoverBound) {
  std::mt19937 rng(11);
  for (double f : {0.05, 0.2, 0.5}) {
    for (int round = 0; round < 40; ++round) {
      BlockedGrid g = Random(&rng, 8 + round % 17, 6 + round % 13, 0.3 + 0.1 * (round % 5));
      std::vector<CellBox> boxes = GreedyCover().Cover(g);
      std::vector<CellBox> merged = BoxMerger(g, f).Merge(boxes);
      ExpectCover(g, merged, false);
      EXPECT_LE(merged.size(), boxes.size());
      for (const CellBox& b : merged) {
        if (std::find(boxes.begin(), boxes.end(), b) != boxes.end()) continue;  // not merged
        EXPECT_LE(static_cast<double>(g.FreeIn(b)), f * static_cast<double>(b.Area()) + 1e-9);
      }
    }
  }
}

TEST(BoxMergerTest, MergesNeighboursWhenAllowed) {
  BlockedGrid g = FromText({"##.##"});
  std::vector<CellBox> two = {{0, 0, 2, 1}, {3, 0, 5, 1}};
  EXPECT_EQ(BoxMerger(g, 0.1).Merge(two).size(), 2u);  // the gap is 1/5 of the merged box
  std::vector<CellBox> one = BoxMerger(g, 0.2).Merge(two);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0], (CellBox{0, 0, 5, 1}));
}

// A 4 x 3 map at 0.5 m, origin (-1, 2): an occupied cell at (0, 0), unknown cells at (2..3, 2).
grid::Map SmallMap() {
  grid::Map map(4, 3, 0.5, {-1, 2});
  map.set(0, 0, grid::Cell::kOccupied);
  map.set(2, 2, grid::Cell::kUnknown);
  map.set(3, 2, grid::Cell::kUnknown);
  return map;
}

TEST(AnalyzeTest, WorldRectanglesAndProvenance) {
  AnalyzeResult r = Analyze(SmallMap(), AnalyzeOptions{}, "small.yaml");
  ASSERT_EQ(r.obstacles.rects.size(), 2u);
  EXPECT_EQ(r.obstacles.rects[0], (core::Rect{-1, 2, -0.5, 2.5}));
  EXPECT_EQ(r.obstacles.rects[1], (core::Rect{0, 3, 1, 3.5}));
  ASSERT_TRUE(r.obstacles.bounds.has_value());
  EXPECT_EQ(*r.obstacles.bounds, (core::Rect{-1, 2, 1, 3.5}));
  EXPECT_EQ(
      r.obstacles.comments,
      (std::vector<std::string>{"autonav an-analyze method=cover unknown=obstacle max_overcover=0",
                                "map=small.yaml", "bounds=-1,2,1,3.5"}));
  EXPECT_EQ(r.blocked_cells, 3);
  EXPECT_EQ(r.covered_cells, 3);
  EXPECT_EQ(r.overcover_cells, 0);
}

TEST(AnalyzeTest, UnknownCellsCanCountAsFree) {
  AnalyzeOptions o;
  o.unknown = "free";
  AnalyzeResult r = Analyze(SmallMap(), o, "small.yaml");
  ASSERT_EQ(r.obstacles.rects.size(), 1u);
  EXPECT_EQ(r.obstacles.rects[0], (core::Rect{-1, 2, -0.5, 2.5}));
  EXPECT_EQ(r.blocked_cells, 1);
}

TEST(AnalyzeTest, BboxReportsOvercoverage) {
  grid::Map map(3, 3, 1, {0, 0});
  map.set(0, 0, grid::Cell::kOccupied);
  map.set(1, 1, grid::Cell::kOccupied);
  map.set(2, 2, grid::Cell::kOccupied);
  AnalyzeOptions o;
  o.method = "bbox";
  AnalyzeResult r = Analyze(map, o, "diag");
  ASSERT_EQ(r.obstacles.rects.size(), 1u);
  EXPECT_EQ(r.obstacles.rects[0], (core::Rect{0, 0, 3, 3}));
  EXPECT_EQ(r.covered_cells, 9);
  EXPECT_EQ(r.overcover_cells, 6);
  o.method = "cover";
  EXPECT_EQ(Analyze(map, o, "diag").obstacles.rects.size(), 3u);
}

TEST(AnalyzeTest, UnknownMethodListsTheValidOnes) {
  AnalyzeOptions o;
  o.method = "nope";
  try {
    Analyze(SmallMap(), o, "m");
    FAIL() << "no error";
  } catch (const core::UsageError& e) {
    EXPECT_STREQ(e.what(), "--method: unknown method 'nope' (valid: bbox, cover)");
  }
}

TEST(AnalyzeTest, ExactOnTheTestMaps) {
  for (const char* name : {"door", "sealed", "unknown", "shapes"}) {
    grid::Map map = io::ReadMap(std::string(AUTONAV_TEST_DATA) + "/maps/" + name + ".yaml");
    for (const char* unknown : {"obstacle", "free"}) {
      AnalyzeOptions o;
      o.unknown = unknown;
      AnalyzeResult r = Analyze(map, o, name);
      EXPECT_EQ(r.covered_cells, r.blocked_cells) << name;
      EXPECT_EQ(r.overcover_cells, 0) << name;
      EXPECT_EQ(r.uncovered_blocked, 0) << name;
      EXPECT_TRUE(std::is_sorted(r.obstacles.rects.begin(), r.obstacles.rects.end(),
                                 [](const core::Rect& a, const core::Rect& b) {
                                   return std::tie(a.ymin, a.xmin) < std::tie(b.ymin, b.xmin);
                                 }));
    }
  }
}

}  // namespace
}  // namespace autonav::analyze
