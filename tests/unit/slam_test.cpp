// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "autonav/core/error.h"
#include "autonav/io/scan_log.h"
#include "autonav/slam/branch_and_bound_matcher.h"
#include "autonav/slam/correlative_matcher.h"
#include "autonav/slam/known_poses.h"
#include "autonav/slam/pose_graph.h"
#include "autonav/slam/pose_graph_optimizer.h"
#include "autonav/slam/probability_grid.h"
#include "autonav/slam/range_data.h"
#include "autonav/slam/range_inserter.h"
#include "autonav/slam/scan_refiner.h"
#include "autonav/slam/slam.h"
#include "autonav/slam/slam_params.h"

namespace autonav::slam {
namespace {

using core::Pose2;
using core::Vec2;

TEST(ProbabilityGrid, ValuesRoundTripWithinOneStep) {
  for (float p : {0.1f, 0.25f, 0.5f, 0.75f, 0.9f})
    EXPECT_NEAR(ValueToProbability(ProbabilityToValue(p)), p, 1e-4);
  EXPECT_EQ(ValueToProbability(kUnknownValue), kMinProbability);
  EXPECT_EQ(ProbabilityToValue(0.99f), kMaxValue);  // clamped
}

TEST(ProbabilityGrid, HitAndMissMultiplyTheOdds) {
  ProbabilityGrid grid(0.1, {0, 0}, 8);
  RangeInserter inserter(0.6, 0.4);
  // One beam from (0.05, 0.05) along +x ending in the cell of (0.35, 0.05).
  RangeData data{{0.05, 0.05}, {{0.35, 0.05}}, {}, {}};
  inserter.Insert(data, &grid);
  int hi, hj, oi, oj;
  grid.CellOf({0.35, 0.05}, &hi, &hj);
  grid.CellOf({0.05, 0.05}, &oi, &oj);
  EXPECT_NEAR(grid.Probability(hi, hj), 0.6, 1e-4);  // unknown takes the hit probability
  for (int i = oi; i < hi; ++i) EXPECT_NEAR(grid.Probability(i, oj), 0.4, 1e-4);
  EXPECT_FALSE(grid.IsKnown(hi + 1, hj));  // nothing beyond the echo
  inserter.Insert(data, &grid);
  // odds 1.5 * 1.5 = 2.25 -> p = 0.6923; miss: (2/3)^2 -> p = 0.3077.
  EXPECT_NEAR(grid.Probability(hi, hj), 2.25 / 3.25, 1e-4);
  EXPECT_NEAR(grid.Probability(oi, oj), (4.0 / 9) / (13.0 / 9), 1e-4);
  // Many hits saturate at kMaxProbability and never reach certainty.
  for (int k = 0; k < 50; ++k) inserter.Insert(data, &grid);
  EXPECT_NEAR(grid.Probability(hi, hj), kMaxProbability, 1e-4);
}

TEST(ProbabilityGrid, AMissMarginKeepsTheCellsJustShortOfAnEchoUntouched) {
  ProbabilityGrid grid(0.1, {0, 0}, 16);
  RangeInserter inserter(0.6, 0.4, 0.12);
  // A beam from (0.05, 0.05) to (0.75, 0.05): misses stop at 0.63, in the cell before the echo's.
  RangeData data{{0.05, 0.05}, {{0.75, 0.05}}, {}, {}};
  inserter.Insert(data, &grid);
  int oi, oj, hi, hj;
  grid.CellOf({0.05, 0.05}, &oi, &oj);
  grid.CellOf({0.75, 0.05}, &hi, &hj);
  for (int i = oi; i < hi - 1; ++i) EXPECT_NEAR(grid.Probability(i, oj), 0.4, 1e-4) << i;
  EXPECT_FALSE(grid.IsKnown(hi - 1, hj));  // within the margin: no miss
  EXPECT_NEAR(grid.Probability(hi, hj), 0.6, 1e-4);
  // A beam shorter than the margin clears nothing.
  ProbabilityGrid short_grid(0.1, {0, 0}, 16);
  inserter.Insert({{0.05, 0.05}, {{0.14, 0.05}}, {}, {}}, &short_grid);
  EXPECT_FALSE(short_grid.IsKnown(oi, oj));
}

TEST(ProbabilityGrid, ACellChangesOncePerScan) {
  ProbabilityGrid grid(0.1, {0, 0}, 8);
  RangeInserter inserter(0.6, 0.4);
  // Two echoes in one cell and a second beam crossing it: one hit, no miss.
  RangeData data{{0.05, 0.05}, {{0.32, 0.05}, {0.34, 0.06}, {0.55, 0.05}}, {}, {}};
  inserter.Insert(data, &grid);
  int i, j;
  grid.CellOf({0.33, 0.05}, &i, &j);
  EXPECT_NEAR(grid.Probability(i, j), 0.6, 1e-4);
}

TEST(ProbabilityGrid, GrowsWithoutMovingCells) {
  ProbabilityGrid grid(0.05, {0, 0}, 4);
  grid.GrowToInclude({0.01, 0.01});
  int i, j;
  grid.CellOf({0.01, 0.01}, &i, &j);
  grid.SetProbability(i, j, 0.8f);
  grid.GrowToInclude({-3.0, 2.0});
  grid.GrowToInclude({5.0, -1.0});
  grid.CellOf({0.01, 0.01}, &i, &j);
  EXPECT_NEAR(grid.Probability(i, j), 0.8, 1e-4);
  grid.CellOf({-3.0, 2.0}, &i, &j);
  EXPECT_TRUE(grid.InBounds(i, j));
}

TEST(ProbabilityGrid, PointsOnKnownCellsKeepsWhatTheGridSawAtThePose) {
  ProbabilityGrid grid(0.1, {0, 0}, 32);
  int i, j;
  for (double x : {1.05, 1.15, 1.25}) {
    grid.CellOf({x, 0.55}, &i, &j);
    grid.SetProbability(i, j, x < 1.2 ? 0.8f : 0.2f);  // seen occupied or seen free: both known
  }
  // Robot frame points; the pose turns them by 90 degrees and moves them to (1.15, 0.25).
  const Pose2 pose{1.15, 0.25, std::numbers::pi / 2};
  const std::vector<Vec2> points{{0.3, 0.1}, {0.3, 0}, {0.3, -0.1}, {0.3, -0.2}, {0.6, 0}};
  const std::vector<Vec2> known = PointsOnKnownCells(grid, points, pose);
  // (0.3, y) lands on (1.15 - y, 0.55): x = 1.05, 1.15, 1.25 are known, 1.35 is not; (0.6, 0)
  // lands on (1.15, 0.85), unknown.
  ASSERT_EQ(known.size(), 3u);
  EXPECT_DOUBLE_EQ(known[0].y, 0.1);
  EXPECT_DOUBLE_EQ(known[2].y, -0.1);
  EXPECT_TRUE(PointsOnKnownCells(grid, points, Pose2{5, 5, 0}).empty());
}

TEST(ScanToRangeData, AShortRunOfMissingEchoesBetweenEchoesIsADropout) {
  core::LaserScan scan;
  scan.has_pose = false;
  scan.max_range = 8;
  // Echoes at 1 m; no echo on beam 1 (a run of one), beams 3-6 (four), beam 8 (the scan's end).
  scan.ranges = {1, 8, 1, 8, 8, 8, 8, 1, 8};
  RangeOptions options;
  options.dropout_run = 3;
  RangeData data = ScanToRangeData(scan, options);
  EXPECT_EQ(data.returns.size(), 3u);
  // Beam 1 clears nothing; the run of four and the unbracketed last beam are open space.
  ASSERT_EQ(data.misses.size(), 5u);
  for (const Vec2& p : data.misses) EXPECT_NEAR(core::Norm(p), options.missing_ray_length, 1e-9);
  EXPECT_NEAR(std::atan2(data.misses[0].y, data.misses[0].x), scan.BeamAngle(3), 1e-12);
  // A run of four is a dropout once dropout_run allows four; 0 keeps every miss.
  options.dropout_run = 4;
  EXPECT_EQ(ScanToRangeData(scan, options).misses.size(), 1u);
  options.dropout_run = 0;
  EXPECT_EQ(ScanToRangeData(scan, options).misses.size(), 6u);
  // Readings too close to count do not bracket a run: beam 1 stays open space.
  scan.ranges = {0.01, 8, 1};
  options.dropout_run = 3;
  EXPECT_EQ(ScanToRangeData(scan, options).misses.size(), 1u);
}

TEST(TraceCells, VisitsEveryCrossedCellInOrder) {
  ProbabilityGrid grid(1.0, {0, 0}, 16);
  std::vector<std::pair<int, int>> cells;
  Vec2 o = grid.origin();
  TraceCells(grid, {o.x + 0.5, o.y + 0.5}, {o.x + 3.5, o.y + 1.5},
             [&](int i, int j) { cells.emplace_back(i, j); });
  // From cell (0,0) to (3,1), excluding the end cell: 0,0 1,0 (crosses y=1 at x=2) 2,1? The line
  // y = 0.5 + (x - 0.5)/3 crosses y = 1 at x = 2, so the cells are (0,0) (1,0) (2,1)... but first
  // (1,0) -> (2,0) at x = 2 exactly: the tie goes to the j step.
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells.front(), std::make_pair(0, 0));
  for (size_t k = 1; k < cells.size(); ++k) {
    int di = std::abs(cells[k].first - cells[k - 1].first);
    int dj = std::abs(cells[k].second - cells[k - 1].second);
    EXPECT_EQ(di + dj, 1);  // 4-connected steps
  }
}

// A room of 6 m x 4 m with a pillar: walls set as occupied cells, free inside.
ProbabilityGrid RoomGrid(double res) {
  ProbabilityGrid grid(res, {0, 0}, 16);
  grid.GrowToInclude({-3.5, -2.5});
  grid.GrowToInclude({3.5, 2.5});
  for (int j = 0; j < grid.height(); ++j) {
    for (int i = 0; i < grid.width(); ++i) {
      Vec2 c = grid.CellCenter(i, j);
      // Two cells thick, centred on the wall lines, so the grid has no half-cell bias.
      bool wall = (std::abs(std::abs(c.x) - 3) < res && std::abs(c.y) <= 2) ||
                  (std::abs(std::abs(c.y) - 2) < res && std::abs(c.x) <= 3);
      bool pillar = std::abs(c.x - 1) < 0.2 && std::abs(c.y + 0.5) < 0.2;
      bool inside = std::abs(c.x) < 3 && std::abs(c.y) < 2;
      if (wall || pillar)
        grid.SetProbability(i, j, 0.9f);
      else if (inside)
        grid.SetProbability(i, j, 0.1f);
    }
  }
  return grid;
}

// Points on the room's walls and pillar seen from `pose`, in the robot frame.
std::vector<Vec2> RoomPoints(const Pose2& pose) {
  std::vector<Vec2> world;
  for (double t = -3; t <= 3; t += 0.1) world.push_back({t, 2}), world.push_back({t, -2});
  for (double t = -2; t <= 2; t += 0.1) world.push_back({3, t}), world.push_back({-3, t});
  for (double t = 0.8; t <= 1.2; t += 0.05) world.push_back({t, -0.3});
  std::vector<Vec2> local;
  Pose2 inverse = core::Inverse(pose);
  for (const Vec2& p : world) local.push_back(inverse.Apply(p));
  return local;
}

TEST(CorrelativeMatcher, RecoversAKnownOffset) {
  ProbabilityGrid grid = RoomGrid(0.05);
  const Pose2 truth{0.4, -0.3, 0.2};
  std::vector<Vec2> points = RoomPoints(truth);
  CorrelativeOptions options;
  options.linear_window = 0.25;  // a window that holds the 0.15 m / 0.08 rad offset
  options.angular_window = 0.35;
  // A prior weak enough for an offset four times local SLAM's typical one: at the default
  // translation_cost (25) a candidate 0.15 m off keeps only 57 % of its score.
  options.translation_cost = 4;
  ScanMatch match = MatchCorrelative(grid, points, {0.55, -0.2, 0.12}, options);
  // Within a cell and an angular step or two (the prior's pull shifts it a little).
  EXPECT_NEAR(match.pose.x, truth.x, 0.05);
  EXPECT_NEAR(match.pose.y, truth.y, 0.05);
  EXPECT_NEAR(match.pose.theta, truth.theta, 0.02);
  // The refinement goes below the cell size.
  Refinement fine = RefineScanPose(grid, points, match.pose, match.pose, {1, 0.1, 0.1, 50});
  EXPECT_NEAR(fine.pose.x, truth.x, 0.015);
  EXPECT_NEAR(fine.pose.y, truth.y, 0.015);
  EXPECT_NEAR(fine.pose.theta, truth.theta, 0.005);
}

TEST(ScanRefiner, InterpolationGradientMatchesFiniteDifferences) {
  ProbabilityGrid grid = RoomGrid(0.05);
  for (Vec2 p : {Vec2{2.97, 0.31}, Vec2{1.18, -0.33}, Vec2{-0.5, 1.96}}) {
    Vec2 g;
    InterpolateProbability(grid, p, &g);
    const double h = 1e-4;
    Vec2 unused;
    double dx = (InterpolateProbability(grid, {p.x + h, p.y}, &unused) -
                 InterpolateProbability(grid, {p.x - h, p.y}, &unused)) /
                (2 * h);
    double dy = (InterpolateProbability(grid, {p.x, p.y + h}, &unused) -
                 InterpolateProbability(grid, {p.x, p.y - h}, &unused)) /
                (2 * h);
    EXPECT_NEAR(g.x, dx, 0.02 * (1 + std::abs(dx)));
    EXPECT_NEAR(g.y, dy, 0.02 * (1 + std::abs(dy)));
  }
}

TEST(BranchAndBound, EqualsBruteForceOnRandomGrids) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> prob(0.1f, 0.9f);
  for (int trial = 0; trial < 20; ++trial) {
    ProbabilityGrid grid(0.1, {0, 0}, 16);
    grid.GrowToInclude({3.0, 3.0});
    for (int j = 0; j < grid.height(); ++j)
      for (int i = 0; i < grid.width(); ++i)
        if (rng() % 4 != 0) grid.SetProbability(i, j, prob(rng));
    std::vector<Vec2> points;
    std::uniform_real_distribution<double> coord(-0.8, 0.8);
    for (int k = 0; k < 15; ++k) points.push_back({coord(rng), coord(rng)});
    BranchAndBoundOptions options{0.6, 0.3, 0.05, 1 + trial % 5};
    PrecomputationStack stack(grid, options.depth);
    const Pose2 initial{0.3, 0.2, 0.1};
    auto fast = MatchBranchAndBound(grid, stack, points, initial, 0.3, options);
    auto brute = MatchBruteForce(grid, points, initial, 0.3, options);
    ASSERT_EQ(fast.has_value(), brute.has_value()) << trial;
    if (!fast) continue;
    EXPECT_DOUBLE_EQ(fast->score, brute->score) << trial;
  }
}

