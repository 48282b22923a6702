// SPDX-License-Identifier: MIT
#include "autonav/slam/surface_model.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace autonav::slam {
namespace {

long Floor(double v) { return static_cast<long>(std::floor(v)); }

core::Vec2 UnitTowards(core::Vec2 from, core::Vec2 to) {
  const core::Vec2 d = to - from;
  const double n = core::Norm(d);
  return n > 0 ? (1 / n) * d : core::Vec2{};
}

}  // namespace

SurfaceModel::SurfaceModel(double voxel, double cell) : voxel_(voxel), cell_(cell) {}

std::int64_t SurfaceModel::Key(long i, long j) const {
  return (static_cast<std::int64_t>(i) << 32) ^ static_cast<std::uint32_t>(j);
}

std::vector<SurfaceModel::Voxel>* SurfaceModel::CellOf(core::Vec2 p, bool create) {
  const std::int64_t key = Key(Floor(p.x / cell_), Floor(p.y / cell_));
  if (create) return &cells_[key];
  auto it = cells_.find(key);
  return it == cells_.end() ? nullptr : &it->second;
}

std::vector<SurfaceModel::Voxel>::iterator SurfaceModel::VoxelOf(core::Vec2 p,
                                                                 std::vector<Voxel>* cell) const {
  const std::int64_t key = Key(Floor(p.x / voxel_), Floor(p.y / voxel_));
  return std::find_if(cell->begin(), cell->end(), [&](const Voxel& v) { return v.key == key; });
}

void SurfaceModel::Add(const std::vector<core::Vec2>& points, core::Vec2 sensor) {
  for (const core::Vec2& p : points) {
    const core::Vec2 view = UnitTowards(p, sensor);
    std::vector<Voxel>* cell = CellOf(p, true);
    auto v = VoxelOf(p, cell);
    if (v == cell->end()) {
      cell->push_back(
          {p.x, p.y, view.x, view.y, Key(Floor(p.x / voxel_), Floor(p.y / voxel_)), p.x, p.y, 1});
      ++voxels_;
      continue;
    }
    v->sum_x += p.x, v->sum_y += p.y, ++v->count;
    v->view_x += view.x, v->view_y += view.y;
    v->UpdateMean();
  }
}

void SurfaceModel::Remove(const std::vector<core::Vec2>& points, core::Vec2 sensor) {
  for (const core::Vec2& p : points) {
    std::vector<Voxel>* cell = CellOf(p, false);
    if (cell == nullptr) continue;
    auto v = VoxelOf(p, cell);
    if (v == cell->end()) continue;
    const core::Vec2 view = UnitTowards(p, sensor);
    v->sum_x -= p.x, v->sum_y -= p.y;
    v->view_x -= view.x, v->view_y -= view.y;
    if (--v->count == 0) {
      cell->erase(v);
      --voxels_;
    } else {
      v->UpdateMean();
    }
  }
}

SurfaceModel::Saved SurfaceModel::Exclude(const std::vector<core::Vec2>& points,
                                          core::Vec2 sensor) {
  Saved saved;
  saved.voxels = voxels_;
  for (const core::Vec2& p : points) {
    const std::int64_t key = Key(Floor(p.x / cell_), Floor(p.y / cell_));
    auto it = cells_.find(key);
    if (it == cells_.end()) continue;
    bool seen = false;
    for (const auto& [k, cell] : saved.cells) seen = seen || k == key;
    if (!seen) saved.cells.emplace_back(key, it->second);
  }
  Remove(points, sensor);
  return saved;
}

void SurfaceModel::Restore(Saved saved) {
  for (auto& [key, cell] : saved.cells) cells_[key] = std::move(cell);
  voxels_ = saved.voxels;
}

