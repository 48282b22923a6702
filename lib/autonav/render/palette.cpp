// SPDX-License-Identifier: MIT
#include "autonav/render/palette.h"

#include "autonav/core/error.h"

namespace autonav::render {

const std::vector<std::pair<std::string, Color>>& PlanColors() {
  static const std::vector<std::pair<std::string, Color>> colors = {
      {"blue", {20, 90, 230}},    {"red", {220, 30, 30}},  {"green", {0, 150, 40}},
      {"magenta", {200, 0, 200}}, {"cyan", {0, 170, 190}}, {"orange", {240, 130, 0}},
      {"black", {0, 0, 0}},
  };
  return colors;
}

std::string PlanColorNames() {
  std::string names;
  for (const auto& [name, c] : PlanColors()) names += (names.empty() ? "" : ", ") + name;
  return names;
}

Color ParseColor(const std::string& name, const std::string& option) {
  for (const auto& [n, c] : PlanColors())
    if (n == name) return c;
  throw core::UsageError(option + ": unknown colour '" + name + "' (valid: " + PlanColorNames() +
                         ")");
}

std::string DefaultPlanColor(int index) {
  const auto& colors = PlanColors();
  return colors[static_cast<size_t>(index) % colors.size()].first;
}

PlanSpec ParsePlanSpec(const std::string& text, int index) {
  PlanSpec spec;
  size_t c1 = text.find(':');
  spec.path = text.substr(0, c1);
  if (c1 != std::string::npos) {
    size_t c2 = text.find(':', c1 + 1);
    spec.color = text.substr(c1 + 1, c2 == std::string::npos ? std::string::npos : c2 - c1 - 1);
    if (c2 != std::string::npos) spec.label = text.substr(c2 + 1);
  }
  if (spec.path.empty())
    throw core::UsageError("--plan: expected FILE[:COLOR[:LABEL]], got '" + text + "'");
  if (spec.color.empty()) spec.color = DefaultPlanColor(index);
  ParseColor(spec.color, "--plan");
  if (spec.label.empty()) {
    size_t slash = spec.path.rfind('/');
    spec.label = spec.path.substr(slash == std::string::npos ? 0 : slash + 1);
    size_t dot = spec.label.rfind('.');
    if (dot != std::string::npos && dot > 0) spec.label.resize(dot);
  }
  return spec;
}

}  // namespace autonav::render
