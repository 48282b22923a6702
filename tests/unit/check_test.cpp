// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "autonav/check/plan_checker.h"

namespace autonav::check {
namespace {

// A 10 m x 10 m map at 0.1 m with one occupied block covering x in [4, 6], y in [0, 6].
grid::Map WallMap() {
  grid::Map map(100, 100, 0.1, {0, 0});
  for (int j = 0; j < 60; ++j)
    for (int i = 40; i < 60; ++i) map.set(i, j, grid::Cell::kOccupied);
  return map;
}

TEST(CheckPlanTest, ClearPlanIsValid) {
  core::Plan plan{{{3.5, 1}, {3.5, 6.8}, {9, 6.8}, {9, 1}}};
  CheckOptions o;
  o.inflate = 0.4;
  o.start = core::Vec2{3.5, 1};
  o.goal = core::Vec2{9, 1};
  CheckResult r = CheckPlan(WallMap(), plan, o);
  EXPECT_EQ(r.verdict, Verdict::kValid) << r.message;
  EXPECT_NEAR(r.length, 5.8 + 5.5 + 5.8, 1e-9);
  EXPECT_NEAR(r.clearance, 0.5, 1e-9);  // x = 3.5 passes 0.5 m left of the block
}

TEST(CheckPlanTest, DiscMustStayClearOfCells) {
  core::Plan plan{{{1, 7}, {9, 7}}};  // 1 m above the block's top edge y = 6
  CheckOptions o;
  o.inflate = 0.99;
  EXPECT_EQ(CheckPlan(WallMap(), plan, o).verdict, Verdict::kValid);
  o.inflate = 1.01;
  CheckResult r = CheckPlan(WallMap(), plan, o);
  EXPECT_EQ(r.verdict, Verdict::kCollides);
  EXPECT_EQ(r.segment, 0);
  EXPECT_NEAR(r.distance, 1.0, 1e-9);
}

TEST(CheckPlanTest, CrossingTheWallCollides) {
  core::Plan plan{{{1, 1}, {9, 1}}};
  CheckResult r = CheckPlan(WallMap(), plan, CheckOptions{});
  EXPECT_EQ(r.verdict, Verdict::kCollides);
  EXPECT_EQ(r.distance, 0);
}

TEST(CheckPlanTest, UnknownCellsBlockUnlessFree) {
  grid::Map map(10, 10, 1, {0, 0});
  map.set(5, 5, grid::Cell::kUnknown);
  core::Plan plan{{{0.5, 5.5}, {9.5, 5.5}}};
  EXPECT_EQ(CheckPlan(map, plan, CheckOptions{}).verdict, Verdict::kCollides);
  CheckOptions o;
  o.unknown_blocks = false;
  EXPECT_EQ(CheckPlan(map, plan, o).verdict, Verdict::kValid);
}

TEST(CheckPlanTest, StartGoalAndBounds) {
  core::Plan plan{{{1, 1}, {1, 8}}};
  CheckOptions o;
  o.start = core::Vec2{1, 1.1};
  EXPECT_EQ(CheckPlan(WallMap(), plan, o).verdict, Verdict::kWrongStart);
  o.start.reset();
  o.goal = core::Vec2{2, 8};
  EXPECT_EQ(CheckPlan(WallMap(), plan, o).verdict, Verdict::kWrongGoal);
  core::Plan outside{{{1, 1}, {1, 11}}};
  EXPECT_EQ(CheckPlan(WallMap(), outside, CheckOptions{}).verdict, Verdict::kOutsideMap);
}

}  // namespace
}  // namespace autonav::check
