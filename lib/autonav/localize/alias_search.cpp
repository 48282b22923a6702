// SPDX-License-Identifier: MIT
#include "autonav/localize/alias_search.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "autonav/core/saturate.h"

namespace autonav::localize {
namespace {

constexpr int kCoarseEchoes = 30;    // echoes of the last scan scored at every grid pose
constexpr size_t kShortlist = 4000;  // grid poses ranked
constexpr size_t kCandidates = 40;   // of them, the best apart from each other refined
constexpr size_t kChained = 8;       // of them, the best moved chains refined
constexpr double kRobotRoom = 0.15;  // metres of free space a grid position needs
constexpr size_t kRayStride = 3;
constexpr double kMinEvidence =
    20;  // echoes     // every kRayStride-th echo of a chain scan is ray-traced

// The mean of per-echo scores.
double Mean(const std::vector<int8_t>& scores) {
  long long sum = 0;
  for (int8_t v : scores) sum += v;
  return scores.empty() ? 0.0 : static_cast<double>(sum) / static_cast<double>(scores.size());
}

// At most `most` points of `points`, evenly spaced.
std::vector<core::Vec2> Subsample(const std::vector<core::Vec2>& points, int most) {
  if (static_cast<int>(points.size()) <= most) return points;
  std::vector<core::Vec2> out;
  for (int k = 0; k < most; ++k) out.push_back(points[points.size() * k / most]);
  return out;
}

bool Near(const core::Pose2& a, const core::Pose2& b) {
  return std::hypot(a.x - b.x, a.y - b.y) < AliasSearch::kApart &&
         std::abs(core::NormalizeAngle(a.theta - b.theta)) < AliasSearch::kApartHeading;
}

}  // namespace

AliasSearch::AliasSearch(const grid::Map& map, const DistanceField& field, double fit_distance)
    : map_(map), field_(field), fit_distance_(fit_distance) {
  const int w = map.width(), h = map.height();
  blurred_.resize(static_cast<size_t>(w) * h);
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const double d = field.At(i, j);
      blurred_[static_cast<size_t>(j) * w + i] =
          static_cast<float>(std::exp(-d * d / (2 * kBlur * kBlur)));
    }
  }
  const int stride = std::max(1, core::RoundToInt(kGridStep / map.resolution()));
  for (double room : {kRobotRoom, 0.0}) {
    for (int j = stride / 2; j < h; j += stride) {
      for (int i = stride / 2; i < w; i += stride) {
        if (map.at(i, j) == grid::Cell::kFree && field.At(i, j) >= room) {
          positions_.push_back(map.CellCenter(i, j));
        }
      }
    }
    if (!positions_.empty()) break;
  }
}

double AliasSearch::Soft(const std::vector<core::Vec2>& points, const core::Pose2& pose) const {
  const double inv = 1.0 / map_.resolution();
  const double c = std::cos(pose.theta) * inv, s = std::sin(pose.theta) * inv;
  const double px = (pose.x - map_.origin().x) * inv, py = (pose.y - map_.origin().y) * inv;
  return SoftCells(points, px, py, c, s);
}

double AliasSearch::SoftCells(const std::vector<core::Vec2>& points, double px, double py, double c,
                              double s) const {
  const int w = map_.width(), h = map_.height();
  double sum = 0;
  for (const core::Vec2& p : points) {
    const double gx = px + c * p.x - s * p.y, gy = py + s * p.x + c * p.y;
    if (gx < 0 || gy < 0 || gx >= w || gy >= h) continue;
    sum += blurred_[static_cast<size_t>(gy) * w + static_cast<size_t>(gx)];
  }
  return sum;
}

double AliasSearch::SoftChain(const std::deque<ChainScan>& chain, const core::Pose2& move) const {
  double sum = 0;
  for (const ChainScan& scan : chain) sum += Soft(scan.echoes, core::Compose(move, scan.pose));
  return sum;
}

bool AliasSearch::Occupied(core::Vec2 p) const {
  int i, j;
  map_.WorldToCell(p, &i, &j);
  return map_.InBounds(i, j) && map_.at(i, j) == grid::Cell::kOccupied;
}