TEST(BranchAndBound, FindsTheRoomPoseFromFarAway) {
  ProbabilityGrid grid = RoomGrid(0.05);
  const Pose2 truth{-1.2, 0.7, -0.35};
  BranchAndBoundOptions options{2.0, 0.6, 0.005, 6};
  PrecomputationStack stack(grid, options.depth);
  auto match = MatchBranchAndBound(grid, stack, RoomPoints(truth), {0.3, -0.5, 0.0}, 0.5, options);
  ASSERT_TRUE(match.has_value());
  EXPECT_NEAR(match->pose.x, truth.x, 0.05);
  EXPECT_NEAR(match->pose.y, truth.y, 0.05);
  EXPECT_NEAR(match->pose.theta, truth.theta, 0.02);  // two angular steps: the walls are flat
  EXPECT_FALSE(MatchBranchAndBound(grid, stack, RoomPoints(truth), {0.3, -0.5, 0.0}, 0.95, options)
                   .has_value());
}

// A square loop of 4 x 10 poses, 1 m apart, turning left at the corners.
std::vector<Pose2> SquareLoop() {
  std::vector<Pose2> poses;
  Pose2 p;
  for (int side = 0; side < 4; ++side) {
    for (int k = 0; k < 10; ++k) {
      poses.push_back(p);
      p = core::Compose(p, {1, 0, k == 9 ? std::numbers::pi / 2 : 0});
    }
  }
  return poses;
}

