// SPDX-License-Identifier: MIT
#include "autonav/slam/scan_refiner.h"

#include <Eigen/Dense>
#include <cmath>

namespace autonav::slam {
namespace {

// Catmull–Rom through p[0..3] at -1, 0, 1, 2, evaluated at t in [0, 1], with its derivative.
inline float CubicInterpolate(const float p[4], float t, float* derivative) {
  const float a = -p[0] + p[2];
  const float b = 2 * p[0] - 5 * p[1] + 4 * p[2] - p[3];
  const float c = -p[0] + 3 * p[1] - 3 * p[2] + p[3];
  *derivative = 0.5f * (a + 2 * b * t + 3 * c * t * t);
  return 0.5f * (2 * p[1] + a * t + b * t * t + c * t * t * t);
}

struct Evaluation {
  double cost = 0;
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();        // JᵀJ
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();       // Jᵀr
  Eigen::Matrix3d match_hessian = Eigen::Matrix3d::Zero();  // JᵀJ of the grid term alone
};

Evaluation Evaluate(const ProbabilityGrid& grid, const std::vector<core::Vec2>& points,
                    const Eigen::Vector3d& x, const core::Pose2& target,
                    const RefineOptions& options) {
  Evaluation e;
  const double c = std::cos(x[2]), s = std::sin(x[2]);
  const double w = options.occupied_weight / std::sqrt(static_cast<double>(points.size()));
  for (const core::Vec2& p : points) {
    core::Vec2 q{x[0] + c * p.x - s * p.y, x[1] + s * p.x + c * p.y};
    core::Vec2 g;
    double r = w * (1 - InterpolateProbability(grid, q, &g));
    // d q / d theta = (-s p.x - c p.y, c p.x - s p.y)
    Eigen::Vector3d j(-w * g.x, -w * g.y,
                      -w * (g.x * (-s * p.x - c * p.y) + g.y * (c * p.x - s * p.y)));
    e.cost += r * r;
    e.hessian += j * j.transpose();
    e.gradient += j * r;
  }
  e.match_hessian = e.hessian;
  const double wt = options.translation_weight, wr = options.rotation_weight;
  const double rx = wt * (x[0] - target.x), ry = wt * (x[1] - target.y);
  const double rt = wr * core::NormalizeAngle(x[2] - target.theta);
  e.cost += rx * rx + ry * ry + rt * rt;
  e.hessian(0, 0) += wt * wt, e.hessian(1, 1) += wt * wt, e.hessian(2, 2) += wr * wr;
  e.gradient += Eigen::Vector3d(wt * rx, wt * ry, wr * rt);
  return e;
}

}  // namespace

float InterpolateProbability(const ProbabilityGrid& grid, core::Vec2 p, core::Vec2* gradient) {
  const double res = grid.resolution();
  const double u = (p.x - grid.origin().x) / res - 0.5, v = (p.y - grid.origin().y) / res - 0.5;
  const int i = static_cast<int>(std::floor(u)), j = static_cast<int>(std::floor(v));
  const auto tu = static_cast<float>(u - i), tv = static_cast<float>(v - j);
  float column[4], column_du[4];
  const bool inside = grid.InBounds(i - 1, j - 1) && grid.InBounds(i + 2, j + 2);
  for (int b = 0; b < 4; ++b) {
    float row[4];
    for (int a = 0; a < 4; ++a)
      row[a] = inside ? grid.ProbabilityInBounds(i - 1 + a, j - 1 + b)
                      : grid.Probability(i - 1 + a, j - 1 + b);
    column[b] = CubicInterpolate(row, tu, &column_du[b]);
  }
  float dv, unused;
  float value = CubicInterpolate(column, tv, &dv);
  float du = CubicInterpolate(column_du, tv, &unused);
  *gradient = {du / res, dv / res};
  return value;
}

Refinement RefineScanPose(const ProbabilityGrid& grid, const std::vector<core::Vec2>& points,
                          const core::Pose2& initial, const core::Pose2& target,
                          const RefineOptions& options) {
  Refinement result{initial, 0, 0};
  if (points.empty()) return result;
  Eigen::Vector3d x(initial.x, initial.y, initial.theta);
  Evaluation current = Evaluate(grid, points, x, target, options);
  double lambda = 1e-3;
  for (int it = 0; it < options.max_iterations; ++it) {
    result.iterations = it + 1;
    Eigen::Matrix3d h = current.hessian;
    h.diagonal() *= 1 + lambda;
    Eigen::Vector3d step = h.ldlt().solve(-current.gradient);
    Eigen::Vector3d candidate = x + step;
    Evaluation next = Evaluate(grid, points, candidate, target, options);
    if (next.cost < current.cost) {
      x = candidate;
      current = next;
      lambda = std::max(lambda / 10, 1e-9);
      if (step.head<2>().norm() < 1e-5 && std::abs(step[2]) < 1e-6) break;
    } else {
      lambda *= 10;
      if (lambda > 1e6) break;
    }
  }
  result.pose = {x[0], x[1], core::NormalizeAngle(x[2])};
  result.cost = current.cost;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) result.match_hessian[3 * a + b] = current.match_hessian(a, b);
  return result;
}

}  // namespace autonav::slam
