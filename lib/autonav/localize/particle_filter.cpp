// SPDX-License-Identifier: MIT
#include "autonav/localize/particle_filter.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "autonav/core/error.h"
#include "autonav/core/saturate.h"

namespace autonav::localize {
namespace {

// The largest injection probability: even a belief that explains nothing keeps some draws.
constexpr double kMaxInjection = 0.95;

// A cluster holding at least this share of the weight is a hypothesis: resampling keeps its
// share and at least kMinHypothesisDraws particles for it (see DrawMoved).
constexpr double kHypothesisWeight = 1e-3;
constexpr size_t kMinHypothesisDraws = 20;

// The factor on the weight of a particle whose motion since the last update crossed an
// occupied cell: a robot does not drive through walls, so that hypothesis is all but ruled out
// (not zero: the map may show a wall where an open door now is).
constexpr double kCrossingPenalty = 1e-3;

// log(exp(a) + exp(b)) without overflow.
double LogAdd(double a, double b) {
  const double m = std::max(a, b);
  return m + std::log(std::exp(a - m) + std::exp(b - m));
}

}  // namespace

FreeSpace::FreeSpace(const grid::Map& map, double clearance) : map_(map) {
  const int w = map.width(), h = map.height();
  const int k = core::RoundToInt(clearance / map.resolution());
  // Prefix sums of the cells that are not free; a square is all free when its sum is 0.
  std::vector<int32_t> sum(static_cast<size_t>(w + 1) * (h + 1), 0);
  auto at = [&](int i, int j) -> int32_t& { return sum[static_cast<size_t>(j) * (w + 1) + i]; };
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      at(i + 1, j + 1) =
          at(i, j + 1) + at(i + 1, j) - at(i, j) + (map.at(i, j) != grid::Cell::kFree);
    }
  }
  std::vector<uint32_t> all;
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      if (map.at(i, j) != grid::Cell::kFree) continue;
      const uint32_t cell = static_cast<uint32_t>(static_cast<size_t>(j) * w + i);
      all.push_back(cell);
      const int i0 = i - k, j0 = j - k, i1 = i + k + 1, j1 = j + k + 1;
      if (i0 < 0 || j0 < 0 || i1 > w || j1 > h) continue;
      if (at(i1, j1) - at(i0, j1) - at(i1, j0) + at(i0, j0) == 0) cells_.push_back(cell);
    }
  }
  if (cells_.empty()) cells_.swap(all);
}

core::Pose2 FreeSpace::Sample(sim::Random& rng) const {
  const size_t k = std::min(cells_.size() - 1, static_cast<size_t>(rng.Uniform() * cells_.size()));
  const int i = static_cast<int>(cells_[k] % map_.width());
  const int j = static_cast<int>(cells_[k] / map_.width());
  const core::Rect r = map_.CellRect(i, j);
  const double x = rng.Uniform(r.xmin, r.xmax), y = rng.Uniform(r.ymin, r.ymax);
  return {x, y, rng.Uniform(-std::numbers::pi, std::numbers::pi)};
}

ParticleFilter::ParticleFilter(const FilterOptions& filter, const MotionOptions& motion,
                               const grid::Map& map, uint64_t seed)
    : options_(filter),
      motion_(motion),
      map_(map),
      free_(map, filter.free_clearance),
      bins_(filter.bin_xy, filter.bin_theta),
      cluster_bins_(0.5, 10 * std::numbers::pi / 180),
      rng_(seed) {}

void ParticleFilter::InitGaussian(const core::Pose2& mean, double sx, double sy, double stheta) {
  // KLD-sampling as at a resampling: draw until the sample holds the bound for its bins.
  const auto lo = static_cast<size_t>(options_.min_particles);
  const auto hi = static_cast<size_t>(options_.max_particles);
  size_t n = lo;
  particles_.clear();
  while (true) {
    while (particles_.size() < n) {
      const double x = mean.x + rng_.Normal(sx), y = mean.y + rng_.Normal(sy);
      particles_.push_back({{x, y, core::NormalizeAngle(mean.theta + rng_.Normal(stheta))}, 0});
    }
    const long long bound = KldBound(bins_.CountBins(particles_), options_.kld_err, options_.kld_z);
    const size_t need = std::clamp(static_cast<size_t>(std::max(bound, 0LL)), lo, hi);
    if (need <= n) break;
    n = need;
  }
  for (Particle& p : particles_) p.weight = 1.0 / n;
  injected_.assign(n, 0);
  averages_set_ = false;
  resample_pending_ = false;
}