TEST(PoseGraphOptimizer, ClosesASyntheticLoopExactly) {
  std::vector<Pose2> truth = SquareLoop();
  std::vector<PoseEdge> edges;
  const int n = static_cast<int>(truth.size());
  for (int k = 0; k + 1 < n; ++k)
    edges.push_back(
        {k, k + 1, core::Between(truth[k], truth[k + 1]), 0.05, 0.02, false, std::nullopt});
  edges.push_back(
      {n - 1, 0, core::Between(truth[n - 1], truth[0]), 0.02, 0.01, true, std::nullopt});
  // Start from a drifted guess: every step turned by 0.02 rad too much.
  std::vector<Pose2> poses{truth[0]};
  for (int k = 0; k + 1 < n; ++k) {
    Pose2 step = core::Between(truth[k], truth[k + 1]);
    step.theta += 0.02;
    poses.push_back(core::Compose(poses.back(), step));
  }
  OptimizePoseGraph(&poses, edges, 0, {1, 100, 1e-12});
  for (int k = 0; k < n; ++k) {
    EXPECT_NEAR(poses[k].x, truth[k].x, 1e-5) << k;
    EXPECT_NEAR(poses[k].y, truth[k].y, 1e-5) << k;
    EXPECT_NEAR(core::NormalizeAngle(poses[k].theta - truth[k].theta), 0, 1e-6) << k;
  }
}

