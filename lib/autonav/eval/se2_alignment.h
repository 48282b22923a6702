// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "autonav/core/geometry.h"
#include "autonav/core/pose2.h"

namespace autonav::eval {

// The rigid 2D transform T (rotation and translation, no scale) that minimises
// sum_k |T(from[k]) - to[k]|^2, in closed form (Horn / Umeyama reduced to 2D): with the centroids
// removed, theta = atan2(sum (a x b), sum (a . b)) over the pairs (a, b) and the translation maps
// the centroid of `from` onto the centroid of `to`. Returned as a Pose2 (Pose2::Apply maps a
// point of the `from` frame into the `to` frame). The two lists have the same length, at least
// one point; when the rotation is undefined (one point, or all `from` points equal) it is 0.
core::Pose2 AlignSe2(const std::vector<core::Vec2>& from, const std::vector<core::Vec2>& to);

}  // namespace autonav::eval
