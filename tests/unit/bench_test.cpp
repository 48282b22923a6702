// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "autonav/bench/job.h"
#include "autonav/bench/job_list.h"
#include "autonav/bench/queries.h"
#include "autonav/bench/run_job.h"
#include "autonav/bench/summary.h"
#include "autonav/core/error.h"
#include "autonav/io/bench_results.h"
#include "error_of.h"

namespace autonav::bench {
namespace {

using testing::ErrorOf;

const std::string kData = AUTONAV_TEST_DATA;

// The words /bin/sh makes of `line`, NUL-separated so that a word may hold a line break.
std::vector<std::string> ShellWords(const std::string& line) {
  std::string script = "set -- " + line + "; printf '%s\\0' \"$@\"";
  FILE* p = popen(("sh -c " + ShellQuote(script)).c_str(), "r");
  std::string out;
  for (int c; (c = std::fgetc(p)) != EOF;) out += static_cast<char>(c);
  pclose(p);
  std::vector<std::string> words;
  for (size_t b = 0, e; (e = out.find('\0', b)) != std::string::npos; b = e + 1) {
    words.push_back(out.substr(b, e - b));
  }
  return words;
}

Job WeirdJob() {
  Job job;
  job.map = "maps/it's a \"map\" $HOME `x`;\n*.yaml";
  job.query = "A-E";
  job.algo = "smt";
  job.start = {-1.25, 2};
  job.goal = {9.5, -0.000125};
  job.optimum = 12.5;
  job.inflate = 0.2;
  job.max_step = 2;
  job.repeat = 3;
  job.params = {{"timeout", "30"}, {"lazy", "1"}};
  job.no_time = true;
  return job;
}

TEST(BenchJobTest, ShellQuoteLeavesPlainWordsAlone) {
  EXPECT_EQ(ShellQuote("--map=maps/environment-1.yaml"), "--map=maps/environment-1.yaml");
  EXPECT_EQ(ShellQuote("--start=-1.5,2"), "--start=-1.5,2");
  EXPECT_EQ(ShellQuote(""), "''");
  EXPECT_EQ(ShellQuote("a b"), "'a b'");
  EXPECT_EQ(ShellQuote("it's"), "'it'\\''s'");
  EXPECT_EQ(ShellQuote("$HOME"), "'$HOME'");
}

TEST(BenchJobTest, JobLineRoundTripsThroughTheShellAndTheRunParser) {
  Job job = WeirdJob();
  std::vector<std::string> words = ShellWords(JobLine(job, "/opt/an bench/an-bench"));
  std::vector<std::string> expected = {"/opt/an bench/an-bench", "run"};
  for (const std::string& a : JobArguments(job)) expected.push_back(a);
  ASSERT_EQ(words, expected);

  CLI::App app;
  RunFlags flags;
  flags.Register(&app);
  std::vector<std::string> args(words.rbegin(), words.rend() - 2);  // CLI11 wants them reversed
  app.parse(args);
  Job back = flags.Finish();
  EXPECT_EQ(back.map, job.map);
  EXPECT_EQ(back.query, job.query);
  EXPECT_EQ(back.algo, job.algo);
  EXPECT_EQ(back.start, job.start);
  EXPECT_EQ(back.goal, job.goal);
  EXPECT_EQ(back.optimum, job.optimum);
  EXPECT_EQ(back.inflate, job.inflate);
  EXPECT_EQ(back.max_step, job.max_step);
  EXPECT_EQ(back.repeat, job.repeat);
  EXPECT_EQ(back.params, job.params);
  EXPECT_EQ(back.no_time, job.no_time);
}

TEST(BenchJobTest, MakeJobsIsQueriesTimesPlannersTimesRepeats) {
  JobsOptions o;
  o.scens = {kData + "/movingai/tiny.map.scen"};
  o.algos = {"astar", "jps"};
  o.repeat = 2;
  std::vector<Job> jobs = MakeJobs(o);
  ASSERT_EQ(jobs.size(), 9u * 2 * 2);
  EXPECT_EQ(jobs[0].algo, "astar");
  EXPECT_EQ(jobs[0].repeat, 1);
  EXPECT_EQ(jobs[1].repeat, 2);
  EXPECT_EQ(jobs[2].algo, "jps");
  EXPECT_EQ(jobs[4].query, "1");
  // Query 0 of tiny.map.scen: (0, 0) to (9, 0), rows counted from the top of an 8-row map.
  EXPECT_EQ(jobs[0].start, (core::Vec2{0.5, 7.5}));
  EXPECT_EQ(jobs[0].goal, (core::Vec2{9.5, 7.5}));
  EXPECT_EQ(jobs[0].optimum, 15.242641);
  EXPECT_EQ(jobs[0].map, kData + "/movingai/tiny.map");
}

TEST(BenchJobTest, MakeJobsRefusesBadCombinations) {
  JobsOptions o;
  EXPECT_NE(ErrorOf([&] { MakeJobs(o); }).find("no queries"), std::string::npos);
  o.scens = {kData + "/movingai/tiny.map.scen"};
  o.algos = {"astar", "dfs"};
  EXPECT_NE(ErrorOf([&] { MakeJobs(o); }).find("unknown planner 'dfs'"), std::string::npos);
  o.algos = {"smt"};
  EXPECT_NE(ErrorOf([&] { MakeJobs(o); }).find("smt needs --max-step"), std::string::npos);
  o.algos = {"astar"};
  o.params = {"astar:speed=2"};
  EXPECT_NE(ErrorOf([&] { MakeJobs(o); }).find("astar has the parameters weight"),
            std::string::npos);
  o.params = {"jps:weight=2"};
  EXPECT_NE(ErrorOf([&] { MakeJobs(o); }).find("jps is not in --algo"), std::string::npos);
  o.params = {"weight=2"};
  EXPECT_NE(ErrorOf([&] { MakeJobs(o); }).find("expected ALGO:KEY=VALUE"), std::string::npos);
  o.params = {};
  o.maps = {kData + "/maps/door.yaml"};
  EXPECT_NE(ErrorOf([&] { MakeJobs(o); }).find("--map names the maps of --random"),
            std::string::npos);
}

TEST(BenchQueriesTest, RandomQueriesAreSeededAndConnected) {
  std::string door = kData + "/maps/door.yaml";
  std::vector<BenchQuery> a = RandomQueries(door, 5, 7, 0.1);
  std::vector<BenchQuery> b = RandomQueries(door, 5, 7, 0.1);
  std::vector<BenchQuery> c = RandomQueries(door, 5, 8, 0.1);
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a[0].id, "r7-1");
  EXPECT_EQ(a[4].id, "r7-5");
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].start, b[k].start);
    EXPECT_EQ(a[k].goal, b[k].goal);
    EXPECT_NE(a[k].start, a[k].goal);
  }
  EXPECT_NE(a[0].start, c[0].start);
  // Every query is solvable: its start and goal lie in one region.
  for (const BenchQuery& q : a) {
    Job job;
    job.map = door;
    job.query = q.id;
    job.start = q.start;
    job.goal = q.goal;
    job.inflate = q.inflate;
    EXPECT_EQ(RunJob(job).row.status, "ok") << q.id;
  }
}

