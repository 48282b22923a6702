// SPDX-License-Identifier: MIT
#include "autonav/bench/run_job.h"

#include <sys/resource.h>

#include <chrono>
#include <new>
#include <optional>

#include "autonav/analyze/map_analyzer.h"
#include "autonav/app/checks.h"
#include "autonav/app/tool.h"
#include "autonav/core/error.h"
#include "autonav/io/map_io.h"
#include "autonav/plan/plan.h"
#include "autonav/plan/smt_planner.h"

namespace autonav::bench {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string StatusOf(plan::Status s) {
  switch (s) {
    case plan::Status::kSolved:
      return "ok";
    case plan::Status::kNoPath:
      return "no-path";
    case plan::Status::kInvalidStart:
    case plan::Status::kInvalidGoal:
      return "invalid";
  }
  return "error";
}

// bfs ... visgraph through plan::Run, as an-plan runs them; visgraph on the map's cover.
void RunClassic(const Job& job, const grid::Map& map, JobOutcome* out) {
  plan::PlanOptions o;
  o.algo = job.algo;
  o.params = job.params;
  o.grid.inflate = job.inflate;
  o.start = job.start;
  o.goal = job.goal;
  std::optional<core::Obstacles> obstacles;
  auto t0 = Clock::now();
  if (plan::ConfigurePlanner(o.algo, o.params)->uses_obstacles()) {
    obstacles = analyze::Analyze(map, analyze::AnalyzeOptions{}, job.map).obstacles;
  }
  double analyze_s = SecondsSince(t0);
  plan::RunResult run = plan::Run(o, {&map, obstacles ? &*obstacles : nullptr});
  const plan::PlanResult& r = run.result;
  io::ResultRow& row = out->row;
  row.status = StatusOf(r.status);
  if (r.status == plan::Status::kSolved) row.length = r.length;
  row.expanded = r.expansions;
  row.seconds = run.time_us * 1e-6;
  row.setup_seconds = analyze_s + run.build_us * 1e-6;
  out->note = r.message;
}

// smt as an-plan --algo smt --steps auto runs it: the setup is an-analyze's cover.
void RunSmt(const Job& job, const grid::Map& map, JobOutcome* out) {
  plan::SmtPlanOptions so;
  so.max_step = job.max_step;
  so.map_name = job.map;
  plan::SmtPlanner planner(so);
  for (const auto& [key, value] : job.params) planner.params().Set("smt", key, value);
  if (!(planner.options().max_step > 0)) {
    throw core::UsageError("smt needs --max-step V > 0 (metres per move)");
  }
  io::ResultRow& row = out->row;
  auto t0 = Clock::now();
  planner.SetMap(map, job.inflate, true);
  row.setup_seconds = SecondsSince(t0);
  t0 = Clock::now();
  try {
    plan::PlanResult r = planner.Solve({job.start, job.goal});
    row.status = StatusOf(r.status);
    if (r.status == plan::Status::kSolved) {
      row.length = r.length;
      if (planner.report().check != "valid") {
        row.status = "error";
        out->note = "the plan fails an-check: " + planner.report().check;
      }
    }
  } catch (const core::SolverError& e) {
    row.status = "timeout";
    out->note = e.what();
  } catch (const core::UsageError& e) {  // the start or goal lies in an inflated rectangle
    row.status = "invalid";
    out->note = e.what();
  } catch (const core::Error& e) {
    row.status = "error";
    out->note = e.what();
  }
  row.seconds = SecondsSince(t0);
}

}  // namespace

void RunFlags::Register(CLI::App* app) {
  app->add_option("--map", job.map, "Map YAML or MovingAI .map")->required();
  app->add_option("--query", job.query, "Query id, the row's query column")->required();
  app->add_option("--algo", job.algo, "Planner")->capture_default_str();
  app->add_option("--start", start, "Start X,Y in metres")->required();
  app->add_option("--goal", goal, "Goal X,Y in metres")->required();
  app->add_option("--optimum", optimum, "The published optimal length, for the ratio column")
      ->check(autonav::app::AtLeast(0));
  app->add_option("--inflate", job.inflate, "Robot radius in metres")
      ->capture_default_str()
      ->check(autonav::app::AtLeast(0));
  app->add_option("--max-step", job.max_step, "smt: move limit per axis in metres")
      ->check(autonav::app::AtLeast(0));
  app->add_option("--repeat", job.repeat, "Which repeat this is (the row's repeat column)")
      ->capture_default_str()
      ->check(autonav::app::AtLeast(1));
  app->add_option("--param", params, "Planner parameter KEY=VALUE (repeatable)");
  app->add_flag("--no-time", job.no_time, "Leave seconds, setup_seconds and peak_rss_kb empty");
}

Job RunFlags::Finish() const {
  Job j = job;
  j.start = app::ParsePoint(start, "--start");
  j.goal = app::ParsePoint(goal, "--goal");
  j.params = app::ParamPairs(params);
  if (optimum >= 0) j.optimum = optimum;
  return j;
}

JobOutcome RunJob(const Job& job) {
  io::CheckCsvField("map path", job.map);
  io::CheckCsvField("query id", job.query);
  plan::ConfigurePlanner(job.algo, job.params);  // unknown names and keys fail before reading
  grid::Map map = io::ReadMap(job.map, job.max_cells);
  JobOutcome out;
  io::ResultRow& row = out.row;
  row.map = job.map;
  row.query = job.query;
  row.planner = job.algo;
  row.repeat = job.repeat;
  row.start = job.start;
  row.goal = job.goal;
  row.optimum = job.optimum;
  try {
    job.algo == "smt" ? RunSmt(job, map, &out) : RunClassic(job, map, &out);
  } catch (const std::bad_alloc&) {
    row.status = "error";
    row.length.reset();
    out.note = "out of memory";
  }
  if (row.length && row.optimum) {
    if (*row.optimum > 0) row.ratio = *row.length / *row.optimum;
    if (*row.optimum == 0 && *row.length == 0) row.ratio = 1;
  }
  if (job.no_time) {
    row.seconds.reset();
    row.setup_seconds.reset();
  } else {
    row.peak_rss_kb = PeakRssKb();
  }
  return out;
}

long long PeakRssKb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // kB on Linux
}

}  // namespace autonav::bench
