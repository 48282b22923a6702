// SPDX-License-Identifier: MIT
// Fuzzes io::ReadTrajectory; what it reads must write and read back, as many poses and
// covariances.
#include <sstream>

#include "autonav/io/trajectory_csv.h"
#include "fuzz.h"

using namespace autonav;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(fuzz::Text(data, size));
  fuzz::Expect("poses.csv", [&] {
    core::Trajectory trajectory = io::ReadTrajectory(in, "poses.csv");
    std::stringstream again;
    io::WriteTrajectory(again, trajectory);
    core::Trajectory back = io::ReadTrajectory(again, "poses.csv");
    if (back.poses.size() != trajectory.poses.size() ||
        back.covariances.size() != trajectory.covariances.size()) {
      fuzz::Finding("trajectory does not read back as written");
    }
  });
  return 0;
}