bool SurfaceModel::LocalLine(core::Vec2 q, core::Vec2 view, double radius, int min_points,
                             double max_flatness, core::Vec2* mean, core::Vec2* normal) const {
  const double r2 = radius * radius;
  // A cell whose square lies farther than this from q holds no point within the radius (the
  // margin covers a mean's rounding at the cell's edge), so its voxels need not be visited.
  const double reach = radius + 1e-3;
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (long i = Floor((q.x - radius) / cell_); i <= Floor((q.x + radius) / cell_); ++i) {
    const double gap_x = std::max({0.0, i * cell_ - q.x, q.x - (i + 1) * cell_});
    for (long j = Floor((q.y - radius) / cell_); j <= Floor((q.y + radius) / cell_); ++j) {
      const double gap_y = std::max({0.0, j * cell_ - q.y, q.y - (j + 1) * cell_});
      if (gap_x * gap_x + gap_y * gap_y > reach * reach) continue;
      auto it = cells_.find(Key(i, j));
      if (it == cells_.end()) continue;
      for (const Voxel& v : it->second) {
        const double x = v.mean_x - q.x, y = v.mean_y - q.y;
        if (x * x + y * y > r2 || v.view_x * view.x + v.view_y * view.y <= 0) continue;
        n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y, syy += y * y;
      }
    }
  }
  if (n < min_points) return false;
  const double mx = sx / n, my = sy / n;
  const double a = sxx / n - mx * mx, b = sxy / n - mx * my, c = syy / n - my * my;
  const double half = 0.5 * (a + c), d = std::hypot(0.5 * (a - c), b);
  const double small = half - d, large = half + d;
  if (large <= 0 || small > max_flatness * large) return false;
  // The eigenvector of the smaller eigenvalue: of the two forms, the better conditioned one.
  core::Vec2 e1{b, small - a}, e2{small - c, b};
  core::Vec2 e = core::Norm(e1) > core::Norm(e2) ? e1 : e2;
  const double len = core::Norm(e);
  if (len == 0) {
    e = a < c ? core::Vec2{1, 0} : core::Vec2{0, 1};
  } else {
    e = (1 / len) * e;
  }
  *mean = {q.x + mx, q.y + my};
  *normal = e;
  return true;
}

Refinement RefineToSurface(const SurfaceModel& model, const std::vector<core::Vec2>& points,
                           const core::Pose2& initial, const core::Pose2& target,
                           const SurfaceRefineOptions& options) {
  Refinement result{initial, 0, 0};
  if (model.empty() || points.empty()) return result;
  Eigen::Vector3d x(initial.x, initial.y, initial.theta);
  const double wp = 1 / (options.point_sigma * options.point_sigma);
  const double wt = 1 / (options.prior_sigma_translation * options.prior_sigma_translation);
  const double wr = 1 / (options.prior_sigma_rotation * options.prior_sigma_rotation);
  Eigen::Matrix3d match = Eigen::Matrix3d::Zero();
  for (int it = 0; it < options.max_iterations; ++it) {
    result.iterations = it + 1;
    const double c = std::cos(x[2]), s = std::sin(x[2]);
    Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    double cost = 0;
    int used = 0;
    for (const core::Vec2& p : points) {
      const core::Vec2 q{x[0] + c * p.x - s * p.y, x[1] + s * p.x + c * p.y};
      core::Vec2 mean, normal;
      if (!model.LocalLine(q, UnitTowards(q, {x[0], x[1]}), options.radius, options.min_points,
                           options.max_flatness, &mean, &normal))
        continue;
      const double d = core::Dot(normal, q - mean);
      if (std::abs(d) > options.radius) continue;
      const double huber = std::abs(d) <= options.huber ? 1 : options.huber / std::abs(d);
      const Eigen::Vector3d j(normal.x, normal.y,
                              normal.x * (-s * p.x - c * p.y) + normal.y * (c * p.x - s * p.y));
      h += huber * wp * j * j.transpose();
      g += huber * wp * d * j;
      cost += huber * wp * d * d;
      ++used;
    }
    if (used < 10) return Refinement{initial, 0, 0};
    match = h;
    const double ex = x[0] - target.x, ey = x[1] - target.y;
    const double er = core::NormalizeAngle(x[2] - target.theta);
    h(0, 0) += wt, h(1, 1) += wt, h(2, 2) += wr;
    g += Eigen::Vector3d(wt * ex, wt * ey, wr * er);
    result.cost = cost + wt * (ex * ex + ey * ey) + wr * er * er;
    const Eigen::Vector3d step = h.ldlt().solve(-g);
    x += step;
    if (step.head<2>().norm() < 1e-5 && std::abs(step[2]) < 1e-6) break;
  }
  result.pose = {x[0], x[1], core::NormalizeAngle(x[2])};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) result.match_hessian[3 * a + b] = match(a, b);
  return result;
}

void PolishGridMatch(const SurfaceModel& model, const std::vector<core::Vec2>& points,
                     const SurfaceRefineOptions& options, Refinement* grid_match) {
  Refinement polished = RefineToSurface(model, points, grid_match->pose, grid_match->pose, options);
  if (polished.iterations > 0) *grid_match = polished;
}

}  // namespace autonav::slam
