// SPDX-License-Identifier: MIT
#include "autonav/render/map_renderer.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "autonav/app/checks.h"
#include "autonav/core/error.h"
#include "autonav/core/format.h"
#include "autonav/core/saturate.h"
#include "autonav/render/footer.h"

namespace autonav::render {
namespace {

constexpr int kShift = 4;  // sub-pixel bits of every OpenCV drawing call
constexpr double kOne = 1 << kShift;
const Color kFree{255, 255, 255}, kOccupied{0, 0, 0}, kUnknown{190, 190, 190};
const Color kObstacle{255, 140, 0}, kInflated{255, 200, 140};
const Color kGoal{0, 170, 60}, kBackground{240, 240, 240};
const Color kHighlight{220, 0, 0};

// World metres to pixels of the map part of the image (y up in the world, down in the image).
class Projection {
 public:
  Projection(const grid::Map& map, int scale)
      : origin_(map.origin()),
        ppm_(scale / map.resolution()),
        height_px_(static_cast<double>(map.height()) * scale) {}

  double ppm() const { return ppm_; }
  double X(double x) const { return (x - origin_.x) * ppm_; }
  double Y(double y) const { return height_px_ - (y - origin_.y) * ppm_; }
  // Fixed-point pixel coordinates for the drawing calls (clamped far outside the image).
  cv::Point Fixed(core::Vec2 p) const {
    auto f = [](double v) { return core::RoundToInt(std::clamp(v, -1e6, 1e6) * kOne); };
    return {f(X(p.x)), f(Y(p.y))};
  }
  int Length(double metres) const { return core::RoundToInt(metres * ppm_ * kOne); }

