// SPDX-License-Identifier: MIT
#include "autonav/io/trajectory_csv.h"

#include <ostream>

#include "autonav/core/format.h"
#include "autonav/io/csv.h"
#include "autonav/io/files.h"

namespace autonav::io {

core::Trajectory ReadTrajectory(std::istream& in, const std::string& source) {
  CsvReader csv(in, source);
  csv.ReadHeader({"t", "x", "y", "theta"});
  int t = csv.Column("t"), x = csv.Column("x"), y = csv.Column("y"), th = csv.Column("theta");
  int cxx = csv.Column("cov_xx"), cxy = csv.Column("cov_xy"), cyy = csv.Column("cov_yy");
  int ctt = csv.Column("cov_tt");
  bool with_cov = cxx >= 0 && cxy >= 0 && cyy >= 0 && ctt >= 0;
  int st = csv.Column("status"), hyp = csv.Column("hypotheses"), bw = csv.Column("best_weight");
  bool with_belief = st >= 0 && hyp >= 0 && bw >= 0;
  core::Trajectory trajectory;
  while (csv.Next()) {
    core::TimedPose p{csv.Number(t), csv.Number(x), csv.Number(y), csv.Number(th)};
    trajectory.poses.push_back(p);
    if (with_cov) {
      trajectory.covariances.push_back(
          {csv.Number(cxx), csv.Number(cxy), csv.Number(cyy), csv.Number(ctt)});
    }
    if (with_belief) {
      const std::optional<core::PoseBelief::Status> status = core::ParseStatus(csv.Field(st));
      if (!status) {
        csv.Fail("status \"" + core::EscapeControl(csv.Field(st)) +
                 "\" is none of converged, ambiguous, lost");
      }
      const long long h = csv.Integer(hyp);
      const double w = csv.Number(bw);
      if (h < 0 || h > 1000000000 || w < 0 || w > 1) {
        csv.Fail("hypotheses must be in [0, 1e9] and best_weight in [0, 1]");
      }
      trajectory.beliefs.push_back({*status, static_cast<int>(h), w});
    }
  }
  return trajectory;
}

void WriteTrajectory(std::ostream& out, const core::Trajectory& trajectory) {
  bool with_cov = !trajectory.covariances.empty();
  bool with_belief = !trajectory.beliefs.empty();
  out << "t,x,y,theta" << (with_cov ? ",cov_xx,cov_xy,cov_yy,cov_tt" : "")
      << (with_belief ? ",status,hypotheses,best_weight" : "") << "\n";
  for (size_t k = 0; k < trajectory.poses.size(); ++k) {
    const core::TimedPose& p = trajectory.poses[k];
    out << core::FormatFixed(p.t) << "," << core::FormatFixed(p.x) << "," << core::FormatFixed(p.y)
        << "," << core::FormatFixed(p.theta);
    if (with_cov) {
      const core::PoseCovariance& c = trajectory.covariances.at(k);
      out << "," << core::FormatFixed(c.xx, 9) << "," << core::FormatFixed(c.xy, 9) << ","
          << core::FormatFixed(c.yy, 9) << "," << core::FormatFixed(c.tt, 9);
    }
    if (with_belief) {
      const core::PoseBelief& b = trajectory.beliefs.at(k);
      out << "," << core::StatusName(b.status) << "," << b.hypotheses << ","
          << core::FormatFixed(b.best_weight, 4);
    }
    out << "\n";
  }
}

core::Trajectory ReadTrajectoryFile(const std::string& path) {
  InputFile in(path);
  return ReadTrajectory(in.stream(), in.name());
}

}  // namespace autonav::io
