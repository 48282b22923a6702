// SPDX-License-Identifier: MIT
#include "autonav/io/particles_csv.h"

#include <ostream>

#include "autonav/core/format.h"
#include "autonav/io/csv.h"
#include "autonav/io/files.h"

namespace autonav::io {

void WriteParticlesHeader(std::ostream& out) { out << "t,x,y,theta,weight\n"; }

void WriteParticleCloud(std::ostream& out, const ParticleCloud& cloud) {
  const std::string t = core::FormatFixed(cloud.t);
  for (size_t k = 0; k < cloud.poses.size(); ++k) {
    const core::Pose2& p = cloud.poses[k];
    out << t << "," << core::FormatFixed(p.x) << "," << core::FormatFixed(p.y) << ","
        << core::FormatFixed(p.theta) << "," << core::FormatFixed(cloud.weights.at(k), 9) << "\n";
  }
}

std::vector<ParticleCloud> ReadParticles(std::istream& in, const std::string& source) {
  CsvReader csv(in, source);
  csv.ReadHeader({"t", "x", "y", "theta", "weight"});
  const int t = csv.Column("t"), x = csv.Column("x"), y = csv.Column("y");
  const int th = csv.Column("theta"), w = csv.Column("weight");
  std::vector<ParticleCloud> clouds;
  while (csv.Next()) {
    const double time = csv.Number(t);
    const double weight = csv.Number(w);
    if (weight < 0) csv.Fail("weight " + csv.Field(w) + " is negative");
    if (clouds.empty() || time != clouds.back().t) {
      if (!clouds.empty() && time < clouds.back().t) {
        csv.Fail("time " + csv.Field(t) + " is earlier than the previous cloud's");
      }
      clouds.push_back({time, {}, {}});
    }
    clouds.back().poses.push_back({csv.Number(x), csv.Number(y), csv.Number(th)});
    clouds.back().weights.push_back(weight);
  }
  return clouds;
}

std::vector<ParticleCloud> ReadParticlesFile(const std::string& path) {
  InputFile in(path);
  return ReadParticles(in.stream(), in.name());
}

}  // namespace autonav::io