 private:
  core::Vec2 origin_;
  double ppm_;
  double height_px_;
};

cv::Mat MapImage(const grid::Map& map, int scale) {
  cv::Mat small(map.height(), map.width(), CV_8UC3);
  for (int j = 0; j < map.height(); ++j) {
    auto* row = small.ptr<cv::Vec3b>(map.height() - 1 - j);
    for (int i = 0; i < map.width(); ++i) {
      grid::Cell c = map.at(i, j);
      const Color& k = c == grid::Cell::kFree       ? kFree
                       : c == grid::Cell::kOccupied ? kOccupied
                                                    : kUnknown;
      row[i] = cv::Vec3b(k.b, k.g, k.r);
    }
  }
  cv::Mat big;
  cv::resize(small, big, cv::Size(), scale, scale, cv::INTER_NEAREST);
  return big;
}

// Axis-aligned outline whose pixels lie inside the rectangle's own pixels.
void Outline(cv::Mat* img, const Projection& p, const core::Rect& r, Color c, int thickness) {
  int x0 = core::RoundToInt(p.X(r.xmin)), x1 = core::RoundToInt(p.X(r.xmax));
  int y0 = core::RoundToInt(p.Y(r.ymax)), y1 = core::RoundToInt(p.Y(r.ymin));
  int t = std::max(1, std::min({thickness, (x1 - x0 + 1) / 2, (y1 - y0 + 1) / 2}));
  for (int k = 0; k < t; ++k) {
    cv::rectangle(*img, cv::Point(x0 + k, y0 + k), cv::Point(x1 - 1 - k, y1 - 1 - k), Bgr(c), 1,
                  cv::LINE_8);
  }
}

// Blends `c` at 40% over the pixels of rectangle r.
void Fill(cv::Mat* img, const Projection& p, const core::Rect& r, Color c) {
  int x0 = std::max(0, core::RoundToInt(p.X(r.xmin)));
  int x1 = std::min(img->cols, core::RoundToInt(p.X(r.xmax)));
  int y0 = std::max(0, core::RoundToInt(p.Y(r.ymax)));
  int y1 = std::min(img->rows, core::RoundToInt(p.Y(r.ymin)));
  if (x0 >= x1 || y0 >= y1) return;
  cv::Mat roi = (*img)(cv::Rect(x0, y0, x1 - x0, y1 - y0));
  cv::Mat color(roi.size(), roi.type(), Bgr(c));
  cv::addWeighted(roi, 0.6, color, 0.4, 0, roi);
}

void Polyline(cv::Mat* img, const Projection& p, const std::vector<core::Vec2>& pts, Color c,
              int thickness) {
  for (size_t k = 1; k < pts.size(); ++k) {
    cv::line(*img, p.Fixed(pts[k - 1]), p.Fixed(pts[k]), Bgr(c), thickness, cv::LINE_AA, kShift);
  }
}

void DrawPlan(cv::Mat* img, const Projection& p, const PlanLayer& layer, const Style& style) {
  Color c = ParseColor(layer.color, "--plan");
  const auto& pts = layer.plan.points;
  Polyline(img, p, pts, c, style.plan_width);
  for (const core::Vec2& q : pts) {
    cv::circle(*img, p.Fixed(q), style.dot_radius * kOne, Bgr(c), cv::FILLED, cv::LINE_AA, kShift);
  }
}

// Purple from light (no weight) to dark (the cloud's heaviest particle).
Color ParticleColor(double share) {
  auto mix = [share](int light, int dark) {
    return static_cast<uint8_t>(std::lround(light + share * (dark - light)));
  };
  return {mix(215, 110), mix(185, 20), mix(235, 150)};
}

void DrawParticles(cv::Mat* img, const Projection& p, const ParticleLayer& cloud,
                   const Style& style) {
  const size_t n = std::min(cloud.poses.size(), cloud.weights.size());
  double heaviest = 0;
  for (size_t k = 0; k < n; ++k) heaviest = std::max(heaviest, cloud.weights[k]);
  std::vector<size_t> order(n);
  for (size_t k = 0; k < n; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return cloud.weights[a] < cloud.weights[b]; });
  const int radius = std::max(1, style.dot_radius / 2);
  const double tick = 3.0 * radius / p.ppm();  // metres
  for (size_t k : order) {
    const core::Pose2& q = cloud.poses[k];
    const cv::Scalar c = Bgr(ParticleColor(heaviest > 0 ? cloud.weights[k] / heaviest : 1));
    const core::Vec2 tip{q.x + tick * std::cos(q.theta), q.y + tick * std::sin(q.theta)};
    cv::line(*img, p.Fixed({q.x, q.y}), p.Fixed(tip), c, 1, cv::LINE_AA, kShift);
    cv::circle(*img, p.Fixed({q.x, q.y}), radius * kOne, c, cv::FILLED, cv::LINE_AA, kShift);
  }
}

// Start: a black ring (the robot's disc when --inflate is given) around a dot; goal: a green
// box. Drawn once per distinct point, above every plan.
void DrawEnds(cv::Mat* img, const Projection& p, const std::vector<PlanLayer>& plans,
              const Style& style, double inflate) {
  const int size = style.dot_radius * 3 * static_cast<int>(kOne);
  const int ring = std::max(size, inflate > 0 ? p.Length(inflate) : 0);
  std::vector<core::Vec2> starts, goals;
  for (const PlanLayer& layer : plans) {
    if (layer.plan.points.empty()) continue;
    core::Vec2 s = layer.plan.points.front(), g = layer.plan.points.back();
    if (std::find(starts.begin(), starts.end(), s) == starts.end()) starts.push_back(s);
    if (std::find(goals.begin(), goals.end(), g) == goals.end()) goals.push_back(g);
  }
  for (core::Vec2 s : starts) {
    cv::circle(*img, p.Fixed(s), ring, Bgr({0, 0, 0}), style.plan_width, cv::LINE_AA, kShift);
    cv::circle(*img, p.Fixed(s), size / 3, Bgr({0, 0, 0}), cv::FILLED, cv::LINE_AA, kShift);
  }
  for (core::Vec2 g : goals) {
    cv::Point c = p.Fixed(g), h(size, size);
    cv::rectangle(*img, c - h, c + h, Bgr(kGoal), cv::FILLED, cv::LINE_AA, kShift);
    cv::rectangle(*img, c - h, c + h, Bgr({0, 0, 0}), 1, cv::LINE_AA, kShift);
  }
}

}  // namespace

void RenderOptions::Register(CLI::App& app) {
  app.add_option("--scale", scale, "Pixels per cell (0 = auto, about 1000 px on the long side)")
      ->capture_default_str()
      ->check(app::Within(0, 64));
  app.add_option("--inflate", inflate,
                 "Also outline each obstacle inflated by this radius (metres)")
      ->check(autonav::app::AtLeast(0));
}

int RenderOptions::ScaleFor(int width, int height) const {
  if (scale > 0) return scale;
  int side = std::max({width, height, 1});
  return std::clamp(core::RoundToInt(static_cast<double>(target_side) / side), 1, max_scale);
}

