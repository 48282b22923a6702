// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "autonav/core/pose2.h"

namespace autonav::io {

// The particles of a localizer at one instant: poses in the map frame and their weights.
struct ParticleCloud {
  double t = 0;
  std::vector<core::Pose2> poses;
  std::vector<double> weights;  // one per pose
};

// Particle CSV: header `t,x,y,theta,weight`, one row per particle, the clouds one after another
// in time order; consecutive rows with the same t form one cloud. Poses use 6 decimals, weights
// 9 (core::FormatFixed).
void WriteParticlesHeader(std::ostream& out);
void WriteParticleCloud(std::ostream& out, const ParticleCloud& cloud);

// Reads the clouds of a particle CSV ('#' comments allowed); times must not decrease and
// weights must be >= 0. Throws core::InputError naming the file and line.
std::vector<ParticleCloud> ReadParticles(std::istream& in, const std::string& source);
std::vector<ParticleCloud> ReadParticlesFile(const std::string& path);

}  // namespace autonav::io
