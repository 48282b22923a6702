// SPDX-License-Identifier: MIT
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "autonav/core/laser_scan.h"
#include "autonav/core/trajectory.h"
#include "autonav/grid/map.h"
#include "autonav/io/carmen_log.h"
#include "autonav/localize/alias_search.h"
#include "autonav/localize/distance_field.h"
#include "autonav/localize/localize_options.h"
#include "autonav/localize/particle_filter.h"
#include "autonav/localize/sensor_model.h"

namespace autonav::localize {

// What the localizer did with one scan.
struct ScanResult {
  bool updated = false;     // the filter ran (first scan, or the robot moved enough)
  long long injected = -1;  // random particles added at a resampling, -1 when it did not resample
  core::TimedPose pose;     // the estimate: the best cluster's mean, or after a scan without an
                            // update the last one moved by the odometry since
  core::PoseCovariance covariance;
  size_t particles = 0;
  int clusters = 0;
  core::PoseBelief belief;                 // whether to trust `pose` (as of the last update)
  std::optional<AliasResult> alias_check;  // the alias search run at this scan, if any
  double best_fit = -1;  // at the last update: the share of the echoes within the fit
                         // distance of an occupied cell at the estimate (-1: too few echoes)
  double fit = -1;       // first scan, --initial only: the largest share, over the particles, of
                         // its echoes that end within kFitDistance of an occupied cell (-1: too few
                         // echoes to tell, or --global, where the particles may be anywhere)
};

// Tracks the robot on a known map scan by scan (amcl as a library): the first scan starts the
// particle filter (a Gaussian around the initial pose, or the whole free space), every later one
// is used once the odometry moved update_min_d or update_min_a since the last update. The map
// must outlive the localizer.
class Localizer {
 public:
  static constexpr double kFitDistance = 0.1;  // metres, for ScanResult::fit

  // Throws core::UsageError when the initial pose lies outside the map, core::InputError when
  // the map has no occupied cell (`map_name` names it).
  Localizer(const LocalizeOptions& options, const grid::Map& map, const std::string& map_name);

  // Processes the next scan, which must carry an odometry pose. When `cloud` is given, it gets
  // the weighted particles after the correction (before a resampling).
  ScanResult Process(const core::LaserScan& scan, std::vector<Particle>* cloud = nullptr);

  const ParticleFilter& filter() const { return filter_; }

 private:
  void Start(const core::LaserScan& scan);
  double Fit(const ScanBeams& beams) const;
  // The share of the echoes of `beams` within `distance` of an occupied cell seen from `pose`,
  // -1 when there are too few echoes to tell.
  double FitAt(const core::Pose2& pose, const ScanBeams& beams, double distance) const;
  // The verdict after an update whose estimate is `e` and fit `fit`; runs the alias search
  // when the estimate is about to be trusted (its result goes to *alias).
  core::PoseBelief Judge(const PoseEstimate& e, double fit, std::optional<AliasResult>* alias);
  // Adds the update's scan to the chain of scans along the estimate's path (`odometry` is the
  // scan's, last_update_odometry_ still the previous update's).
  void Remember(const ScanBeams& beams, const core::Pose2& estimate, const core::Pose2& odometry);

  LocalizeOptions options_;
  const grid::Map& map_;
  DistanceField field_;
  ParticleFilter filter_;
  std::unique_ptr<SensorModel> model_;
  bool started_ = false;
  core::Pose2 last_update_odometry_;  // the odometry at the last update
  core::Pose2 estimate_;              // the estimate then
  core::PoseCovariance covariance_;
  size_t particles_ = 0;
  int clusters_ = 0;
  double fit_distance_ = 0;
  int streak_ = 0;  // updates in a row that met the convergence test
  AliasSearch alias_search_;
  std::deque<ChainScan> chain_;  // the last scans along the estimate's path
  int since_check_ = 0;          // updates since the last alias search
  // The aliases found so far and the odometry then, to be examined again at the next search.
  std::vector<std::pair<core::Pose2, core::Pose2>> aliases_;
  core::Pose2 odometry_;  // of the update being judged
  core::PoseBelief belief_;
  double best_fit_ = -1;
};

// The totals of a run over a log.
struct LocalizeResult {
  core::Trajectory trajectory;  // one row per scan used, with covariances
  long long scans = 0;          // scans used (after --skip)
  long long skipped_scans = 0;  // passed over by --skip
  long long updates = 0;        // filter updates
  long long resamples = 0;
  long long injected = 0;         // random particles in all
  double particle_updates = 0;    // the sum over updates of the particle count
  double first_fit = -1;          // ScanResult::fit of the first scan
  long long converged_from = -1;  // the scan (0 = the first used) from which the status stayed
                                  // converged to the end, -1 if the last one is not
  long long lost_scans = 0;       // scans whose status was lost
  long long alias_searches = 0;   // AliasSearch runs, and how many found an alias
  long long aliases = 0;
  std::optional<AliasResult> last_alias;  // the last search's result
  std::vector<Particle> final_particles;  // the cloud after the last scan
  double loop_seconds = 0;  // wall-clock time of the scan loop (reading and filtering; the
                            // map's distance field excluded)
  double MeanParticles() const { return updates > 0 ? particle_updates / updates : 0; }
};

// Optional callbacks of Localize.
struct LocalizeHooks {
  // Whether to hand the particle cloud of scan `index` (0 = the first one used) at time t to
  // `cloud`.
  std::function<bool(long long index, double t)> want_cloud;
  std::function<void(double t, const std::vector<Particle>& particles)> cloud;
  // Called after every scan.
  std::function<void(long long index, const ScanResult& result)> progress;
};

// Runs the localizer over every laser scan with a pose in `log` (RAWLASER1 is skipped). Throws
// core::InputError when the log has no such scan (or no more than --skip), and, with an initial
// pose, when the first scan fits the map nowhere near it (a map that is not the log's, or an
// --initial pose far off): fewer than kMinFit of its echoes end near an occupied cell at the
// particle that fits best.
LocalizeResult Localize(const LocalizeOptions& options, const grid::Map& map,
                        const std::string& map_name, io::CarmenLogReader& log,
                        const LocalizeHooks& hooks = {});

constexpr double kMinFit = 0.5;

}  // namespace autonav::localize