TEST(PoseGraphOptimizer, AFullInformationEdgeConstrainsOnlyWhatItKnows) {
  // Variable 1 seen from the fixed 0 by two edges: one sure of x only (a corridor along y: its
  // information has no y part), one sure of y only. Each alone leaves the other coordinate free;
  // together they fix the pose exactly, whatever their measured values along the free axes.
  std::vector<Pose2> poses{{0, 0, 0}, {0.5, -0.5, 0.1}};
  const std::array<double, 9> across_x{100, 0, 0, 0, 1e-6, 0, 0, 0, 100};
  const std::array<double, 9> across_y{1e-6, 0, 0, 0, 100, 0, 0, 0, 100};
  std::vector<PoseEdge> edges{{0, 1, {2, 7, 0}, 1, 1, false, across_x},
                              {0, 1, {-4, 3, 0}, 1, 1, false, across_y}};
  OptimizePoseGraph(&poses, edges, 0, {1, 100, 1e-14});
  EXPECT_NEAR(poses[1].x, 2, 1e-4);
  EXPECT_NEAR(poses[1].y, 3, 1e-4);
  EXPECT_NEAR(poses[1].theta, 0, 1e-6);
}

TEST(ScanRefiner, ACorridorPinsOnlyTheAcrossDirection) {
  // Two long walls along x: the grid term's Hessian is large across (y) and tiny along (x).
  // The walls run through cell centres, so the grid's best fit is exactly at y = 0.
  ProbabilityGrid grid(0.05, {0, 0});
  RangeInserter inserter(0.75, 0.4);
  std::vector<Vec2> walls;
  for (double x = -10; x <= 10; x += 0.05)
    walls.push_back({x, 1.025}), walls.push_back({x, -0.975});
  RangeData data{{0, 0}, walls, {}, {}};
  for (int k = 0; k < 5; ++k) inserter.Insert(data, &grid);
  std::vector<Vec2> scan;
  for (double x = -4; x <= 4; x += 0.1) scan.push_back({x, 1.025}), scan.push_back({x, -0.975});
  Refinement r = RefineScanPose(grid, scan, {0, 0.02, 0}, {0, 0.02, 0}, {1, 0.01, 0.01, 50});
  EXPECT_NEAR(r.pose.y, 0, 0.01);
  EXPECT_GT(r.match_hessian[4], 100 * std::abs(r.match_hessian[0]));
}