bool AliasSearch::Blocked(core::Vec2 a, core::Vec2 b) const {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const int steps = 1 + core::CeilToInt(2 * std::hypot(dx, dy) / map_.resolution());
  for (int s = 0; s <= steps; ++s) {
    const double f = static_cast<double>(s) / steps;
    if (Occupied({a.x + f * dx, a.y + f * dy})) return true;
  }
  return false;
}

double AliasSearch::ChainFit(const std::deque<ChainScan>& chain, const core::Pose2& move) const {
  std::vector<int8_t> scores;
  if (!ChainScores(chain, move, &scores)) return -1;
  return Mean(scores);
}

bool AliasSearch::ChainScores(const std::deque<ChainScan>& chain, const core::Pose2& move,
                              std::vector<int8_t>* scores) const {
  scores->clear();
  bool first = true;
  core::Pose2 previous_pose;
  for (const ChainScan& scan : chain) {
    const core::Pose2 pose = core::Compose(move, scan.pose);
    // A robot does not drive through walls: such a place cannot be where it was.
    if (first ? Occupied(pose.position()) : Blocked(previous_pose.position(), pose.position())) {
      return false;
    }
    first = false;
    previous_pose = pose;
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    for (size_t k = 0; k < scan.echoes.size(); ++k) {
      const core::Vec2& p = scan.echoes[k];
      const core::Vec2 end{pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y};
      int i, j;
      map_.WorldToCell(end, &i, &j);
      int8_t score = 0;
      if (map_.InBounds(i, j)) {
        const double d = field_.At(i, j);
        score = d < fit_distance_ && d < field_.cap();
      }
      // A beam that went through what the map holds as a wall (short of its end by more than
      // the fit distance) counts against the place: the likelihood field sees only end points,
      // so a pillar the robot would have seen is otherwise invisible.
      if (k % kRayStride == 0) {
        const double range = std::hypot(p.x, p.y);
        if (range > 2 * fit_distance_) {
          const double f = (range - 2 * fit_distance_) / range;
          if (Blocked(pose.position(),
                      {pose.x + f * (end.x - pose.x), pose.y + f * (end.y - pose.y)})) {
            score -= 1;
          }
        }
      }
      scores->push_back(score);
    }
  }
  return true;
}

AliasSearch::Evidence AliasSearch::Compare(const std::vector<int8_t>& estimate,
                                           const std::vector<int8_t>& alias) {
  Evidence e;
  for (size_t k = 0; k < estimate.size() && k < alias.size(); ++k) {
    const int d = estimate[k] - alias[k];
    e.difference += d;
    e.variance += d * d;
  }
  return e;
}

template <typename Score>
core::Pose2 AliasSearch::Climb(core::Pose2 pose, double step_xy, double step_theta,
                               Score score) const {
  double best = score(pose);
  for (int iteration = 0; iteration < 200 && (step_xy > 0.01 || step_theta > 0.004); ++iteration) {
    const core::Pose2 probes[6] = {{pose.x + step_xy, pose.y, pose.theta},
                                   {pose.x - step_xy, pose.y, pose.theta},
                                   {pose.x, pose.y + step_xy, pose.theta},
                                   {pose.x, pose.y - step_xy, pose.theta},
                                   {pose.x, pose.y, core::NormalizeAngle(pose.theta + step_theta)},
                                   {pose.x, pose.y, core::NormalizeAngle(pose.theta - step_theta)}};
    int pick = -1;
    for (int k = 0; k < 6; ++k) {
      const double v = score(probes[k]);
      if (v > best) {
        best = v;
        pick = k;
      }
    }
    if (pick >= 0) {
      pose = probes[pick];
    } else {
      step_xy *= 0.5;
      step_theta *= 0.5;
    }
  }
  return pose;
}

