// SPDX-License-Identifier: MIT
// an-slam on synthetic logs of a large open hall: sparse scans (1 m apart, as the Radish logs'),
// long ranges, noisy odometry, and a log without odometry at all.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "autonav/core/laser_scan.h"
#include "autonav/core/pose2.h"
#include "autonav/slam/range_data.h"
#include "autonav/slam/run.h"
#include "autonav/slam/self_check.h"
#include "autonav/slam/slam.h"

namespace autonav::slam {
namespace {

using core::Pose2;
using core::Vec2;

constexpr double kPi = std::numbers::pi;
constexpr double kNoEcho = 81.83;  // a SICK LMS's reading without an echo

struct Segment {
  Vec2 a, b;
};

// A 40 m x 30 m hall with irregularly placed pillars and wall stubs: most of what a scan sees is
// tens of metres away, as in the Radish logs' open spaces.
std::vector<Segment> Hall() {
  std::vector<Segment> walls = {{{-20, -15}, {20, -15}}, {{20, -15}, {20, 15}},
                                {{20, 15}, {-20, 15}},   {{-20, 15}, {-20, -15}},
                                {{-20, 4}, {-16, 4}},    {{12, 15}, {12, 11}},
                                {{20, -6}, {17, -6}}};
  const Vec2 pillars[] = {{-12, -7}, {-5, -8.5}, {3, -6.5}, {11, -8}, {-9, 6},
                          {-1, 7.5}, {7, 5.5},   {13, 8},   {0, 0},   {-14, 1}};
  for (const Vec2& c : pillars) {
    const double h = 0.3;
    walls.push_back({{c.x - h, c.y - h}, {c.x + h, c.y - h}});
    walls.push_back({{c.x + h, c.y - h}, {c.x + h, c.y + h}});
    walls.push_back({{c.x + h, c.y + h}, {c.x - h, c.y + h}});
    walls.push_back({{c.x - h, c.y + h}, {c.x - h, c.y - h}});
  }
  return walls;
}

// The range along the ray from p in direction a to the nearest segment, or kNoEcho.
double CastRay(const std::vector<Segment>& walls, Vec2 p, double a, double max_range) {
  const Vec2 d{std::cos(a), std::sin(a)};
  double best = max_range;
  for (const Segment& s : walls) {
    const Vec2 e{s.b.x - s.a.x, s.b.y - s.a.y};
    const double den = d.x * e.y - d.y * e.x;
    if (std::abs(den) < 1e-12) continue;
    const Vec2 w{s.a.x - p.x, s.a.y - p.y};
    const double t = (w.x * e.y - w.y * e.x) / den;  // along the ray
    const double u = (w.x * d.y - w.y * d.x) / den;  // along the segment
    if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
  }
  return best < max_range ? best : kNoEcho;
}

// A rectangular loop through the hall, `step` metres between scans, turning at the corners in
// steps of at most `turn_step`.
std::vector<Pose2> LoopPath(double step, double turn_step) {
  const Vec2 corners[] = {{-15, -11}, {15, -11}, {15, 10}, {-15, 10}};
  std::vector<Pose2> path;
  for (int c = 0; c < 4; ++c) {
    const Vec2 a = corners[c], b = corners[(c + 1) % 4];
    const double heading = std::atan2(b.y - a.y, b.x - a.x);
    if (!path.empty()) {  // turn on the spot towards the next side
      const double from = path.back().theta;
      const double turn = core::NormalizeAngle(heading - from);
      const int n = static_cast<int>(std::ceil(std::abs(turn) / turn_step));
      for (int k = 1; k < n; ++k) path.push_back({a.x, a.y, from + turn * k / n});
    }
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    for (double s = 0; s < length - 1e-9; s += step)
      path.push_back({a.x + s * std::cos(heading), a.y + s * std::sin(heading), heading});
  }
  path.push_back({corners[0].x, corners[0].y, path.back().theta});
  return path;
}

// Scans along `path`: 181 beams over 180°, 80 m, 1 cm range noise; odometry from the true motion
// with `noise` (0: exact) of its per-step error, starting at the true first pose, or every scan
// at (0, 0, 0) when `odometry` is false.
std::vector<core::LaserScan> Scans(const std::vector<Pose2>& path, double noise, bool odometry) {
  const std::vector<Segment> walls = Hall();
  std::mt19937 rng(7);
  std::normal_distribution<double> gauss(0, 1);
  std::vector<core::LaserScan> scans;
  Pose2 odom = path.front();
  for (size_t k = 0; k < path.size(); ++k) {
    if (k > 0) {
      const Pose2 m = core::Between(path[k - 1], path[k]);
      const double d = std::hypot(m.x, m.y);
      // About 5 % of the distance along, 2 % across, 2° per metre and 5 % of a turn.
      const Pose2 error{noise * 0.05 * d * gauss(rng), noise * 0.02 * d * gauss(rng),
                        noise * (0.035 * d + 0.05 * std::abs(m.theta)) * gauss(rng)};
      odom = core::Compose(odom, core::Compose(m, error));
    }
    core::LaserScan s;
    s.t = static_cast<double>(k);
    s.max_range = kNoEcho;
    s.angular_resolution = kPi / 180;
    for (int b = 0; b < 181; ++b) {
      const double r = CastRay(walls, path[k].position(), path[k].theta + s.BeamAngle(b), 80);
      s.ranges.push_back(r < kNoEcho ? r + 0.01 * gauss(rng) : r);
    }
    s.robot_pose = s.laser_pose = odometry ? odom : Pose2{};
    scans.push_back(std::move(s));
  }
  return scans;
}

struct StepErrors {
  double max_rotation = 0, max_translation = 0, max_position = 0;
};

// Per-step motion errors of `poses` against `truth`, and the largest position error (the map
// frame is the first scan's odometry frame, so a log whose odometry starts at the truth needs
// no alignment; otherwise `align` moves the estimate's first pose onto the truth's).
StepErrors Compare(const std::vector<Pose2>& poses, const std::vector<Pose2>& truth, bool align) {
  StepErrors e;
  const Pose2 shift = align ? core::Compose(truth.front(), core::Inverse(poses.front())) : Pose2{};
  for (size_t k = 0; k < truth.size(); ++k) {
    const Pose2 p = core::Compose(shift, poses[k]);
    e.max_position = std::max(e.max_position, std::hypot(p.x - truth[k].x, p.y - truth[k].y));
    if (k == 0) continue;
    const Pose2 d =
        core::Between(core::Between(truth[k - 1], truth[k]), core::Between(poses[k - 1], poses[k]));
    e.max_rotation = std::max(e.max_rotation, std::abs(d.theta));
    e.max_translation = std::max(e.max_translation, std::hypot(d.x, d.y));
  }
  return e;
}

std::vector<Pose2> Poses(const core::Trajectory& t) {
  std::vector<Pose2> out;
  for (const core::TimedPose& p : t.poses) out.push_back({p.x, p.y, p.theta});
  return out;
}

TEST(SparseHall, ScanMatchingHoldsOneMetreStepsInALargeOpenHall) {
  const std::vector<Pose2> path = LoopPath(1.0, kPi / 4);
  const std::vector<core::LaserScan> scans = Scans(path, 1, true);
  std::vector<Pose2> odometry;
  for (const core::LaserScan& s : scans) odometry.push_back(s.robot_pose);
  const StepErrors odo = Compare(odometry, path, false);
  // The odometry is as bad per step as the Radish logs' noisy one.
  EXPECT_GT(odo.max_rotation, 4 * kPi / 180);
  EXPECT_GT(odo.max_position, 1.0);

  SlamOptions options;
  options.range.max_range = 80;  // the whole lidar range
  SlamResult result = RunSlam(scans, options);
  ASSERT_EQ(result.trajectory.poses.size(), path.size());
  EXPECT_FALSE(result.no_odometry);
  const StepErrors slam = Compare(Poses(result.trajectory), path, false);
  EXPECT_LT(slam.max_rotation, 0.5 * kPi / 180);
  EXPECT_LT(slam.max_translation, 0.05);
  EXPECT_LT(slam.max_position, 0.15);
}

TEST(SparseHall, AHeadingTheOdometryNeverTurnedIsSearchedForAndReported) {
  // The odometry reports a 23° turn that never happened (and is 23° off from then on): beyond
  // the window the motion grows it to, so the match there scores poorly, is searched again in
  // the widest window, and the step shows up as a jump away from the odometry.
  const std::vector<Pose2> path = LoopPath(1.0, kPi / 4);
  std::vector<core::LaserScan> scans = Scans(path, 1, true);
  const size_t glitch = 20;
  const Pose2 before = scans[glitch - 1].robot_pose;
  for (size_t k = glitch; k < scans.size(); ++k) {
    const Pose2 rel = core::Between(before, scans[k].robot_pose);
    scans[k].robot_pose = scans[k].laser_pose =
        core::Compose(core::Compose(before, Pose2{0, 0, 0.4}), rel);
  }
  SlamOptions options;
  options.range.max_range = 80;
  SlamResult result = RunSlam(scans, options);
  const StepErrors slam = Compare(Poses(result.trajectory), path, false);
  EXPECT_LT(slam.max_position, 0.15);
  EXPECT_LT(slam.max_rotation, 0.5 * kPi / 180);
  EXPECT_EQ(result.check.jumps, 1) << result.check.Verdict();
  EXPECT_DOUBLE_EQ(result.check.largest_jump_t, scans[glitch].t);
  // Without the gate the map turns 23° there and nothing says so.
  options.local.poor_match_ratio = 0;
  SlamResult blind = RunSlam(scans, options);
  EXPECT_GT(Compare(Poses(blind.trajectory), path, false).max_position, 5.0);
  EXPECT_EQ(blind.check.jumps, 0);
}

TEST(SparseHall, ALogWithoutOdometryIsMappedByScanMatchingAlone) {
  // Scans 0.1 m and at most 10° apart (a 10 Hz lidar on a robot at 1 m/s): without odometry the
  // motion between scans comes from the scans alone, from a constant-velocity guess.
  const std::vector<Pose2> path = LoopPath(0.1, 10 * kPi / 180);
  const std::vector<core::LaserScan> scans = Scans(path, 0, false);
  EXPECT_TRUE(HasNoOdometry(scans));
  SlamOptions options;
  options.range.max_range = 80;
  SlamResult result = RunSlam(scans, options);
  ASSERT_EQ(result.trajectory.poses.size(), path.size());
  EXPECT_TRUE(result.no_odometry);
  // Without odometry the map frame is wherever the first scan is: compare after moving the first
  // pose onto the truth's.
  // The first steps start from a guess of no motion.
  const StepErrors slam = Compare(Poses(result.trajectory), path, true);
  EXPECT_LT(slam.max_rotation, 0.5 * kPi / 180);
  EXPECT_LT(slam.max_translation, 0.1);
  EXPECT_LT(slam.max_position, 0.3);
}

TEST(SparseHall, OdometryIsMissingOnlyWhenEveryScanHasTheSamePose) {
  const std::vector<Pose2> path = LoopPath(1.0, kPi / 4);
  std::vector<core::LaserScan> scans = Scans(path, 1, true);
  EXPECT_FALSE(HasNoOdometry(scans));
  for (core::LaserScan& s : scans) s.robot_pose = {1, 2, 3};  // one pose, not only zero
  EXPECT_TRUE(HasNoOdometry(scans));
  for (core::LaserScan& s : scans) s.has_pose = false;  // RAWLASER1 without ODOM
  EXPECT_TRUE(HasNoOdometry(scans));
  scans.resize(1);  // a single scan says nothing
  EXPECT_FALSE(HasNoOdometry(scans));
}

TEST(SelfCheck, ASecondLapOffByAFewDecimetresDisagreesWithTheFirst) {
  // Two laps of the hall; the check compares each place with the other lap's scans there.
  std::vector<Pose2> path = LoopPath(1.0, kPi / 4);
  const size_t lap = path.size();
  path.insert(path.end(), path.begin() + 1, path.end());
  const std::vector<core::LaserScan> scans = Scans(path, 0, true);
  std::vector<RangeData> data;
  std::vector<double> travel;
  for (size_t k = 0; k < scans.size(); ++k) {
    data.push_back(ScanToRangeData(scans[k], RangeOptions{}));
    travel.push_back(k == 0 ? 0
                            : travel.back() +
                                  std::hypot(path[k].x - path[k - 1].x, path[k].y - path[k - 1].y));
  }
  SelfCheck right = CheckRevisits(data, path, travel, SelfCheckOptions{});
  EXPECT_TRUE(right.consistent) << right.Verdict();
  EXPECT_GT(right.compared, 50);
  EXPECT_EQ(right.disagreeing, 0) << right.Verdict();
  // The second lap 0.25 m and 1° off: a doubled wall, what a loop that did not close leaves.
  std::vector<Pose2> doubled = path;
  for (size_t k = lap; k < doubled.size(); ++k)
    doubled[k] = core::Compose(Pose2{0.25, 0, 0.0175}, doubled[k]);
  SelfCheck wrong = CheckRevisits(data, doubled, travel, SelfCheckOptions{});
  EXPECT_FALSE(wrong.consistent) << wrong.Verdict();
  EXPECT_GT(wrong.disagreeing, wrong.compared / 2) << wrong.Verdict();
  EXPECT_NE(wrong.Verdict().find("INCONSISTENT"), std::string::npos);
  EXPECT_TRUE(wrong.failed());
  // Only a tenth of the second lap off: a few places disagree, the map is doubtful.
  std::vector<Pose2> part = path;
  for (size_t k = lap; k < lap + (path.size() - lap) / 10; ++k)
    part[k] = core::Compose(Pose2{0.25, 0, 0.0175}, part[k]);
  SelfCheck some = CheckRevisits(data, part, travel, SelfCheckOptions{});
  EXPECT_FALSE(some.consistent) << some.Verdict();
  EXPECT_TRUE(some.doubtful) << some.Verdict();
  EXPECT_FALSE(some.failed());
  EXPECT_NE(some.Verdict().find("DOUBTFUL"), std::string::npos);
}

TEST(SelfCheck, AStepUnlikeTheOdometryIsAJump) {
  const std::vector<Pose2> odometry = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  std::vector<Pose2> slam = {{0, 0, 0}, {1.05, 0, 0}, {2.05, 0, 0}, {3.05, 0.02, 0}};
  const std::vector<double> times = {10, 11, 12, 13};
  SelfCheck close;
  CompareWithOdometry(times, odometry, slam, SelfCheckOptions{}, &close);
  EXPECT_EQ(close.steps, 3);
  EXPECT_EQ(close.jumps, 0);
  EXPECT_NEAR(close.largest_step_translation, 0.05, 1e-9);
  EXPECT_EQ(close.Verdict().find("worst at"), std::string::npos) << close.Verdict();
  // The third scan 0.8 m off where the odometry put it: the steps into and out of it jump.
  slam[2] = {2.05, 0.8, 0};
  SelfCheck jumped;
  CompareWithOdometry(times, odometry, slam, SelfCheckOptions{}, &jumped);
  EXPECT_EQ(jumped.jumps, 2);
  EXPECT_DOUBLE_EQ(jumped.largest_jump_t, 12);
  EXPECT_NE(jumped.Verdict().find("2 of 3 steps jump away from the odometry"), std::string::npos)
      << jumped.Verdict();
  // A turn of 20° that the odometry did not see.
  slam = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0.35}, {3, 0, 0.35}};
  SelfCheck turned;
  CompareWithOdometry(times, odometry, slam, SelfCheckOptions{}, &turned);
  EXPECT_EQ(turned.jumps, 1);  // the step after it goes on 0.35 m aside: no jump
}

}  // namespace
}  // namespace autonav::slam
