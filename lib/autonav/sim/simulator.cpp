// SPDX-License-Identifier: MIT
#include "autonav/sim/simulator.h"

#include <algorithm>
#include <cmath>

#include "autonav/core/error.h"
#include "autonav/core/format.h"

namespace autonav::sim {
namespace {

// Streams of the run's random numbers.
constexpr uint64_t kLidarStream = 1;
constexpr uint64_t kOdometryStream = 2;

// Whether the k-th event of a `rate` Hz series is due at time t (a step of length dt covers it).
bool Due(long long k, double rate, double t, double dt) {
  return t + 1e-6 * dt >= static_cast<double>(k) / rate;
}

double Limit(double target, double current, double max_abs, double max_change) {
  target = std::clamp(target, -max_abs, max_abs);
  return std::clamp(target, current - max_change, current + max_change);
}

}  // namespace

void SimOptions::Validate() const {
  robot.Validate();
  lidar.Validate();
  odometry.Validate();
  if (!(odom_rate > 0)) throw core::UsageError("--odom-rate must be positive");
  if (!(dt > 0 && dt <= 0.1)) throw core::UsageError("--dt must be in (0, 0.1] seconds");
  if (lidar.rate > 1 / dt || odom_rate > 1 / dt) {
    throw core::UsageError("--rate and --odom-rate must not exceed the step rate 1/--dt");
  }
}

void SimOptions::CheckSteps(double duration, const std::string& what) const {
  const double steps = duration / dt;
  if (steps > kMaxSteps)
    throw core::UsageError(what + " / --dt: " + core::FormatFixed(steps, 0) +
                           " simulation steps, more than the " + core::FormatFixed(kMaxSteps, 0) +
                           " a run may take; raise --dt or shorten the run");
}

void SimOptions::NoiseOff() {
  lidar.range_noise = lidar.dropout = lidar.max_range_prob = 0;
  odometry.alpha1 = odometry.alpha2 = odometry.alpha3 = odometry.alpha4 = 0;
  odometry.trans_scale = odometry.rot_scale = odometry.drift = 0;
}

Simulator::Simulator(const SimOptions& options, const World& world, const core::Pose2& start,
                     io::CarmenLogWriter* log, core::Trajectory* truth, ScanObserver* observer)
    : options_(options),
      world_(world),
      lidar_(options.lidar),
      log_(log),
      truth_log_(truth),
      observer_(observer),
      lidar_rng_(Random::StreamSeed(options.seed, kLidarStream)),
      odometry_rng_(Random::StreamSeed(options.seed, kOdometryStream)),
      truth_(start),
      odometry_(options.odometry, start, options.odom_from_zero ? core::Pose2{} : start,
                &odometry_rng_) {
  options_.Validate();
  scan_ = lidar_.EmptyScan();
  true_ranges_.assign(scan_.ranges.size(), 0.0);
}

void Simulator::Start() {
  if (log_) {
    const core::Pose2& o = options_.lidar.offset;
    log_->Param("robot_frontlaser_offset", core::FormatFixed(o.x));
    log_->Param("robot_frontlaser_side_offset", core::FormatFixed(o.y));
    log_->Param("robot_frontlaser_angular_offset", core::FormatFixed(o.theta));
    log_->Param("robot_front_laser_max", core::FormatFixed(options_.lidar.max_range));
    log_->Param("robot_width", core::FormatFixed(2 * options_.robot.radius));
  }
  last_odom_pose_ = odometry();
  WriteOdometry();
  TakeScan();
}

Simulator::Events Simulator::Step(double v, double w) {
  const RobotOptions& r = options_.robot;
  const double dt = options_.dt;
  v_ = Limit(v, v_, r.max_speed, r.max_accel * dt);
  w_ = Limit(w, w_, r.max_turn, r.max_turn_accel * dt);
  Events events;
  core::Pose2 next = Drive(truth_, v_, w_, dt);
  if (v_ != 0 && !world_.MoveClear(truth_.position(), next.position())) {
    // An emergency stop: the robot keeps only its turn, which a disc can always make.
    events.blocked = true;
    ++blocked_steps_;
    v_ = 0;
    next = {truth_.x, truth_.y, core::NormalizeAngle(truth_.theta + w_ * dt)};
  }
  distance_ += std::hypot(next.x - truth_.x, next.y - truth_.y);
  truth_ = next;
  ++steps_;
  odometry_.Update(truth_);
  const double t = time();
  if (Due(odometry_messages_, options_.odom_rate, t, dt)) WriteOdometry();
  if (Due(scans_, options_.lidar.rate, t, dt)) {
    TakeScan();
    events.scan = true;
  }
  return events;
}

void Simulator::WriteOdometry() {
  const double t = time();
  core::OdometryReading reading{t, odometry(), 0, 0, 0};
  if (t > last_odom_t_) {
    core::Pose2 d = core::Between(last_odom_pose_, reading.pose);
    reading.tv = d.x / (t - last_odom_t_);
    reading.rv = d.theta / (t - last_odom_t_);
  }
  last_odom_pose_ = reading.pose;
  last_odom_t_ = t;
  ++odometry_messages_;
  if (log_) log_->Odometry(reading);
}

void Simulator::TakeScan() {
  const core::Pose2 laser = lidar_.LaserPose(truth_);
  for (int k = 0; k < lidar_.beams(); ++k) {
    const Lidar::Echo echo = lidar_.SampleEcho(lidar_rng_);
    const bool returns = echo == Lidar::Echo::kReturn && observer_ != nullptr;
    int hi = -1, hj = -1;
    const double range = world_.caster().Cast(
        laser.position(), laser.theta + lidar_.BeamAngle(k), lidar_.max_range(),
        [&](int i, int j) {
          if (returns) observer_->Seen(i, j);
        },
        &hi, &hj);
    if (returns && hi >= 0) observer_->Hit(hi, hj);
    true_ranges_[k] = range;
    scan_.ranges[k] = lidar_.Measure(range, echo, lidar_rng_);
  }
  scan_.t = time();
  scan_.robot_pose = odometry();
  scan_.laser_pose = lidar_.LaserPose(scan_.robot_pose);
  ++scans_;
  if (log_) log_->Laser(scan_);
  if (truth_log_) truth_log_->poses.push_back({scan_.t, truth_.x, truth_.y, truth_.theta});
}

}  // namespace autonav::sim
