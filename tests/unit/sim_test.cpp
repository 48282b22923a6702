// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include "autonav/core/error.h"
#include "autonav/io/carmen_log.h"
#include "autonav/io/map_io.h"
#include "autonav/sim/corrupt.h"
#include "autonav/sim/explore.h"
#include "autonav/sim/follow.h"
#include "autonav/sim/odometry.h"
#include "autonav/sim/pure_pursuit.h"
#include "autonav/sim/ray_caster.h"
#include "autonav/sim/sim_options.h"
#include "autonav/sim/simulator.h"
#include "error_of.h"
#include "scratch_dir.h"

namespace autonav::sim {
namespace {

using autonav::testing::ErrorOf;
using core::Pose2;
using core::Vec2;

const std::string kMaps = AUTONAV_TEST_DATA "/maps/";
const std::string kCarmen = AUTONAV_TEST_DATA "/carmen/";
constexpr double kInf = std::numeric_limits<double>::infinity();

// The entry distance of the ray o + t d (t >= 0, |d| = 1) into the closed square r, or infinity:
// the slab method, independent of the DDA under test.
double SlabEntry(Vec2 o, Vec2 d, const core::Rect& r) {
  double t0 = 0, t1 = kInf;
  const double lo[2] = {r.xmin, r.ymin}, hi[2] = {r.xmax, r.ymax};
  const double p[2] = {o.x, o.y}, v[2] = {d.x, d.y};
  for (int a = 0; a < 2; ++a) {
    if (v[a] == 0) {
      if (p[a] < lo[a] || p[a] > hi[a]) return kInf;
      continue;
    }
    double ta = (lo[a] - p[a]) / v[a], tb = (hi[a] - p[a]) / v[a];
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  return t0 <= t1 ? t0 : kInf;
}

// The range of every blocked square's nearest entry point, capped at max_range.
double BruteForceCast(const grid::Map& map, Vec2 o, double angle, double max_range) {
  const Vec2 d{std::cos(angle), std::sin(angle)};
  double best = max_range;
  for (int j = 0; j < map.height(); ++j) {
    for (int i = 0; i < map.width(); ++i) {
      if (map.at(i, j) == grid::Cell::kFree) continue;
      best = std::min(best, SlabEntry(o, d, map.CellRect(i, j)));
    }
  }
  return best;
}

grid::Map RandomMap(uint64_t seed) {
  grid::Map map(60, 50, 0.1, {-1, 2});
  Random rng(seed);
  for (int j = 0; j < map.height(); ++j) {
    for (int i = 0; i < map.width(); ++i) {
      double u = rng.Uniform();
      map.set(i, j,
              u < 0.08  ? grid::Cell::kOccupied
              : u < 0.1 ? grid::Cell::kUnknown
                        : grid::Cell::kFree);
    }
  }
  return map;
}

TEST(RayCasterTest, MatchesABruteForceCast) {
  grid::Map map = RandomMap(7);
  RayCaster caster(map);
  Random rng(11);
  int hits = 0;
  for (int k = 0; k < 400; ++k) {
    int i = static_cast<int>(rng.Uniform() * map.width());
    int j = static_cast<int>(rng.Uniform() * map.height());
    if (map.at(i, j) != grid::Cell::kFree) continue;
    core::Rect c = map.CellRect(i, j);
    Vec2 o{rng.Uniform(c.xmin, c.xmax), rng.Uniform(c.ymin, c.ymax)};
    double angle = rng.Uniform(-std::numbers::pi, std::numbers::pi);
    double max_range = rng.Uniform(0.5, 4);
    std::vector<std::pair<int, int>> visited;
    int hi = -1, hj = -1;
    double range = caster.Cast(
        o, angle, max_range, [&](int a, int b) { visited.emplace_back(a, b); }, &hi, &hj);
    ASSERT_NEAR(range, BruteForceCast(map, o, angle, max_range), 1e-9) << "ray " << k;
    ASSERT_EQ(visited.front(), std::make_pair(i, j));
    for (auto [a, b] : visited) ASSERT_EQ(map.at(a, b), grid::Cell::kFree);
    if (range < max_range) {
      ++hits;
      ASSERT_GE(hi, 0);
      EXPECT_NE(map.at(hi, hj), grid::Cell::kFree);
    }
  }
  EXPECT_GT(hits, 100);
}

TEST(RayCasterTest, OriginInABlockedCellReadsZero) {
  grid::Map map(4, 4, 1, {0, 0});
  map.set(1, 1, grid::Cell::kOccupied);
  RayCaster caster(map);
  EXPECT_EQ(caster.Cast({1.5, 1.5}, 0.3, 5), 0);
  EXPECT_DOUBLE_EQ(caster.Cast({0.5, 1.5}, 0, 5), 0.5);
  EXPECT_DOUBLE_EQ(caster.Cast({0.5, 1.5}, std::numbers::pi, 5), 5);  // off the map: free
  map.set(1, 1, grid::Cell::kUnknown);
  RayCaster unknown_free(map, false);
  EXPECT_DOUBLE_EQ(unknown_free.Cast({0.5, 1.5}, 0, 5), 5);
}

TEST(SimulatorTest, NoiselessRangesEqualAnIndependentCast) {
  grid::Map map = io::ReadMap(kMaps + "door.yaml");
  SimOptions o;
  o.NoiseOff();
  o.robot.radius = 0.15;
  o.lidar.beams = 37;
  o.lidar.fov = 270;
  o.lidar.offset = {0.1, 0.05, 0.2};
  World world(map, o.robot.radius);
  Simulator sim(o, world, {0.5, 0.6, 0.3}, nullptr, nullptr);
  sim.Start();
  int scans = 0;
  for (int step = 0; step < 300; ++step) {
    if (step == 0 || sim.Step(0.3, step < 150 ? 0.4 : -0.6).scan) {
      const Pose2 laser = core::Compose(sim.truth(), o.lidar.offset);
      for (int k = 0; k < o.lidar.beams; ++k) {
        double angle = laser.theta + sim.lidar().BeamAngle(k);
        ASSERT_NEAR(sim.scan().ranges[k], BruteForceCast(map, laser.position(), angle, 8), 1e-9);
      }
      ++scans;
    }
  }
  EXPECT_EQ(scans, 15);  // t = 0, 0.2, ..., 2.8
}

TEST(SimulatorTest, NoiselessOdometryEqualsTruth) {
  grid::Map map = io::ReadMap(kMaps + "door.yaml");
  SimOptions o;
  o.NoiseOff();
  o.robot.radius = 0.15;
  World world(map, o.robot.radius);
  std::ostringstream log_text;
  io::CarmenLogWriter log(log_text);
  core::Trajectory truth;
  Simulator sim(o, world, {0.5, 0.6, 0.3}, &log, &truth);
  sim.Start();
  for (int step = 0; step < 400; ++step) {
    sim.Step(0.4, std::sin(step * 0.02));
    ASSERT_NEAR(sim.odometry().x, sim.truth().x, 1e-9);
    ASSERT_NEAR(sim.odometry().y, sim.truth().y, 1e-9);
    ASSERT_NEAR(core::NormalizeAngle(sim.odometry().theta - sim.truth().theta), 0, 1e-9);
  }
  // The log's odometry poses, as printed, are the truth at every scan.
  std::istringstream in(log_text.str());
  io::CarmenLogReader reader(in, "log");
  io::CarmenMessage m;
  size_t k = 0;
  while (reader.Next(&m)) {
    if (m.kind != io::CarmenMessage::Kind::kLaser) continue;
    ASSERT_LT(k, truth.poses.size());
    EXPECT_NEAR(m.laser.robot_pose.x, truth.poses[k].x, 1e-6);
    EXPECT_NEAR(m.laser.robot_pose.y, truth.poses[k].y, 1e-6);
    EXPECT_DOUBLE_EQ(m.laser.t, truth.poses[k].t);
    ++k;
  }
  EXPECT_EQ(k, truth.poses.size());
  EXPECT_EQ(k, 21u);
}

TEST(OdometryTest, NoiseHasTheModelsSpread) {
  OdometryNoise n;  // alpha 0.05, 0.01, 0.05, 0.01 and a 1% rotation scale
  Random rng(3);
  const int count = 20000;
  double sx = 0, sxx = 0, sth = 0, stt = 0;
  for (int k = 0; k < count; ++k) {
    Pose2 r = SampleOdometry({0.05, 0, 0}, n, rng);
    sx += r.x;
    sxx += r.x * r.x;
    sth += r.theta;
    stt += r.theta * r.theta;
  }
  const double mx = sx / count, mth = sth / count;
  EXPECT_NEAR(mx, 0.05, 1e-3);
  EXPECT_NEAR(std::sqrt(sxx / count - mx * mx), std::sqrt(n.alpha3) * 0.05, 3e-4);
  EXPECT_NEAR(mth, 0, 2e-4);
  // rot1 and rot2 each carry sqrt(alpha2) * trans; a straight motion has no scaled rotation.
  EXPECT_NEAR(std::sqrt(stt / count - mth * mth), std::sqrt(2 * n.alpha2) * 0.05, 2e-4);
}

TEST(OdometryTest, ExactNoiseReproducesTheMotion) {
  OdometryNoise exact{0, 0, 0, 0, 0, 0, 0, 0.05, 0.05};
  Random rng(1);
  for (Pose2 d : {Pose2{0.03, 0.01, 0.2}, Pose2{-0.04, 0.002, -0.1}, Pose2{0, 0, 0.04},
                  Pose2{0.001, -0.02, 1.5}}) {
    Pose2 r = SampleOdometry(d, exact, rng);
    EXPECT_NEAR(r.x, d.x, 1e-15);
    EXPECT_NEAR(r.y, d.y, 1e-15);
    EXPECT_NEAR(r.theta, d.theta, 1e-15);
  }
  std::vector<Pose2> readings;
  Pose2 end = DeadReckon({1, 2, 3}, {1.5, 1.8, -2.9}, {1, 2, 3}, exact, rng, &readings);
  EXPECT_NEAR(end.x, 1.5, 1e-12);
  EXPECT_NEAR(end.y, 1.8, 1e-12);
  EXPECT_NEAR(end.theta, -2.9, 1e-12);
  EXPECT_EQ(readings.size(), 11u);  // 0.54 m in 5 cm substeps
}

TEST(RandomTest, SameSeedSameNumbers) {
  Random a(42), b(42), c(43);
  for (int k = 0; k < 100; ++k) {
    double x = a.Normal();
    EXPECT_EQ(x, b.Normal());
    if (k == 0) {
      EXPECT_NE(x, c.Normal());
    }
  }
  // Pinned: the generator and our transforms, not the standard library's distributions.
  Random d(1), e(1);
  EXPECT_EQ(d.Uniform(), 0x1.122deafddb434p-3);        // integer arithmetic only: exact
  EXPECT_NEAR(e.Normal(), 0x1.676a93ccea5p-2, 1e-12);  // log, sqrt and cos of libm
  EXPECT_NE(Random::StreamSeed(1, 1), Random::StreamSeed(1, 2));
}

// Reads the FLASER robot poses of a log text.
std::vector<Pose2> LaserPoses(const std::string& text) {
  std::istringstream in(text);
  io::CarmenLogReader reader(in, "out");
  io::CarmenMessage m;
  std::vector<Pose2> poses;
  while (reader.Next(&m)) {
    if (m.kind == io::CarmenMessage::Kind::kLaser) poses.push_back(m.laser.robot_pose);
  }
  return poses;
}

std::string CorruptIntelHead(const CorruptOptions& options, core::Trajectory* truth,
                             std::vector<Pose2>* readings, CorruptResult* result) {
  io::CarmenLogInput in(kCarmen + "intel-head.log");
  io::CarmenLogReader reader(in.stream(), in.name());
  std::ostringstream out;
  io::CarmenLogWriter writer(out, "an-sim", 6);
  *result = Corrupt(options, reader, writer, truth, readings);
  return out.str();
}

TEST(CorruptTest, IntegratingTheOdometryReproducesTheWrittenPoses) {
  CorruptOptions options;
  options.from_zero = true;
  core::Trajectory truth;
  std::vector<Pose2> readings;
  CorruptResult r;
  std::string text = CorruptIntelHead(options, &truth, &readings, &r);
  EXPECT_EQ(r.scans, 12);
  EXPECT_EQ(r.dropped_odometry, 283);
  EXPECT_EQ(r.params, 2);
  std::vector<Pose2> poses = LaserPoses(text);
  ASSERT_EQ(poses.size(), 12u);
  EXPECT_EQ(poses[0], (Pose2{0, 0, 0}));
  // Compose the sampled readings from the first pose: the path passes through every written
  // pose (as printed, to 1e-6), in order.
  Pose2 p = poses[0];
  size_t next = 1;
  for (const Pose2& reading : readings) {
    p = core::Compose(p, reading);
    const Pose2& w = poses[next];
    if (std::abs(p.x - w.x) < 1e-6 && std::abs(p.y - w.y) < 1e-6 &&
        std::abs(core::NormalizeAngle(p.theta - w.theta)) < 1e-6) {
      if (++next == poses.size()) break;
    }
  }
  EXPECT_EQ(next, poses.size());
  // The noise moved them away from the reference; the truth is the reference.
  ASSERT_EQ(truth.poses.size(), 12u);
  EXPECT_DOUBLE_EQ(truth.poses[0].x, 0.600266);
  EXPECT_GT(std::hypot(poses[11].x - poses[0].x - (truth.poses[11].x - truth.poses[0].x),
                       poses[11].y - poses[0].y - (truth.poses[11].y - truth.poses[0].y)),
            1e-4);
}

TEST(CorruptTest, WithoutNoiseThePosesAreTheReference) {
  CorruptOptions options;
  options.noise = {0, 0, 0, 0, 0, 0, 0, 0.05, 0.05};
  core::Trajectory truth;
  std::vector<Pose2> readings;
  CorruptResult r;
  std::string text = CorruptIntelHead(options, &truth, &readings, &r);
  std::vector<Pose2> poses = LaserPoses(text);
  ASSERT_EQ(poses.size(), truth.poses.size());
  for (size_t k = 0; k < poses.size(); ++k) {
    EXPECT_NEAR(poses[k].x, truth.poses[k].x, 1e-6);
    EXPECT_NEAR(poses[k].y, truth.poses[k].y, 1e-6);
    EXPECT_NEAR(core::NormalizeAngle(poses[k].theta - truth.poses[k].theta), 0, 1e-6);
  }
  EXPECT_LT(r.final_error, 1e-9);
  // One ODOM line per scan, none of the input's.
  size_t odom = 0, pos = 0;
  while ((pos = text.find("\nODOM ", pos + 1)) != std::string::npos) ++odom;
  EXPECT_EQ(odom, 12u);
  EXPECT_EQ(text.find("pippo"), std::string::npos);
}

// A 4 x 4 m room at 0.1 m whose walls are its outer ring of cells (inner faces at 0.1 and 3.9).
grid::Map WalledRoom() {
  grid::Map map(40, 40, 0.1, {0, 0});
  for (int k = 0; k < 40; ++k) {
    map.set(k, 0, grid::Cell::kOccupied);
    map.set(k, 39, grid::Cell::kOccupied);
    map.set(0, k, grid::Cell::kOccupied);
    map.set(39, k, grid::Cell::kOccupied);
  }
  return map;
}

// Corrupts `log` (its poses are the reference) with `options` in the walled room; the scans out.
std::vector<core::LaserScan> CorruptInRoom(CorruptOptions options, const std::string& log) {
  const grid::Map room = WalledRoom();
  options.world = &room;
  std::istringstream in(log);
  io::CarmenLogReader reader(in, "replay.log");
  std::ostringstream out;
  io::CarmenLogWriter writer(out, "an-sim", 6);
  core::Trajectory truth;
  Corrupt(options, reader, writer, &truth);
  std::istringstream written(out.str());
  io::CarmenLogReader back(written, "out");
  io::CarmenMessage m;
  std::vector<core::LaserScan> scans;
  while (back.Next(&m)) {
    if (m.kind == io::CarmenMessage::Kind::kLaser) scans.push_back(m.laser);
  }
  return scans;
}

// Three beams (-90°, 0°, +90°; FLASER's 3-beam layout) from (1.5, 2) heading 0, then heading 90°.
const std::string kReplayLog =
    "PARAM robot_front_laser_max 5\n"
    "FLASER 3 9 9 9 1.5 2 0 1.5 2 0 1 host 1\n"
    "FLASER 3 9 9 9 1.5 2 1.5707963267948966 1.5 2 1.5707963267948966 2 host 2\n";

TEST(CorruptTest, WithAWorldTheRangesAreTheWorldsFromTheReferencePose) {
  CorruptOptions options;
  options.lidar.range_noise = 0;
  const std::vector<core::LaserScan> scans = CorruptInRoom(options, kReplayLog);
  ASSERT_EQ(scans.size(), 2u);
  // Heading 0: the south wall 1.9 m away, the east wall 2.4 m, the north wall 1.9 m.
  ASSERT_EQ(scans[0].ranges.size(), 3u);
  EXPECT_NEAR(scans[0].ranges[0], 1.9, 1e-6);
  EXPECT_NEAR(scans[0].ranges[1], 2.4, 1e-6);
  EXPECT_NEAR(scans[0].ranges[2], 1.9, 1e-6);
  // Heading 90°: east 2.4 m, north 1.9 m, west 1.4 m.
  EXPECT_NEAR(scans[1].ranges[0], 2.4, 1e-6);
  EXPECT_NEAR(scans[1].ranges[1], 1.9, 1e-6);
  EXPECT_NEAR(scans[1].ranges[2], 1.4, 1e-6);
}

TEST(CorruptTest, WithAWorldTheLidarNoiseAndMissesApply) {
  CorruptOptions options;
  options.lidar.range_noise = 0.05;
  const std::vector<core::LaserScan> noisy = CorruptInRoom(options, kReplayLog);
  ASSERT_EQ(noisy.size(), 2u);
  EXPECT_NE(noisy[0].ranges[1], 2.4);
  EXPECT_NEAR(noisy[0].ranges[1], 2.4, 0.3);                                 // six sigma
  EXPECT_EQ(CorruptInRoom(options, kReplayLog)[0].ranges, noisy[0].ranges);  // one seed, one noise
  options.lidar.range_noise = 0;
  options.lidar.max_range_prob = 1;  // every echo missed: every beam reads the log's range, 5 m
  for (const core::LaserScan& scan : CorruptInRoom(options, kReplayLog))
    for (double r : scan.ranges) EXPECT_EQ(r, 5);
}

TEST(CorruptTest, AReferencePoseInsideAWallOfTheWorldIsAnError) {
  EXPECT_EQ(ErrorOf([] { CorruptInRoom({}, "FLASER 3 9 9 9 0.05 2 0 0.05 2 0 1 host 1\n"); }),
            "replay.log:1: the reference laser pose 0.05,2 lies in a solid cell of the world");
}

TEST(CorruptTest, ALogWithoutPosesIsAnError) {
  std::istringstream in("PARAM a b\nRAWLASER1 0 -0.5 1 0.5 30 0.01 0 1 7 0 10.8 host 10.8\n");
  io::CarmenLogReader reader(in, "raw.log");
  std::ostringstream out;
  io::CarmenLogWriter writer(out);
  EXPECT_EQ(ErrorOf([&] { Corrupt({}, reader, writer, nullptr); }),
            "raw.log: no FLASER or ROBOTLASER1 line with a pose: no reference to corrupt");
}

ExploreResult ExploreDoor(const std::string& policy, double duration, core::Trajectory* truth) {
  grid::Map map = io::ReadMap(kMaps + "door.yaml");
  ExploreOptions o;
  o.policy = policy;
  o.duration = duration;
  o.sim.robot.radius = 0.12;
  std::ostringstream log_text;
  io::CarmenLogWriter log(log_text);
  return Explore(o, map, {0.4, 0.4, 0}, &log, truth);
}

void ExpectCollisionFree(const core::Trajectory& truth, double radius) {
  grid::Map map = io::ReadMap(kMaps + "door.yaml");
  World world(map, radius);
  for (const auto& p : truth.poses) ASSERT_TRUE(world.PoseClear({p.x, p.y})) << p.t;
}

TEST(ExploreTest, FrontierCoversTheDoorMap) {
  core::Trajectory truth;
  ExploreResult r = ExploreDoor("frontier", 300, &truth);
  EXPECT_GE(r.coverage, 0.95);
  EXPECT_NE(r.end, ExploreEnd::kDuration);
  EXPECT_EQ(r.blocked_steps, 0);
  EXPECT_GT(r.distance, 1.0);  // it went through the door
  ExpectCollisionFree(truth, 0.12);
}

TEST(ExploreTest, RandomWalkNeverCollides) {
  core::Trajectory truth;
  ExploreResult r = ExploreDoor("random-walk", 120, &truth);
  EXPECT_GT(r.distance, 5.0);
  ExpectCollisionFree(truth, 0.12);
}

TEST(ExploreTest, BadPolicyAndStart) {
  core::Trajectory truth;
  EXPECT_EQ(ErrorOf([&] { ExploreDoor("spiral", 10, &truth); }),
            "--policy: unknown policy 'spiral' (valid: frontier, random-walk)");
  grid::Map map = io::ReadMap(kMaps + "door.yaml");
  ExploreOptions o;
  EXPECT_EQ(ErrorOf([&] {
              Explore(o, map, {1.1, 0.5, 0}, nullptr, nullptr);
            }),
            "--start (1.1, 0.5): the robot (radius 0.2 m) overlaps the occupied cell at (1.05, "
            "0.45)");
  EXPECT_EQ(ErrorOf([&] {
              Explore(o, map, {5, 0.5, 0}, nullptr, nullptr);
            }),
            "--start (5, 0.5) lies outside the map");
}

FollowResult FollowOn(const std::string& map_name, core::Plan plan) {
  grid::Map map = io::ReadMap(kMaps + map_name);
  FollowOptions o;
  o.sim.robot.radius = 0.15;
  o.plan_name = "plan.csv";
  return Follow(o, map, plan, PlanStart(plan), nullptr, nullptr);
}

TEST(FollowTest, DrivesThroughTheDoorAndStopsAtAWall) {
  FollowResult r = FollowOn("door.yaml", {{{0.5, 0.5}, {0.6, 1.1}, {1.7, 1.1}, {1.6, 1.6}}});
  EXPECT_EQ(r.end, FollowEnd::kGoal);
  EXPECT_LE(r.goal_error, 0.1);
  EXPECT_GT(r.distance, 1.5);
  r = FollowOn("sealed.yaml", {{{0.5, 0.5}, {0.6, 1.1}, {1.7, 1.1}, {1.6, 1.6}}});
  EXPECT_EQ(r.end, FollowEnd::kCollision);
  EXPECT_NE(r.message.find("collision at (0.8"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("would touch the occupied cell at (1.05, 1."), std::string::npos)
      << r.message;
}

TEST(FollowTest, RejectsAOnePointPlan) {
  EXPECT_EQ(ErrorOf([] {
              FollowOn("door.yaml", {{{0.5, 0.5}}});
            }),
            "plan.csv: a plan needs at least two way-points (start and goal), it has 1");
}

TEST(PurePursuitTest, TurnsThenReachesTheGoal) {
  PurePursuit pursuit({}, 0.5, 1.0);
  pursuit.SetPath({{0, 0}, {2, 0}, {2, 1}});
  Pose2 pose{0, 0, std::numbers::pi / 2};
  double t = 0;
  for (; t < 30 && !pursuit.arrived(); t += 0.01) {
    Velocity v = pursuit.Control(pose);
    pose = Drive(pose, v.v, v.w, 0.01);
    ASSERT_LT(pursuit.deviation(), 0.2);
  }
  EXPECT_TRUE(pursuit.arrived());
  EXPECT_LE(std::hypot(pose.x - 2, pose.y - 1), 0.1);
  EXPECT_LT(t, 12);
}

TEST(ParamFileTest, SetsWhatTheCommandLineDidNotGive) {
  CLI::App app;
  SimOptions o;
  SimFlags flags;
  flags.Register(&app, &o);
  const char* argv[] = {"an-sim", "--beams", "91"};
  app.parse(3, argv);
  const autonav::testing::ScratchDir scratch("sim-params");
  const std::string path = scratch / "sim_params.yaml";
  std::ofstream(path) << "# lidar\nbeams: 45\nrange-noise: 0.05\nodom-alpha: [0.1, 0.2, 0.3, 0.4]\n"
                         "no-noise: false\n";
  ApplyParamFile(&app, path);
  flags.Finish();
  EXPECT_EQ(o.lidar.beams, 91);
  EXPECT_DOUBLE_EQ(o.lidar.range_noise, 0.05);
  EXPECT_DOUBLE_EQ(o.odometry.alpha1, 0.1);
  EXPECT_DOUBLE_EQ(o.odometry.alpha4, 0.4);
  std::ofstream(path) << "beams: 45\nbogus: 1\n";
  EXPECT_EQ(ErrorOf([&] { ApplyParamFile(&app, path); }),
            path + ":2: unknown parameter 'bogus' (see --help for the flags)");
  std::ofstream(path) << "rate: -5\n";
  EXPECT_EQ(ErrorOf([&] { ApplyParamFile(&app, path); }),
            path + ":1: --rate: must be a number > 0, got '-5'");
}

TEST(CorruptFlagsTest, NoNoiseAlsoSilencesTheReplayedScans) {
  CLI::App app;
  CorruptOptions o;
  SimFlags flags;
  flags.RegisterOdometry(&app, &o.noise, &o.seed, &o.from_zero);
  flags.RegisterScanNoise(&app, &o.lidar);
  const char* argv[] = {"an-sim", "--range-noise", "0.03", "--dropout", "0.1"};
  app.parse(5, argv);
  flags.Finish();
  EXPECT_DOUBLE_EQ(o.lidar.range_noise, 0.03);
  EXPECT_DOUBLE_EQ(o.lidar.dropout, 0.1);
  EXPECT_DOUBLE_EQ(o.noise.alpha1, 0.05);
  const char* quiet[] = {"an-sim", "--range-noise", "0.03", "--dropout", "0.1", "--no-noise"};
  app.parse(6, quiet);
  flags.Finish();
  EXPECT_EQ(o.lidar.range_noise, 0);
  EXPECT_EQ(o.lidar.dropout, 0);
  EXPECT_EQ(o.lidar.max_range_prob, 0);
  EXPECT_TRUE(o.noise.Exact());
}

}  // namespace
}  // namespace autonav::sim