std::vector<uint8_t> RenderPng(const Scene& scene, const RenderOptions& options) {
  if (scene.map == nullptr) throw core::UsageError("an-render needs a map");
  const grid::Map& map = *scene.map;
  const int scale = options.ScaleFor(map.width(), map.height());
  const long long pixels = static_cast<long long>(map.width()) * map.height() * scale * scale;
  if (pixels > 400LL * 1000 * 1000) {
    throw core::UsageError("--scale " + std::to_string(scale) + " makes an image of " +
                           std::to_string(pixels / 1000000) + " Mpx (limit 400)");
  }
  for (const PlanLayer& layer : scene.plans) ParseColor(layer.color, "--plan");
  cv::Mat img = MapImage(map, scale);
  Projection proj(map, scale);
  Style style = Style::For(img.cols, img.rows, scale);

  if (scene.obstacles != nullptr) {
    if (options.inflate >= 0) {
      for (const core::Rect& r : scene.obstacles->rects)
        Outline(&img, proj, r.Inflated(options.inflate), kInflated, 1);
    }
    for (const core::Rect& r : scene.obstacles->rects)
      Outline(&img, proj, r, kObstacle, style.obstacle_width);
  }
  if (scene.highlight != nullptr) {
    for (const core::Rect& r : scene.highlight->rects) {
      Fill(&img, proj, r, kHighlight);
      Outline(&img, proj, r, kHighlight, 2 * style.obstacle_width);
    }
  }
  std::vector<TrajectoryLayer> trajectories;
  if (scene.trajectory != nullptr) trajectories.push_back({*scene.trajectory});
  trajectories.insert(trajectories.end(), scene.trajectories.begin(), scene.trajectories.end());
  for (const ParticleLayer& cloud : scene.particles) DrawParticles(&img, proj, cloud, style);
  for (const TrajectoryLayer& t : trajectories) {
    std::vector<core::Vec2> pts;
    for (const core::TimedPose& q : t.trajectory.poses) pts.push_back({q.x, q.y});
    Polyline(&img, proj, pts, t.color, t.width);
  }
  for (const PlanLayer& layer : scene.plans) DrawPlan(&img, proj, layer, style);
  DrawEnds(&img, proj, scene.plans, style, options.inflate);

  // The footer: scale bar, legend, size.
  std::vector<LegendEntry> legend;
  for (const PlanLayer& layer : scene.plans) {
    legend.push_back({LegendEntry::kPlan, ParseColor(layer.color, "--plan"),
                      layer.label + " (" + std::to_string(layer.plan.points.size()) + " pts)"});
  }
  for (const TrajectoryLayer& t : trajectories)
    legend.push_back({LegendEntry::kLine, t.color, t.label});
  if (!scene.particles.empty()) {
    size_t count = 0;
    for (const ParticleLayer& cloud : scene.particles) count += cloud.poses.size();
    legend.push_back({LegendEntry::kBox, ParticleColor(1),
                      std::to_string(count) + " particles in " +
                          std::to_string(scene.particles.size()) +
                          (scene.particles.size() == 1 ? " cloud" : " clouds")});
  }
  if (scene.obstacles != nullptr) {
    legend.push_back({LegendEntry::kBox, kObstacle,
                      std::to_string(scene.obstacles->rects.size()) + " obstacles"});
    if (options.inflate >= 0) {
      legend.push_back({LegendEntry::kBox, kInflated,
                        "inflated " + core::FormatFixed(options.inflate, 3) + " m"});
    }
  }
  if (scene.highlight != nullptr) {
    legend.push_back({LegendEntry::kBox, kHighlight,
                      std::to_string(scene.highlight->rects.size()) + " highlighted"});
  }
  std::string size = core::FormatFixed(map.width() * map.resolution(), 3) + " x " +
                     core::FormatFixed(map.height() * map.resolution(), 3) + " m, " +
                     std::to_string(map.width()) + " x " + std::to_string(map.height()) +
                     " cells of " + core::FormatFixed(map.resolution(), 4) + " m";
  cv::Mat footer = DrawFooter(img.cols, style, proj.ppm(), legend, size);
  if (footer.cols > img.cols) {  // a tiny map: widen the canvas, with a line at the map's edge
    int edge = img.cols;
    cv::copyMakeBorder(img, img, 0, 0, 0, footer.cols - img.cols, cv::BORDER_CONSTANT,
                       Bgr(kBackground));
    cv::line(img, cv::Point(edge, 0), cv::Point(edge, img.rows - 1), Bgr({160, 160, 160}));
  }
  cv::Mat out;
  cv::vconcat(img, footer, out);

  std::vector<uint8_t> png;
  if (!cv::imencode(".png", out, png, {cv::IMWRITE_PNG_COMPRESSION, 6})) {
    throw core::Error(core::ExitCode::kBadInput, "PNG encoding failed");
  }
  return png;
}

}  // namespace autonav::render
