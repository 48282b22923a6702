// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

#include "autonav/core/cleanup.h"

#include "autonav/core/format.h"
#include "autonav/core/geometry.h"

namespace autonav::core {
namespace {

TEST(FormatTest, FixedDropsTrailingZerosAndNegativeZero) {
  EXPECT_EQ(FormatFixed(1.5), "1.5");
  EXPECT_EQ(FormatFixed(2.0), "2");
  EXPECT_EQ(FormatFixed(-0.0000001), "0");
  EXPECT_EQ(FormatFixed(-3.25), "-3.25");
  EXPECT_EQ(FormatFixed(0.1234567), "0.123457");
  EXPECT_EQ(FormatFixed(1.0 / 3, 3), "0.333");
}

TEST(FormatTest, ParseDoubleRejectsJunk) {
  double v;
  EXPECT_TRUE(ParseDouble("1e-3", &v));
  EXPECT_DOUBLE_EQ(v, 1e-3);
  EXPECT_FALSE(ParseDouble("", &v));
  EXPECT_FALSE(ParseDouble("1.5x", &v));
  EXPECT_FALSE(ParseDouble("nan", &v));
  EXPECT_FALSE(ParseDouble("inf", &v));
  EXPECT_FALSE(ParseDouble("0x10", &v));
}

TEST(FormatTest, ParseNumberListNeedsExactCount) {
  double v[3];
  EXPECT_TRUE(ParseNumberList("1,2.5", 2, v));
  EXPECT_EQ(v[1], 2.5);
  EXPECT_FALSE(ParseNumberList("1,2,3", 2, v));
  EXPECT_FALSE(ParseNumberList("1", 2, v));
  EXPECT_FALSE(ParseNumberList("1,,3", 3, v));
}

TEST(GeometryTest, SegmentRectDistance) {
  Rect r{0, 0, 1, 1};
  EXPECT_DOUBLE_EQ(SegmentRectDistance({-1, 0.5}, {2, 0.5}, r), 0);            // crosses
  EXPECT_DOUBLE_EQ(SegmentRectDistance({0.5, 0.5}, {0.6, 0.6}, r), 0);         // inside
  EXPECT_DOUBLE_EQ(SegmentRectDistance({-1, 2}, {2, 2}, r), 1);                // parallel above
  EXPECT_NEAR(SegmentRectDistance({2, 2}, {3, 3}, r), std::sqrt(2.0), 1e-12);  // corner
  EXPECT_NEAR(SegmentRectDistance({-1, 1.5}, {1.5, -1}, r), 0, 1e-12);         // clips the corner
  EXPECT_NEAR(SegmentRectDistance({-1, 2}, {2, -1}, r), 0, 1e-12);             // touches the corner
  EXPECT_NEAR(SegmentRectDistance({-1, 3.5}, {3.5, -1}, r), std::sqrt(0.125), 1e-12);
}

TEST(GeometryTest, RectInflateAndContain) {
  Rect r = Rect{1, 1, 2, 3}.Inflated(0.5);
  EXPECT_EQ(r, (Rect{0.5, 0.5, 2.5, 3.5}));
  EXPECT_TRUE(r.Contains({0.5, 1}));
  EXPECT_FALSE(r.ContainsStrictly({0.5, 1}));
}

}  // namespace
}  // namespace autonav::core

namespace autonav::core {
namespace {

// The signal handler, in a forked child (it ends the process): its registered temporary is
// removed and its registered child killed, and it exits 128 + the signal.
TEST(SignalCleanupTest, ATerminatedRunRemovesItsTemporariesAndKillsItsChildren) {
  const std::string temp = ::testing::TempDir() + "/autonav_cleanup_test.tmp";
  std::remove(temp.c_str());
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    InstallSignalCleanup();
    FILE* f = std::fopen(temp.c_str(), "w");
    if (f) std::fclose(f);
    RegisterTemp(temp);
    const pid_t sleeper = fork();
    if (sleeper == 0) {
      setpgid(0, 0);
      execlp("sleep", "sleep", "30", static_cast<char*>(nullptr));
      _exit(127);
    }
    setpgid(sleeper, sleeper);
    RegisterChild(sleeper, true);
    (void)!write(pipe_fds[1], &sleeper, sizeof sleeper);
    raise(SIGTERM);
    _exit(0);  // not reached: the handler exits
  }
  pid_t sleeper = 0;
  ASSERT_EQ(read(pipe_fds[0], &sleeper, sizeof sleeper), static_cast<ssize_t>(sizeof sleeper));
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  EXPECT_NE(access(temp.c_str(), F_OK), 0);  // removed
  // The sleeper was killed (it is the test's grandchild: reaped by init, so poll for it).
  bool gone = false;
  for (int k = 0; k < 200 && !gone; ++k) {
    gone = kill(sleeper, 0) != 0;
    if (!gone) usleep(10000);
  }
  EXPECT_TRUE(gone);
  close(pipe_fds[0]);
  close(pipe_fds[1]);
}

}  // namespace
}  // namespace autonav::core
