// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "autonav/core/error.h"
#include "autonav/io/carmen_log.h"
#include "autonav/io/files.h"
#include "autonav/io/map_io.h"
#include "autonav/io/particles_csv.h"
#include "autonav/io/trajectory_csv.h"
#include "autonav/localize/distance_field.h"
#include "autonav/localize/kld.h"
#include "autonav/localize/localizer.h"
#include "autonav/localize/motion_model.h"
#include "autonav/localize/scan_beams.h"
#include "autonav/localize/sensor_model.h"
#include "error_of.h"

namespace autonav::localize {
namespace {

using autonav::testing::ErrorOf;
using core::Pose2;

const std::string kData = AUTONAV_TEST_DATA "/localize/";

// Every laser scan of a log, in order.
std::vector<core::LaserScan> ReadScans(const std::string& path) {
  io::CarmenLogInput in(path);
  io::CarmenLogReader reader(in.stream(), in.name());
  std::vector<core::LaserScan> scans;
  io::CarmenMessage m;
  while (reader.Next(&m)) {
    if (m.kind == io::CarmenMessage::Kind::kLaser) scans.push_back(m.laser);
  }
  return scans;
}

double Distance(const core::TimedPose& a, const core::TimedPose& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

LocalizeOptions TrackingOptions() {
  LocalizeOptions o;
  o.start.initial = Pose2{0.6, 0.6, 0};
  return o;
}

// ------------------------------------------------------------------------------ motion model

// The closed-form mean and covariance of x' = x + t cos(th + r1), y' = y + t sin(th + r1),
// th' = th + r1 + r2 for independent Gaussian r1, t, r2: E[cos(a + r)] = cos(a + m) e^(-s^2/2),
// E[cos^2(a + r)] = (1 + cos(2(a + m)) e^(-2 s^2)) / 2, and Stein's lemma
// E[(r - m) g(r)] = s^2 E[g'(r)] for the cross terms with the heading.
TEST(MotionModelTest, SampleMeanAndCovarianceMatchTheClosedForm) {
  MotionOptions options{0.05, 0.02, 0.04, 0.03};
  const MotionModel model(options);
  const Pose2 start{1.0, 2.0, 0.3};
  const Pose2 delta{0.8, 0.3, 0.5};
  const MotionStep step = model.Decompose(delta);
  ASSERT_NEAR(step.trans, std::hypot(0.8, 0.3), 1e-12);
  ASSERT_NEAR(step.rot1, std::atan2(0.3, 0.8), 1e-12);
  ASSERT_NEAR(step.rot2, 0.5 - std::atan2(0.3, 0.8), 1e-12);
  ASSERT_NEAR(
      step.sd_trans * step.sd_trans,
      0.04 * step.trans * step.trans + 0.03 * (step.rot1 * step.rot1 + step.rot2 * step.rot2),
      1e-12);

  const double a = start.theta + step.rot1, s1 = step.sd_rot1, s2 = step.sd_rot2;
  const double mt = step.trans, st = step.sd_trans;
  const double ec = std::cos(a) * std::exp(-s1 * s1 / 2), es = std::sin(a) * std::exp(-s1 * s1 / 2);
  const double e2 = std::exp(-2 * s1 * s1);
  const double ecc = (1 + std::cos(2 * a) * e2) / 2, ess = (1 - std::cos(2 * a) * e2) / 2;
  const double esc = std::sin(2 * a) * e2 / 2, et2 = mt * mt + st * st;
  const double mean[3] = {start.x + mt * ec, start.y + mt * es, a + step.rot2};
  const double cov[3][3] = {
      {et2 * ecc - mt * mt * ec * ec, et2 * esc - mt * mt * ec * es, -mt * s1 * s1 * es},
      {et2 * esc - mt * mt * ec * es, et2 * ess - mt * mt * es * es, mt * s1 * s1 * ec},
      {-mt * s1 * s1 * es, mt * s1 * s1 * ec, s1 * s1 + s2 * s2}};

  sim::Random rng(7);
  constexpr int kSamples = 400000;
  std::vector<std::array<double, 3>> v(kSamples);
  double m[3] = {0, 0, 0};
  for (auto& p : v) {
    const Pose2 q = MotionModel::Sample(start, step, rng);
    // Unwrap the heading around the expected one (it lies far from +-pi here).
    p = {q.x, q.y, mean[2] + core::NormalizeAngle(q.theta - mean[2])};
    for (int k = 0; k < 3; ++k) m[k] += p[k] / kSamples;
  }
  double c[3][3] = {};
  for (const auto& p : v) {
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k) c[r][k] += (p[r] - m[r]) * (p[k] - m[k]) / (kSamples - 1);
    }
  }
  for (int r = 0; r < 3; ++r) {
    // Five standard errors of a mean, and of a (co)variance: sqrt((s_rr s_kk + s_rk^2) / n).
    EXPECT_NEAR(m[r], mean[r], 5 * std::sqrt(cov[r][r] / kSamples)) << "mean " << r;
    for (int k = 0; k < 3; ++k) {
      const double se = std::sqrt((cov[r][r] * cov[k][k] + cov[r][k] * cov[r][k]) / kSamples);
      EXPECT_NEAR(c[r][k], cov[r][k], 5 * se) << "cov " << r << "," << k;
    }
  }
}

TEST(MotionModelTest, BackwardMotionIsNotAHalfTurn) {
  const MotionModel model(MotionOptions{0.1, 0, 0, 0});
  // Straight back by 1 m: rot1 = pi, yet no rotation noise (only alpha1 is set).
  const MotionStep step = model.Decompose(Pose2{-1, 0, 0});
  EXPECT_NEAR(std::abs(step.rot1), std::numbers::pi, 1e-12);
  EXPECT_NEAR(step.sd_rot1, 0, 1e-9);
  EXPECT_NEAR(step.sd_rot2, 0, 1e-9);
}

TEST(MotionModelTest, WithoutNoiseTheMotionIsExact) {
  const MotionModel model(MotionOptions{0, 0, 0, 0});
  sim::Random rng(1);
  const Pose2 start{1, 2, 3}, delta{0.5, -0.2, -1.0};
  const Pose2 end = MotionModel::Sample(start, model.Decompose(delta), rng);
  const Pose2 expected = core::Compose(start, delta);
  EXPECT_NEAR(end.x, expected.x, 1e-12);
  EXPECT_NEAR(end.y, expected.y, 1e-12);
  EXPECT_NEAR(core::NormalizeAngle(end.theta - expected.theta), 0, 1e-12);
}

// ------------------------------------------------------------------------------ distance field

// The nearest occupied cell centre by looking at all of them.
double BruteForceDistance(const grid::Map& map, int i, int j, double cap) {
  double best = cap;
  for (int b = 0; b < map.height(); ++b) {
    for (int a = 0; a < map.width(); ++a) {
      if (map.at(a, b) != grid::Cell::kOccupied) continue;
      best = std::min(best, std::hypot(a - i, b - j) * map.resolution());
    }
  }
  return best;
}

TEST(DistanceFieldTest, MatchesABruteForceNearestObstacleSearch) {
  grid::Map map(37, 23, 0.05, {-1, 2});
  sim::Random rng(3);
  for (int j = 0; j < map.height(); ++j) {
    for (int i = 0; i < map.width(); ++i) {
      const double u = rng.Uniform();
      map.set(i, j,
              u < 0.04  ? grid::Cell::kOccupied
              : u < 0.2 ? grid::Cell::kUnknown
                        : grid::Cell::kFree);
    }
  }
  for (double cap : {0.3, 10.0}) {
    const DistanceField field(map, cap);
    ASSERT_TRUE(field.has_obstacles());
    for (int j = 0; j < map.height(); ++j) {
      for (int i = 0; i < map.width(); ++i) {
        ASSERT_NEAR(field.At(i, j), BruteForceDistance(map, i, j, cap), 1e-5)
            << "cell " << i << "," << j << " cap " << cap;
      }
    }
  }
}

TEST(DistanceFieldTest, AMapWithoutObstaclesIsAllCap) {
  const grid::Map map(5, 4, 0.1, {0, 0}, grid::Cell::kUnknown);
  const DistanceField field(map, 2.0);
  EXPECT_FALSE(field.has_obstacles());
  for (float d : field.values()) EXPECT_EQ(d, 2.0f);
}

// ------------------------------------------------------------------------------ KLD, clusters

TEST(KldTest, BoundMatchesTheFormula) {
  // n = (k - 1) / (2 err) * (1 - 2 / (9 (k - 1)) + sqrt(2 / (9 (k - 1))) z)^3, rounded up;
  // values computed separately (Python floats).
  EXPECT_EQ(KldBound(2, 0.01, 0.99), 97);       // 96.365...
  EXPECT_EQ(KldBound(10, 0.01, 0.99), 651);     // 650.808...
  EXPECT_EQ(KldBound(100, 0.05, 2.326), 1347);  // 1346.490...
  EXPECT_EQ(KldBound(1000, 0.01, 0.99), 52162);
  EXPECT_EQ(KldBound(3, 0.25, 3.0), 27);  // 26.957...
  // It approximates the chi-square quantile over 2 err: chi2(0.99; 99) = 134.642.
  EXPECT_NEAR(KldBound(100, 0.05, 2.326) * 0.1, 134.642, 0.2);
  EXPECT_EQ(KldBound(1, 0.01, 0.99), 0);
  EXPECT_EQ(KldBound(0, 0.01, 0.99), 0);
}

TEST(KldTest, BinsWrapAroundTheHeading) {
  const PoseBins bins(0.5, 10 * std::numbers::pi / 180);
  EXPECT_EQ(bins.theta_bins(), 36);
  std::vector<Particle> p = {{{0.1, 0.1, 0.01}, 1},  {{0.2, 0.4, 0.02}, 1}, {{0.6, 0.1, 0.01}, 1},
                             {{0.1, 0.1, -0.01}, 1}, {{0.1, 0.1, 3.14}, 1}, {{0.1, 0.1, -3.14}, 1}};
  EXPECT_EQ(bins.CountBins(p), 5);
}

TEST(ClusterTest, TheHeavierClusterWinsAndItsMeanIsCircular) {
  const PoseBins bins(0.5, 10 * std::numbers::pi / 180);
  std::vector<Particle> p;
  // A cluster straddling the heading +-pi at (1, 1), weight 0.6, and one at (5, 5), weight 0.4.
  for (int k = 0; k < 6; ++k) {
    p.push_back({{1.0 + 0.01 * k, 1.0, k % 2 ? 3.13 : -3.13}, 0.1});
  }
  for (int k = 0; k < 4; ++k) p.push_back({{5.0, 5.0 + 0.01 * k, 0.5}, 0.1});
  const PoseEstimate e = BestClusterEstimate(p, bins);
  EXPECT_EQ(e.clusters, 2);
  EXPECT_NEAR(e.weight, 0.6, 1e-12);
  EXPECT_NEAR(e.mean.x, 1.025, 1e-12);
  EXPECT_NEAR(e.mean.y, 1.0, 1e-12);
  EXPECT_NEAR(std::abs(e.mean.theta), std::numbers::pi, 1e-9);
  EXPECT_NEAR(e.covariance.tt, std::pow(std::numbers::pi - 3.13, 2), 1e-9);
  EXPECT_NEAR(e.covariance.xx, (2 * (0.025 * 0.025 + 0.015 * 0.015 + 0.005 * 0.005)) / 6, 1e-12);
}

// ------------------------------------------------------------------------------ beams, sensor

TEST(ScanBeamsTest, SubsamplesEvenlyAndSkipsInvalidReadings) {
  core::LaserScan scan;
  scan.ranges = {1, 2, NAN, 4, 0, 6, 7, 8, 50, 10, 11};
  scan.start_angle = 0;
  scan.angular_resolution = 0.1;
  scan.max_range = 50;
  SensorOptions o;
  o.beams = 6;  // stride 2: beams 0, 2, 4, 6, 8, 10
  const ScanBeams b = PrepareBeams(scan, o);
  EXPECT_EQ(b.selected, 6);
  ASSERT_EQ(b.range.size(), 4u);  // NaN (2) and 0 (4) dropped; 50 (8) kept as no echo
  EXPECT_EQ(b.range[0], 1);
  EXPECT_EQ(b.range[1], 7);
  EXPECT_EQ(b.range[2], 50);
  EXPECT_EQ(b.range[3], 11);
  ASSERT_EQ(b.echoes(), 3);
  EXPECT_NEAR(b.ex[1], 7 * std::cos(0.6), 1e-12);
  EXPECT_NEAR(b.ey[1], 7 * std::sin(0.6), 1e-12);
}

TEST(SensorModelTest, LikelihoodFieldScoresEachEchoByItsDistance) {
  grid::Map map(20, 10, 0.1, {0, 0});
  for (int j = 0; j < 10; ++j) map.set(15, j, grid::Cell::kOccupied);  // a wall at x = 1.55
  SensorOptions o;
  o.sigma_hit = 0.2;
  const DistanceField field(map, o.max_dist);
  auto model = MakeSensorModel(o, map, field, 10);
  core::LaserScan scan;
  scan.ranges = {1.0};
  scan.start_angle = 0;
  scan.max_range = 10;
  const ScanBeams beams = PrepareBeams(scan, o);
  // From x = 0.55 the echo ends in the wall's cell; from x = 0.35, 0.2 m before it.
  std::vector<Particle> p = {{{0.55, 0.55, 0}, 1}, {{0.35, 0.55, 0}, 1}};
  std::vector<double> log_l;
  model->LogLikelihood(beams, p, &log_l);
  const double rand = o.z_rand / 10;
  EXPECT_NEAR(log_l[0], std::log(o.z_hit + rand), 1e-6);
  EXPECT_NEAR(log_l[1], std::log(o.z_hit * std::exp(-0.5) + rand), 1e-6);
  EXPECT_THROW(
      {
        SensorOptions bad;
        bad.model = "nope";
        MakeSensorModel(bad, map, field, 10);
      },
      core::UsageError);
}

TEST(SensorModelTest, TheDefaultHitSigmaIsTheRangeNoiseAndOneCell) {
  SensorOptions o;
  EXPECT_EQ(o.sigma_hit, 0);
  EXPECT_NEAR(o.HitSigma(0.05), std::sqrt(0.01 * 0.01 + 0.05 * 0.05), 1e-12);
  o.range_noise = 0.03;
  EXPECT_NEAR(o.HitSigma(0.04), 0.05, 1e-12);
  o.sigma_hit = 0.2;  // given: used as it is
  EXPECT_EQ(o.HitSigma(0.05), 0.2);
  // The likelihood field uses it: on a 0.1 m map an echo one cell before the wall scores with
  // sigma = sqrt(0.01^2 + 0.1^2).
  grid::Map map(20, 10, 0.1, {0, 0});
  for (int j = 0; j < 10; ++j) map.set(15, j, grid::Cell::kOccupied);
  SensorOptions d;
  const DistanceField field(map, d.max_dist);
  auto model = MakeSensorModel(d, map, field, 10);
  core::LaserScan scan;
  scan.ranges = {1.0};
  scan.start_angle = 0;
  scan.max_range = 10;
  std::vector<Particle> p = {{{0.45, 0.55, 0}, 1}};
  std::vector<double> log_l;
  model->LogLikelihood(PrepareBeams(scan, d), p, &log_l);
  const double s2 = 0.01 * 0.01 + 0.1 * 0.1;
  EXPECT_NEAR(log_l[0], std::log(d.z_hit * std::exp(-0.01 / (2 * s2)) + d.z_rand / 10), 1e-6);
}

TEST(SensorModelTest, BeamModelPrefersTheTruePose) {
  grid::Map map(20, 10, 0.1, {0, 0});
  for (int j = 0; j < 10; ++j) map.set(15, j, grid::Cell::kOccupied);
  SensorOptions o;
  o.model = "beam";
  const DistanceField field(map, o.max_dist);
  auto model = MakeSensorModel(o, map, field, 10);
  core::LaserScan scan;
  scan.ranges = {1.0, 10.0};  // an echo at the wall's face and a no-echo reading
  scan.start_angle = 0;
  scan.angular_resolution = std::numbers::pi;
  scan.max_range = 10;
  const ScanBeams beams = PrepareBeams(scan, o);
  std::vector<Particle> p = {{{0.5, 0.55, 0}, 1}, {{0.2, 0.55, 0}, 1}};
  std::vector<double> log_l;
  model->LogLikelihood(beams, p, &log_l);
  EXPECT_GT(log_l[0], log_l[1]);
}

// ------------------------------------------------------------------------------ localizer

TEST(LocalizerTest, TracksTheSimulatedRoomFromTheTrueStart) {
  const grid::Map map = io::ReadMap(kData + "room.yaml");
  const core::Trajectory truth = io::ReadTrajectoryFile(kData + "room-truth.csv");
  io::CarmenLogInput in(kData + "room.clf");
  io::CarmenLogReader reader(in.stream(), in.name());
  const LocalizeResult r = Localize(TrackingOptions(), map, "room.yaml", reader);
  ASSERT_EQ(r.trajectory.poses.size(), truth.poses.size());
  ASSERT_EQ(r.trajectory.covariances.size(), truth.poses.size());
  double sum2 = 0, worst = 0;
  for (size_t k = 0; k < truth.poses.size(); ++k) {
    EXPECT_EQ(r.trajectory.poses[k].t, truth.poses[k].t);
    const double d = Distance(r.trajectory.poses[k], truth.poses[k]);
    sum2 += d * d;
    worst = std::max(worst, d);
  }
  EXPECT_LT(std::sqrt(sum2 / truth.poses.size()), 0.08);
  EXPECT_LT(worst, 0.3);
  EXPECT_GE(r.first_fit, 0.9);
  EXPECT_GT(r.updates, 0);
  EXPECT_LE(r.updates, r.scans);
}

TEST(LocalizerTest, SameSeedSameTrajectory) {
  const grid::Map map = io::ReadMap(kData + "room.yaml");
  auto run = [&](uint64_t seed) {
    LocalizeOptions o = TrackingOptions();
    o.seed = seed;
    io::CarmenLogInput in(kData + "room.clf");
    io::CarmenLogReader reader(in.stream(), in.name());
    std::ostringstream out;
    io::WriteTrajectory(out, Localize(o, map, "room.yaml", reader).trajectory);
    return out.str();
  };
  EXPECT_EQ(run(4), run(4));
  EXPECT_NE(run(4), run(5));
}

TEST(LocalizerTest, GlobalLocalizationConverges) {
  const grid::Map map = io::ReadMap(kData + "room.yaml");
  const core::Trajectory truth = io::ReadTrajectoryFile(kData + "room-truth.csv");
  LocalizeOptions o;
  o.start.global = true;
  o.filter.max_particles = 20000;
  io::CarmenLogInput in(kData + "room.clf");
  io::CarmenLogReader reader(in.stream(), in.name());
  const LocalizeResult r = Localize(o, map, "room.yaml", reader);
  // Within 0.3 m and 10 degrees from the 10th scan on.
  for (size_t k = 10; k < truth.poses.size(); ++k) {
    EXPECT_LT(Distance(r.trajectory.poses[k], truth.poses[k]), 0.3) << "scan " << k;
    EXPECT_LT(std::abs(core::NormalizeAngle(r.trajectory.poses[k].theta - truth.poses[k].theta)),
              10 * std::numbers::pi / 180)
        << "scan " << k;
  }
  // KLD-sampling shrank the cloud once it converged.
  EXPECT_LT(r.final_particles.size(), 5000u);
}

// The log cut after scan `cut` and resumed at scan `resume`, the odometry re-based so that it
// reports no motion at the cut: the robot is teleported.
std::vector<core::LaserScan> Splice(const std::vector<core::LaserScan>& scans, size_t cut,
                                    size_t resume) {
  std::vector<core::LaserScan> out(scans.begin(), scans.begin() + cut);
  const Pose2 rebase =
      core::Compose(scans[cut - 1].robot_pose, core::Inverse(scans[resume].robot_pose));
  for (size_t k = resume; k < scans.size(); ++k) {
    core::LaserScan s = scans[k];
    s.robot_pose = core::Compose(rebase, s.robot_pose);
    s.laser_pose = core::Compose(rebase, s.laser_pose);
    out.push_back(s);
  }
  return out;
}

TEST(LocalizerTest, RecoversFromAKidnapping) {
  const grid::Map map = io::ReadMap(kData + "room.yaml");
  const core::Trajectory truth = io::ReadTrajectoryFile(kData + "room-truth.csv");
  const std::vector<core::LaserScan> scans = ReadScans(kData + "room.clf");
  ASSERT_EQ(scans.size(), truth.poses.size());
  constexpr size_t kCut = 40, kResume = 80;
  const std::vector<core::LaserScan> spliced = Splice(scans, kCut, kResume);
  const LocalizeOptions options = TrackingOptions();
  Localizer localizer(options, map, "room.yaml");
  std::vector<double> error;
  long long most_injected = 0;
  for (size_t k = 0; k < spliced.size(); ++k) {
    const ScanResult r = localizer.Process(spliced[k]);
    const core::TimedPose& t = truth.poses[k < kCut ? k : k - kCut + kResume];
    error.push_back(Distance(r.pose, t));
    if (k >= kCut) most_injected = std::max(most_injected, r.injected);
  }
  // The recovery searches the free space with a share of --max-particles, not a share of the
  // (small) tracking belief.
  EXPECT_GT(most_injected, options.filter.max_particles / 10);
  EXPECT_LT(*std::max_element(error.begin(), error.begin() + kCut), 0.3);
  EXPECT_GT(error[kCut], 1.0);  // the teleport: the estimate is far off right after it
  // Recovered before the end: the last 10 estimates are within 0.3 m.
  EXPECT_LT(*std::max_element(error.end() - 10, error.end()), 0.3);
}

// ------------------------------------------------------------------------------ verdicts

using Status = core::PoseBelief::Status;

// Two copies of the room side by side (the second `shift` cells to the right), with, when
// `mark` is set, a pillar in the second copy that the robot in the first cannot see.
grid::Map TwoRooms(const grid::Map& room, bool mark) {
  grid::Map map(2 * room.width(), room.height(), room.resolution(), room.origin(),
                grid::Cell::kOccupied);
  for (int copy = 0; copy < 2; ++copy) {
    for (int j = 0; j < room.height(); ++j) {
      for (int i = 0; i < room.width(); ++i) map.set(copy * room.width() + i, j, room.at(i, j));
    }
  }
  if (mark) {
    for (int j = 10; j < 16; ++j) {
      for (int i = 10; i < 16; ++i) map.set(room.width() + i, j, grid::Cell::kOccupied);
    }
  }
  return map;
}

LocalizeResult GlobalOn(const grid::Map& map) {
  LocalizeOptions o;
  o.start.global = true;
  o.filter.max_particles = 20000;
  io::CarmenLogInput in(kData + "room.clf");
  io::CarmenLogReader reader(in.stream(), in.name());
  return Localize(o, map, "two-rooms", reader);
}

TEST(VerdictTest, GlobalLocalizationSaysConvergedOnlyWhereItIsRight) {
  const core::Trajectory truth = io::ReadTrajectoryFile(kData + "room-truth.csv");
  const LocalizeResult r = GlobalOn(io::ReadMap(kData + "room.yaml"));
  ASSERT_EQ(r.trajectory.beliefs.size(), truth.poses.size());
  EXPECT_EQ(r.trajectory.beliefs.back().status, Status::kConverged);
  EXPECT_GE(r.converged_from, 0);
  EXPECT_LT(r.converged_from, 30);
  for (size_t k = 0; k < truth.poses.size(); ++k) {
    if (r.trajectory.beliefs[k].status != Status::kConverged) continue;
    EXPECT_LT(Distance(r.trajectory.poses[k], truth.poses[k]), 0.3) << "scan " << k;
    EXPECT_GE(r.trajectory.beliefs[k].best_weight, 0.95) << "scan " << k;
  }
}

TEST(VerdictTest, TwoIdenticalRoomsStayAmbiguous) {
  // The robot never leaves the first room, and the second looks the same from inside: no
  // evidence can tell them apart, so the filter must never say converged.
  const LocalizeResult r = GlobalOn(TwoRooms(io::ReadMap(kData + "room.yaml"), false));
  for (size_t k = 0; k < r.trajectory.beliefs.size(); ++k) {
    EXPECT_NE(r.trajectory.beliefs[k].status, Status::kConverged) << "scan " << k;
  }
  const core::PoseBelief& last = r.trajectory.beliefs.back();
  EXPECT_EQ(last.status, Status::kAmbiguous);
  // What kept it from converging: the alias search found the other room, 5 m to the side.
  EXPECT_GT(r.alias_searches, 0);
  ASSERT_TRUE(r.last_alias && r.last_alias->alias);
  EXPECT_NEAR(std::abs(r.last_alias->alias->x - r.trajectory.poses.back().x), 5.0, 0.3);
  EXPECT_NEAR(r.last_alias->alias->y, r.trajectory.poses.back().y, 0.3);
}

TEST(VerdictTest, APillarInTheOtherRoomSettlesIt) {
  // The same two rooms, but the second has a pillar the robot would see: only the first fits.
  const core::Trajectory truth = io::ReadTrajectoryFile(kData + "room-truth.csv");
  const LocalizeResult r = GlobalOn(TwoRooms(io::ReadMap(kData + "room.yaml"), true));
  EXPECT_EQ(r.trajectory.beliefs.back().status, Status::kConverged);
  for (size_t k = 0; k < truth.poses.size(); ++k) {
    if (r.trajectory.beliefs[k].status != Status::kConverged) continue;
    EXPECT_LT(Distance(r.trajectory.poses[k], truth.poses[k]), 0.3) << "scan " << k;
  }
}

TEST(VerdictTest, AKidnappingIsNoticedAndRecovered) {
  const grid::Map map = io::ReadMap(kData + "room.yaml");
  const core::Trajectory truth = io::ReadTrajectoryFile(kData + "room-truth.csv");
  const std::vector<core::LaserScan> scans = ReadScans(kData + "room.clf");
  constexpr size_t kCut = 40, kResume = 80;
  const std::vector<core::LaserScan> spliced = Splice(scans, kCut, kResume);
  Localizer localizer(TrackingOptions(), map, "room.yaml");
  std::vector<ScanResult> results;
  for (const core::LaserScan& scan : spliced) results.push_back(localizer.Process(scan));
  EXPECT_EQ(results[kCut - 1].belief.status, Status::kConverged);
  // Noticed: within 10 scans of the teleport the filter no longer says converged.
  size_t noticed = kCut;
  while (noticed < results.size() && results[noticed].belief.status == Status::kConverged) {
    ++noticed;
  }
  EXPECT_LT(noticed, kCut + 10);
  // Recovered, and every converged row from then on is right.
  EXPECT_EQ(results.back().belief.status, Status::kConverged);
  for (size_t k = noticed; k < results.size(); ++k) {
    if (results[k].belief.status != Status::kConverged) continue;
    EXPECT_LT(Distance(results[k].pose, truth.poses[k - kCut + kResume]), 0.3) << "scan " << k;
  }
}

TEST(LocalizerTest, SkipStartsLater) {
  const grid::Map map = io::ReadMap(kData + "room.yaml");
  const core::Trajectory truth = io::ReadTrajectoryFile(kData + "room-truth.csv");
  LocalizeOptions o;
  o.start.initial = Pose2{truth.poses[20].x, truth.poses[20].y, truth.poses[20].theta};
  o.start.skip = 20;
  io::CarmenLogInput in(kData + "room.clf");
  io::CarmenLogReader reader(in.stream(), in.name());
  const LocalizeResult r = Localize(o, map, "room.yaml", reader);
  EXPECT_EQ(r.skipped_scans, 20);
  EXPECT_EQ(r.scans, static_cast<long long>(truth.poses.size()) - 20);
  EXPECT_EQ(r.trajectory.poses[0].t, truth.poses[20].t);
}

// ------------------------------------------------------------------------------ bad input

std::string LocalizeError(const LocalizeOptions& o, const std::string& map_path,
                          const std::string& log_text) {
  return ErrorOf([&] {
    const grid::Map map = io::ReadMap(map_path);
    std::istringstream in(log_text);
    io::CarmenLogReader reader(in, "run.clf");
    o.Validate();
    Localize(o, map, "map.yaml", reader);
  });
}

std::string RoomLog() { return io::ReadAll(kData + "room.clf"); }

TEST(LocalizerTest, AnInitialPoseOutsideTheMapIsAnError) {
  LocalizeOptions o;
  o.start.initial = Pose2{7, 1, 0};
  EXPECT_EQ(LocalizeError(o, kData + "room.yaml", RoomLog()),
            "--initial: 7,1 lies outside the map map.yaml, which covers x in [0, 5], y in [0, 4]");
}

TEST(LocalizerTest, ALogWithoutScansIsAnError) {
  EXPECT_EQ(LocalizeError(TrackingOptions(), kData + "room.yaml", "ODOM 0 0 0 0 0 0 1 h 1\n"),
            "run.clf: no laser scan with an odometry pose (FLASER or ROBOTLASER1)");
  LocalizeOptions o = TrackingOptions();
  o.start.skip = 1000;
  EXPECT_EQ(LocalizeError(o, kData + "room.yaml", RoomLog()),
            "run.clf: --skip 1000: the log has only 121 laser scans with a pose");
}

TEST(LocalizerTest, ANanRangeIsAnError) {
  std::string log = RoomLog();
  const size_t at = log.find("FLASER 61 ");
  ASSERT_NE(at, std::string::npos);
  // The first reading becomes nan (the count and the readings still agree).
  const size_t first_end = log.find(' ', at + 10);
  log.replace(at + 10, first_end - (at + 10), "nan");
  const std::string e = LocalizeError(TrackingOptions(), kData + "room.yaml", log);
  EXPECT_NE(e.find("run.clf:"), std::string::npos) << e;
  EXPECT_NE(e.find("is not a number: 'nan'"), std::string::npos) << e;
}

TEST(LocalizerTest, AScanThatFitsNowhereNearTheStartIsAMapMismatch) {
  // The room's log on the map of a corridor with a door.
  const std::string e =
      LocalizeError(TrackingOptions(), AUTONAV_TEST_DATA "/maps/door.yaml", RoomLog());
  EXPECT_EQ(e.rfind("run.clf:8: the first scan does not fit the map near the start: ", 0), 0u) << e;
}

TEST(LocalizerTest, AMapWithoutObstaclesIsAnError) {
  const grid::Map empty(10, 10, 0.1, {0, 0});
  EXPECT_EQ(ErrorOf([&] { Localizer(TrackingOptions(), empty, "map.yaml"); }),
            "map.yaml: the map has no occupied cell to localize against");
}

TEST(LocalizeOptionsTest, ExactlyOneStart) {
  LocalizeOptions o;
  EXPECT_NE(ErrorOf([&] { o.Validate(); }).find("give exactly one of"), std::string::npos);
  o.start.initial = Pose2{};
  o.start.global = true;
  EXPECT_NE(ErrorOf([&] { o.Validate(); }).find("give exactly one of"), std::string::npos);
  o.start.global = false;
  EXPECT_EQ(ErrorOf([&] { o.Validate(); }), "");
  o.filter.max_particles = 10;
  EXPECT_EQ(ErrorOf([&] { o.Validate(); }), "--max-particles: must be >= --min-particles");
}

// ------------------------------------------------------------------------------ particle CSV

TEST(ParticlesCsvTest, RoundTrip) {
  std::ostringstream out;
  io::WriteParticlesHeader(out);
  io::WriteParticleCloud(out, {1.5, {{1, 2, 0.5}, {3, 4, -0.25}}, {0.75, 0.25}});
  io::WriteParticleCloud(out, {2, {{5, 6, 1}}, {1}});
  EXPECT_EQ(out.str(), "t,x,y,theta,weight\n1.5,1,2,0.5,0.75\n1.5,3,4,-0.25,0.25\n2,5,6,1,1\n");
  std::istringstream in(out.str());
  const std::vector<io::ParticleCloud> clouds = io::ReadParticles(in, "cloud.csv");
  ASSERT_EQ(clouds.size(), 2u);
  EXPECT_EQ(clouds[0].t, 1.5);
  ASSERT_EQ(clouds[0].poses.size(), 2u);
  EXPECT_EQ(clouds[0].poses[1], (Pose2{3, 4, -0.25}));
  EXPECT_EQ(clouds[0].weights[1], 0.25);
  EXPECT_EQ(clouds[1].poses.size(), 1u);
}

TEST(ParticlesCsvTest, BadRowsNameTheLine) {
  std::istringstream negative("t,x,y,theta,weight\n1,0,0,0,-1\n");
  EXPECT_EQ(ErrorOf([&] { io::ReadParticles(negative, "c.csv"); }),
            "c.csv:2: weight -1 is negative");
  std::istringstream back("t,x,y,theta,weight\n2,0,0,0,1\n1,0,0,0,1\n");
  EXPECT_EQ(ErrorOf([&] { io::ReadParticles(back, "c.csv"); }),
            "c.csv:3: time 1 is earlier than the previous cloud's");
}

}  // namespace
}  // namespace autonav::localize