TEST(PoseGraphOptimizer, HuberExposesAFalseLoopClosure) {
  std::vector<Pose2> truth = SquareLoop();
  const int n = static_cast<int>(truth.size());
  std::vector<PoseEdge> edges;
  for (int k = 0; k + 1 < n; ++k)
    edges.push_back(
        {k, k + 1, core::Between(truth[k], truth[k + 1]), 0.05, 0.02, false, std::nullopt});
  for (int k = 0; k < 10; ++k)  // true closures between the last side and the start
    edges.push_back(
        {n - 1 - k, 0, core::Between(truth[n - 1 - k], truth[0]), 0.02, 0.01, true, std::nullopt});
  // A false closure: node 15 "seen" 3 m and 0.5 rad away from where it is relative to node 35.
  const size_t false_edge = edges.size();
  edges.push_back({35, 15, core::Compose(core::Between(truth[35], truth[15]), {3, 1, 0.5}), 0.02,
                   0.01, true, std::nullopt});
  auto worst_error = [&](const std::vector<Pose2>& poses) {
    double worst = 0;
    for (int k = 0; k < n; ++k)
      worst = std::max(worst, std::hypot(poses[k].x - truth[k].x, poses[k].y - truth[k].y));
    return worst;
  };
  auto whitened = [](const PoseEdge& e, const std::vector<Pose2>& poses) {
    double r[3];
    EdgeError(e, poses, r);
    return std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  };
  std::vector<Pose2> robust = truth;
  OptimizePoseGraph(&robust, edges, 0, {1, 200, 1e-12});
  std::vector<PoseEdge> plain_edges = edges;
  for (PoseEdge& e : plain_edges) e.robust = false;
  std::vector<Pose2> plain = truth;
  OptimizePoseGraph(&plain, plain_edges, 0, {1, 200, 1e-12});
  // The Huber loss bends the map less than least squares does ...
  EXPECT_LT(worst_error(robust), worst_error(plain));
  // ... and leaves the false closure far off while every true edge fits: the outlier test the
  // pose graph runs (PoseGraphOptions::outlier_threshold = 8) tells them apart.
  EXPECT_GT(whitened(edges[false_edge], robust), 8);
  for (size_t k = 0; k < false_edge; ++k) EXPECT_LT(whitened(edges[k], robust), 8) << k;
  // Without it the loop closes exactly again.
  edges.pop_back();
  OptimizePoseGraph(&robust, edges, 0, {1, 200, 1e-12});
  EXPECT_LT(worst_error(robust), 1e-4);
}

