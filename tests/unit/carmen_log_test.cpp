// SPDX-License-Identifier: MIT
#include "autonav/io/carmen_log.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <vector>

#include "autonav/core/error.h"
#include "autonav/io/files.h"
#include "error_of.h"

namespace autonav::io {
namespace {

using autonav::testing::ErrorOf;
using Kind = CarmenMessage::Kind;

const std::string kData = AUTONAV_TEST_DATA "/carmen/";
constexpr double kPi = std::numbers::pi;

std::vector<CarmenMessage> ReadAllMessages(const std::string& path, long long* skipped = nullptr) {
  CarmenLogInput in(path);
  CarmenLogReader reader(in.stream(), in.name());
  std::vector<CarmenMessage> out;
  CarmenMessage m;
  while (reader.Next(&m)) out.push_back(m);
  if (skipped) *skipped = reader.skipped();
  return out;
}

std::vector<CarmenMessage> ParseText(const std::string& text) {
  std::istringstream in(text);
  CarmenLogReader reader(in, "x.log");
  std::vector<CarmenMessage> out;
  CarmenMessage m;
  while (reader.Next(&m)) out.push_back(m);
  return out;
}

int Count(const std::vector<CarmenMessage>& ms, Kind kind) {
  int n = 0;
  for (const auto& m : ms) n += m.kind == kind;
  return n;
}

TEST(CarmenLogTest, ReadsTheIntelLog) {
  long long skipped = 0;
  auto ms = ReadAllMessages(kData + "intel-head.log", &skipped);
  EXPECT_EQ(Count(ms, Kind::kParam), 2);
  EXPECT_EQ(Count(ms, Kind::kLaser), 12);
  EXPECT_EQ(Count(ms, Kind::kOdometry), 283);
  EXPECT_EQ(skipped, 12);  // NEFF lines
  EXPECT_EQ(ms[0].param_name, "robot_frontlaser_offset");
  EXPECT_EQ(ms[0].param_value, "0.0");
  const CarmenMessage* first = nullptr;
  for (const auto& m : ms) {
    if (m.kind == Kind::kLaser && !first) first = &m;
  }
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->type, "FLASER");
  EXPECT_EQ(first->line, 175);
  const core::LaserScan& s = first->laser;
  ASSERT_EQ(s.ranges.size(), 180u);
  EXPECT_DOUBLE_EQ(s.ranges[0], 1.09);
  EXPECT_DOUBLE_EQ(s.ranges[179], 1.23);
  EXPECT_DOUBLE_EQ(s.start_angle, -kPi / 2);
  EXPECT_DOUBLE_EQ(s.angular_resolution, kPi / 180);  // -90..+89 degrees
  EXPECT_DOUBLE_EQ(s.max_range, 81.83);
  EXPECT_TRUE(s.has_pose);
  EXPECT_DOUBLE_EQ(s.laser_pose.x, 0.600266);
  EXPECT_DOUBLE_EQ(s.robot_pose.theta, -0.354665);
  EXPECT_DOUBLE_EQ(s.t, 32.9068);
}

TEST(CarmenLogTest, GzipReadsLikePlainText) {
  auto plain = ReadAllMessages(kData + "intel-head.log");
  auto gz = ReadAllMessages(kData + "intel-head.log.gz");
  ASSERT_EQ(plain.size(), gz.size());
  for (size_t k = 0; k < plain.size(); ++k) {
    EXPECT_EQ(plain[k].line, gz[k].line);
    EXPECT_EQ(plain[k].type, gz[k].type);
    EXPECT_EQ(plain[k].laser.ranges, gz[k].laser.ranges);
    EXPECT_EQ(plain[k].odometry.pose, gz[k].odometry.pose);
  }
}

TEST(CarmenLogTest, ATruncatedGzipEndsAtItsLastWholeLine) {
  // The first 6000 compressed bytes hold the log's first lines and part of one more: the reader
  // gets the whole lines (the same messages as the plain log's) and is told the data stopped.
  CarmenLogInput in(kData + "truncated.log.gz");
  CarmenLogReader reader(in.stream(), in.name());
  std::vector<CarmenMessage> got;
  CarmenMessage m;
  while (reader.Next(&m)) got.push_back(m);
  EXPECT_TRUE(in.truncated());
  EXPECT_EQ(reader.truncated_line(), 0);  // no half line reached the reader
  const auto plain = ReadAllMessages(kData + "intel-head.log");
  ASSERT_GT(got.size(), 5u);
  ASSERT_LT(got.size(), plain.size());
  for (size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].line, plain[k].line);
    EXPECT_EQ(got[k].laser.ranges, plain[k].laser.ranges);
    EXPECT_EQ(got[k].odometry.pose, plain[k].odometry.pose);
  }
  EXPECT_EQ(LogEndWarning(in.name(), in.truncated(), reader.line(), reader.truncated_line()),
            in.name() + ":" + std::to_string(reader.line() + 1) +
                ": the compressed data ends here (a truncated .gz); the lines before it are used");
  CarmenLogInput whole(kData + "intel-head.log.gz");
  CarmenLogReader all(whole.stream(), whole.name());
  while (all.Next(&m)) {
  }
  EXPECT_FALSE(whole.truncated());
  EXPECT_EQ(LogEndWarning(whole.name(), whole.truncated(), all.line(), all.truncated_line()), "");
}

