// SPDX-License-Identifier: MIT
#include "autonav/sim/explore_policy.h"

#include "autonav/core/error.h"

namespace autonav::sim {
namespace {

struct Entry {
  const char* name;
  const char* summary;
  std::unique_ptr<ExplorePolicy> (*make)();
};

const Entry kPolicies[] = {
    {"frontier", "drives to the nearest reachable frontier of its belief map, re-planning",
     MakeFrontierPolicy},
    {"random-walk", "drives straight, turns to a random open heading before obstacles",
     MakeRandomWalkPolicy},
};

}  // namespace

std::unique_ptr<ExplorePolicy> MakeExplorePolicy(const std::string& name) {
  for (const Entry& e : kPolicies) {
    if (name == e.name) return e.make();
  }
  std::string names;
  for (const Entry& e : kPolicies) names += (names.empty() ? "" : ", ") + std::string(e.name);
  throw core::UsageError("--policy: unknown policy '" + name + "' (valid: " + names + ")");
}

std::vector<std::string> ExplorePolicyNames() {
  std::vector<std::string> names;
  for (const Entry& e : kPolicies) names.emplace_back(e.name);
  return names;
}

std::string ExplorePolicyHelp() {
  std::string text;
  for (const Entry& e : kPolicies) {
    std::string params = e.make()->params().Describe();
    text += std::string("\n  ") + e.name + ": " + e.summary;
    if (!params.empty()) text += "\n    " + params;
  }
  return text;
}

}  // namespace autonav::sim