TEST(PoseGraph, ANodeCountsTowardsLoopSearchesByItsNovelty) {
  RangeInserter inserter(0.55, 0.49);
  ActiveSubmaps submaps(10, 0.05, 0.05, inserter);
  PoseGraphOptions options;
  options.novelty_distance = 0.5;
  options.novelty_angle = 0.35;
  PoseGraph graph(options, submaps);
  graph.AddNode(0, {0, 0, 0}, {}, {});
  graph.AddNode(1, {0.05, 0, 0}, {}, {});      // 5 cm on: a tenth of a fresh view
  graph.AddNode(2, {1.05, 0, 0}, {}, {});      // 1 m on: a whole one
  graph.AddNode(3, {1.05, 0, 0.175}, {}, {});  // half of novelty_angle
  graph.AddNode(4, {1.05, 0, 0.175}, {}, {});  // standing still: the floor
  const auto& n = graph.nodes();
  EXPECT_DOUBLE_EQ(n[0].novelty, 1);
  EXPECT_NEAR(n[1].novelty, 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(n[2].novelty, 1);
  EXPECT_NEAR(n[3].novelty, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(n[4].novelty, 0.05);
  options.novelty_distance = 0;  // off: every node counts fully
  PoseGraph off(options, submaps);
  off.AddNode(0, {0, 0, 0}, {}, {});
  off.AddNode(1, {0.05, 0, 0}, {}, {});
  EXPECT_DOUBLE_EQ(off.nodes()[1].novelty, 1);
}

// A pose graph of `count` nodes `step` metres apart along x, with no echoes (nothing to match),
// and a submap every 2 nodes, each finished at 4.
struct StraightRun {
  StraightRun(const PoseGraphOptions& options, int count, double step = 1)
      : graph(options, submaps) {
    for (int k = 0; k < count; ++k) {
      const Pose2 pose{step * k, 0, 0};
      graph.AddNode(k, pose, {}, submaps.Insert({pose.position(), {}, {}, {}}));
      graph.SubmapsFinished(submaps.just_finished());
    }
  }
  RangeInserter inserter{0.55, 0.49};
  ActiveSubmaps submaps{2, 0.05, 0.05, inserter};
  PoseGraph graph;
};

TEST(PoseGraph, LearnsTheDriftRateItAllowsFromVerifiedClosures) {
  PoseGraphOptions options;
  options.drift_translation = 0.3;
  options.drift_per_metre = 0.05;
  options.drift_learn_factor = 2;
  options.drift_min_per_metre = 0.02;
  options.drift_sparse_step = 0;  // nodes 1 m apart are a sparse log: the test below
  StraightRun run(options, 10);
  PoseGraph& graph = run.graph;
  // No closure yet: the floor, 0.3 + 0.02 · 50 m.
  EXPECT_NEAR(graph.DriftRate(), 0.02, 1e-12);
  EXPECT_NEAR(graph.DriftWindow(50).linear_window, 1.3, 1e-12);
  const Pose2 here = graph.nodes()[9].global;
  // 0.8 m of correction needs (0.8 - 0.3) / 0.02 = 25 m of graph; submap 0 is 7.5 m away.
  EXPECT_FALSE(graph.WithinDrift(9, 0, core::Compose(here, {0.8, 0, 0})));
  EXPECT_FALSE(graph.WithinDrift(9, 0, core::Compose(here, {0.6, 0, 0})));
  Constraint loop;
  loop.kind = Constraint::Kind::kLoop;
  loop.node = 9;
  loop.drift_rate = 0.005;  // below half the floor: the floor stays
  graph.AddConstraint(loop);
  EXPECT_NEAR(graph.DriftRate(), 0.02, 1e-12);
  loop.drift_rate = 0.015;  // twice that, 0.03, is the rate now
  loop.verified = false;    // ... but only once verified
  graph.AddConstraint(loop);
  EXPECT_NEAR(graph.DriftRate(), 0.02, 1e-12);
  loop.verified = true;
  graph.AddConstraint(loop);
  EXPECT_NEAR(graph.DriftRate(), 0.03, 1e-12);
  EXPECT_NEAR(graph.DriftWindow(50).linear_window, 1.8, 1e-12);
  loop.drift_rate = 0.04;  // twice that is beyond drift_per_metre, the cap
  graph.AddConstraint(loop);
  EXPECT_NEAR(graph.DriftRate(), 0.05, 1e-12);
  // 0.6 m now needs (0.6 - 0.3) / 0.05 = 6 m of graph, and there are 7.5.
  EXPECT_TRUE(graph.WithinDrift(9, 0, core::Compose(here, {0.6, 0, 0})));
}

TEST(PoseGraph, ASparseLogGetsTheSparseDriftRateBeforeAnyClosure) {
  PoseGraphOptions options;
  options.drift_min_per_metre = 0.035;
  options.drift_sparse_step = 0.3;
  options.drift_sparse_per_metre = 0.06;
  EXPECT_NEAR(StraightRun(options, 20, 0.1).graph.DriftRate(), 0.035, 1e-12);  // a 5 Hz log
  StraightRun run(options, 20, 0.7);  // 0.7 m a node: a Radish log
  const PoseGraph& sparse = run.graph;
  EXPECT_NEAR(sparse.DriftRate(), 0.06, 1e-12);
  // 1.2 m of correction from node 19 to submap 0 (12.25 m of graph: node 19 at 13.3 m, submap 0
  // centred on its nodes 0-3): (1.2 - 0.3) / 0.06 = 15 m needed, too far; 0.9 m needs 10 m.
  const Pose2 here = sparse.nodes()[19].global;
  EXPECT_FALSE(sparse.WithinDrift(19, 0, core::Compose(here, {1.2, 0, 0})));
  EXPECT_TRUE(sparse.WithinDrift(19, 0, core::Compose(here, {0.9, 0, 0})));
  EXPECT_NEAR(sparse.GraphDistance(19, 0, std::numeric_limits<double>::infinity()), 12.25, 1e-9);
  options.drift_learn_factor = 0;  // no learning: drift_per_metre throughout, sparse or not
  EXPECT_NEAR(StraightRun(options, 20, 0.7).graph.DriftRate(), options.drift_per_metre, 1e-12);
}

TEST(PoseGraph, TheDensePassSkipsNodesThatHaveHardlyMovedSinceTheLastOneItSearched) {
  PoseGraphOptions options;
  options.dense_node_step = 0;  // every node
  auto dense_searches = [](StraightRun& run) {
    const long long before = run.graph.counts().searches;
    run.graph.DenseSearch();
    return run.graph.counts().searches - before;
  };
  StraightRun every(options, 20, 0.1);  // nodes 0.1 m apart, as in a 5 Hz log
  const long long all = dense_searches(every);
  options.dense_node_step = 0.35;
  options.dense_node_turn = 0.25;
  StraightRun spaced(options, 20, 0.1);
  // Nodes 0, 4, 8, 12 and 16 (0.4 m apart) are searched: a quarter of the searches.
  EXPECT_GT(all, 0);
  EXPECT_EQ(4 * dense_searches(spaced), all);
  StraightRun sparse(options, 20, 0.7);  // nodes 0.7 m apart: every one searched
  options.dense_node_step = 0;
  StraightRun sparse_all(options, 20, 0.7);
  EXPECT_EQ(dense_searches(sparse), dense_searches(sparse_all));
}

TEST(PoseGraph, GatesALoopClosureThatAsksForMoreCorrectionThanDriftAlongTheGraph) {
  PoseGraphOptions options;
  options.drift_translation = 0.3;
  options.drift_per_metre = 0.05;
  options.drift_learn_factor = 0;  // the fixed rate (the learned one: the test below)
  StraightRun run(options, 40);    // 40 nodes 1 m apart
  PoseGraph& graph = run.graph;
  const ActiveSubmaps& submaps = run.submaps;
  const int last = 39;
  // Submap 0 holds nodes 0..3: it sits 1.5 m along the trajectory, 37.5 m from the last node.
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NEAR(graph.GraphDistance(last, 0, inf), 37.5, 1e-9);
  EXPECT_EQ(graph.GraphDistance(last, 0, 10), inf);  // farther than the bound
  const Pose2 here = graph.nodes()[last].global;
  // 1 m of correction needs (1 - 0.3) / 0.05 = 14 m of graph: there are 37.5. 2.5 m needs 44.
  EXPECT_TRUE(graph.WithinDrift(last, 0, core::Compose(here, {1, 0, 0})));
  EXPECT_FALSE(graph.WithinDrift(last, 0, core::Compose(here, {0, 2.5, 0})));
  EXPECT_TRUE(graph.WithinDrift(last, 0, core::Compose(here, {0.2, 0, 0.05})));
  // The online search looks no farther than that: 0.3 + 0.05 · 37.5 m, 0.1 + 0.01 · 37.5 rad.
  const BranchAndBoundOptions window = graph.DriftWindow(37.5);
  EXPECT_NEAR(window.linear_window, 2.175, 1e-12);
  EXPECT_NEAR(window.angular_window, 0.475, 1e-12);
  // A pair far apart through the graph gets the widest window, the whole usual angular one.
  EXPECT_EQ(graph.DriftWindow(inf).linear_window, options.max_linear_window);
  EXPECT_EQ(graph.DriftWindow(inf).angular_window, options.search.angular_window);
  EXPECT_NEAR(graph.DriftWindow(200).linear_window, 10.3, 1e-12);
  // One search from a vertex gives every vertex's distance: the same as one search per pair.
  const int node_count = static_cast<int>(graph.nodes().size());
  const std::vector<double> from_last = graph.GraphDistances(last, inf);
  const std::vector<double> from_submap = graph.GraphDistances(node_count + 3, inf);
  for (int s = 0; s < 19; ++s)
    EXPECT_DOUBLE_EQ(from_last[node_count + s], graph.GraphDistance(last, s, inf)) << s;
  for (int n = 0; n < node_count; ++n)
    EXPECT_DOUBLE_EQ(from_submap[n], graph.GraphDistance(n, 3, inf)) << n;
  EXPECT_EQ(graph.GraphDistances(last, 10)[node_count], inf);  // submap 0, beyond the bound
  // A verified loop closure from the last node to submap 0 ties them, once it is optimised.
  graph.AddConstraint({Constraint::Kind::kLoop, 0, last,
                       core::Between(submaps.all()[0]->local_pose, here), 0.9, false, true,
                       std::nullopt});
  EXPECT_NEAR(graph.GraphDistance(last, 0, inf), 37.5, 1e-9);
  graph.Optimize(10, false);
  EXPECT_NEAR(graph.GraphDistance(last, 0, inf), 0, 1e-9);
  EXPECT_NEAR(graph.GraphDistance(last - 5, 0, inf), 5, 1e-9);
  // Now the same 1 m is more than drift can explain.
  EXPECT_FALSE(graph.WithinDrift(last, 0, core::Compose(here, {1, 0, 0})));
  EXPECT_TRUE(graph.WithinDrift(last, 0, core::Compose(here, {0.25, 0, 0})));
}

TEST(Slam, AnInjectedFalseLoopClosureIsRemovedAndTheMapKept) {
  const std::string log = std::string(AUTONAV_TEST_DATA) + "/carmen/intel-head.log";
  std::vector<core::LaserScan> scans = io::ReadScanLog(log).scans;
  ASSERT_EQ(scans.size(), 12u);
  Slam slam(SlamOptions{});
  for (const core::LaserScan& scan : scans) slam.AddScan(scan);
  slam.Finish();
  PoseGraph& graph = slam.pose_graph();
  const std::vector<PoseGraphNode> before = graph.nodes();
  const int last = static_cast<int>(graph.nodes().size()) - 1;
  ASSERT_GT(last, 5);
  // The last node "seen" 2 m and 0.4 rad away from where it is in submap 0.
  core::Pose2 truth = core::Between(graph.SubmapGlobal(0), graph.nodes()[last].global);
  graph.AddConstraint({Constraint::Kind::kLoop, 0, last, core::Compose(truth, {2, -1, 0.4}), 0.9,
                       false, true, std::nullopt});
  const long long removed = graph.counts().removed;
  graph.Optimize(100, true);
  EXPECT_EQ(graph.counts().removed, removed + 1);
  // The graph's poses (not the refined trajectory) are where they were without it.
  for (size_t k = 0; k < before.size(); ++k) {
    EXPECT_NEAR(graph.nodes()[k].global.x, before[k].global.x, 0.01) << k;
    EXPECT_NEAR(graph.nodes()[k].global.y, before[k].global.y, 0.01) << k;
  }
}

TEST(KnownPoses, ScansWithOneTimeForAllTakeThePosesInSequence) {
  // Some Radish logs carry the same time (0) on every scan: the known poses must still be taken
  // in order, not all the first one.
  const std::string log = std::string(AUTONAV_TEST_DATA) + "/carmen/intel-head.log";
  std::vector<core::LaserScan> scans = io::ReadScanLog(log).scans;
  core::Trajectory known;
  for (size_t k = 0; k < scans.size(); ++k) {
    scans[k].t = 0;
    known.poses.push_back({0, 1.0 * k, 0, 0});
  }
  PosedScans posed = PairWithKnownPoses(scans, known, 0.05, SlamOptions{});
  ASSERT_EQ(posed.poses.size(), scans.size());
  for (size_t k = 0; k < scans.size(); ++k) EXPECT_DOUBLE_EQ(posed.poses[k].x, 1.0 * k) << k;
}

TEST(SlamParams, RejectsUnknownNamesAndBadValues) {
  SlamOptions options;
  SetSlamParam(&options, "scans_per_submap", "12");
  EXPECT_EQ(options.local.scans_per_submap, 12);
  SetSlamParam(&options, "loop_min_score", "0.6");
  EXPECT_DOUBLE_EQ(options.global.min_score, 0.6);
  EXPECT_THROW(SetSlamParam(&options, "no_such", "1"), core::UsageError);
  EXPECT_THROW(SetSlamParam(&options, "hit", "0.3"), core::UsageError);
  EXPECT_THROW(SetSlamParam(&options, "scans_per_submap", "1.5"), core::UsageError);
}

}  // namespace
}  // namespace autonav::slam