TEST(BenchRunTest, StatusesOfOneJob) {
  Job job;
  job.map = kData + "/movingai/tiny.map";
  job.query = "0";
  job.algo = "jps";
  job.start = {0.5, 7.5};
  job.goal = {9.5, 7.5};
  job.optimum = 15.242641;
  JobOutcome ok = RunJob(job);
  EXPECT_EQ(ok.row.status, "ok");
  EXPECT_NEAR(*ok.row.length, 15.242641, 1e-6);
  EXPECT_NEAR(*ok.row.ratio, 1, 1e-6);
  EXPECT_TRUE(ok.row.seconds && ok.row.setup_seconds && ok.row.peak_rss_kb);
  EXPECT_GT(*ok.row.expanded, 0);

  job.no_time = true;
  job.start = {2.5, 7.5};  // '@' in the top row
  JobOutcome invalid = RunJob(job);
  EXPECT_EQ(invalid.row.status, "invalid");
  EXPECT_FALSE(invalid.row.length || invalid.row.ratio || invalid.row.seconds ||
               invalid.row.peak_rss_kb);
  EXPECT_NE(invalid.note, "");

  job.map = kData + "/maps/sealed.yaml";
  job.start = {0.3, 1};
  job.goal = {1.7, 1};
  job.optimum.reset();
  EXPECT_EQ(RunJob(job).row.status, "no-path");

  job.algo = "dfs";
  EXPECT_NE(ErrorOf([&] { RunJob(job); }).find("unknown planner 'dfs'"), std::string::npos);
  job.algo = "astar";
  job.map = "no-such-map.yaml";
  EXPECT_NE(ErrorOf([&] { RunJob(job); }).find("no-such-map.yaml"), std::string::npos);
  job.map = "a,b.yaml";
  EXPECT_NE(ErrorOf([&] { RunJob(job); }).find("cannot be a field"), std::string::npos);
}

