// SPDX-License-Identifier: MIT
#include "autonav/eval/eval_output.h"

#include <cmath>
#include <numbers>
#include <ostream>
#include <variant>

#include "autonav/core/format.h"

namespace autonav::eval {
namespace {

struct ValueText {
  std::string operator()(long long v) const { return std::to_string(v); }
  std::string operator()(bool v) const { return v ? "true" : "false"; }
  std::string operator()(const std::string& v) const { return v; }
  std::string operator()(double v) const {
    return std::isfinite(v) ? core::FormatFixed(v, kDecimals) : "nan";
  }
};

}  // namespace

std::string SummaryLine(const core::Stats& stats) {
  std::string line;
  for (const auto& [key, value] : stats.entries()) {
    if (!line.empty()) line += ' ';
    line += key + "=" + std::visit(ValueText{}, value);
  }
  return line;
}

void WritePoseErrors(std::ostream& out, const TrajectoryEval& e) {
  using core::FormatFixed;
  constexpr double kDeg = 180 / std::numbers::pi;
  out << "t,err_trans,err_rot_deg,x,y,theta\n";
  for (const PoseError& p : e.poses) {
    out << FormatFixed(p.t) << "," << FormatFixed(p.trans) << "," << FormatFixed(p.rot * kDeg)
        << "," << FormatFixed(p.aligned.x) << "," << FormatFixed(p.aligned.y) << ","
        << FormatFixed(p.aligned.theta) << "\n";
  }
}

void WriteTransform(std::ostream& out, const core::Pose2& transform) {
  using core::FormatFixed;
  out << FormatFixed(transform.x, 9) << "," << FormatFixed(transform.y, 9) << ","
      << FormatFixed(transform.theta, 9) << "\n";
}

}  // namespace autonav::eval
