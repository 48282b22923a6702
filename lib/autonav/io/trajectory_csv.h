// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <string>

#include "autonav/core/trajectory.h"

namespace autonav::io {

// Trajectory CSV: '#' comment lines, header `t,x,y,theta` (other columns allowed, in any order),
// with the optional columns `cov_xx,cov_xy,cov_yy,cov_tt` read when all four are present, and
// a localizer's `status,hypotheses,best_weight` (core::PoseBelief) when all three are. Rows
// stay in file order; times may step back, as the scan timestamps of real logs do (the Radish
// Intel log goes back by up to 0.9 s four times), so users of times must not assume they are
// sorted.
core::Trajectory ReadTrajectory(std::istream& in, const std::string& source);
// Writes `t,x,y,theta` (and the covariance and belief columns when the trajectory has them).
void WriteTrajectory(std::ostream& out, const core::Trajectory& trajectory);

core::Trajectory ReadTrajectoryFile(const std::string& path);

}  // namespace autonav::io
