// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "autonav/bench/job.h"
#include "autonav/io/grid_limit.h"

namespace autonav::bench {

// What `an-bench jobs` sweeps: queries from MovingAI scenarios, bench pairs files and seeded
// random queries on maps, times the planners, times the repeats.
struct JobsOptions {
  std::vector<std::string> scens;  // MovingAI .scen files (each on the map beside it)
  std::vector<std::string> pairs;  // bench/pairs-*.txt files (each line names its map)
  std::vector<std::string> maps;   // maps for --random
  int random = 0;                  // random queries per map
  uint64_t seed = 1;               // of the random queries
  double inflate = 0;              // robot radius of the random queries
  double max_step = 0;             // smt's move limit for scenario and random queries
  std::vector<std::string> algos = {"astar"};
  std::vector<std::string> params;  // ALGO:KEY=VALUE, a --param of that planner's jobs
  int repeat = 1;
  bool no_time = false;                        // every job line gets --no-time
  bool absolute = false;                       // map paths made absolute
  std::string exe = "an-bench";                // the command the job lines start with
  long long max_cells = io::kDefaultMaxCells;  // maps read and job lines: --max-cells

  // Registers --scen, --pairs, --map, --random, --seed, --inflate, --max-step, --algo, --param,
  // --repeat, --no-time, --absolute and --exe.
  void Register(CLI::App* app);
};

// The jobs in order: each query of each source (scenarios, pairs files, random maps), each
// planner, each repeat. Throws core::UsageError for a bad combination, an unknown planner or
// parameter, smt without a move limit, or a map path or query id that the results CSV cannot
// hold (a comma, a line break, surrounding blanks); core::InputError for bad input files.
std::vector<Job> MakeJobs(const JobsOptions& options);

}  // namespace autonav::bench
