// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <sstream>

#include "autonav/core/error.h"
#include "autonav/io/trajectory_csv.h"

namespace autonav::io {
namespace {

TEST(TrajectoryCsvTest, ReadsAnyColumnOrderAndCovariances) {
  std::istringstream in(
      "# from an-localize\nx,y,theta,t,cov_xx,cov_xy,cov_yy,cov_tt\n1,2,0.5,0,0.01,0,0.02,0.001\n"
      "1.5,2,0.25,0.5,0.01,0,0.02,0.001\n");
  core::Trajectory t = ReadTrajectory(in, "poses.csv");
  ASSERT_EQ(t.poses.size(), 2u);
  EXPECT_DOUBLE_EQ(t.poses[1].t, 0.5);
  EXPECT_DOUBLE_EQ(t.poses[1].x, 1.5);
  EXPECT_DOUBLE_EQ(t.poses[1].theta, 0.25);
  ASSERT_EQ(t.covariances.size(), 2u);
  EXPECT_DOUBLE_EQ(t.covariances[0].yy, 0.02);
}

TEST(TrajectoryCsvTest, RoundTrip) {
  core::Trajectory t;
  t.poses = {{0, 1, 2, 0.1}, {0.25, 1.125, 2, -3.14159}};
  std::stringstream s;
  WriteTrajectory(s, t);
  EXPECT_EQ(s.str(), "t,x,y,theta\n0,1,2,0.1\n0.25,1.125,2,-3.14159\n");
  core::Trajectory back = ReadTrajectory(s, "t.csv");
  ASSERT_EQ(back.poses.size(), 2u);
  EXPECT_DOUBLE_EQ(back.poses[1].theta, -3.14159);
  EXPECT_TRUE(back.covariances.empty());
}

TEST(TrajectoryCsvTest, ErrorsNameFileAndLine) {
  std::istringstream missing("t,x,y\n0,1,2\n");
  try {
    ReadTrajectory(missing, "a.csv");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "a.csv:1: missing column 'theta' in header");
  }
  // Real logs' timestamps step back now and then: read in file order, not an error.
  std::istringstream backwards("t,x,y,theta\n1,0,0,0\n0.5,2,0,0\n");
  core::Trajectory b = ReadTrajectory(backwards, "b.csv");
  ASSERT_EQ(b.poses.size(), 2u);
  EXPECT_EQ(b.poses[1].t, 0.5);
  EXPECT_EQ(b.poses[1].x, 2);
}

TEST(TrajectoryCsvTest, BeliefColumnsRoundTrip) {
  core::Trajectory t;
  t.poses = {{0, 1, 2, 0}, {0.5, 1, 2, 0}};
  using Status = core::PoseBelief::Status;
  t.beliefs = {{Status::kAmbiguous, 3, 0.41234}, {Status::kConverged, 1, 1}};
  std::stringstream s;
  WriteTrajectory(s, t);
  EXPECT_EQ(s.str(),
            "t,x,y,theta,status,hypotheses,best_weight\n0,1,2,0,ambiguous,3,0.4123\n"
            "0.5,1,2,0,converged,1,1\n");
  const core::Trajectory back = ReadTrajectory(s, "t.csv");
  ASSERT_EQ(back.beliefs.size(), 2u);
  EXPECT_EQ(back.beliefs[0].status, Status::kAmbiguous);
  EXPECT_EQ(back.beliefs[0].hypotheses, 3);
  EXPECT_DOUBLE_EQ(back.beliefs[0].best_weight, 0.4123);
  EXPECT_EQ(back.beliefs[1].status, Status::kConverged);
}

TEST(TrajectoryCsvTest, ABadStatusNamesTheLine) {
  std::istringstream bad("t,x,y,theta,status,hypotheses,best_weight\n0,0,0,0,lost,1,1\n"
                         "1,0,0,0,sure,1,1\n");
  try {
    ReadTrajectory(bad, "p.csv");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_STREQ(e.what(), "p.csv:3: status \"sure\" is none of converged, ambiguous, lost");
  }
  std::istringstream weight("t,x,y,theta,status,hypotheses,best_weight\n0,0,0,0,lost,1,1.5\n");
  EXPECT_THROW(ReadTrajectory(weight, "w.csv"), core::InputError);
}

}  // namespace
}  // namespace autonav::io
