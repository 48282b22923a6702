// SPDX-License-Identifier: MIT
#include "autonav/io/movingai_scen.h"

#include <charconv>
#include <istream>
#include <ostream>
#include <sstream>

#include "autonav/core/error.h"
#include "autonav/core/format.h"
#include "autonav/io/files.h"

namespace autonav::io {
namespace {

bool ParseInt(const std::string& text, int* value) {
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, *value);
  return ec == std::errc() && ptr == end;
}

// One query line: 9 fields separated by tabs (or blanks).
ScenQuery ParseQuery(const std::string& line, const std::string& source, int line_no) {
  auto fail = [&](const std::string& what) { throw core::InputError(source, line_no, what); };
  std::istringstream words(line);
  std::vector<std::string> f;
  for (std::string w; words >> w;) f.push_back(w);
  if (f.size() != 9) {
    fail(
        "expected 9 fields (bucket, map, width, height, start x, start y, goal x, goal y, "
        "optimal length), got " +
        std::to_string(f.size()));
  }
  static const char* const kNames[] = {"bucket",  "map",     "map width", "map height",
                                       "start x", "start y", "goal x",    "goal y"};
  ScenQuery q;
  int* ints[] = {&q.bucket,  nullptr,    &q.map_width, &q.map_height,
                 &q.start_x, &q.start_y, &q.goal_x,    &q.goal_y};
  for (int k = 0; k < 8; ++k) {
    if (k == 1) continue;
    if (!ParseInt(f[k], ints[k]))
      fail(std::string(kNames[k]) + " '" + f[k] + "' is not an integer");
    if (*ints[k] < 0) fail(std::string(kNames[k]) + " " + f[k] + " is negative");
  }
  if (q.map_width == 0 || q.map_height == 0) fail("map width and height must be positive");
  if (!core::ParseDouble(f[8], &q.optimum) || q.optimum < 0) {
    fail("optimal length '" + f[8] + "' is not a non-negative number");
  }
  q.map = f[1];
  q.line = line_no;
  return q;
}

}  // namespace

Scenario ReadMovingAiScen(std::istream& in, const std::string& source) {
  Scenario scenario;
  scenario.source = source;
  std::string line;
  int line_no = 0;
  while (ReadLine(in, &line, source, line_no + 1)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (line_no == 1 && line.rfind("version", 0) == 0) {
      std::string version = line.substr(7);
      version.erase(0, version.find_first_not_of(" \t"));
      if (version != "1" && version != "1.0") {
        throw core::InputError(source, line_no,
                               "unsupported scenario version '" + version + "' (expected 1)");
      }
      continue;
    }
    ScenQuery q = ParseQuery(line, source, line_no);
    if (!scenario.queries.empty() && q.map != scenario.queries.front().map) {
      throw core::InputError(source, line_no,
                             "map '" + q.map + "' differs from '" + scenario.queries.front().map +
                                 "' of line " + std::to_string(scenario.queries.front().line));
    }
    scenario.queries.push_back(std::move(q));
  }
  if (scenario.queries.empty()) throw core::InputError(source, line_no, "scenario has no queries");
  return scenario;
}

Scenario ReadMovingAiScenFile(const std::string& path) {
  InputFile in(path);
  return ReadMovingAiScen(in.stream(), in.name());
}

std::string ScenarioMapPath(const std::string& scen_path, const Scenario& scenario) {
  const std::string& column = scenario.queries.front().map;
  size_t slash = column.find_last_of("/\\");
  std::string base = slash == std::string::npos ? column : column.substr(slash + 1);
  return JoinPath(DirName(scen_path), base);
}

void WriteScenResults(std::ostream& out, const std::vector<ScenResult>& results) {
  out << "query,line,bucket,start_x,start_y,goal_x,goal_y,optimum,status,length,steps,min_steps,"
         "expansions,generated,optimal,time_us\n";
  for (const ScenResult& r : results) {
    const ScenQuery& q = *r.source;
    out << r.query << "," << q.line << "," << q.bucket << "," << q.start_x << "," << q.start_y
        << "," << q.goal_x << "," << q.goal_y << "," << core::FormatFixed(q.optimum) << ","
        << r.status << "," << core::FormatFixed(r.length) << "," << r.steps << "," << r.min_steps
        << "," << r.expansions << "," << r.generated << "," << (r.optimal ? 1 : 0) << ","
        << core::FormatFixed(r.time_us, 3) << "\n";
  }
}

}  // namespace autonav::io
