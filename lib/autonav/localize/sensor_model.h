// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "autonav/core/pose2.h"
#include "autonav/grid/map.h"
#include "autonav/localize/distance_field.h"
#include "autonav/localize/localize_options.h"
#include "autonav/localize/scan_beams.h"

namespace autonav::localize {

// One hypothesis of the robot's pose in the map and its normalized importance weight.
struct Particle {
  core::Pose2 pose;
  double weight = 0;
};

// A laser measurement model: the log-likelihood of a scan at each particle's pose. Models are
// chosen by name (SensorModelNames()); the log of a product over beams keeps many beams from
// underflowing.
class SensorModel {
 public:
  virtual ~SensorModel() = default;
  // Sets (*log_likelihood)[k] = log p(beams | particles[k].pose).
  virtual void LogLikelihood(const ScanBeams& beams, const std::vector<Particle>& particles,
                             std::vector<double>* log_likelihood) const = 0;
  // How many of `beams` the model scores (the likelihood field skips no-echo readings).
  virtual int ScoredBeams(const ScanBeams& beams) const = 0;
};

// "likelihood-field" and "beam".
std::vector<std::string> SensorModelNames();

// The model `options.model` on `map`. `field` (capped at options.max_dist) must outlive it, and
// so must the map; `range_max` is the laser's maximum range, for the density of random readings.
// Throws core::UsageError for an unknown name.
std::unique_ptr<SensorModel> MakeSensorModel(const SensorOptions& options, const grid::Map& map,
                                             const DistanceField& field, double range_max);

}  // namespace autonav::localize
