// SPDX-License-Identifier: MIT
// Fuzzes io::ReadParticles; what it reads must write and read back, as many particles.
#include <sstream>

#include "autonav/io/particles_csv.h"
#include "fuzz.h"

using namespace autonav;

namespace {

size_t Count(const std::vector<io::ParticleCloud>& clouds) {
  size_t n = 0;
  for (const auto& c : clouds) n += c.poses.size();
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(fuzz::Text(data, size));
  fuzz::Expect("particles.csv", [&] {
    std::vector<io::ParticleCloud> clouds = io::ReadParticles(in, "particles.csv");
    std::stringstream again;
    io::WriteParticlesHeader(again);
    for (const auto& cloud : clouds) io::WriteParticleCloud(again, cloud);
    // Times are written with 6 decimals, so clouds closer than that merge; particles stay.
    if (Count(io::ReadParticles(again, "particles.csv")) != Count(clouds)) {
      fuzz::Finding("particles do not read back as written");
    }
  });
  return 0;
}
