// SPDX-License-Identifier: MIT
#include "autonav/eval/eval_options.h"

#include "autonav/core/error.h"
#include "autonav/core/format.h"
#include "autonav/io/trajectory_csv.h"

namespace autonav::eval {

void TrajectoryFlags::Register(CLI::App* app, TrajectoryEvalOptions* o) {
  options_ = o;
  app->add_option("--max-dt", o->max_dt, "Largest time gap of an estimate and its truth pose, s")
      ->capture_default_str();
  app->add_option("--align", align_,
                  "se2: move the estimate by the least-squares rigid transform onto the truth "
                  "first; none: compare as given")
      ->capture_default_str()
      ->check(CLI::IsMember({"se2", "none"}));
  app->add_option("--delta", o->delta, "RPE over matched poses N apart")->capture_default_str();
  app->add_option("--converged", converged_,
                  "D,A: converged once every later pose is within D metres and A degrees")
      ->capture_default_str();
  app->add_option("--lost", o->lost_trans,
                  "Count poses beyond this error (m) once converged as lost")
      ->capture_default_str();
}

void TrajectoryFlags::Finish() {
  options_->align = align_ == "none" ? Alignment::kNone : Alignment::kSe2;
  double v[2];
  if (!core::ParseNumberList(converged_, 2, v)) {
    throw core::UsageError("--converged: expected D,A (metres, degrees), got '" + converged_ + "'");
  }
  options_->converged_trans = v[0];
  options_->converged_rot_deg = v[1];
  options_->Validate();
}

void MapFlags::Register(CLI::App* app, MapEvalOptions* o) {
  options_ = o;
  app->add_option("--tolerance", o->tolerance,
                  "Cells (Chebyshev, on the estimate's grid) a match may be off")
      ->capture_default_str();
  CLI::Option* transform =
      app->add_option("--transform", transform_,
                      "X,Y,THETA (m, rad) mapping estimate-frame points into the truth frame "
                      "(default identity; an-eval traj --transform-out writes it)");
  app->add_option("--align", align_,
                  "EST_TRAJ TRUTH_TRAJ: compute the transform as an-eval traj --align se2 does")
      ->expected(2)
      ->excludes(transform);
  app->add_option("--max-dt", max_dt_, "Time matching of --align, s")->capture_default_str();
}

void MapFlags::Finish() {
  if (options_->tolerance < 0) throw core::UsageError("--tolerance must be >= 0");
  if (!transform_.empty()) options_->transform = ParseTransform(transform_, "--transform");
  if (align_.size() == 2) {
    if (!(max_dt_ >= 0)) throw core::UsageError("--max-dt must be >= 0");
    core::Trajectory estimate = io::ReadTrajectoryFile(align_[0]);
    core::Trajectory truth = io::ReadTrajectoryFile(align_[1]);
    options_->transform = AlignTrajectories(estimate, truth, max_dt_, {align_[0], align_[1]});
  }
}

core::Pose2 ParseTransform(const std::string& text, const std::string& option) {
  double v[3];
  if (!core::ParseNumberList(text, 3, v)) {
    throw core::UsageError(option + ": expected X,Y,THETA (metres, radians), got '" + text + "'");
  }
  return {v[0], v[1], v[2]};
}

}  // namespace autonav::eval
