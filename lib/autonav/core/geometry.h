// SPDX-License-Identifier: MIT
#pragma once

#include <algorithm>
#include <cmath>

namespace autonav::core {

// A point or vector in world coordinates (metres; x right, y up).
struct Vec2 {
  double x = 0;
  double y = 0;

  friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend bool operator==(Vec2 a, Vec2 b) = default;
};

inline double Dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double Norm(Vec2 a) { return std::hypot(a.x, a.y); }
inline double Distance(Vec2 a, Vec2 b) { return Norm(a - b); }

// An axis-aligned rectangle [xmin, xmax] x [ymin, ymax].
struct Rect {
  double xmin = 0;
  double ymin = 0;
  double xmax = 0;
  double ymax = 0;

  double Width() const { return xmax - xmin; }
  double Height() const { return ymax - ymin; }
  double Area() const { return Width() * Height(); }
  bool Contains(Vec2 p) const { return p.x >= xmin && p.x <= xmax && p.y >= ymin && p.y <= ymax; }
  // Strictly inside (not on the boundary).
  bool ContainsStrictly(Vec2 p) const {
    return p.x > xmin && p.x < xmax && p.y > ymin && p.y < ymax;
  }
  Rect Inflated(double r) const { return {xmin - r, ymin - r, xmax + r, ymax + r}; }
  Rect Union(const Rect& o) const {
    return {std::min(xmin, o.xmin), std::min(ymin, o.ymin), std::max(xmax, o.xmax),
            std::max(ymax, o.ymax)};
  }
  friend bool operator==(const Rect& a, const Rect& b) = default;
};

// Euclidean distance from point p to segment [a, b].
inline double PointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  Vec2 d = b - a;
  double len2 = Dot(d, d);
  double t = len2 > 0 ? std::clamp(Dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
  return Distance(p, a + t * d);
}

// Euclidean distance between segment [a, b] and rectangle r (0 when they intersect).
double SegmentRectDistance(Vec2 a, Vec2 b, const Rect& r);

}  // namespace autonav::core
