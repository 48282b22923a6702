// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "autonav/core/error.h"
#include "autonav/render/map_renderer.h"
#include "autonav/render/palette.h"

namespace autonav::render {
namespace {

// 10 x 5 cells at 0.1 m: occupied column i = 0, unknown cell (9, 4) at the top right.
grid::Map TestMap() {
  grid::Map map(10, 5, 0.1, {0, 0});
  for (int j = 0; j < 5; ++j) map.set(0, j, grid::Cell::kOccupied);
  map.set(9, 4, grid::Cell::kUnknown);
  return map;
}

cv::Mat Decode(const std::vector<uint8_t>& png) { return cv::imdecode(png, cv::IMREAD_COLOR); }

cv::Vec3b Rgb(uint8_t r, uint8_t g, uint8_t b) { return cv::Vec3b(b, g, r); }

TEST(PaletteTest, PlanSpecDefaults) {
  PlanSpec a = ParsePlanSpec("out/plan.csv", 0);
  EXPECT_EQ(a.path, "out/plan.csv");
  EXPECT_EQ(a.color, "blue");
  EXPECT_EQ(a.label, "plan");
  PlanSpec b = ParsePlanSpec("astar.csv", 1);
  EXPECT_EQ(b.color, "red");
  PlanSpec c = ParsePlanSpec("p.csv:green:A* search", 0);
  EXPECT_EQ(c.color, "green");
  EXPECT_EQ(c.label, "A* search");
  PlanSpec d = ParsePlanSpec("p.csv::mine", 2);
  EXPECT_EQ(d.color, "green");
  EXPECT_EQ(d.label, "mine");
}

TEST(PaletteTest, UnknownColourListsTheValidOnes) {
  try {
    ParsePlanSpec("p.csv:purple", 0);
    FAIL() << "no error";
  } catch (const core::UsageError& e) {
    EXPECT_STREQ(e.what(),
                 "--plan: unknown colour 'purple' (valid: blue, red, green, magenta, cyan, "
                 "orange, black)");
  }
  EXPECT_THROW(ParsePlanSpec(":red", 0), core::UsageError);
}

TEST(RenderOptionsTest, AutoScaleAimsAtAThousandPixels) {
  RenderOptions o;
  EXPECT_EQ(o.ScaleFor(1100, 1100), 1);
  EXPECT_EQ(o.ScaleFor(100, 50), 10);
  EXPECT_EQ(o.ScaleFor(20, 20), 32);  // capped
  EXPECT_EQ(o.ScaleFor(5000, 10), 1);
  o.scale = 3;
  EXPECT_EQ(o.ScaleFor(20, 20), 3);
}

TEST(RenderTest, MapCellsWithYUp) {
  grid::Map map = TestMap();
  Scene scene;
  scene.map = &map;
  RenderOptions o;
  o.scale = 4;
  cv::Mat img = Decode(RenderPng(scene, o));
  ASSERT_GE(img.cols, 40);                                  // wider when the footer needs it
  ASSERT_GT(img.rows, 20);                                  // the map and a footer below it
  EXPECT_EQ(img.at<cv::Vec3b>(19, 0), Rgb(0, 0, 0));        // cell (0, 0): bottom left
  EXPECT_EQ(img.at<cv::Vec3b>(19, 4), Rgb(255, 255, 255));  // cell (1, 0)
  EXPECT_EQ(img.at<cv::Vec3b>(0, 39), Rgb(190, 190, 190));  // cell (9, 4): top right
  EXPECT_EQ(img.at<cv::Vec3b>(4, 39), Rgb(255, 255, 255));  // cell (9, 3)
}

TEST(RenderTest, DrawsPlansObstaclesAndIsDeterministic) {
  grid::Map map = TestMap();
  core::Obstacles obstacles;
  obstacles.rects = {{0, 0, 0.1, 0.5}};
  core::Trajectory trajectory;
  trajectory.poses = {{0, 0.2, 0.1, 0}, {1, 0.9, 0.1, 0}};
  Scene scene;
  scene.map = &map;
  scene.obstacles = &obstacles;
  scene.trajectory = &trajectory;
  scene.plans.push_back({core::Plan{{{0.25, 0.25}, {0.45, 0.25}, {0.85, 0.25}}}, "red", "p"});
  RenderOptions o;
  o.scale = 20;
  o.inflate = 0.05;
  std::vector<uint8_t> png = RenderPng(scene, o);
  EXPECT_EQ(png, RenderPng(scene, o));
  cv::Mat img = Decode(png);
  ASSERT_GE(img.cols, 200);
  // The middle of the plan's second segment, y = 0.25 m -> row 50.
  EXPECT_EQ(img.at<cv::Vec3b>(50, 130), Rgb(220, 30, 30));
  // The obstacle's outline on its left edge (orange), inside the occupied column.
  EXPECT_EQ(img.at<cv::Vec3b>(20, 0), Rgb(255, 140, 0));
  // Orange is nowhere in the middle of free space.
  EXPECT_EQ(img.at<cv::Vec3b>(20, 100), Rgb(255, 255, 255));
}

TEST(RenderTest, RejectsUnknownColours) {
  grid::Map map = TestMap();
  Scene scene;
  scene.map = &map;
  scene.plans.push_back({core::Plan{{{0.5, 0.2}}}, "purple", "p"});
  EXPECT_THROW(RenderPng(scene, RenderOptions{}), core::UsageError);
}

}  // namespace
}  // namespace autonav::render