io::ResultRow Row(std::string planner, std::string query, std::string status, double length,
                  double seconds, int repeat = 1) {
  io::ResultRow r;
  r.map = "m";
  r.query = std::move(query);
  r.planner = std::move(planner);
  r.repeat = repeat;
  r.status = std::move(status);
  if (r.status == "ok") r.length = length;
  r.optimum = 10;
  r.seconds = seconds;
  r.expanded = std::llround(seconds * 1000);
  r.peak_rss_kb = 100 + repeat;
  return r;
}

TEST(BenchSummaryTest, Medians) {
  EXPECT_FALSE(Median({}));
  EXPECT_EQ(*Median({3, 1, 2}), 2);
  EXPECT_EQ(*Median({4, 1, 3, 2}), 2.5);
}

TEST(BenchSummaryTest, PerMapAndPlanner) {
  std::vector<io::ResultRow> rows = {
      // astar: three queries; q1's repeats take the median time (2 of 1, 2, 30).
      Row("astar", "q1", "ok", 10, 0.001), Row("astar", "q1", "ok", 10, 0.002, 2),
      Row("astar", "q1", "ok", 10, 0.030, 3), Row("astar", "q2", "ok", 12, 0.004),
      Row("astar", "q3", "ok", 11, 0.003),
      // theta: q2 failed in one repeat, so it is not solved.
      Row("theta", "q1", "ok", 9, 0.010), Row("theta", "q2", "ok", 11, 0.020),
      Row("theta", "q2", "timeout", 0, 0.5, 2), Row("theta", "q3", "ok", 10.5, 0.040)};
  std::vector<SummaryLine> lines = Summarize(rows);
  ASSERT_EQ(lines.size(), 2u);
  const SummaryLine& a = lines[0];
  EXPECT_EQ(a.planner, "astar");
  EXPECT_EQ(a.solved, 3);
  EXPECT_EQ(a.queries, 3);
  EXPECT_DOUBLE_EQ(*a.median_seconds, 0.003);  // of 0.002, 0.004, 0.003
  EXPECT_DOUBLE_EQ(*a.median_ratio, 1.1);      // of 1, 1.2, 1.1
  EXPECT_DOUBLE_EQ(*a.max_ratio, 1.2);
  EXPECT_EQ(*a.max_peak_rss_kb, 103);
  const SummaryLine& t = lines[1];
  EXPECT_EQ(t.solved, 2);
  EXPECT_EQ(t.queries, 3);
  EXPECT_DOUBLE_EQ(*t.median_seconds, 0.025);  // of 0.010 and 0.040
  EXPECT_DOUBLE_EQ(*t.median_ratio, 0.975);    // of 0.9 and 1.05

  // Against astar's lengths instead of the optimum column.
  lines = Summarize(rows, "astar");
  EXPECT_DOUBLE_EQ(*lines[0].max_ratio, 1);
  EXPECT_DOUBLE_EQ(*lines[1].median_ratio, 0.5 * (0.9 + 10.5 / 11));
  EXPECT_NE(ErrorOf([&] { Summarize(rows, "jps"); }).find("no rows of that planner"),
            std::string::npos);

  std::ostringstream md;
  WriteSummary(md, Summarize(rows));
  EXPECT_EQ(md.str(),
            "| map | planner | solved | median ms | median setup ms | median / optimum | max / "
            "optimum | median expanded | peak RSS kB |\n"
            "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n"
            "| m | astar | 3/3 | 3 | - | 1.1 | 1.2 | 3 | 103 |\n"
            "| m | theta | 2/3 | 25 | - | 0.975 | 1.05 | 25 | 102 |\n");
}

}  // namespace
}  // namespace autonav::bench
