// SPDX-License-Identifier: MIT
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "autonav/bench/job.h"
#include "autonav/io/bench_results.h"

namespace autonav::bench {

// `an-bench run`'s flags: the fields of a Job, with the points and parameters as text.
struct RunFlags {
  Job job;
  std::string start;
  std::string goal;
  std::vector<std::string> params;
  double optimum = -1;  // < 0: none

  // Registers --map, --query, --algo, --start, --goal, --optimum, --inflate, --max-step,
  // --repeat, --param and --no-time, the words JobArguments() writes.
  void Register(CLI::App* app);
  // The job; core::UsageError for a malformed point or parameter.
  Job Finish() const;
};

// One job's row, and for the statuses invalid, timeout and error one line saying why.
struct JobOutcome {
  io::ResultRow row;
  std::string note;
};

// The bench stage's entry point: runs `job` in this process with the library calls an-plan
// makes (plan::Run for the classical planners, visgraph on an-analyze's cover rectangles of the
// map, plan::SmtPlanner with --steps auto for smt) and measures the search, the setup and the
// process's peak RSS. What the planner answers, including no path, a refused start, a solver
// without an answer and a plan that fails an-check, is the row's status; bad input (an
// unreadable map, an unknown planner or parameter, smt without max_step) throws core::Error.
JobOutcome RunJob(const Job& job);

// The peak resident set size of this process so far, in kB (getrusage).
long long PeakRssKb();

}  // namespace autonav::bench
