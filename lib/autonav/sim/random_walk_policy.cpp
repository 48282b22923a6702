// SPDX-License-Identifier: MIT
// The random walk of the paper's explorer: drive straight ahead; when the scan shows an obstacle
// in the corridor the robot is about to sweep, stop and turn to a heading picked at random among
// the open beams of the scan (turn around when none is open); now and then pick a new heading
// anyway, so that the walk does not settle into a cycle.
#include <cmath>
#include <numbers>

#include "autonav/sim/explore_policy.h"

namespace autonav::sim {
namespace {

class RandomWalkPolicy : public ExplorePolicy {
 public:
  RandomWalkPolicy() {
    params_.Declare("avoid", &avoid_, 0.05, "metres of free corridor kept ahead of the robot");
    params_.Declare("open", &open_, 0, "metres a beam must reach beyond that to count as open");
    params_.Declare("turn_time", &turn_time_, 0, "mean seconds between random turns; 0: never");
  }
  std::string name() const override { return "random-walk"; }

  void Setup(const SimOptions& sim, uint64_t seed) override {
    sim_ = sim;
    rng_ = std::make_unique<Random>(seed);
  }

  Decision Decide(const PolicyInput& in) override {
    const RobotOptions& robot = sim_.robot;
    if (in.scan) {
      last_scan_ = *in.scan;
      scan_heading_ = in.pose.theta + sim_.lidar.offset.theta;
    }
    if (turning_) {
      const double error = core::NormalizeAngle(target_ - in.pose.theta);
      if (std::abs(error) > 0.05)
        return {{0, std::clamp(2 * error, -robot.max_turn, robot.max_turn)}};
      turning_ = false;
    }
    const bool spontaneous =
        turn_time_ > 0 && rng_->Bernoulli(sim_.dt / turn_time_) && !last_scan_.ranges.empty();
    if (in.blocked || ObstacleAhead(in) || spontaneous) {
      PickHeading(in.pose);
      ++turns_;
      return {};
    }
    return {{robot.max_speed, 0}};
  }

  void AddStats(core::Stats* stats) const override { stats->Set("turns", turns_); }

 private:
  // An echo in the rectangle the robot sweeps over the next `avoid` metres.
  bool ObstacleAhead(const PolicyInput& in) const {
    if (!in.scan_points) return false;
    const double r = sim_.robot.radius;
    const core::Pose2 inverse = core::Inverse(in.pose);
    for (core::Vec2 p : *in.scan_points) {
      core::Vec2 q = inverse.Apply(p);
      if (q.x > 0 && q.x < r + avoid_ && std::abs(q.y) < r + 0.05) return true;
    }
    return false;
  }

  void PickHeading(const core::Pose2& pose) {
    const double reach = sim_.robot.radius + avoid_ + open_;
    std::vector<double> open;
    for (size_t k = 0; k < last_scan_.ranges.size(); ++k) {
      if (last_scan_.ranges[k] > reach) open.push_back(last_scan_.BeamAngle(k));
    }
    if (open.empty()) {
      target_ = core::NormalizeAngle(pose.theta + std::numbers::pi +
                                     rng_->Uniform(-std::numbers::pi / 4, std::numbers::pi / 4));
    } else {
      size_t pick = std::min(open.size() - 1, static_cast<size_t>(rng_->Uniform() * open.size()));
      target_ = core::NormalizeAngle(scan_heading_ + open[pick]);
    }
    turning_ = true;
  }

  double avoid_ = 0.4;
  double open_ = 1.0;
  double turn_time_ = 20;
  SimOptions sim_;
  std::unique_ptr<Random> rng_;
  core::LaserScan last_scan_;
  double scan_heading_ = 0;
  bool turning_ = false;
  double target_ = 0;
  long long turns_ = 0;
};

}  // namespace

std::unique_ptr<ExplorePolicy> MakeRandomWalkPolicy() {
  return std::make_unique<RandomWalkPolicy>();
}

}  // namespace autonav::sim
