// SPDX-License-Identifier: MIT
#include "autonav/io/pairs_file.h"

#include <cmath>
#include <istream>
#include <sstream>

#include "autonav/core/error.h"
#include "autonav/core/format.h"
#include "autonav/io/files.h"

namespace autonav::io {

std::vector<PairsQuery> ReadPairs(std::istream& in, const std::string& source) {
  std::vector<PairsQuery> queries;
  std::string line;
  for (int n = 1; ReadLine(in, &line, source, n); ++n) {
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string w; fields >> w;) f.push_back(w);
    if (f.empty() || f[0][0] == '#') continue;
    auto fail = [&](const std::string& what) { throw core::InputError(source, n, what); };
    if (f.size() != 7) {
      fail("expected 7 fields (name map start goal steps max_step inflate), got " +
           std::to_string(f.size()));
    }
    PairsQuery q;
    q.name = f[0];
    q.map = f[1];
    q.line = n;
    double start[2], goal[2], steps, max_step, inflate;
    if (!core::ParseNumberList(f[2], 2, start)) fail("start: expected X,Y, got '" + f[2] + "'");
    if (!core::ParseNumberList(f[3], 2, goal)) fail("goal: expected X,Y, got '" + f[3] + "'");
    if (!core::ParseDouble(f[4], &steps) || steps < 1 || steps != std::floor(steps)) {
      fail("steps: expected a whole number >= 1, got '" + f[4] + "'");
    }
    if (!core::ParseDouble(f[5], &max_step) || !(max_step > 0)) {
      fail("max_step: expected a positive number, got '" + f[5] + "'");
    }
    if (!core::ParseDouble(f[6], &inflate) || inflate < 0) {
      fail("inflate: expected a number >= 0, got '" + f[6] + "'");
    }
    q.start = {start[0], start[1]};
    q.goal = {goal[0], goal[1]};
    q.steps = steps;
    q.max_step = max_step;
    q.inflate = inflate;
    queries.push_back(q);
  }
  if (queries.empty()) {
    throw core::InputError(source, 0, "no queries (name map start goal steps max_step inflate)");
  }
  return queries;
}

std::vector<PairsQuery> ReadPairsFile(const std::string& path) {
  InputFile in(path);
  return ReadPairs(in.stream(), path);
}

}  // namespace autonav::io