void ParticleFilter::InitGlobal() {
  if (free_.empty()) throw core::UsageError("--global: the map has no free cell");
  const size_t n = static_cast<size_t>(options_.max_particles);
  particles_.assign(n, {});
  for (Particle& p : particles_) p = {free_.Sample(rng_), 1.0 / n};
  injected_.assign(n, 1);  // no particle carries a belief yet
  averages_set_ = false;
  resample_pending_ = false;
}

long long ParticleFilter::Predict(const core::Pose2& delta) {
  const MotionStep step = motion_.Decompose(delta);
  if (resample_pending_) return Resample(step);
  for (Particle& p : particles_) {
    const core::Pose2 from = p.pose;
    p.pose = MotionModel::Sample(from, step, rng_);
    if (grid::SegmentTouchesOccupied(map_, from.position(), p.pose.position()))
      p.weight *= kCrossingPenalty;
  }
  Normalize(&particles_);
  return -1;
}

void ParticleFilter::Normalize(std::vector<Particle>* particles) {
  double total = 0;
  for (const Particle& p : *particles) total += p.weight;
  if (total <= 0) return;
  for (Particle& p : *particles) p.weight /= total;
}

CorrectionInfo ParticleFilter::Correct(const SensorModel& model, const ScanBeams& beams) {
  CorrectionInfo info;
  info.beams = model.ScoredBeams(beams);
  if (info.beams == 0 || particles_.empty()) {
    info.ess = EffectiveSampleSize();
    return info;
  }
  model.LogLikelihood(beams, particles_, &log_likelihood_);
  info.mean_beam_likelihood = MeanBeamLikelihood(info.beams);
  UpdateAverages(info.mean_beam_likelihood);
  info.beta = Temper();
  Reweight(info.beta);
  info.ess = EffectiveSampleSize();
  // Resample when the weights degenerated; also when the sample is larger than KLD-sampling
  // needs for the bins it spans: otherwise a well-spread cloud whose weights stay even (a
  // converged global localization) would never shrink. And when the recovery asks for random
  // particles, which only a resampling adds: after a kidnapping every particle may be equally
  // wrong, the weights stay even and the effective sample size high.
  const size_t n = particles_.size();
  const auto bound = static_cast<size_t>(
      std::max(KldBound(bins_.CountBins(particles_), options_.kld_err, options_.kld_z),
               static_cast<long long>(options_.min_particles)));
  resample_pending_ =
      info.ess < options_.resample_threshold * n || n > bound || InjectionProbability() > 0;
  return info;
}

double ParticleFilter::MeanBeamLikelihood(int beams) const {
  // Over the particles that carry the belief, not last resampling's random ones (they would keep
  // the average low and the injection going after a recovery), weighted by their prior weight.
  const bool all_injected =
      std::all_of(injected_.begin(), injected_.end(), [](uint8_t v) { return v; });
  double prior = 0, sum = 0;
  for (size_t k = 0; k < particles_.size(); ++k) {
    if (!all_injected && injected_[k]) continue;
    prior += particles_[k].weight;
    sum += particles_[k].weight * std::exp(log_likelihood_[k] / beams);
  }
  return prior > 0 ? sum / prior : 0.0;
}

void ParticleFilter::UpdateAverages(double mean_beam_likelihood) {
  // Running averages that start from no history: the sums S += alpha (w - S) from S = 0, read
  // as S / (1 - (1 - alpha)^t) (bias-corrected, so early on they are plain means of all
  // corrections, not stuck at the first one's value as amcl's are). Kept as logarithms.
  const double as = options_.alpha_slow, af = options_.alpha_fast;
  if (as <= 0 || af <= 0) return;  // recovery off
  const double log_w = std::log(std::max(mean_beam_likelihood, 1e-300));
  if (!averages_set_) {
    log_w_slow_ = std::log(as) + log_w;
    log_w_fast_ = std::log(af) + log_w;
    corrections_ = 1;
    averages_set_ = true;
    return;
  }
  log_w_slow_ = LogAdd(std::log1p(-as) + log_w_slow_, std::log(as) + log_w);
  log_w_fast_ = LogAdd(std::log1p(-af) + log_w_fast_, std::log(af) + log_w);
  ++corrections_;
}

