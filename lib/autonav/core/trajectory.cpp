// SPDX-License-Identifier: MIT
#include "autonav/core/trajectory.h"

namespace autonav::core {
namespace {

constexpr std::string_view kNames[] = {"converged", "ambiguous", "lost"};

}  // namespace

std::string_view StatusName(PoseBelief::Status status) { return kNames[static_cast<int>(status)]; }

std::optional<PoseBelief::Status> ParseStatus(std::string_view name) {
  for (int k = 0; k < 3; ++k) {
    if (name == kNames[k]) return static_cast<PoseBelief::Status>(k);
  }
  return std::nullopt;
}

}  // namespace autonav::core
