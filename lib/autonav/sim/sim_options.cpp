// SPDX-License-Identifier: MIT
#include "autonav/sim/sim_options.h"

#include "autonav/app/checks.h"
#include "autonav/core/error.h"
#include "autonav/core/format.h"
#include "autonav/io/param_file.h"
#include "autonav/sim/explore_policy.h"

namespace autonav::sim {
namespace {

using core::FormatFixed;

using app::Above;
using app::AtLeast;
using app::Within;

std::string Join(std::initializer_list<double> values) {
  std::string text;
  for (double v : values) text += (text.empty() ? "" : ",") + FormatFixed(v, 9);
  return text;
}

void ParseList(const std::string& text, const std::string& option, const std::string& form,
               int count, double* out) {
  if (!core::ParseNumberList(text, count, out)) {
    throw core::UsageError(option + ": expected " + form + ", got '" + text + "'");
  }
}

void AddScanNoiseFlags(CLI::App* app, LidarOptions* l) {
  app->add_option("--range-noise", l->range_noise, "Range noise standard deviation, m")
      ->capture_default_str()
      ->check(AtLeast(0));
  app->add_option("--dropout", l->dropout, "Probability a beam reads 0")
      ->capture_default_str()
      ->check(Within(0, 1));
  app->add_option("--max-range-prob", l->max_range_prob, "Probability a beam misses its echo")
      ->capture_default_str()
      ->check(Within(0, 1));
}

}  // namespace

core::Pose2 ParsePose(const std::string& text, const std::string& option) {
  double v[3] = {0, 0, 0};
  if (!core::ParseNumberList(text, 3, v) && !core::ParseNumberList(text, 2, v)) {
    throw core::UsageError(option + ": expected X,Y,THETA (metres, radians), got '" + text + "'");
  }
  return {v[0], v[1], v[2]};
}

void SimFlags::Register(CLI::App* app, SimOptions* o) {
  sim_ = o;
  RobotOptions& r = o->robot;
  LidarOptions& l = o->lidar;
  app->add_option("--radius", r.radius, "Robot radius, m")->capture_default_str()->check(Above(0));
  app->add_option("--max-speed", r.max_speed, "Speed limit, m/s")
      ->capture_default_str()
      ->check(Above(0));
  app->add_option("--max-turn", r.max_turn, "Turn rate limit, rad/s")
      ->capture_default_str()
      ->check(Above(0));
  app->add_option("--max-accel", r.max_accel, "Acceleration limit, m/s^2")
      ->capture_default_str()
      ->check(Above(0));
  app->add_option("--max-turn-accel", r.max_turn_accel, "Turn acceleration limit, rad/s^2")
      ->capture_default_str()
      ->check(Above(0));
  app->add_option("--beams", l.beams, "Lidar beams")
      ->capture_default_str()
      ->check(Within(1, 100000));
  app->add_option("--fov", l.fov, "Lidar field of view, degrees")
      ->capture_default_str()
      ->check(Above(0) & Within(0, 360));
  app->add_option("--max-range", l.max_range, "Lidar range, m")
      ->capture_default_str()
      ->check(Above(0));
  app->add_option("--rate", l.rate, "Scans per second")->capture_default_str()->check(Above(0));
  app->add_option("--laser-offset", laser_offset_, "Laser pose on the robot X,Y,THETA (m, rad)")
      ->capture_default_str();
  AddScanNoiseFlags(app, &l);
  app->add_option("--odom-rate", o->odom_rate, "ODOM messages per second")
      ->capture_default_str()
      ->check(Above(0));
  app->add_option("--dt", o->dt, "Seconds per simulation step")
      ->capture_default_str()
      ->check(Above(0) & Within(0, 0.1));
  RegisterOdometry(app, &o->odometry, &o->seed, &o->odom_from_zero);
}

void SimFlags::RegisterScanNoise(CLI::App* app, LidarOptions* lidar) {
  scan_noise_ = lidar;
  AddScanNoiseFlags(app, lidar);
}

void SimFlags::RegisterOdometry(CLI::App* app, OdometryNoise* n, uint64_t* seed, bool* from_zero) {
  noise_ = n;
  seed_ = seed;
  from_zero_ = from_zero;
  odom_alpha_ = Join({n->alpha1, n->alpha2, n->alpha3, n->alpha4});
  odom_scale_ = Join({n->trans_scale, n->rot_scale});
  odom_step_ = Join({n->step_trans, n->step_rot});
  app->add_option("--seed", *seed, "Random seed")->capture_default_str();
  app->add_option("--odom-alpha", odom_alpha_,
                  "Odometry noise A1,A2,A3,A4 (Probabilistic Robotics Table 5.6, variances)")
      ->capture_default_str();
  app->add_option("--odom-scale", odom_scale_, "Systematic odometry scale errors TRANS,ROT")
      ->capture_default_str();
  app->add_option("--odom-drift", n->drift, "Systematic heading drift, rad per m")
      ->capture_default_str();
  app->add_option("--odom-step", odom_step_, "Odometry noise substep bounds TRANS,ROT (m, rad)")
      ->capture_default_str();
  app->add_option("--odom-origin", odom_origin_,
                  "Odometry frame: start (the true start pose) or zero (0,0,0)")
      ->capture_default_str()
      ->check(CLI::IsMember({"start", "zero"}));
  app->add_flag("--no-noise", no_noise_, "No range, dropout or odometry error at all");
  app->add_option("--params", params_file_, "YAML file of flag values (flag: value)");
}

void SimFlags::Finish() {
  double v[4];
  ParseList(odom_alpha_, "--odom-alpha", "A1,A2,A3,A4", 4, v);
  noise_->alpha1 = v[0];
  noise_->alpha2 = v[1];
  noise_->alpha3 = v[2];
  noise_->alpha4 = v[3];
  ParseList(odom_scale_, "--odom-scale", "TRANS,ROT", 2, v);
  noise_->trans_scale = v[0];
  noise_->rot_scale = v[1];
  ParseList(odom_step_, "--odom-step", "TRANS,ROT", 2, v);
  noise_->step_trans = v[0];
  noise_->step_rot = v[1];
  *from_zero_ = odom_origin_ == "zero";
  if (sim_) {
    sim_->lidar.offset = ParsePose(laser_offset_, "--laser-offset");
    if (no_noise_) sim_->NoiseOff();
  } else if (no_noise_) {
    *noise_ = OdometryNoise{0, 0, 0, 0, 0, 0, 0, noise_->step_trans, noise_->step_rot};
    if (scan_noise_)
      scan_noise_->range_noise = scan_noise_->dropout = scan_noise_->max_range_prob = 0;
  }
  noise_->Validate();
}

std::string SimFlags::Describe() const {
  const OdometryNoise& n = *noise_;
  std::string text = "seed=" + std::to_string(*seed_);
  if (sim_) {
    const LidarOptions& l = sim_->lidar;
    text += " radius=" + FormatFixed(sim_->robot.radius) + " beams=" + std::to_string(l.beams) +
            " fov=" + FormatFixed(l.fov) + " max_range=" + FormatFixed(l.max_range) +
            " rate=" + FormatFixed(l.rate) + " range_noise=" + FormatFixed(l.range_noise) +
            " dropout=" + FormatFixed(l.dropout) +
            " max_range_prob=" + FormatFixed(l.max_range_prob) +
            " odom_rate=" + FormatFixed(sim_->odom_rate);
  }
  return text + " odom_alpha=" + Join({n.alpha1, n.alpha2, n.alpha3, n.alpha4}) +
         " odom_scale=" + Join({n.trans_scale, n.rot_scale}) +
         " odom_drift=" + FormatFixed(n.drift) + " odom_step=" + Join({n.step_trans, n.step_rot}) +
         " odom_origin=" + odom_origin_;
}

void RegisterExploreFlags(CLI::App* app, ExploreOptions* o, std::vector<std::string>* params) {
  app->add_option("--policy", o->policy, "Exploration policy:" + ExplorePolicyHelp())
      ->capture_default_str();
  app->add_option("--param", *params, "Policy parameter KEY=VALUE (repeatable)");
  app->add_option("--coverage", o->coverage, "Stop at this share of the reachable free space")
      ->capture_default_str();
  app->add_option("--duration", o->duration, "Simulated seconds at most")->capture_default_str();
  app->add_option("--belief-resolution", o->belief_resolution, "Belief map block size, m")
      ->capture_default_str();
}

void RegisterFollowFlags(CLI::App* app, FollowOptions* o) {
  PursuitOptions& p = o->pursuit;
  app->add_option("--lookahead", p.lookahead, "Pure pursuit lookahead, m")->capture_default_str();
  app->add_option("--tolerance", p.tolerance, "Goal tolerance, m")->capture_default_str();
  app->add_option("--corner", p.corner,
                  "Turns sharper than this (rad) are driven into and turned on the spot")
      ->capture_default_str()
      ->check(Above(0));
  app->add_option("--turn-in-place", p.turn_in_place,
                  "A heading error above this (rad) stops the robot to turn on the spot; small "
                  "values keep it on the plan's segments")
      ->capture_default_str()
      ->check(Above(0));
  app->add_option("--duration", o->duration, "Simulated seconds at most (0: from the plan)")
      ->capture_default_str();
  app->add_option("--stall-time", o->stall_time, "Seconds without progress that make a stall")
      ->capture_default_str();
  app->add_flag("--steer-by-odometry", o->steer_by_odometry,
                "Steer by the odometry pose instead of the true pose");
}

void ApplyParamFile(CLI::App* app, const std::string& path) {
  for (const io::ParamEntry& p : io::ReadParamFile(path)) {
    CLI::Option* opt = app->get_option_no_throw("--" + p.key);
    if (opt == nullptr || p.key == "params" || p.key == "help") {
      throw core::InputError(path, p.line,
                             "unknown parameter '" + p.key + "' (see --help for the flags)");
    }
    if (opt->count() > 0) continue;  // given on the command line
    try {
      opt->add_result(p.value);
      opt->run_callback();
    } catch (const CLI::Error& e) {
      throw core::InputError(path, p.line, e.what());
    }
    // The range Tool::Run gives the command line's values, after the option's own check.
    if (opt->get_type_name().rfind("FLOAT", 0) == 0)
      if (std::string error = app::CommonRangeError("--" + p.key, p.value); !error.empty())
        throw core::InputError(path, p.line, error);
  }
}

}  // namespace autonav::sim
