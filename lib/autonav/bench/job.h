// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "autonav/core/geometry.h"
#include "autonav/io/grid_limit.h"

namespace autonav::bench {

// One benchmark job: one query of one planner on one map (docs/bench.md). `an-bench jobs` writes
// it as a self-contained `an-bench run ...` line; `an-bench run` parses that line back into a
// Job and runs it. Grid planners search the map's 8-connected grid (no corner cutting, one node
// per cell, unknown cells blocked) for a disc of radius `inflate`; smt moves less than
// `max_step` per axis and searches the smallest number of moves.
struct Job {
  std::string map;    // map YAML or MovingAI .map, as the shell will see it
  std::string query;  // query id: the scenario index, the pairs file's name, r<seed>-<k>
  std::string algo = "astar";
  core::Vec2 start;
  core::Vec2 goal;
  std::optional<double> optimum;  // the published optimal length (MovingAI scenarios)
  double inflate = 0;
  double max_step = 0;  // smt only
  int repeat = 1;       // 1..R: which of the --repeat runs of the same query
  std::vector<std::pair<std::string, std::string>> params;  // the planner's --param KEY=VALUE
  bool no_time = false;  // leave the time and memory columns empty (deterministic rows)
  long long max_cells = io::kDefaultMaxCells;  // refuse bigger maps (--max-cells)
};

// `text` as one POSIX shell word: unchanged when it is non-empty and made only of letters,
// digits and `_./:=,+@%-`, otherwise in single quotes (each ' written as '\'').
std::string ShellQuote(const std::string& text);

// The arguments of `an-bench run` for `job`, each a whole `--key=value` word (so that a value
// such as a negative coordinate can never be taken for an option).
std::vector<std::string> JobArguments(const Job& job);

// The job line: `exe run ARGUMENTS`, every word shell-quoted.
std::string JobLine(const Job& job, const std::string& exe);

}  // namespace autonav::bench