void ParticleFilter::Reweight(double beta) {
  double log_max = -INFINITY;
  for (size_t k = 0; k < particles_.size(); ++k) {
    log_likelihood_[k] = std::log(particles_[k].weight) + beta * log_likelihood_[k];
    log_max = std::max(log_max, log_likelihood_[k]);
  }
  for (size_t k = 0; k < particles_.size(); ++k) {
    particles_[k].weight = std::exp(log_likelihood_[k] - log_max);
  }
  Normalize(&particles_);
}

void ParticleFilter::AddHypothesis(const core::Pose2& pose, double sxy, double stheta, size_t count,
                                   double share) {
  if (count == 0 || share <= 0 || share >= 1) return;
  for (Particle& p : particles_) p.weight *= 1 - share;
  for (size_t k = 0; k < count; ++k) {
    const core::Pose2 q{pose.x + rng_.Normal(sxy), pose.y + rng_.Normal(sxy),
                        core::NormalizeAngle(pose.theta + rng_.Normal(stheta))};
    particles_.push_back({q, share / static_cast<double>(count)});
  }
  injected_.resize(particles_.size(), 0);
  Normalize(&particles_);
}

double ParticleFilter::TemperedEss(double beta) const {
  double log_max = -INFINITY;
  for (size_t k = 0; k < particles_.size(); ++k) {
    log_max = std::max(log_max, std::log(particles_[k].weight) + beta * log_likelihood_[k]);
  }
  double sum = 0, sum2 = 0;
  for (size_t k = 0; k < particles_.size(); ++k) {
    const double w = std::exp(std::log(particles_[k].weight) + beta * log_likelihood_[k] - log_max);
    sum += w;
    sum2 += w * w;
  }
  return sum * sum / sum2;
}

double ParticleFilter::Temper() const {
  if (options_.min_ess <= 0) return 1.0;
  const double target = options_.min_ess * EffectiveSampleSize();
  if (TemperedEss(1.0) >= target) return 1.0;
  // The effective sample size falls as beta grows: bisect for the largest beta that keeps it.
  double lo = 0, hi = 1;
  for (int k = 0; k < 30; ++k) {
    const double mid = 0.5 * (lo + hi);
    (TemperedEss(mid) >= target ? lo : hi) = mid;
  }
  return lo;
}

double ParticleFilter::EffectiveSampleSize() const {
  double sum2 = 0;
  for (const Particle& p : particles_) sum2 += p.weight * p.weight;
  return sum2 > 0 ? 1.0 / sum2 : 0.0;
}

double ParticleFilter::InjectionProbability() const {
  const double as = options_.alpha_slow, af = options_.alpha_fast;
  if (as <= 0 || af <= 0 || !averages_set_) return 0;
  // log(1 - (1 - alpha)^t), the bias correction of an average after t corrections.
  auto log_norm = [&](double alpha) {
    return std::log(-std::expm1(corrections_ * std::log1p(-alpha)));
  };
  const double log_ratio = (log_w_fast_ - log_norm(af)) - (log_w_slow_ - log_norm(as));
  return std::max(0.0, 1.0 - std::exp(log_ratio) / options_.recovery_ratio);
}

void ParticleFilter::DrawFrom(const std::vector<size_t>& members, size_t n, double mass,
                              const MotionStep& step) {
  double total = 0;
  for (size_t k : members) total += particles_[k].weight;
  const double share = total / n;
  const double r = rng_.Uniform() * share;
  size_t i = 0;
  double c = particles_[members[0]].weight;
  for (size_t m = 0; m < n; ++m) {
    const double u = r + m * share;
    while (u > c && i + 1 < members.size()) c += particles_[members[++i]].weight;
    const core::Pose2& from = particles_[members[i]].pose;
    const core::Pose2 to = MotionModel::Sample(from, step, rng_);
    const double penalty =
        grid::SegmentTouchesOccupied(map_, from.position(), to.position()) ? kCrossingPenalty : 1.0;
    drawn_.push_back({to, penalty * mass / n});
  }
}

