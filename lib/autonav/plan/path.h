// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "autonav/plan/grid_graph.h"
#include "autonav/plan/planner.h"

namespace autonav::plan {

// Finds the node of a query's start or goal point. The point must lie in a block of the grid, a
// disc of the robot radius on the point itself must be clear (an-check's rule), and the node must
// be free in the inflated grid; otherwise it returns false with a one-line `message` ("start
// (1, 2) lies in an obstacle" and the like). `what` is "start" or "goal".
bool LocateEndpoint(const GridGraph& graph, core::Vec2 p, const std::string& what, NodeId* id,
                    std::string* message);

// Turns a node path (consecutive nodes joined by straight or diagonal runs, or by clear
// any-angle segments) into the result's plan: the query's start, the turning points of the
// path, the query's goal. Start and goal join their node points by short segments, tested
// exactly (when one is not clear, the start joins the next turning point instead, likewise the
// goal), so all optimal planners give the same length. Sets plan, length, steps (for grid runs;
// -1 when `any_angle`) and status.
void FinishGridPlan(const GridGraph& graph, const std::vector<NodeId>& path, const Query& query,
                    bool any_angle, PlanResult* result);

// The plan's length in metres.
double PlanLength(const core::Plan& plan);

}  // namespace autonav::plan
