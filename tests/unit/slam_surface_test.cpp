// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "autonav/slam/surface_model.h"

namespace autonav::slam {
namespace {

using core::Pose2;
using core::Vec2;

// A 6 × 4 m room with a pillar, its walls off every cell and voxel boundary, sampled densely.
std::vector<Vec2> RoomWalls(double step) {
  std::vector<Vec2> world;
  for (double t = -3; t <= 3; t += step) world.push_back({t, 2.013}), world.push_back({t, -1.987});
  for (double t = -2; t <= 2; t += step) world.push_back({3.007, t}), world.push_back({-2.993, t});
  for (double t = 0.8; t <= 1.2; t += step) world.push_back({t, -0.311});
  return world;
}

std::vector<Vec2> InFrame(const std::vector<Vec2>& world, const Pose2& pose) {
  std::vector<Vec2> local;
  const Pose2 inverse = core::Inverse(pose);
  for (const Vec2& p : world) local.push_back(inverse.Apply(p));
  return local;
}

TEST(SurfaceModel, FitsTheLineThroughNearbyPoints) {
  SurfaceModel model;
  model.Add(RoomWalls(0.02), {0, 0});
  Vec2 mean, normal;
  ASSERT_TRUE(model.LocalLine({0.5, 1.95}, {0, -1}, 0.1, 4, 0.1, &mean, &normal));
  EXPECT_NEAR(mean.y, 2.013, 1e-9);
  EXPECT_NEAR(std::abs(normal.y), 1, 1e-9);
  // A corner is not a line, and empty space has none.
  EXPECT_FALSE(model.LocalLine({3.0, 2.0}, {-1, -1}, 0.1, 4, 0.1, &mean, &normal));
  EXPECT_FALSE(model.LocalLine({0, 0}, {0, 1}, 0.1, 4, 0.1, &mean, &normal));
}

TEST(SurfaceModel, OnlyTheFaceSeenFromTheQuerysSideCounts) {
  // The two faces of a 6 cm wall, each seen from its own side.
  std::vector<Vec2> near_face, far_face;
  for (double x = -1; x <= 1; x += 0.02) near_face.push_back({x, 0}), far_face.push_back({x, 0.06});
  SurfaceModel model;
  model.Add(near_face, {0, -2});
  model.Add(far_face, {0, 2});
  Vec2 mean, normal;
  ASSERT_TRUE(model.LocalLine({0, 0.04}, {0, -1}, 0.1, 4, 0.1, &mean, &normal));
  EXPECT_NEAR(mean.y, 0, 1e-9);  // the near face only, though the far one is nearer to q
  ASSERT_TRUE(model.LocalLine({0, 0.02}, {0, 1}, 0.1, 4, 0.1, &mean, &normal));
  EXPECT_NEAR(mean.y, 0.06, 1e-9);
}

TEST(SurfaceModel, RemoveTakesBackWhatAddPut) {
  SurfaceModel model;
  const std::vector<Vec2> wall = RoomWalls(0.02);
  model.Add(wall, {0, 0});
  std::vector<Vec2> shifted;
  for (const Vec2& p : wall) shifted.push_back({p.x + 0.004, p.y + 0.004});
  model.Add(shifted, {0, 0});
  model.Remove(shifted, {0, 0});
  Vec2 mean, normal;
  ASSERT_TRUE(model.LocalLine({0.5, 1.95}, {0, -1}, 0.1, 4, 0.1, &mean, &normal));
  EXPECT_NEAR(mean.y, 2.013, 1e-9);
  model.Remove(wall, {0, 0});
  EXPECT_TRUE(model.empty());
}

TEST(RefineToSurface, RecoversAKnownOffsetFinerThanAGridCell) {
  SurfaceModel model;
  model.Add(RoomWalls(0.02), {0, 0});
  const Pose2 truth{0.4137, -0.2961, 0.2013};
  const std::vector<Vec2> scan = InFrame(RoomWalls(0.1), truth);
  SurfaceRefineOptions options;
  options.prior_sigma_translation = 1, options.prior_sigma_rotation = 1;  // the points decide
  Refinement r = RefineToSurface(model, scan, {0.44, -0.27, 0.19}, {0.44, -0.27, 0.19}, options);
  ASSERT_GT(r.iterations, 0);
  // Exact points: the pose to well under a millimetre (a 5 cm grid gets within about 1 cm).
  EXPECT_NEAR(r.pose.x, truth.x, 2e-4);
  EXPECT_NEAR(r.pose.y, truth.y, 2e-4);
  EXPECT_NEAR(r.pose.theta, truth.theta, 1e-4);
}

TEST(RefineToSurface, ACorridorLeavesTheAlongDirectionToThePrior) {
  SurfaceModel model;
  std::vector<Vec2> walls;
  for (double x = -10; x <= 10; x += 0.02)
    walls.push_back({x, 1.013}), walls.push_back({x, -0.987});
  model.Add(walls, {0, 0});
  std::vector<Vec2> scan;
  for (double x = -4; x <= 4; x += 0.1) scan.push_back({x, 1.013}), scan.push_back({x, -0.987});
  const Pose2 start{0.3, 0.03, 0};
  Refinement r = RefineToSurface(model, scan, start, start, SurfaceRefineOptions{});
  EXPECT_NEAR(r.pose.y, 0, 1e-4);    // pinned across
  EXPECT_NEAR(r.pose.x, 0.3, 1e-4);  // along: where the prior holds it
  EXPECT_GT(r.match_hessian[4], 1e6 * std::abs(r.match_hessian[0]) + 1);
}

TEST(RefineToSurface, TooFewMatchedPointsKeepTheStart) {
  SurfaceModel model;
  model.Add(RoomWalls(0.02), {0, 0});
  const Pose2 start{0.1, 0.1, 0};
  Refinement r = RefineToSurface(model, {{0.5, 0.5}, {1, 1}}, start, start, SurfaceRefineOptions{});
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.pose, start);
}

}  // namespace
}  // namespace autonav::slam
