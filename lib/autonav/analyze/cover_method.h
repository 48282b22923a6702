// SPDX-License-Identifier: MIT
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "autonav/analyze/blocked_grid.h"

namespace autonav::analyze {

// One way of turning the blocked cells of a grid into axis-aligned boxes of whole cells. Users
// compare methods by name (`an-analyze --method NAME`); each is stateless and deterministic.
class CoverMethod {
 public:
  virtual ~CoverMethod() = default;
  // The boxes, in any order (the caller sorts them).
  virtual std::vector<CellBox> Cover(const BlockedGrid& grid) const = 0;
};

// The registry: the valid names, in the order `--help` lists them, and a one-line description.
struct CoverMethodInfo {
  const char* name;
  const char* description;
  std::unique_ptr<CoverMethod> (*make)();
};
const std::vector<CoverMethodInfo>& CoverMethods();
// "bbox, cover" for messages.
std::string CoverMethodNames();

// The method called `name`; a core::UsageError that lists the valid names otherwise.
std::unique_ptr<CoverMethod> MakeCoverMethod(const std::string& name);

}  // namespace autonav::analyze
