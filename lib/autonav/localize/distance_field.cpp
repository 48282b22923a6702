// SPDX-License-Identifier: MIT
#include "autonav/localize/distance_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autonav::localize {

void SquaredDistance1d(const double* f, int n, double* d, int* v, double* z) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    // Where the parabola rooted at q crosses the rightmost one of the envelope.
    double s =
        ((f[q] + q * static_cast<double>(q)) - (f[v[k]] + v[k] * static_cast<double>(v[k]))) /
        (2.0 * (q - v[k]));
    while (s <= z[k]) {
      --k;
      s = ((f[q] + q * static_cast<double>(q)) - (f[v[k]] + v[k] * static_cast<double>(v[k]))) /
          (2.0 * (q - v[k]));
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

DistanceField::DistanceField(const grid::Map& map, double cap)
    : width_(map.width()), height_(map.height()), cap_(cap) {
  const int w = width_, h = height_;
  // A finite "far" value keeps the parabola arithmetic exact; it exceeds every real distance.
  const double far = 4.0 * (static_cast<double>(w) * w + static_cast<double>(h) * h) + 1;
  std::vector<double> g(static_cast<size_t>(w) * h);
  const int n = std::max(w, h);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  for (int i = 0; i < w; ++i) {
    for (int j = 0; j < h; ++j) {
      const bool occupied = map.at(i, j) == grid::Cell::kOccupied;
      has_obstacles_ = has_obstacles_ || occupied;
      f[j] = occupied ? 0.0 : far;
    }
    SquaredDistance1d(f.data(), h, d.data(), v.data(), z.data());
    for (int j = 0; j < h; ++j) g[static_cast<size_t>(j) * w + i] = d[j];
  }
  dist_.resize(g.size());
  const double res = map.resolution();
  for (int j = 0; j < h; ++j) {
    double* row = &g[static_cast<size_t>(j) * w];
    SquaredDistance1d(row, w, d.data(), v.data(), z.data());
    for (int i = 0; i < w; ++i) {
      const double metres = d[i] >= far ? cap : std::sqrt(d[i]) * res;
      dist_[static_cast<size_t>(j) * w + i] = static_cast<float>(std::min(metres, cap));
    }
  }
}

}  // namespace autonav::localize
