// SPDX-License-Identifier: MIT
#include "autonav/io/obstacles_csv.h"

#include <ostream>

#include "autonav/core/error.h"
#include "autonav/core/format.h"
#include "autonav/io/csv.h"
#include "autonav/io/files.h"

namespace autonav::io {

core::Obstacles ReadObstacles(std::istream& in, const std::string& source) {
  CsvReader csv(in, source);
  csv.ReadHeader({"id", "xmin", "ymin", "xmax", "ymax"});
  core::Obstacles obstacles;
  obstacles.comments = csv.comments();
  for (const auto& c : obstacles.comments) {
    if (c.rfind("bounds", 0) != 0) continue;
    // The map's extent, which the encoders keep every way-point inside: a malformed one ignored
    // silently gave formulas without the bound.
    double b[4];
    if (c.rfind("bounds=", 0) != 0 || !core::ParseNumberList(c.substr(7), 4, b) ||
        !(b[0] < b[2] && b[1] < b[3]))
      throw core::InputError(source, 0,
                             "'# " + c +
                                 "': expected '# bounds=XMIN,YMIN,XMAX,YMAX' with XMIN < "
                                 "XMAX and YMIN < YMAX");
    if (obstacles.bounds)
      throw core::InputError(source, 0, "'# " + c + "': a second bounds comment");
    obstacles.bounds = core::Rect{b[0], b[1], b[2], b[3]};
  }
  int id = csv.Column("id"), x0 = csv.Column("xmin"), y0 = csv.Column("ymin");
  int x1 = csv.Column("xmax"), y1 = csv.Column("ymax");
  while (csv.Next()) {
    if (csv.Integer(id) != static_cast<long long>(obstacles.rects.size())) {
      csv.Fail("id " + csv.Field(id) + " out of order: expected " +
               std::to_string(obstacles.rects.size()));
    }
    core::Rect r{csv.Number(x0), csv.Number(y0), csv.Number(x1), csv.Number(y1)};
    if (r.xmin > r.xmax || r.ymin > r.ymax) csv.Fail("rectangle has xmin > xmax or ymin > ymax");
    obstacles.rects.push_back(r);
  }
  return obstacles;
}

void WriteObstacles(std::ostream& out, const core::Obstacles& obstacles) {
  for (const auto& c : obstacles.comments) out << "# " << core::EscapeControl(c) << "\n";
  out << "id,xmin,ymin,xmax,ymax\n";
  for (size_t k = 0; k < obstacles.rects.size(); ++k) {
    const core::Rect& r = obstacles.rects[k];
    out << k << "," << core::FormatFixed(r.xmin) << "," << core::FormatFixed(r.ymin) << ","
        << core::FormatFixed(r.xmax) << "," << core::FormatFixed(r.ymax) << "\n";
  }
}

core::Plan ReadPlan(std::istream& in, const std::string& source) {
  CsvReader csv(in, source);
  csv.ReadHeader({"i", "x", "y"});
  int i = csv.Column("i"), x = csv.Column("x"), y = csv.Column("y");
  core::Plan plan;
  while (csv.Next()) {
    if (csv.Integer(i) != static_cast<long long>(plan.points.size())) {
      csv.Fail("way-point index " + csv.Field(i) + " out of order: expected " +
               std::to_string(plan.points.size()));
    }
    plan.points.push_back({csv.Number(x), csv.Number(y)});
  }
  if (plan.points.empty()) csv.Fail("plan has no way-points");
  return plan;
}

void WritePlan(std::ostream& out, const core::Plan& plan) {
  out << "i,x,y\n";
  for (size_t k = 0; k < plan.points.size(); ++k) {
    out << k << "," << core::FormatFixed(plan.points[k].x) << ","
        << core::FormatFixed(plan.points[k].y) << "\n";
  }
}

core::Obstacles ReadObstaclesFile(const std::string& path) {
  InputFile in(path);
  return ReadObstacles(in.stream(), in.name());
}

core::Plan ReadPlanFile(const std::string& path) {
  InputFile in(path);
  return ReadPlan(in.stream(), in.name());
}

}  // namespace autonav::io
