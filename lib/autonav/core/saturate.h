// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>

namespace autonav::core {

// A real number of cells, steps or pixels as an int, saturated at ±2^30 (NaN gives the low end):
// a value from a user's option or file (a robot radius of 2e8 m on a 0.1 m map) must stay huge,
// not overflow into a small or negative index as a plain cast does (undefined behaviour, and in
// practice an-check calling a plan through walls valid). ±2^30 leaves room to add a few cells.
inline int SaturatedInt(double v) {
  constexpr double kLimit = 1 << 30;
  if (!(v > -kLimit)) return -(1 << 30);
  if (v > kLimit) return 1 << 30;
  return static_cast<int>(v);
}
inline int FloorToInt(double v) { return SaturatedInt(std::floor(v)); }
inline int CeilToInt(double v) { return SaturatedInt(std::ceil(v)); }
inline int RoundToInt(double v) { return SaturatedInt(std::round(v)); }

}  // namespace autonav::core
