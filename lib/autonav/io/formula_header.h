// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <string>

#include "autonav/core/geometry.h"

namespace autonav::io {

// What an-encode records in a formula so that an-extract can read the answer back without any
// other file. It is one SMT-LIB comment line:
//   ; autonav: encoding=lra-faces steps=8 start=1,1 goal=9,9 max_step=1.5 inflate=0.2
//     margin=0.001 bounds=0,0,11,11 obstacles=37      (all on one line)
// Way-point variables are x_0 y_0 ... x_<steps> y_<steps>.
struct FormulaHeader {
  std::string encoding;
  int steps = 0;
  core::Vec2 start;
  core::Vec2 goal;
  double max_step = 0;
  double inflate = 0;
  double margin = 0;
  core::Rect bounds;
  int obstacles = 0;
};

// The header line, without a trailing newline.
std::string FormatFormulaHeader(const FormulaHeader& header);
// Finds and parses the header line in a formula; errors name `source` and the line.
FormulaHeader ReadFormulaHeader(std::istream& in, const std::string& source);

}  // namespace autonav::io
