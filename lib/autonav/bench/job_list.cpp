// SPDX-License-Identifier: MIT
#include "autonav/bench/job_list.h"

#include <filesystem>
#include <utility>

#include "autonav/app/checks.h"
#include "autonav/bench/queries.h"
#include "autonav/core/error.h"
#include "autonav/io/bench_results.h"
#include "autonav/plan/plan.h"

namespace autonav::bench {
namespace {

using Params = std::vector<std::pair<std::string, std::string>>;

// --param ALGO:KEY=VALUE, checked against the planner's parameters.
std::vector<Params> PlannerParams(const JobsOptions& o) {
  std::vector<Params> params(o.algos.size());
  for (const std::string& p : o.params) {
    size_t colon = p.find(':'), eq = p.find('=', colon == std::string::npos ? 0 : colon);
    if (colon == std::string::npos || colon == 0 || eq == std::string::npos || eq == colon + 1) {
      throw core::UsageError("--param: expected ALGO:KEY=VALUE, got '" + p + "'");
    }
    std::string algo = p.substr(0, colon);
    size_t k = 0;
    while (k < o.algos.size() && o.algos[k] != algo) ++k;
    if (k == o.algos.size())
      throw core::UsageError("--param " + p + ": " + algo + " is not in --algo");
    params[k].emplace_back(p.substr(colon + 1, eq - colon - 1), p.substr(eq + 1));
    plan::ConfigurePlanner(algo, params[k]);  // an unknown key or a bad value fails here
  }
  return params;
}

std::vector<BenchQuery> Queries(const JobsOptions& o) {
  if (o.random > 0 && o.maps.empty()) throw core::UsageError("--random N needs --map MAP...");
  if (o.random == 0 && !o.maps.empty()) {
    throw core::UsageError(
        "--map names the maps of --random N (scenarios and pairs files name their own maps)");
  }
  if (o.scens.empty() && o.pairs.empty() && o.random == 0) {
    throw core::UsageError("no queries: give --scen SCEN, --pairs FILE or --map MAP --random N");
  }
  std::vector<BenchQuery> queries;
  auto add = [&](std::vector<BenchQuery> more) {
    for (BenchQuery& q : more) queries.push_back(std::move(q));
  };
  for (const std::string& s : o.scens) add(ScenarioQueries(s, "", o.max_cells));
  for (const std::string& p : o.pairs) add(PairsQueries(p));
  for (const std::string& m : o.maps)
    add(RandomQueries(m, o.random, o.seed, o.inflate, o.max_cells));
  return queries;
}

}  // namespace

void JobsOptions::Register(CLI::App* app) {
  app->add_option("--scen", scens, "MovingAI scenario (repeatable; its map is found beside it)");
  app->add_option("--pairs", pairs, "Pairs file: name map start goal steps max_step inflate");
  app->add_option("--map", maps, "Map of the --random queries (repeatable)");
  // Counts are bounded: --random 1e9 drew queries until the memory ran out.
  app->add_option("--random", random, "Random connected queries per --map")
      ->check(autonav::app::Within(0, 100000));
  app->add_option("--seed", seed, "Seed of the --random queries")->capture_default_str();
  app->add_option("--inflate", inflate, "Robot radius of the --random queries, m")
      ->capture_default_str()
      ->check(autonav::app::AtLeast(0));
  app->add_option("--max-step", max_step, "smt: move limit per axis (m) of scen/random queries")
      ->check(autonav::app::AtLeast(0));
  app->add_option(
         "--algo", algos,
         "Planners, comma-separated: " +
             [] {
               std::string names;
               for (const std::string& n : plan::PlannerNames())
                 names += (names.empty() ? "" : ",") + n;
               return names;
             }())
      ->delimiter(',')
      ->capture_default_str();
  app->add_option("--param", params, "ALGO:KEY=VALUE, a planner parameter (repeatable)");
  app->add_option("--repeat", repeat, "Jobs per (query, planner), for timing")
      ->capture_default_str()
      ->check(autonav::app::Within(1, 10000));
  app->add_flag("--no-time", no_time, "Jobs leave time and memory empty (deterministic rows)");
  app->add_flag("--absolute", absolute, "Write absolute map paths");
  app->add_option("--exe", exe, "Command that starts each job line")->capture_default_str();
}

std::vector<Job> MakeJobs(const JobsOptions& o) {
  for (const std::string& a : o.algos) plan::MakePlanner(a);  // an unknown name lists the valid
  std::vector<Params> params = PlannerParams(o);
  std::vector<Job> jobs;
  for (const BenchQuery& q : Queries(o)) {
    io::CheckCsvField("map path", q.map);
    io::CheckCsvField("query id", q.id);
    for (size_t k = 0; k < o.algos.size(); ++k) {
      Job job;
      job.map = o.absolute ? std::filesystem::absolute(q.map).lexically_normal().string() : q.map;
      job.query = q.id;
      job.algo = o.algos[k];
      job.start = q.start;
      job.goal = q.goal;
      job.optimum = q.optimum;
      job.inflate = q.inflate;
      job.params = params[k];
      job.no_time = o.no_time;
      job.max_cells = o.max_cells;
      if (job.algo == "smt") {
        job.max_step = q.max_step.value_or(o.max_step);
        if (!(job.max_step > 0)) {
          throw core::UsageError(
              "smt needs --max-step V (m per move) for scenario and random queries");
        }
      }
      for (int r = 1; r <= o.repeat; ++r) {
        job.repeat = r;
        jobs.push_back(job);
      }
    }
  }
  return jobs;
}

}  // namespace autonav::bench