AliasResult AliasSearch::Search(const std::deque<ChainScan>& chain) const {
  AliasResult result;
  if (chain.empty()) return result;
  const core::Pose2 estimate = chain.back().pose;
  const core::Pose2 to_origin = core::Inverse(estimate);
  // The estimate gets the same rigid refinement as every candidate.
  auto chain_score = [&](const core::Pose2& q) {
    return SoftChain(chain, core::Compose(q, to_origin));
  };
  const core::Pose2 settled = Climb(estimate, 0.05, 0.02, chain_score);
  std::vector<int8_t> estimate_scores, scores;
  ChainScores(chain, {0, 0, 0}, &estimate_scores);
  if (ChainScores(chain, core::Compose(settled, to_origin), &scores) &&
      std::accumulate(scores.begin(), scores.end(), 0) >
          std::accumulate(estimate_scores.begin(), estimate_scores.end(), 0)) {
    estimate_scores.swap(scores);
  }
  result.estimate_fit = Mean(estimate_scores);

  // Every grid pose scored on the last scan, the best ones kept (one per neighbourhood).
  const std::vector<core::Vec2>& last = chain.back().echoes;
  const std::vector<core::Vec2> coarse = Subsample(last, kCoarseEchoes);
  const int headings = core::CeilToInt(2 * std::numbers::pi / kHeadingStep);
  struct Scored {
    double score;
    core::Pose2 pose;
  };
  std::vector<Scored> scored;
  scored.reserve(positions_.size() * headings);
  const double inv = 1.0 / map_.resolution();
  std::vector<double> cs(headings), sn(headings);
  for (int h = 0; h < headings; ++h) {
    const double theta = -std::numbers::pi + h * 2 * std::numbers::pi / headings;
    cs[h] = std::cos(theta) * inv;
    sn[h] = std::sin(theta) * inv;
  }
  for (const core::Vec2& p : positions_) {
    const double px = (p.x - map_.origin().x) * inv, py = (p.y - map_.origin().y) * inv;
    for (int h = 0; h < headings; ++h) {
      const core::Pose2 pose{p.x, p.y, -std::numbers::pi + h * 2 * std::numbers::pi / headings};
      scored.push_back({SoftCells(coarse, px, py, cs[h], sn[h]), pose});
    }
  }
  // The best few thousand, in a deterministic order (score, then position and heading).
  auto better = [](const Scored& a, const Scored& b) {
    if (a.score != b.score) return a.score > b.score;
    if (a.pose.x != b.pose.x) return a.pose.x < b.pose.x;
    if (a.pose.y != b.pose.y) return a.pose.y < b.pose.y;
    return a.pose.theta < b.pose.theta;
  };
  const size_t keep = std::min(scored.size(), kShortlist);
  std::nth_element(scored.begin(), scored.begin() + keep, scored.end(), better);
  scored.resize(keep);
  std::sort(scored.begin(), scored.end(), better);
  std::vector<core::Pose2> candidates;
  for (const Scored& s : scored) {
    if (candidates.size() >= kCandidates) break;
    if (Near(s.pose, estimate)) continue;
    bool seen = false;
    for (const core::Pose2& c : candidates) seen = seen || Near(s.pose, c);
    if (!seen) candidates.push_back(s.pose);
  }
  // Refined on the last scan, then the best few with the whole chain moved there.
  auto last_score = [&](const core::Pose2& q) { return Soft(last, q); };
  std::vector<Scored> refined;
  for (const core::Pose2& c : candidates) {
    const core::Pose2 q = Climb(c, 0.1, 0.05, last_score);
    if (!Near(q, estimate)) refined.push_back({chain_score(q), q});
  }
  std::sort(refined.begin(), refined.end(),
            [](const Scored& a, const Scored& b) { return a.score > b.score; });
  if (refined.size() > kChained) refined.resize(kChained);
  for (const Scored& r : refined) {
    const core::Pose2 q = Climb(r.pose, 0.05, 0.02, chain_score);
    if (Near(q, estimate)) continue;
    if (!ChainScores(chain, core::Compose(q, to_origin), &scores)) continue;
    // The alias that the evidence speaks least against.
    const Evidence e = Compare(estimate_scores, scores);
    if (!result.alias || e.difference - 3 * std::sqrt(e.variance) <
                             result.evidence - 3 * std::sqrt(result.variance)) {
      result.alias = q;
      result.alias_fit = Mean(scores);
      result.evidence = e.difference;
      result.variance = e.variance;
    }
  }
  // Ruled out when the estimate explains clearly more echoes than the alias: by three standard
  // deviations of a paired sign test, and by kMinEvidence echoes at least, since neighbouring
  // beams that see the same thing are not independent.
  if (result.alias && result.evidence >= 3 * std::sqrt(result.variance) + kMinEvidence) {
    result.alias.reset();
  }
  return result;
}

}  // namespace autonav::localize
