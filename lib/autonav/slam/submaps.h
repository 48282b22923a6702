// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <vector>

#include "autonav/core/pose2.h"
#include "autonav/slam/likelihood_field.h"
#include "autonav/slam/probability_grid.h"
#include "autonav/slam/range_inserter.h"
#include "autonav/slam/surface_model.h"

namespace autonav::slam {

// A probability grid built from a run of consecutive scans, in the local SLAM frame. Its pose is
// where it was started (position of the first scan, heading 0); the pose graph moves submaps as
// rigid wholes.
struct Submap {
  int id = 0;
  core::Pose2 local_pose;
  ProbabilityGrid grid;
  SurfaceModel surface;  // the same echoes as points, for sub-cell matching
  // What local SLAM matches against while the submap is active; emptied when it is finished.
  std::unique_ptr<LikelihoodField> field;
  int scans = 0;
  bool finished = false;

  Submap(int id_in, core::Pose2 pose, double resolution, double field_sigma)
      : id(id_in),
        local_pose(pose),
        grid(resolution, pose.position()),
        field(std::make_unique<LikelihoodField>(field_sigma)) {}
};

// Cartographer's two overlapping active submaps: every scan goes into both; a new submap is begun
// when the newer one holds `scans_per_submap` scans, and the older one is finished (frozen) when
// it holds twice that. Scans are matched against the older, fuller one.
class ActiveSubmaps {
 public:
  ActiveSubmaps(int scans_per_submap, double resolution, double field_sigma,
                const RangeInserter& inserter);

  // Inserts `data` (local frame), starting and finishing submaps as needed. Returns the ids of the
  // submaps it went into.
  std::vector<int> Insert(const RangeData& data);

  // The submap to match new scans against, or null before the first scan.
  const Submap* matching() const;
  const std::vector<std::unique_ptr<Submap>>& all() const { return all_; }
  // Ids of submaps finished by the last Insert().
  const std::vector<int>& just_finished() const { return just_finished_; }
  // Marks the active submaps finished (at the end of the run).
  void FinishAll();
  // Frees every submap's grid and echoes (poses and ids stay): once nothing is matched any more.
  void ReleaseData();

 private:
  // Freezes a submap: its matching field goes, its grid shrinks to what it saw.
  static void Finish(Submap* submap);

  int scans_per_submap_;
  double resolution_;
  double field_sigma_;
  const RangeInserter& inserter_;
  std::vector<std::unique_ptr<Submap>> all_;
  std::vector<int> active_;
  std::vector<int> just_finished_;
};

}  // namespace autonav::slam
