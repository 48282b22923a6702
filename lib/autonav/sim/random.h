// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <random>

namespace autonav::sim {

// The simulator's random numbers: std::mt19937_64 (whose output the standard fixes) with our own
// uniform and Gaussian transforms, because the std:: distributions may give different numbers
// with another standard library. Same seed, same sequence, same bytes out.
class Random {
 public:
  explicit Random(uint64_t seed) : engine_(seed) {}

  // A seed for an independent stream number `stream` of a run seeded with `seed` (SplitMix64),
  // so that the lidar, the odometry and a policy draw from streams that do not disturb each other.
  static uint64_t StreamSeed(uint64_t seed, uint64_t stream);

  // Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  bool Bernoulli(double p) { return p > 0 && Uniform() < p; }
  // Standard normal by the Box-Muller transform (both values of a pair are used).
  double Normal();
  double Normal(double stddev) { return stddev > 0 ? stddev * Normal() : 0.0; }

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0;
};

}  // namespace autonav::sim
