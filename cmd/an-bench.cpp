// SPDX-License-Identifier: MIT
// an-bench: benchmark sweeps as job lines (one per map, query, planner and repeat), the
// executor of one job, and the merge and summary of their CSV rows.
#include <iostream>

#include "autonav/app/tool.h"
#include "autonav/bench/job_list.h"
#include "autonav/bench/row_stats.h"
#include "autonav/bench/run_job.h"
#include "autonav/bench/summary.h"
#include "autonav/io/bench_results.h"
#include "autonav/io/files.h"

using autonav::core::ExitCode;
namespace bench = autonav::bench;
namespace io = autonav::io;

namespace {

struct Flags {
  bench::JobsOptions jobs;
  bench::RunFlags run;
  std::vector<std::string> inputs;
  std::string output = "-", reference = "optimum";
};

ExitCode Jobs(const autonav::app::Tool& tool, const Flags& f) {
  bench::JobsOptions options = f.jobs;
  options.max_cells = tool.max_cells();
  std::vector<bench::Job> jobs = bench::MakeJobs(options);
  io::OutputFile out(f.output);
  for (const bench::Job& job : jobs) out.stream() << bench::JobLine(job, f.jobs.exe) << "\n";
  out.Commit();
  autonav::core::Stats stats;
  stats.Set("jobs", static_cast<long long>(jobs.size()));
  tool.WriteStats(stats);
  tool.Info(std::to_string(jobs.size()) + " jobs -> " + f.output);
  return ExitCode::kSuccess;
}

ExitCode Run(const autonav::app::Tool& tool, const Flags& f) {
  bench::Job job = f.run.Finish();
  job.max_cells = tool.max_cells();
  bench::JobOutcome outcome = bench::RunJob(job);
  io::OutputFile out(f.output);
  out.stream() << io::FormatResultRow(outcome.row) << "\n";
  out.Commit();
  autonav::core::Stats stats;
  bench::AddRowStats(outcome.row, &stats);
  tool.WriteStats(stats);
  if (!outcome.note.empty()) {
    tool.Warn(job.map + " query " + job.query + " " + job.algo + ": " + outcome.row.status + ": " +
              outcome.note);
  }
  return ExitCode::kSuccess;
}

ExitCode Merge(const autonav::app::Tool& tool, const Flags& f) {
  std::vector<io::ResultRow> rows = io::ReadResultFiles(f.inputs);
  io::OutputFile out(f.output);
  io::WriteResults(out.stream(), rows);
  out.Commit();
  autonav::core::Stats stats;
  stats.Set("rows", static_cast<long long>(rows.size()));
  tool.WriteStats(stats);
  tool.Info(std::to_string(rows.size()) + " rows from " + std::to_string(f.inputs.size()) +
            (f.inputs.size() == 1 ? " file" : " files") + " -> " + f.output);
  return ExitCode::kSuccess;
}

ExitCode Summary(const Flags& f) {
  std::vector<io::ResultRow> rows = io::ReadResultFiles(f.inputs);
  std::vector<bench::SummaryLine> lines = bench::Summarize(rows, f.reference);
  io::OutputFile out(f.output);
  bench::WriteSummary(out.stream(), lines, f.reference);
  out.Commit();
  return ExitCode::kSuccess;
}

}  // namespace

int main(int argc, char** argv) {
  autonav::app::Tool tool(
      "an-bench",
      "Benchmark sweeps that spread over cores, machines or a Slurm array (docs/bench.md).\n"
      "jobs: one self-contained `an-bench run ...` shell line per map, query, planner and repeat;\n"
      "run: one job in this process, one CSV row on stdout (no header), exit 0 whatever the\n"
      "planner answered; results merge by concatenation (`cat`, or merge for a checked file\n"
      "with its header); summary: a Markdown table per map and planner.\n"
      "`an-bench SUBCOMMAND --help` lists its options.",
      "  an-bench jobs --scen den011d.map.scen --algo astar,jps,theta -o jobs.txt\n"
      "  an-bench jobs --pairs bench/pairs-environment-1.txt --algo astar,visgraph,smt -o j.txt\n"
      "  an-bench jobs --map maps/environment-1.yaml --random 20 --seed 1 --inflate 0.2 -o j.txt\n"
      "  parallel --jobs 2 --keep-order < jobs.txt > rows.csv\n"
      "  an-bench merge rows.csv -o results.csv && an-bench summary results.csv\n"
      "  (an-bench header; cat out/*.csv) > results.csv\n");
  CLI::App& app = tool.app();
  app.require_subcommand(1, 1);
  app.fallthrough();
  Flags f;
  CLI::App* jobs = app.add_subcommand("jobs", "Write the job lines of a sweep");
  f.jobs.Register(jobs);
  tool.AddMapLimit(jobs);
  jobs->add_option("-o,--output", f.output, "Job lines; - for stdout")->capture_default_str();
  CLI::App* run = app.add_subcommand("run", "Run one job and print its CSV row");
  f.run.Register(run);
  tool.AddMapLimit(run);
  run->add_option("-o,--output", f.output, "The row; - for stdout")->capture_default_str();
  app.add_subcommand("header", "Print the results CSV's header line");
  CLI::App* merge = app.add_subcommand("merge", "Check result rows and write them with a header");
  merge->add_option("results", f.inputs, "Result CSVs (rows, with or without headers); - stdin")
      ->required();
  merge->add_option("-o,--output", f.output, "Merged CSV; - for stdout")->capture_default_str();
  CLI::App* summary = app.add_subcommand("summary", "Markdown table per map and planner");
  summary->add_option("results", f.inputs, "Result CSVs; - for stdin")->required();
  summary
      ->add_option("--reference", f.reference,
                   "Ratio of length to: optimum (the scenario's column) or a planner's length")
      ->capture_default_str();
  summary->add_option("-o,--output", f.output, "Markdown; - for stdout")->capture_default_str();

  return tool.Run(argc, argv, [&] {
    std::vector<io::NamedPath> inputs;
    for (const std::string& in : f.inputs) inputs.push_back({"the input " + in, in});
    tool.CheckPaths(inputs, {{"-o", f.output}});
    if (jobs->parsed()) return Jobs(tool, f);
    if (run->parsed()) return Run(tool, f);
    if (merge->parsed()) return Merge(tool, f);
    if (summary->parsed()) return Summary(f);
    std::cout << io::ResultHeader() << "\n";
    return ExitCode::kSuccess;
  });
}
