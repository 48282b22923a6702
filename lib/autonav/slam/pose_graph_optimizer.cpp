// SPDX-License-Identifier: MIT
#include "autonav/slam/pose_graph_optimizer.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <cmath>

namespace autonav::slam {
namespace {

// The edge's whitened error and its Jacobians with respect to (x, y, θ) of `from` and `to`.
// The prediction is Between(from, to) = R(θf)ᵀ (pt − pf), θt − θf.
void Linearize(const PoseEdge& e, const core::Pose2& f, const core::Pose2& t, double r[3],
               double jf[3][3], double jt[3][3]) {
  const double c = std::cos(f.theta), s = std::sin(f.theta);
  const double dx = t.x - f.x, dy = t.y - f.y;
  const double px = c * dx + s * dy, py = -s * dx + c * dy;
  const double raw[3] = {px - e.measured.x, py - e.measured.y,
                         core::NormalizeAngle(t.theta - f.theta - e.measured.theta)};
  const double jfv[3][3] = {{-c, -s, py}, {s, -c, -px}, {0, 0, -1}};
  const double jtv[3][3] = {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
  // The whitening matrix L: diagonal from the sigmas, or the edge's own.
  double l[3][3] = {{1 / e.sigma_translation, 0, 0},
                    {0, 1 / e.sigma_translation, 0},
                    {0, 0, 1 / e.sigma_rotation}};
  if (e.sqrt_information)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) l[a][b] = (*e.sqrt_information)[3 * a + b];
  for (int a = 0; a < 3; ++a) {
    r[a] = 0;
    for (int m = 0; m < 3; ++m) r[a] += l[a][m] * raw[m];
    for (int b = 0; b < 3; ++b) {
      jf[a][b] = jt[a][b] = 0;
      for (int m = 0; m < 3; ++m) jf[a][b] += l[a][m] * jfv[m][b], jt[a][b] += l[a][m] * jtv[m][b];
    }
  }
}

// Huber IRLS weight of a whitened error of norm n, and the robust cost.
double HuberWeight(double n, double k) { return n <= k ? 1 : k / n; }
double HuberCost(double n2, double k) {
  double n = std::sqrt(n2);
  return n <= k ? n2 : 2 * k * n - k * k;
}

double TotalCost(const std::vector<core::Pose2>& poses, const std::vector<PoseEdge>& edges,
                 double k) {
  double cost = 0;
  for (const PoseEdge& e : edges) {
    double r[3];
    EdgeError(e, poses, r);
    double n2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    cost += e.robust ? HuberCost(n2, k) : n2;
  }
  return cost;
}

}  // namespace

void EdgeError(const PoseEdge& edge, const std::vector<core::Pose2>& poses, double error[3]) {
  double jf[3][3], jt[3][3];
  Linearize(edge, poses[edge.from], poses[edge.to], error, jf, jt);
}

OptimizerReport OptimizePoseGraph(std::vector<core::Pose2>* poses,
                                  const std::vector<PoseEdge>& edges, int fixed,
                                  const OptimizerOptions& options) {
  OptimizerReport report;
  const int n = static_cast<int>(poses->size());
  const double k = options.huber_scale;
  double cost = TotalCost(*poses, edges, k);
  report.initial_cost = report.final_cost = cost;
  if (edges.empty() || n < 2) return report;
  double lambda = 1e-4;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  for (int it = 0; it < options.max_iterations; ++it) {
    report.iterations = it + 1;
    triplets.clear();
    Eigen::VectorXd g = Eigen::VectorXd::Zero(3 * n);
    for (const PoseEdge& e : edges) {
      double r[3], jf[3][3], jt[3][3];
      Linearize(e, (*poses)[e.from], (*poses)[e.to], r, jf, jt);
      double w = e.robust ? HuberWeight(std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]), k) : 1;
      const int idx[2] = {3 * e.from, 3 * e.to};
      const double(*jac[2])[3] = {jf, jt};
      for (int p = 0; p < 2; ++p) {
        for (int a = 0; a < 3; ++a) {
          double ga = 0;
          for (int m = 0; m < 3; ++m) ga += jac[p][m][a] * r[m];
          g[idx[p] + a] += w * ga;
          for (int q = 0; q < 2; ++q) {
            for (int b = 0; b < 3; ++b) {
              double h = 0;
              for (int m = 0; m < 3; ++m) h += jac[p][m][a] * jac[q][m][b];
              triplets.emplace_back(idx[p] + a, idx[q] + b, w * h);
            }
          }
        }
      }
    }
    // Hold the gauge variable with a stiff prior instead of removing its rows.
    for (int a = 0; a < 3; ++a) triplets.emplace_back(3 * fixed + a, 3 * fixed + a, 1e12);
    Eigen::SparseMatrix<double> h(3 * n, 3 * n);
    h.setFromTriplets(triplets.begin(), triplets.end());
    for (int d = 0; d < 3 * n; ++d) h.coeffRef(d, d) += lambda * (h.coeff(d, d) + 1e-9);
    // The sparsity pattern is the same every iteration: order it (AMD) once.
    if (it == 0) solver.analyzePattern(h);
    solver.factorize(h);
    if (solver.info() != Eigen::Success) break;
    Eigen::VectorXd step = solver.solve(-g);
    std::vector<core::Pose2> candidate = *poses;
    for (int v = 0; v < n; ++v) {
      candidate[v].x += step[3 * v];
      candidate[v].y += step[3 * v + 1];
      candidate[v].theta = core::NormalizeAngle(candidate[v].theta + step[3 * v + 2]);
    }
    double next = TotalCost(candidate, edges, k);
    if (next < cost) {
      *poses = std::move(candidate);
      double gain = (cost - next) / std::max(cost, 1e-12);
      cost = next;
      lambda = std::max(lambda / 10, 1e-9);
      if (gain < options.tolerance) break;
    } else {
      lambda *= 10;
      if (lambda > 1e8) break;
    }
  }
  report.final_cost = cost;
  return report;
}

}  // namespace autonav::slam
