// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace autonav::core {

// Ordered key/value statistics of one run, written by `--stats FILE` as a flat JSON object.
class Stats {
 public:
  using Value = std::variant<long long, double, std::string, bool>;

  void Set(const std::string& key, Value value) {
    for (auto& [k, v] : entries_) {
      if (k == key) {
        v = std::move(value);
        return;
      }
    }
    entries_.emplace_back(key, std::move(value));
  }
  const std::vector<std::pair<std::string, Value>>& entries() const { return entries_; }

 private:
  std::vector<std::pair<std::string, Value>> entries_;
};

}  // namespace autonav::core
