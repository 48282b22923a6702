// SPDX-License-Identifier: MIT
#pragma once

#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "autonav/render/palette.h"

namespace autonav::render {

// Line widths and text size for an image of a given size (pixels), so that small and large
// pictures read alike.
struct Style {
  double font_scale = 0.5;
  int plan_width = 2;
  int dot_radius = 3;
  int obstacle_width = 1;
  int pad = 8;

  static Style For(int width, int height, int scale);
};

// One legend item: a plan (line and dot), a plain line, or a box outline, then its text.
struct LegendEntry {
  enum Kind { kPlan, kLine, kBox } kind;
  Color color;
  std::string text;
};

// The footer strip below the map, at least `width` pixels wide (wider when one item alone does
// not fit): a scale bar (a round length in metres about a fifth of the width), the legend
// entries and `size_text`, laid out left to right and wrapped onto more lines when needed.
cv::Mat DrawFooter(int width, const Style& style, double pixels_per_metre,
                   const std::vector<LegendEntry>& legend, const std::string& size_text);

// The OpenCV (blue, green, red) form of a colour.
cv::Scalar Bgr(Color c);

}  // namespace autonav::render
