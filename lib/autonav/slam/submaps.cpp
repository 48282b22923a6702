// SPDX-License-Identifier: MIT
#include "autonav/slam/submaps.h"

namespace autonav::slam {

ActiveSubmaps::ActiveSubmaps(int scans_per_submap, double resolution, double field_sigma,
                             const RangeInserter& inserter)
    : scans_per_submap_(scans_per_submap),
      resolution_(resolution),
      field_sigma_(field_sigma),
      inserter_(inserter) {}

std::vector<int> ActiveSubmaps::Insert(const RangeData& data) {
  just_finished_.clear();
  if (active_.empty() || all_[active_.back()]->scans == scans_per_submap_) {
    int id = static_cast<int>(all_.size());
    all_.push_back(std::make_unique<Submap>(id, core::Pose2{data.origin.x, data.origin.y, 0},
                                            resolution_, field_sigma_));
    active_.push_back(id);
  }
  std::vector<int> inserted = active_;
  for (int id : active_) {
    inserter_.Insert(data, &all_[id]->grid);
    all_[id]->field->Update(all_[id]->grid, data.returns);
    all_[id]->field->Update(all_[id]->grid, data.fill);
    all_[id]->surface.Add(data.returns, data.origin);
    ++all_[id]->scans;
  }
  if (all_[active_.front()]->scans >= 2 * scans_per_submap_) {
    Finish(all_[active_.front()].get());
    just_finished_.push_back(active_.front());
    active_.erase(active_.begin());
  }
  return inserted;
}

void ActiveSubmaps::Finish(Submap* submap) {
  submap->finished = true;
  submap->field.reset();
  submap->grid.CropToKnown();
}

void ActiveSubmaps::ReleaseData() {
  for (auto& submap : all_) {
    submap->grid = ProbabilityGrid(submap->grid.resolution(), submap->grid.origin(), 1);
    submap->surface = SurfaceModel();
    submap->field.reset();
  }
}

const Submap* ActiveSubmaps::matching() const {
  return active_.empty() ? nullptr : all_[active_.front()].get();
}

void ActiveSubmaps::FinishAll() {
  just_finished_.clear();
  for (int id : active_) {
    Finish(all_[id].get());
    just_finished_.push_back(id);
  }
  active_.clear();
}

}  // namespace autonav::slam
