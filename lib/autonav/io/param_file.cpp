// SPDX-License-Identifier: MIT
#include "autonav/io/param_file.h"

#include <yaml-cpp/yaml.h>

#include "autonav/core/error.h"
#include "autonav/io/files.h"

namespace autonav::io {

std::vector<ParamEntry> ReadParams(std::istream& in, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw core::InputError(source, e.mark.line + 1, e.msg);
  }
  std::vector<ParamEntry> entries;
  if (root.IsNull()) return entries;
  if (!root.IsMap()) {
    throw core::InputError(source, root.Mark().line + 1, "expected flag: value lines");
  }
  for (const auto& entry : root) {
    const YAML::Node& name = entry.first;
    const YAML::Node& node = entry.second;
    if (!name.IsScalar()) {
      throw core::InputError(source, name.Mark().line + 1, "expected a flag name before ':'");
    }
    ParamEntry p{name.Scalar(), "", name.Mark().line + 1};
    if (node.IsScalar()) {
      p.value = node.as<std::string>();
    } else if (node.IsSequence()) {
      for (const auto& item : node) {
        if (!item.IsScalar()) throw core::InputError(source, p.line, p.key + ": expected a value");
        p.value += (p.value.empty() ? "" : ",") + item.as<std::string>();
      }
    } else {
      throw core::InputError(source, p.line, p.key + ": expected a value or a list of values");
    }
    entries.push_back(std::move(p));
  }
  return entries;
}

std::vector<ParamEntry> ReadParamFile(const std::string& path) {
  InputFile in(path);
  return ReadParams(in.stream(), in.name());
}

}  // namespace autonav::io
