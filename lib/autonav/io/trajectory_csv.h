// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <string>

#include "autonav/core/trajectory.h"

namespace autonav::io {

// Trajectory CSV: '#' comment lines, header `t,x,y,theta` (other columns allowed, in any order),
// with the optional columns `cov_xx,cov_xy,cov_yy,cov_tt` read when all four are present. Times
// must not decrease.
core::Trajectory ReadTrajectory(std::istream& in, const std::string& source);
// Writes `t,x,y,theta` (and the covariance columns when the trajectory has them).
void WriteTrajectory(std::ostream& out, const core::Trajectory& trajectory);

core::Trajectory ReadTrajectoryFile(const std::string& path);

}  // namespace autonav::io
