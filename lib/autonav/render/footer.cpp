// SPDX-License-Identifier: MIT
#include "autonav/render/footer.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <functional>

#include "autonav/core/format.h"
#include "autonav/core/saturate.h"

namespace autonav::render {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const Color kBackground{240, 240, 240}, kText{30, 30, 30};

// The largest 1, 2 or 5 times a power of ten not above `metres`.
double RoundLength(double metres) {
  double p = std::pow(10.0, std::floor(std::log10(metres)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= metres * (1 + 1e-9)) return m * p;
  return p;
}

// An item of the flow layout: its width and how to draw it with its left end at x and its text
// baseline at y.
struct Item {
  int width;
  std::function<void(cv::Mat*, int x, int y)> draw;
};

}  // namespace

cv::Scalar Bgr(Color c) { return cv::Scalar(c.b, c.g, c.r); }

Style Style::For(int width, int height, int scale) {
  int side = std::max(width, height);
  Style s;
  s.font_scale = std::clamp(side / 1800.0, 0.4, 0.7);
  s.plan_width = std::max(2, side / 400);
  s.dot_radius = s.plan_width + 1;
  s.obstacle_width = std::clamp(scale / 10, 1, 4);
  s.pad = core::RoundToInt(6 + 10 * s.font_scale);
  return s;
}

cv::Mat DrawFooter(int min_width, const Style& style, double pixels_per_metre,
                   const std::vector<LegendEntry>& legend, const std::string& size_text) {
  const double fs = style.font_scale;
  int baseline = 0;
  const int text_h = cv::getTextSize("Ag", kFont, fs, 1, &baseline).height;
  const int line_h = text_h + baseline + style.pad;
  const int swatch = core::RoundToInt(text_h * 2.2);
  auto text_w = [&](const std::string& t) {
    return cv::getTextSize(t, kFont, fs, 1, &baseline).width;
  };
  auto put = [&](cv::Mat* img, const std::string& t, int x, int y, Color c) {
    cv::putText(*img, t, cv::Point(x, y), kFont, fs, Bgr(c), 1, cv::LINE_AA);
  };

  int width = min_width;
  std::vector<Item> items;
  // Scale bar.
  double metres = RoundLength(std::max(1e-6, std::min(width / 5.0, 240.0) / pixels_per_metre));
  int bar = std::max(1, core::RoundToInt(metres * pixels_per_metre));
  std::string bar_text = core::FormatFixed(metres, 3) + " m";
  items.push_back({bar + style.pad / 2 + text_w(bar_text), [=](cv::Mat* img, int x, int y) {
                     int t = std::max(2, text_h / 4);
                     cv::rectangle(*img, cv::Point(x, y - t), cv::Point(x + bar - 1, y - 1),
                                   Bgr(kText), cv::FILLED);
                     cv::line(*img, cv::Point(x, y - text_h), cv::Point(x, y - 1), Bgr(kText));
                     cv::line(*img, cv::Point(x + bar - 1, y - text_h),
                              cv::Point(x + bar - 1, y - 1), Bgr(kText));
                     put(img, bar_text, x + bar + style.pad / 2, y, kText);
                   }});
  for (const LegendEntry& e : legend) {
    items.push_back({swatch + style.pad / 2 + text_w(e.text), [=](cv::Mat* img, int x, int y) {
                       int mid = y - text_h / 2;
                       if (e.kind == LegendEntry::kBox) {
                         cv::rectangle(*img, cv::Point(x, y - text_h), cv::Point(x + swatch - 1, y),
                                       Bgr(e.color), std::max(1, style.obstacle_width));
                       } else {
                         int w = e.kind == LegendEntry::kPlan ? style.plan_width : 1;
                         cv::line(*img, cv::Point(x, mid), cv::Point(x + swatch - 1, mid),
                                  Bgr(e.color), w, cv::LINE_AA);
                         if (e.kind == LegendEntry::kPlan) {
                           cv::circle(*img, cv::Point(x + swatch / 2, mid), style.dot_radius,
                                      Bgr(e.color), cv::FILLED, cv::LINE_AA);
                         }
                       }
                       put(img, e.text, x + swatch + style.pad / 2, y, kText);
                     }});
  }
  items.push_back({text_w(size_text), [=](cv::Mat* img, int x, int y) {
                     put(img, size_text, x, y, {90, 90, 90});
                   }});

  for (const Item& it : items) width = std::max(width, it.width + 2 * style.pad);
  // Flow layout: place items left to right, start a new line when the next does not fit.
  std::vector<std::pair<int, int>> at;  // (x, line) of each item
  int x = style.pad, line = 0;
  for (const Item& it : items) {
    if (x > style.pad && x + it.width > width - style.pad) x = style.pad, ++line;
    at.emplace_back(x, line);
    x += it.width + 2 * style.pad;
  }
  cv::Mat footer(line_h * (line + 1) + style.pad, width, CV_8UC3, Bgr(kBackground));
  cv::line(footer, cv::Point(0, 0), cv::Point(width - 1, 0), Bgr({160, 160, 160}));
  for (size_t k = 0; k < items.size(); ++k) {
    items[k].draw(&footer, at[k].first, style.pad + at[k].second * line_h + text_h);
  }
  return footer;
}

}  // namespace autonav::render
