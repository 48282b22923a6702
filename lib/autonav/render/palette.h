// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace autonav::render {

// An 8-bit colour, red-green-blue.
struct Color {
  uint8_t r = 0;
  uint8_t g = 0;
  uint8_t b = 0;
  friend bool operator==(const Color&, const Color&) = default;
};

// The named plan colours, in the order plans get them by default.
const std::vector<std::pair<std::string, Color>>& PlanColors();
// "blue, red, ..." for messages.
std::string PlanColorNames();
// The colour called `name`; a core::UsageError that lists the valid names otherwise.
Color ParseColor(const std::string& name, const std::string& option);
// The default name for the `index`-th plan (0-based): blue, red, green, ...
std::string DefaultPlanColor(int index);

// What `--plan FILE[:COLOR[:LABEL]]` names. An empty colour or label in the text means the
// default: the next colour in PlanColors() order, and the file's base name without extension.
struct PlanSpec {
  std::string path;
  std::string color;
  std::string label;
};
PlanSpec ParsePlanSpec(const std::string& text, int index);

}  // namespace autonav::render