TEST(CarmenLogTest, CorruptGzipIsAnError) {
  std::string e = ErrorOf([] { ReadAllMessages(kData + "corrupt.log.gz"); });
  EXPECT_NE(e.find("corrupt.log.gz: cannot read: "), std::string::npos) << e;
  e = ErrorOf([] { CarmenLogInput in(kData + "missing.log"); });
  EXPECT_NE(e.find("missing.log: cannot open: No such file"), std::string::npos) << e;
}

TEST(CarmenLogTest, ReadsEveryKnownMessage) {
  long long skipped = 0;
  auto ms = ReadAllMessages(kData + "formats.log", &skipped);
  EXPECT_EQ(skipped, 3);  // SYNC, RLASER, NEFF
  ASSERT_EQ(ms.size(), 6u);
  EXPECT_EQ(ms[0].param_value, "7.5");
  const core::OdometryReading& o = ms[1].odometry;
  EXPECT_EQ(o.pose, (core::Pose2{1, 2, 0.5}));
  EXPECT_DOUBLE_EQ(o.tv, 0.3);
  EXPECT_DOUBLE_EQ(o.rv, 0.1);
  EXPECT_DOUBLE_EQ(o.t, 10.5);  // the CRLF line
  const core::LaserScan& f = ms[2].laser;
  EXPECT_EQ(f.ranges, (std::vector<double>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(f.angular_resolution, kPi / 2);  // odd count: -90, 0, +90
  EXPECT_DOUBLE_EQ(f.max_range, 7.5);               // from the PARAM
  EXPECT_EQ(f.laser_pose, (core::Pose2{1.1, 2, 0.5}));
  const core::LaserScan& r = ms[3].laser;
  EXPECT_EQ(ms[3].type, "ROBOTLASER1");
  EXPECT_DOUBLE_EQ(r.start_angle, -1.5708);
  EXPECT_DOUBLE_EQ(r.fov, 3.1416);
  EXPECT_DOUBLE_EQ(r.angular_resolution, 1.5708);
  EXPECT_DOUBLE_EQ(r.max_range, 20);
  EXPECT_EQ(r.ranges, (std::vector<double>{4, 5, 6}));
  EXPECT_EQ(r.laser_pose, (core::Pose2{1.2, 2.1, 0.6}));
  EXPECT_EQ(r.robot_pose, (core::Pose2{1, 2, 0.6}));
  EXPECT_DOUBLE_EQ(r.tv, 0.2);
  EXPECT_DOUBLE_EQ(r.t, 10.7);
  EXPECT_EQ(ms[4].type, "RAWLASER1");  // with a tab
  EXPECT_FALSE(ms[4].laser.has_pose);
  EXPECT_EQ(ms[4].laser.ranges, (std::vector<double>{7, 8, 9}));
  EXPECT_DOUBLE_EQ(ms[4].laser.t, 10.8);
  EXPECT_EQ(ms[5].true_pose.truth, (core::Pose2{1.5, 2.5, 0.7}));
  EXPECT_EQ(ms[5].true_pose.odometry, (core::Pose2{1, 2, 0.6}));
}

TEST(CarmenLogTest, MalformedLinesNameTheirLine) {
  EXPECT_EQ(ErrorOf([] { ParseText("# c\nFLASER 180 1 2 3\n"); }),
            "x.log:2: FLASER: 4 fields, expected at least 188 (180 ranges, laser pose, odometry "
            "pose, timestamp)");
  EXPECT_EQ(ErrorOf([] { ParseText("ODOM 1 2 x 0 0 0 1 h 1\n"); }),
            "x.log:1: ODOM: field 3 is not a number: 'x'");
  EXPECT_EQ(ErrorOf([] { ParseText("ODOM 1 2 nan 0 0 0 1 h 1\n"); }),
            "x.log:1: ODOM: field 3 is not a number: 'nan'");
  EXPECT_EQ(ErrorOf([] { ParseText("FLASER -3 1 2 3\n"); }),
            "x.log:1: FLASER: field 1 is not a count: '-3'");
  EXPECT_EQ(ErrorOf([] { ParseText("PARAM lonely\n"); }),
            "x.log:1: PARAM: 1 fields, expected at least 2 (name value)");
  EXPECT_NE(ErrorOf([] {
              ParseText("ROBOTLASER1 0 0 1 0.5 8 0 0 3 1 2 3 0 1 2 3\n");
            }).find("x.log:1: ROBOTLASER1: 15 fields, expected at least 24"),
            std::string::npos);
  EXPECT_EQ(ErrorOf([] { ParseText("SOMETHING else entirely\nNEFF\n"); }), "");
}

TEST(CarmenLogTest, ACountThatDisagreesWithItsReadingsIsRefused) {
  // Three readings, pose, odometry, timestamp, host, logger timestamp: right as it is...
  const std::string tail = " 1 2 0 1 2 0 5.0 host 5.1\n";
  EXPECT_EQ(ErrorOf([&] { ParseText("FLASER 3 1 2 3" + tail); }), "");
  EXPECT_EQ(ErrorOf([&] { ParseText("FLASER 3 1 2 3 1 2 0 1 2 0 5.0\n"); }), "");  // no host
  // ...and with the count one too small or too large, every later field would shift.
  EXPECT_EQ(ErrorOf([&] { ParseText("FLASER 2 1 2 3" + tail); }),
            "x.log:1: FLASER: 10 fields after the 2 readings, expected 7 or 9 (with host and "
            "logger timestamp): a count disagrees with its readings");
  EXPECT_NE(ErrorOf([&] {
              ParseText("FLASER 4 1 2 3 4" + tail + "FLASER 4 1 2 3" + tail);
            }).find("x.log:2: FLASER: 8 fields after the 4 readings"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] {
              ParseText("RAWLASER1 0 0 1 0.5 8 0 0 2 1 2 0 3 4 5 6\n");
            }).find("x.log:1: RAWLASER1: 4 fields after the 2 readings and their remissions"),
            std::string::npos);
}

TEST(CarmenLogTest, ASubnormalReadingIsANumber) {
  EXPECT_EQ(ErrorOf([] { ParseText("FLASER 3 1e-320 2 3 1 2 0 1 2 0 5.0 host 5.1\n"); }), "");
}

TEST(CarmenLogTest, ALineBeyondTheLimitIsRefusedWithoutReadingItAll) {
  std::string huge = "FLASER 3 " + std::string(kMaxLineBytes + 10, '1');
  EXPECT_EQ(ErrorOf([&] { ParseText("# first\n" + huge); }),
            "x.log:2: line longer than 16 MiB, the limit for one line");
}

TEST(CarmenLogTest, FlaserBeamSpacing) {
  EXPECT_DOUBLE_EQ(FlaserAngularResolution(180), kPi / 180);
  EXPECT_DOUBLE_EQ(FlaserAngularResolution(181), kPi / 180);
  EXPECT_DOUBLE_EQ(FlaserAngularResolution(361), kPi / 360);
  EXPECT_DOUBLE_EQ(FlaserAngularResolution(360), kPi / 360);
}

TEST(CarmenLogTest, WriterRoundTrip) {
  core::LaserScan flaser;
  flaser.t = 1.5;
  flaser.angular_resolution = FlaserAngularResolution(181);
  flaser.ranges.assign(181, 2.0);
  flaser.ranges[3] = 1.2344;  // printed with 3 decimals
  flaser.laser_pose = {1.1, 2, 0.25};
  flaser.robot_pose = {1, 2, 0.25};
  core::LaserScan robot = flaser;
  robot.start_angle = -2;
  robot.fov = 4;
  robot.angular_resolution = 4.0 / 180;
  robot.max_range = 30;
  core::LaserScan raw = robot;
  raw.has_pose = false;
  std::ostringstream out;
  CarmenLogWriter writer(out);
  writer.Comment("test");
  writer.Param("robot_front_laser_max", "8");
  writer.Odometry({1.4, {1, 2, 0.25}, 0.5, -0.1, 0});
  writer.Laser(flaser);
  writer.Laser(robot);
  writer.Laser(raw);
  EXPECT_EQ(out.str().substr(0, 81),
            "# test\nPARAM robot_front_laser_max 8 an-sim 0\nODOM 1 2 0.25 0.5 -0.1 0 1.4 an-sim");
  auto ms = ParseText(out.str());
  ASSERT_EQ(ms.size(), 5u);
  EXPECT_EQ(ms[1].odometry.pose, (core::Pose2{1, 2, 0.25}));
  EXPECT_EQ(ms[2].type, "FLASER");
  EXPECT_DOUBLE_EQ(ms[2].laser.ranges[3], 1.234);
  EXPECT_DOUBLE_EQ(ms[2].laser.max_range, 8);
  EXPECT_EQ(ms[2].laser.laser_pose, flaser.laser_pose);
  EXPECT_EQ(ms[3].type, "ROBOTLASER1");
  EXPECT_DOUBLE_EQ(ms[3].laser.start_angle, -2);
  EXPECT_NEAR(ms[3].laser.angular_resolution, 4.0 / 180, 1e-9);
  EXPECT_DOUBLE_EQ(ms[3].laser.max_range, 30);
  EXPECT_EQ(ms[3].laser.robot_pose, flaser.robot_pose);
  EXPECT_EQ(ms[4].type, "RAWLASER1");
  EXPECT_EQ(ms[4].laser.ranges.size(), 181u);
  EXPECT_DOUBLE_EQ(ms[4].laser.t, 1.5);
}

TEST(CarmenLogTest, NoisyLogPairsEveryScanWithAnOdometryLine) {
  auto ms = ReadAllMessages(kData + "intel-noisy-head.clf");
  int pairs = 0;
  for (size_t k = 1; k < ms.size(); ++k) {
    if (ms[k].kind != Kind::kLaser) continue;
    ASSERT_EQ(ms[k - 1].kind, Kind::kOdometry);
    EXPECT_EQ(ms[k - 1].odometry.t, ms[k].laser.t);
    EXPECT_EQ(ms[k - 1].odometry.pose, ms[k].laser.robot_pose);
    ++pairs;
  }
  EXPECT_EQ(pairs, 6);
}

}  // namespace
}  // namespace autonav::io
