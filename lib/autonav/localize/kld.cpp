// SPDX-License-Identifier: MIT
#include "autonav/localize/kld.h"
#include "autonav/core/saturate.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace autonav::localize {
namespace {

constexpr int kAxisBits = 24;  // bits per position axis of a bin key
constexpr int64_t kAxisOffset = int64_t{1} << (kAxisBits - 1);
constexpr int kThetaBits = 16;

uint64_t PackKey(int64_t ix, int64_t iy, int64_t it) {
  const uint64_t mask = (uint64_t{1} << kAxisBits) - 1;
  return ((static_cast<uint64_t>(ix + kAxisOffset) & mask) << (kAxisBits + kThetaBits)) |
         ((static_cast<uint64_t>(iy + kAxisOffset) & mask) << kThetaBits) |
         static_cast<uint64_t>(it);
}

// Union-find with path halving over bin indices.
int Find(std::vector<int>& parent, int a) {
  while (parent[a] != a) {
    parent[a] = parent[parent[a]];
    a = parent[a];
  }
  return a;
}

// The estimate of the particles k with `member(k)` true.
template <typename Member>
PoseEstimate EstimateOf(const std::vector<Particle>& particles, Member member) {
  PoseEstimate e;
  double w = 0, mx = 0, my = 0, ms = 0, mc = 0;
  for (size_t k = 0; k < particles.size(); ++k) {
    if (!member(k)) continue;
    const Particle& p = particles[k];
    w += p.weight;
    mx += p.weight * p.pose.x;
    my += p.weight * p.pose.y;
    ms += p.weight * std::sin(p.pose.theta);
    mc += p.weight * std::cos(p.pose.theta);
  }
  if (w <= 0) return e;
  e.weight = w;
  e.mean = {mx / w, my / w, std::atan2(ms, mc)};
  core::PoseCovariance& c = e.covariance;
  for (size_t k = 0; k < particles.size(); ++k) {
    if (!member(k)) continue;
    const Particle& p = particles[k];
    const double dx = p.pose.x - e.mean.x, dy = p.pose.y - e.mean.y;
    const double dt = core::NormalizeAngle(p.pose.theta - e.mean.theta);
    c.xx += p.weight * dx * dx;
    c.xy += p.weight * dx * dy;
    c.yy += p.weight * dy * dy;
    c.tt += p.weight * dt * dt;
  }
  c = {c.xx / w, c.xy / w, c.yy / w, c.tt / w};
  return e;
}

}  // namespace

long long KldBound(long long bins, double err, double z) {
  if (bins <= 1) return 0;
  const double k1 = static_cast<double>(bins - 1);
  const double a = 2.0 / (9.0 * k1);
  const double b = 1.0 - a + std::sqrt(a) * z;
  return static_cast<long long>(std::ceil(k1 / (2.0 * err) * b * b * b));
}

PoseBins::PoseBins(double xy, double theta)
    : inv_xy_(1.0 / xy),
      theta_(theta),
      theta_bins_(std::max(1, core::CeilToInt(2 * std::numbers::pi / theta - 1e-9))) {}

uint64_t PoseBins::Key(const core::Pose2& pose) const {
  const auto ix = static_cast<int64_t>(std::floor(pose.x * inv_xy_));
  const auto iy = static_cast<int64_t>(std::floor(pose.y * inv_xy_));
  auto it = static_cast<int64_t>(std::floor((pose.theta + std::numbers::pi) / theta_));
  it = std::clamp<int64_t>(it, 0, theta_bins_ - 1);
  return PackKey(ix, iy, it);
}

long long PoseBins::CountBins(const std::vector<Particle>& particles) const {
  keys_.resize(particles.size());
  for (size_t k = 0; k < particles.size(); ++k) keys_[k] = Key(particles[k].pose);
  std::sort(keys_.begin(), keys_.end());
  return std::unique(keys_.begin(), keys_.end()) - keys_.begin();
}

Clusters ClusterParticles(const std::vector<Particle>& particles, const PoseBins& bins) {
  const size_t n = particles.size();
  std::vector<uint64_t> key(n);
  for (size_t k = 0; k < n; ++k) key[k] = bins.Key(particles[k].pose);
  std::vector<uint64_t> unique_keys = key;
  std::sort(unique_keys.begin(), unique_keys.end());
  unique_keys.erase(std::unique(unique_keys.begin(), unique_keys.end()), unique_keys.end());
  const int m = static_cast<int>(unique_keys.size());
  auto index_of = [&](uint64_t k) {
    auto it = std::lower_bound(unique_keys.begin(), unique_keys.end(), k);
    return it != unique_keys.end() && *it == k ? static_cast<int>(it - unique_keys.begin()) : -1;
  };
  std::vector<int> parent(m);
  std::iota(parent.begin(), parent.end(), 0);
  const uint64_t axis_mask = (uint64_t{1} << kAxisBits) - 1;
  const int nt = bins.theta_bins();
  for (int b = 0; b < m; ++b) {
    const uint64_t k = unique_keys[b];
    const int64_t ix =
        static_cast<int64_t>((k >> (kAxisBits + kThetaBits)) & axis_mask) - kAxisOffset;
    const int64_t iy = static_cast<int64_t>((k >> kThetaBits) & axis_mask) - kAxisOffset;
    const int64_t it = static_cast<int64_t>(k & ((uint64_t{1} << kThetaBits) - 1));
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dt = -1; dt <= 1; ++dt) {
          const int other = index_of(PackKey(ix + dx, iy + dy, ((it + dt) % nt + nt) % nt));
          if (other < 0) continue;
          // The root of a cluster is its smallest bin index, hence its smallest key.
          const int ra = Find(parent, b), rb = Find(parent, other);
          if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
        }
      }
    }
  }
  // Number the clusters by their roots, in key order.
  std::vector<int> number(m, -1);
  Clusters c;
  for (int b = 0; b < m; ++b) {
    if (Find(parent, b) == b) {
      number[b] = static_cast<int>(c.weight.size());
      c.weight.push_back(0.0);
    }
  }
  c.of.resize(n);
  for (size_t k = 0; k < n; ++k) {
    c.of[k] = number[Find(parent, index_of(key[k]))];
    c.weight[c.of[k]] += particles[k].weight;
  }
  for (int i = 0; i < c.count(); ++i) {
    if (c.best < 0 || c.weight[i] > c.weight[c.best]) c.best = i;
  }
  return c;
}

PoseEstimate ClusterEstimate(const std::vector<Particle>& particles, const Clusters& clusters,
                             int cluster) {
  PoseEstimate e = EstimateOf(particles, [&](size_t k) { return clusters.of[k] == cluster; });
  e.clusters = clusters.count();
  double total = 0;
  for (double w : clusters.weight) total += w;
  for (double w : clusters.weight) e.hypotheses += w >= kSignificantWeight * total;
  if (total > 0) e.weight /= total;
  return e;
}

PoseEstimate BestClusterEstimate(const std::vector<Particle>& particles, const PoseBins& bins) {
  const Clusters c = ClusterParticles(particles, bins);
  if (c.best < 0) return {};
  return ClusterEstimate(particles, c, c.best);
}

PoseEstimate WeightedEstimate(const std::vector<Particle>& particles) {
  PoseEstimate e = EstimateOf(particles, [](size_t) { return true; });
  e.clusters = e.hypotheses = particles.empty() ? 0 : 1;
  return e;
}

}  // namespace autonav::localize
