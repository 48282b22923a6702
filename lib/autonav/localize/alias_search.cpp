// SPDX-License-Identifier: MIT
#include "autonav/localize/alias_search.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "autonav/core/saturate.h"

namespace autonav::localize {
namespace {

constexpr size_t kCoarseScans = 6;   // the last scans scored together at every grid pose,
constexpr int kCoarseEchoes = 12;    // this many echoes of each
constexpr int kRefineEchoes = 60;    // echoes of the last scan a candidate is refined on
constexpr size_t kShortlist = 4000;  // grid poses ranked
constexpr size_t kCandidates = 200;  // of them, the best apart from each other refined
constexpr size_t kChained = 16;      // of them, the best moved chains refined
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
  sharp_.resize(static_cast<size_t>(w) * h);
  const double sharp = std::max(kSharp, map.resolution());
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const double d = field.At(i, j);
      blurred_[static_cast<size_t>(j) * w + i] =
          static_cast<float>(std::exp(-d * d / (2 * kBlur * kBlur)));
      sharp_[static_cast<size_t>(j) * w + i] =
          static_cast<float>(std::exp(-d * d / (2 * sharp * sharp)));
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

double AliasSearch::Soft(const std::vector<core::Vec2>& points, const core::Pose2& pose,
                         const std::vector<float>& table) const {
  // Interpolated between cell centres: a refinement below the cell size needs a score that
  // changes below it (with one value per cell, a twin's climb stopped anywhere on a plateau,
  // up to a cell off, and lost echoes that the estimate kept).
  const double inv = 1.0 / map_.resolution();
  const double c = std::cos(pose.theta) * inv, s = std::sin(pose.theta) * inv;
  const double px = (pose.x - map_.origin().x) * inv - 0.5;
  const double py = (pose.y - map_.origin().y) * inv - 0.5;
  const int w = map_.width(), h = map_.height();
  auto at = [&](int i, int j) {
    return i < 0 || j < 0 || i >= w || j >= h ? 0.0f : table[static_cast<size_t>(j) * w + i];
  };
  double sum = 0;
  for (const core::Vec2& p : points) {
    const double gx = px + c * p.x - s * p.y, gy = py + s * p.x + c * p.y;
    if (gx < -1 || gy < -1 || gx >= w || gy >= h) continue;
    const int i = static_cast<int>(std::floor(gx)), j = static_cast<int>(std::floor(gy));
    const double fx = gx - i, fy = gy - j;
    sum += (1 - fy) * ((1 - fx) * at(i, j) + fx * at(i + 1, j)) +
           fy * ((1 - fx) * at(i, j + 1) + fx * at(i + 1, j + 1));
  }
  return sum;
}

double AliasSearch::SoftCells(const std::vector<core::Vec2>& points, double px, double py, double c,
                              double s, const std::vector<float>& table) const {
  const int w = map_.width(), h = map_.height();
  double sum = 0;
  for (const core::Vec2& p : points) {
    const double gx = px + c * p.x - s * p.y, gy = py + s * p.x + c * p.y;
    if (gx < 0 || gy < 0 || gx >= w || gy >= h) continue;
    sum += table[static_cast<size_t>(gy) * w + static_cast<size_t>(gx)];
  }
  return sum;
}

double AliasSearch::SoftChain(const std::deque<ChainScan>& chain, const core::Pose2& move,
                              const std::vector<float>& table) const {
  double sum = 0;
  for (const ChainScan& scan : chain) {
    sum += Soft(scan.sparse, core::Compose(move, scan.pose), table);
  }
  return sum;
}

bool AliasSearch::ChainScores(const std::deque<ChainScan>& chain, const core::Pose2& move,
                              std::vector<int8_t>* scores) const {
  scores->clear();
  bool first = true;
  core::Pose2 previous_pose;
  for (const ChainScan& scan : chain) {
    const core::Pose2 pose = core::Compose(move, scan.pose);
    // A robot does not drive through walls: such a place cannot be where it was.
    if (first ? grid::OccupiedAt(map_, pose.position())
              : grid::SegmentTouchesOccupied(map_, previous_pose.position(), pose.position())) {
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
          if (grid::SegmentTouchesOccupied(
                  map_, pose.position(),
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
core::Pose2 AliasSearch::Climb(core::Pose2 pose, double step_xy, double step_theta, double min_xy,
                               double min_theta, Score score) const {
  double best = score(pose);
  for (int iteration = 0; iteration < 300 && (step_xy > min_xy || step_theta > min_theta);
       ++iteration) {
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

AliasResult AliasSearch::Search(const std::deque<ChainScan>& chain,
                                const std::vector<core::Pose2>& known) const {
  AliasResult result;
  if (chain.empty()) return result;
  const core::Pose2 estimate = chain.back().pose;
  const core::Pose2 to_origin = core::Inverse(estimate);
  // The estimate gets the same rigid refinement as every candidate.
  auto chain_score = [&](const core::Pose2& q) {
    return SoftChain(chain, core::Compose(q, to_origin), blurred_);
  };
  // The last refinement against the sharp field, to a few millimetres: an alias that is only
  // roughly aligned would lose echoes that a perfectly aligned one keeps, and a twin in a
  // symmetric building would be ruled out by that loss alone.
  auto sharp_score = [&](const core::Pose2& q) {
    return SoftChain(chain, core::Compose(q, to_origin), sharp_);
  };
  auto settle = [&](const core::Pose2& q) {
    return Climb(Climb(q, 0.05, 0.02, 0.01, 0.004, chain_score), 0.02, 0.005, 0.002, 0.0005,
                 sharp_score);
  };
  const core::Pose2 settled = settle(estimate);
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
  // The coarse score takes the last few scans together, in the robot's frame now: one scan of a
  // corner of a room fits in every room, a short stretch of path less often.
  std::vector<core::Vec2> coarse;
  for (size_t k = chain.size() > kCoarseScans ? chain.size() - kCoarseScans : 0; k < chain.size();
       ++k) {
    const core::Pose2 rel = core::Compose(to_origin, chain[k].pose);
    const double c = std::cos(rel.theta), s = std::sin(rel.theta);
    for (const core::Vec2& p : Subsample(chain[k].echoes, kCoarseEchoes)) {
      coarse.push_back({rel.x + c * p.x - s * p.y, rel.y + s * p.x + c * p.y});
    }
  }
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
      scored.push_back({SoftCells(coarse, px, py, cs[h], sn[h], blurred_), pose});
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
  const std::vector<core::Vec2> last_sparse = Subsample(last, kRefineEchoes);
  auto last_score = [&](const core::Pose2& q) { return Soft(last_sparse, q, blurred_); };
  std::vector<Scored> refined;
  for (const core::Pose2& c : candidates) {
    const core::Pose2 q = Climb(c, 0.1, 0.05, 0.01, 0.004, last_score);
    if (!Near(q, estimate)) refined.push_back({chain_score(q), q});
  }
  std::sort(refined.begin(), refined.end(),
            [](const Scored& a, const Scored& b) { return a.score > b.score; });
  if (refined.size() > kChained) refined.resize(kChained);
  // The places found before are examined again whatever the grid ranks them: a twin that the
  // grid's shortlist happens to miss this time must not count as ruled out.
  for (const core::Pose2& k : known) refined.push_back({0, k});
  for (const Scored& r : refined) {
    const core::Pose2 q = settle(r.pose);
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
  // The best alias polished on the per-echo scores themselves: along a corridor the fields are
  // nearly flat, a refinement may stop a few centimetres short of the twin's exact place, and
  // the echoes and beams that this costs at door jambs would rule out a true twin.
  if (result.alias) {
    const core::Pose2 centre = *result.alias;
    for (double dx : {-0.04, -0.02, 0.0, 0.02, 0.04}) {
      for (double dy : {-0.04, -0.02, 0.0, 0.02, 0.04}) {
        for (double dt : {-0.005, 0.0, 0.005}) {
          const core::Pose2 q{centre.x + dx, centre.y + dy,
                              core::NormalizeAngle(centre.theta + dt)};
          if (!ChainScores(chain, core::Compose(q, to_origin), &scores)) continue;
          const Evidence e = Compare(estimate_scores, scores);
          if (e.difference - 3 * std::sqrt(e.variance) <
              result.evidence - 3 * std::sqrt(result.variance)) {
            result.alias = q;
            result.alias_fit = Mean(scores);
            result.evidence = e.difference;
            result.variance = e.variance;
          }
        }
      }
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
