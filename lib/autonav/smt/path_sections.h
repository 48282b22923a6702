// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "autonav/smt/formula.h"
#include "autonav/smt/problem.h"

namespace autonav::smt {

// The way-point variable names x_<t> and y_<t>.
std::string XName(int t);
std::string YName(int t);
Term X(int t);
Term Y(int t);

// The constraint families every encoding shares, as the paper writes them: the way-point
// declarations, Init, Goal (reached at some t, then kept), Mov and Bounds. Appends the sections
// to `formula` and sets its get-value list.
void AddPathSections(const Problem& problem, Formula* formula);

// Comment lines for an obstacle section: each inflated rectangle as the formula uses it, and
// how many (segment, obstacle) pairs reachability pruning left out.
void AddObstacleList(const Problem& problem, std::vector<std::string>* comment);

}  // namespace autonav::smt
