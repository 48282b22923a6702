// SPDX-License-Identifier: MIT
#include "autonav/io/stats_json.h"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace autonav::io {
namespace {

void WriteJsonString(std::ostream& out, const std::string& s) {
  out << '"';
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out << '\\' << c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out << buf;
    } else {
      out << c;
    }
  }
  out << '"';
}

struct ValueWriter {
  std::ostream& out;
  void operator()(long long v) const { out << v; }
  void operator()(bool v) const { out << (v ? "true" : "false"); }
  void operator()(const std::string& v) const { WriteJsonString(out, v); }
  void operator()(double v) const {
    if (!std::isfinite(v)) {
      out << "null";
      return;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    out << buf;
  }
};

}  // namespace

void WriteStatsJson(std::ostream& out, const core::Stats& stats) {
  out << "{";
  bool first = true;
  for (const auto& [key, value] : stats.entries()) {
    out << (first ? "\n  " : ",\n  ");
    first = false;
    WriteJsonString(out, key);
    out << ": ";
    std::visit(ValueWriter{out}, value);
  }
  out << "\n}\n";
}

}  // namespace autonav::io
