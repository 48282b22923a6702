// SPDX-License-Identifier: MIT
#include "autonav/localize/localize_options.h"

#include <cmath>

#include "autonav/core/error.h"
#include "autonav/core/format.h"

namespace autonav::localize {
namespace {

void Require(bool ok, const std::string& flag, const std::string& what) {
  if (!ok) throw core::UsageError(flag + ": " + what);
}

}  // namespace

void LocalizeOptions::Validate() const {
  const MotionOptions& m = motion;
  Require(m.alpha1 >= 0 && m.alpha2 >= 0 && m.alpha3 >= 0 && m.alpha4 >= 0, "--alpha",
          "the noise parameters must be >= 0");
  const SensorOptions& s = sensor;
  Require(s.model == "likelihood-field" || s.model == "beam", "--laser-model",
          "unknown model '" + s.model + "' (valid: likelihood-field, beam)");
  Require(s.beams >= 1, "--beams", "must be >= 1");
  Require(s.z_hit >= 0 && s.z_short >= 0 && s.z_max >= 0 && s.z_rand >= 0, "--z-hit",
          "the mixture weights must be >= 0");
  Require(s.z_hit + s.z_rand > 0, "--z-hit", "z_hit and z_rand must not both be 0");
  Require(s.sigma_hit >= 0, "--sigma-hit", "must be >= 0 (0: from the map and --range-noise)");
  Require(s.range_noise >= 0, "--range-noise", "must be >= 0");
  Require(s.lambda_short > 0, "--lambda-short", "must be > 0");
  Require(s.max_dist > 0, "--max-dist", "must be > 0");
  Require(s.range_min >= 0 && s.range_max >= 0, "--range-max", "must be >= 0");
  const FilterOptions& f = filter;
  Require(f.min_particles >= 1, "--min-particles", "must be >= 1");
  Require(f.max_particles >= f.min_particles, "--max-particles", "must be >= --min-particles");
  Require(f.kld_err > 0 && f.kld_err < 1, "--kld-err", "must lie in (0, 1)");
  Require(f.kld_z > 0, "--kld-z", "must be > 0");
  Require(f.bin_xy > 0 && f.bin_theta > 0, "--bin", "bin sizes must be > 0");
  Require(f.update_min_d >= 0 && f.update_min_a >= 0, "--update-min-d", "must be >= 0");
  Require(f.resample_threshold >= 0 && f.resample_threshold <= 1, "--resample-threshold",
          "must lie in [0, 1]");
  Require(f.alpha_slow >= 0 && f.alpha_fast >= 0 && f.alpha_slow <= 1 && f.alpha_fast <= 1,
          "--alpha-slow", "the recovery rates must lie in [0, 1]");
  Require(f.alpha_slow == 0 || f.alpha_fast > f.alpha_slow, "--alpha-fast",
          "must be greater than --alpha-slow (or set --alpha-slow 0 to disable recovery)");
  Require(f.recovery_ratio > 0 && f.recovery_ratio <= 1, "--recovery-ratio", "must lie in (0, 1]");
  Require(f.kidnap_prior > 0 && f.kidnap_prior < 1, "--kidnap-prior", "must lie in (0, 1)");
  Require(f.min_ess >= 0 && f.min_ess <= 1, "--min-ess", "must lie in [0, 1]");
  Require(f.free_clearance >= 0, "--free-clearance", "must be >= 0");
  const VerdictOptions& v = verdict;
  Require(v.converged_weight > 0.5 && v.converged_weight <= 1, "--converged-weight",
          "must lie in (0.5, 1]");
  Require(v.converged_updates >= 1, "--converged-updates", "must be >= 1");
  Require(v.converged_std > 0, "--converged-std", "must be > 0");
  Require(v.converged_fit >= 0 && v.converged_fit <= 1, "--converged-fit", "must lie in [0, 1]");
  Require(v.lost_fit >= 0 && v.lost_fit <= v.converged_fit, "--lost-fit",
          "must lie in [0, --converged-fit]");
  Require(v.fit_distance >= 0, "--fit-distance", "must be >= 0 (0: from the map)");
  Require(start.global != start.initial.has_value(), "--initial",
          "give exactly one of --initial X,Y,THETA[,SX,SY,ST] and --global");
  Require(start.sx >= 0 && start.sy >= 0 && start.stheta >= 0, "--initial",
          "the standard deviations must be >= 0");
  Require(start.skip >= 0, "--skip", "must be >= 0");
}

double SensorOptions::HitSigma(double resolution) const {
  return sigma_hit > 0 ? sigma_hit : std::hypot(range_noise, resolution);
}

namespace {
void RegisterFilterFlags(CLI::App* app, FilterOptions* filter, std::string* alpha);
void RegisterSensorFlags(CLI::App* app, SensorOptions* sensor);
void RegisterVerdictFlags(CLI::App* app, VerdictOptions* verdict);
}  // namespace

void LocalizeFlags::Register(CLI::App* app, LocalizeOptions* o) {
  options_ = o;
  // A flag given twice takes its last value, so scripts can override a preset.
  app->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app->add_option("--initial", initial_,
                  "Start pose X,Y,THETA (m, rad), optionally with standard deviations SX,SY,ST "
                  "(default 0.5,0.5,0.2618)");
  app->add_flag("--global", o->start.global,
                "Global localization: start from particles spread over all free space");
  app->add_option("--skip", o->start.skip, "Pass over the first N scans of the log")
      ->capture_default_str();
  app->add_option("--seed", o->seed, "Random seed")->capture_default_str();
  RegisterFilterFlags(app, &o->filter, &alpha_);
  RegisterSensorFlags(app, &o->sensor);
  RegisterVerdictFlags(app, &o->verdict);
}

namespace {

void RegisterVerdictFlags(CLI::App* app, VerdictOptions* verdict) {
  VerdictOptions& v = *verdict;
  app->add_option("--converged-weight", v.converged_weight,
                  "Converged: the best hypothesis holds this share of the weight")
      ->capture_default_str();
  app->add_option("--converged-updates", v.converged_updates,
                  "Converged: for this many filter updates in a row")
      ->capture_default_str();
  app->add_option("--converged-std", v.converged_std,
                  "Converged: with a position standard deviation of at most this, m")
      ->capture_default_str();
  app->add_option("--converged-fit", v.converged_fit,
                  "Converged: and this share of the echoes ends near a wall at its pose")
      ->capture_default_str();
  app->add_option("--lost-fit", v.lost_fit,
                  "Lost: fewer than this share of the echoes ends near a wall at the best pose")
      ->capture_default_str();
  app->add_option("--fit-distance", v.fit_distance,
                  "An echo within this of an occupied cell fits, m (0: max(0.1, 1.5 cells))")
      ->capture_default_str();
}

void RegisterFilterFlags(CLI::App* app, FilterOptions* filter, std::string* alpha) {
  FilterOptions& f = *filter;
  app->add_option("--min-particles", f.min_particles, "KLD-sampling: fewest particles")
      ->capture_default_str();
  app->add_option("--max-particles", f.max_particles,
                  "KLD-sampling: most particles (and the count of a --global start)")
      ->capture_default_str();
  app->add_option("--kld-err", f.kld_err, "KLD-sampling: bound on the belief's error")
      ->capture_default_str();
  app->add_option("--kld-z", f.kld_z, "KLD-sampling: standard normal quantile of 1 - delta")
      ->capture_default_str();
  app->add_option("--bin-xy", f.bin_xy, "KLD-sampling bin size, m")->capture_default_str();
  app->add_option("--bin-theta", f.bin_theta, "KLD-sampling bin size, rad")->capture_default_str();
  app->add_option("--update-min-d", f.update_min_d, "Update after this translation, m")
      ->capture_default_str();
  app->add_option("--update-min-a", f.update_min_a, "Update after this rotation, rad")
      ->capture_default_str();
  app->add_option("--resample-threshold", f.resample_threshold,
                  "Resample when the effective sample size is below this share of N")
      ->capture_default_str();
  app->add_option("--alpha-slow", f.alpha_slow, "Recovery: slow average rate (0: no recovery)")
      ->capture_default_str();
  app->add_option("--alpha-fast", f.alpha_fast, "Recovery: fast average rate")
      ->capture_default_str();
  app->add_option("--recovery-ratio", f.recovery_ratio,
                  "Recovery: random particles once w_fast falls below this times w_slow")
      ->capture_default_str();
  app->add_option("--kidnap-prior", f.kidnap_prior,
                  "Recovery: prior probability of a kidnapping, the random particles' weight")
      ->capture_default_str();
  app->add_option("--min-ess", f.min_ess,
                  "Temper a scan's likelihood so that the effective sample size keeps this share "
                  "(0: off)")
      ->capture_default_str();
  app->add_option("--free-clearance", f.free_clearance,
                  "Random particles only where this much free space surrounds them, m")
      ->capture_default_str();
  app->add_option("--alpha", *alpha, "Odometry noise A1,A2,A3,A4 (variances, amcl's odom_alpha)")
      ->capture_default_str();
}

void RegisterSensorFlags(CLI::App* app, SensorOptions* sensor) {
  SensorOptions& s = *sensor;
  app->add_option("--laser-model", s.model, "likelihood-field or beam")->capture_default_str();
  app->add_option("--beams", s.beams, "Beams used per scan (evenly spaced)")->capture_default_str();
  app->add_option("--z-hit", s.z_hit, "Weight of the hit component")->capture_default_str();
  app->add_option("--z-short", s.z_short, "Weight of the short component (beam model)")
      ->capture_default_str();
  app->add_option("--z-max", s.z_max, "Weight of the max-range component (beam model)")
      ->capture_default_str();
  app->add_option("--z-rand", s.z_rand, "Weight of the random component")->capture_default_str();
  app->add_option("--sigma-hit", s.sigma_hit,
                  "Hit standard deviation, m (0: sqrt(range-noise^2 + map resolution^2))")
      ->capture_default_str();
  app->add_option("--range-noise", s.range_noise,
                  "Range standard deviation of the laser, m (for --sigma-hit 0)")
      ->capture_default_str();
  app->add_option("--lambda-short", s.lambda_short, "Short-reading rate, 1/m (beam model)")
      ->capture_default_str();
  app->add_option("--max-dist", s.max_dist, "Likelihood field: distance cap, m")
      ->capture_default_str();
  app->add_option("--range-min", s.range_min, "Readings at or below this are ignored, m")
      ->capture_default_str();
  app->add_option("--range-max", s.range_max,
                  "Readings at or beyond this mean no echo, m (0: the log's maximum range)")
      ->capture_default_str();
}

}  // namespace

void LocalizeFlags::Finish() {
  LocalizeOptions& o = *options_;
  double a[4];
  if (!core::ParseNumberList(alpha_, 4, a)) {
    throw core::UsageError("--alpha: expected A1,A2,A3,A4, got '" + alpha_ + "'");
  }
  o.motion = {a[0], a[1], a[2], a[3]};
  if (!initial_.empty()) {
    double v[6];
    if (core::ParseNumberList(initial_, 6, v)) {
      o.start.sx = v[3];
      o.start.sy = v[4];
      o.start.stheta = v[5];
    } else if (!core::ParseNumberList(initial_, 3, v)) {
      throw core::UsageError("--initial: expected X,Y,THETA or X,Y,THETA,SX,SY,ST, got '" +
                             initial_ + "'");
    }
    o.start.initial = core::Pose2{v[0], v[1], core::NormalizeAngle(v[2])};
  }
  o.Validate();
}

}  // namespace autonav::localize