void ParticleFilter::DrawMoved(size_t n, const MotionStep& step) {
  // Low-variance draws within each hypothesis, as many as its share of n (at least
  // kMinHypothesisDraws), each drawn particle carrying an equal part of the hypothesis' weight.
  // Plain resampling lets the shares of hypotheses that fit equally well (look-alike rooms)
  // drift at random until one of them is gone, and the filter then converges to it without any
  // evidence; here only the likelihood moves weight between them. The clusters below
  // kHypothesisWeight are drawn from together, in proportion to their weight.
  drawn_.clear();
  std::vector<size_t> rest;
  double rest_mass = 0;
  for (int c = 0; c < clusters_.count(); ++c) {
    const double w = clusters_.weight[c];
    if (w < kHypothesisWeight) {
      rest.insert(rest.end(), members_[c].begin(), members_[c].end());
      rest_mass += w;
      continue;
    }
    const size_t draws =
        std::max(kMinHypothesisDraws, static_cast<size_t>(std::lround(w * static_cast<double>(n))));
    DrawFrom(members_[c], draws, w, step);
  }
  const auto rest_draws = static_cast<size_t>(rest_mass * static_cast<double>(n) + rng_.Uniform());
  if (!rest.empty() && rest_draws > 0) DrawFrom(rest, rest_draws, rest_mass, step);
  Normalize(&drawn_);
}

long long ParticleFilter::Resample(const MotionStep& step) {
  resample_pending_ = false;
  // KLD-sampling: grow the sample until it holds the bound for the bins it fills.
  const auto lo = static_cast<size_t>(options_.min_particles);
  const auto hi = static_cast<size_t>(options_.max_particles);
  clusters_ = ClusterParticles(particles_, cluster_bins_);
  members_.assign(clusters_.count(), {});
  for (size_t k = 0; k < particles_.size(); ++k) members_[clusters_.of[k]].push_back(k);
  size_t n = lo;
  while (true) {
    DrawMoved(n, step);
    const long long bound = KldBound(bins_.CountBins(drawn_), options_.kld_err, options_.kld_z);
    const size_t need = std::clamp(static_cast<size_t>(std::max(bound, 0LL)), lo, hi);
    if (need <= n) break;
    n = need;
  }
  const long long injected = AddRandomParticles(hi);
  particles_.swap(drawn_);
  return injected;
}

long long ParticleFilter::AddRandomParticles(size_t most) {
  // Random particles come on top of the belief's sample, so that a strong recovery does not
  // thin the belief: p times `most` of them (at most `most` particles in all). At p -> 1 the
  // belief explains nothing and this is a global localization's start; below, a share p of
  // one. The count must cover the free space, not follow the belief's: a random particle helps
  // only if it lands in the basin of the true pose, and n p / (1 - p) of them (a few hundred
  // for a tracking belief, amcl's rule) fill about 1% of the 0.5 m x 0.5 m x 10 degree cells of
  // a 500 m^2 building per update, so recovery there took up to hundreds of scans or failed
  // (docs/localize.md).
  const double p_random = std::min(InjectionProbability(), kMaxInjection);
  const size_t n = drawn_.size();
  injected_.assign(n, 0);
  if (p_random <= 0 || free_.empty()) return 0;
  const auto wanted = static_cast<size_t>(std::lround(p_random * most));
  const size_t extra = std::min(wanted, most > n ? most - n : 0);
  if (extra == 0) return 0;
  // The prior that the robot was kidnapped is only kidnap_prior: importance weights put that
  // share, not p, on the random particles, so one must explain the scans far better than the
  // belief does before it takes over (in a building of look-alike corridors it otherwise often
  // would).
  const double eps = options_.kidnap_prior;
  const double q = static_cast<double>(extra) / (n + extra);  // the mixture's actual share
  const double weight = (eps / q) * (1 - q) / (1 - eps) / n;
  for (size_t k = 0; k < extra; ++k) drawn_.push_back({free_.Sample(rng_), weight});
  injected_.resize(drawn_.size(), 1);
  Normalize(&drawn_);
  return static_cast<long long>(extra);
}

}  // namespace autonav::localize
