// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <string>

#include "autonav/core/obstacles.h"

namespace autonav::io {

// Obstacle CSV: '#' comment lines (provenance; "bounds=x0,y0,x1,y1" records the map's extent),
// then header `id,xmin,ymin,xmax,ymax` and one rectangle per row, ids 0, 1, 2, ... in order.
core::Obstacles ReadObstacles(std::istream& in, const std::string& source);
void WriteObstacles(std::ostream& out, const core::Obstacles& obstacles);

// Plan CSV: header `i,x,y`, way-points in order with i = 0, 1, 2, ...
core::Plan ReadPlan(std::istream& in, const std::string& source);
void WritePlan(std::ostream& out, const core::Plan& plan);

// Convenience wrappers that open the path ("-" for stdin).
core::Obstacles ReadObstaclesFile(const std::string& path);
core::Plan ReadPlanFile(const std::string& path);

}  // namespace autonav::io
