// SPDX-License-Identifier: MIT
#include "autonav/io/formula_header.h"
#include "autonav/io/files.h"

#include <cmath>
#include <istream>
#include <map>
#include <sstream>

#include "autonav/core/error.h"
#include "autonav/core/format.h"

namespace autonav::io {
namespace {

constexpr char kPrefix[] = "; autonav:";

std::string Pair(core::Vec2 p) { return core::FormatFixed(p.x) + "," + core::FormatFixed(p.y); }

}  // namespace

std::string FormatFormulaHeader(const FormulaHeader& h) {
  const core::Rect& b = h.bounds;
  return std::string(kPrefix) + " encoding=" + h.encoding + " steps=" + std::to_string(h.steps) +
         " start=" + Pair(h.start) + " goal=" + Pair(h.goal) +
         " max_step=" + core::FormatFixed(h.max_step) + " inflate=" + core::FormatFixed(h.inflate) +
         " margin=" + core::FormatFixed(h.margin) + " bounds=" + Pair({b.xmin, b.ymin}) + "," +
         Pair({b.xmax, b.ymax}) + " obstacles=" + std::to_string(h.obstacles);
}

FormulaHeader ReadFormulaHeader(std::istream& in, const std::string& source) {
  std::string line;
  int line_no = 0;
  while (ReadLine(in, &line, source, line_no + 1)) {
    ++line_no;
    if (line.rfind(kPrefix, 0) == 0) break;
  }
  if (line.rfind(kPrefix, 0) != 0) {
    throw core::InputError(source, 0,
                           "no '; autonav:' header line: not a formula written by an-encode");
  }
  std::map<std::string, std::string> fields;
  std::istringstream words(line.substr(sizeof kPrefix - 1));
  std::string word;
  while (words >> word) {
    size_t eq = word.find('=');
    if (eq == std::string::npos)
      throw core::InputError(source, line_no, "header field '" + word + "' is not key=value");
    fields[word.substr(0, eq)] = word.substr(eq + 1);
  }
  auto get = [&](const char* key) {
    auto it = fields.find(key);
    if (it == fields.end())
      throw core::InputError(source, line_no, std::string("header lacks '") + key + "='");
    return it->second;
  };
  auto numbers = [&](const char* key, int count, double* out) {
    if (!core::ParseNumberList(get(key), count, out)) {
      throw core::InputError(source, line_no,
                             std::string("header field '") + key + "' is malformed");
    }
  };
  // A whole number in [lo, hi], checked before any conversion to int.
  auto whole = [&](const char* key, double lo, double hi, const char* what) {
    double n;
    numbers(key, 1, &n);
    if (n < lo || n > hi || n != std::floor(n)) {
      throw core::InputError(source, line_no,
                             std::string("header field '") + key + "' must be " + what);
    }
    return static_cast<int>(n);
  };
  FormulaHeader h;
  h.encoding = get("encoding");
  double v[4];
  h.steps = whole("steps", 1, 1e6, "a positive integer");
  numbers("start", 2, v);
  h.start = {v[0], v[1]};
  numbers("goal", 2, v);
  h.goal = {v[0], v[1]};
  numbers("max_step", 1, &h.max_step);
  numbers("inflate", 1, &h.inflate);
  numbers("margin", 1, &h.margin);
  numbers("bounds", 4, v);
  h.bounds = {v[0], v[1], v[2], v[3]};
  h.obstacles = whole("obstacles", 0, 1e9, "a non-negative integer");
  return h;
}

}  // namespace autonav::io
