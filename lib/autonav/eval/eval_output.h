// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <string>

#include "autonav/core/pose2.h"
#include "autonav/core/stats.h"
#include "autonav/eval/trajectory_eval.h"

namespace autonav::eval {

// The digits after the point of every number an-eval prints (core::FormatFixed).
constexpr int kDecimals = 6;

// `stats` as one line of `key=value` pairs separated by single spaces, in the stats' order:
// integers in decimal, doubles with FormatFixed(v, kDecimals) ("nan" when undefined), strings
// as they are, booleans as true/false. No newline at the end.
std::string SummaryLine(const core::Stats& stats);

// The per-pose CSV of `an-eval traj -o`: header `t,err_trans,err_rot_deg,x,y,theta`, one row
// per matched pose with its errors and the aligned estimate pose (readable as a trajectory).
void WritePoseErrors(std::ostream& out, const TrajectoryEval& e);

// One line `X,Y,THETA` (metres, radians; 9 decimals): exactly the text that
// `an-eval map --transform` takes.
void WriteTransform(std::ostream& out, const core::Pose2& transform);

}  // namespace autonav::eval
