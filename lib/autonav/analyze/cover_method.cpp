// SPDX-License-Identifier: MIT
#include "autonav/analyze/cover_method.h"

#include "autonav/analyze/component_boxes.h"
#include "autonav/analyze/greedy_cover.h"
#include "autonav/core/error.h"

namespace autonav::analyze {

namespace {

template <typename T>
std::unique_ptr<CoverMethod> Make() {
  return std::make_unique<T>();
}

}  // namespace

const std::vector<CoverMethodInfo>& CoverMethods() {
  static const std::vector<CoverMethodInfo> methods = {
      {"bbox", "one bounding box per 8-connected component of blocked cells (the paper's)",
       Make<ComponentBoxes>},
      {"cover", "an exact cover of the blocked cells by few maximal rectangles", Make<GreedyCover>},
  };
  return methods;
}

std::string CoverMethodNames() {
  std::string names;
  for (const auto& m : CoverMethods()) names += (names.empty() ? "" : ", ") + std::string(m.name);
  return names;
}

std::unique_ptr<CoverMethod> MakeCoverMethod(const std::string& name) {
  for (const auto& m : CoverMethods())
    if (name == m.name) return m.make();
  throw core::UsageError("--method: unknown method '" + name + "' (valid: " + CoverMethodNames() +
                         ")");
}

}  // namespace autonav::analyze
