// SPDX-License-Identifier: MIT
// an-encode: writes "a safe way-point path exists" as an SMT-LIB formula.
#include <limits>
#include <optional>
#include <string>

#include "autonav/app/tool.h"
#include "autonav/core/format.h"
#include "autonav/io/files.h"
#include "autonav/io/obstacles_csv.h"
#include "autonav/io/smtlib_writer.h"
#include "autonav/smt/encode.h"
#include "autonav/smt/encoder.h"

using autonav::core::ExitCode;

namespace {

// "auto" or x0,y0,x1,y1.
std::optional<autonav::core::Rect> ParseBounds(const std::string& text) {
  if (text == "auto") return std::nullopt;
  double b[4];
  if (!autonav::core::ParseNumberList(text, 4, b)) {
    throw autonav::core::UsageError("--bounds: expected auto or x0,y0,x1,y1, got '" + text + "'");
  }
  return autonav::core::Rect{b[0], b[1], b[2], b[3]};
}

std::string EncodingHelp() {
  std::string help = "Encoding (smt/encodings.md):";
  for (const std::string& name : autonav::smt::EncoderNames()) {
    help += "\n  " + name + ": " + autonav::smt::MakeEncoder(name)->description();
  }
  return help;
}

constexpr int kNotGiven = std::numeric_limits<int>::min();

// The command line as given; Resolve() turns it into EncodeOptions.
struct Flags {
  std::string obstacles_path;
  std::string start;
  std::string goal;
  std::string bounds = "auto";
  std::string output = "-";
  bool prune = false;
  bool no_prune = false;
  std::string metric;  // empty: not given
  int polygon = kNotGiven;
  autonav::smt::EncodeOptions options;

  void Register(CLI::App& app) {
    app.add_option("obstacles", obstacles_path,
                   "Obstacle CSV (id,xmin,ymin,xmax,ymax); - for stdin")
        ->required();
    app.add_option("--start", start, "Start X,Y in metres")->required();
    app.add_option("--goal", goal, "Goal X,Y in metres")->required();
    app.add_option("--steps", options.steps, "Number of moves M (way-points 0..M)")->required();
    app.add_option("--max-step", options.max_step, "Each move is shorter than this per axis (m)")
        ->required();
    app.add_option("--inflate", options.inflate, "Robot radius R in metres")->required();
    app.add_option("--margin", options.margin, "Extra clearance beyond --inflate (m)")
        ->capture_default_str();
    app.add_option("--bounds", bounds,
                   "Map extent: auto (the CSV's '# bounds=', else a box around obstacles, start "
                   "and goal) or x0,y0,x1,y1")
        ->capture_default_str();
    app.add_option("--encoding", options.encoding, EncodingHelp())->capture_default_str();
    app.add_flag("--prune", prune,
                 "Leave out (segment, obstacle) pairs that reachability rules out (exact; default "
                 "for lra-faces)");
    app.add_flag("--no-prune", no_prune, "Constrain every pair (default for nra-paper)");
    app.add_option("--objective", options.objective,
                   "none, or length: minimise the path length with (minimize ...) (OMT; z3 only)")
        ->capture_default_str();
    app.add_option("--metric", metric,
                   "Length for --objective length: euclid (a --polygon-gon bound, error "
                   "1/cos(pi/K) - 1), l1 or linf (exact) [default: euclid]");
    app.add_option("--polygon", polygon,
                   "Sides K of the polygon bounding each segment's Euclidean length [default: 16]");
    app.add_option("-o,--output", output, "Formula file; - for stdout")->capture_default_str();
  }

  autonav::smt::EncodeOptions Resolve() const {
    autonav::smt::EncodeOptions o = options;
    o.start = autonav::app::ParsePoint(start, "--start");
    o.goal = autonav::app::ParsePoint(goal, "--goal");
    o.bounds = ParseBounds(bounds);
    if (prune && no_prune) throw autonav::core::UsageError("--prune and --no-prune conflict");
    if (prune || no_prune) o.prune = prune;
    if ((!metric.empty() || polygon != kNotGiven) && o.objective != "length") {
      throw autonav::core::UsageError("--metric and --polygon need --objective length");
    }
    if (polygon != kNotGiven && !metric.empty() && metric != "euclid") {
      throw autonav::core::UsageError("--polygon applies to --metric euclid only");
    }
    if (!metric.empty()) o.metric = metric;
    if (polygon != kNotGiven) o.polygon = polygon;
    autonav::smt::MakeEncoder(o.encoding);  // an unknown name fails before any input is read
    return o;
  }
};

std::string Summary(const autonav::smt::EncodeResult& r, const std::string& output) {
  const auto& c = r.counts;
  const auto& p = r.problem;
  return p.options.encoding + " (" + r.formula.logic + "): " + std::to_string(c.variables) +
         " variables, " + std::to_string(c.assertions) + " assertions, " + std::to_string(c.atoms) +
         " atoms; " + std::to_string(p.pairs.size()) + " of " + std::to_string(p.pair_total()) +
         " (segment, obstacle) pairs" + (p.pruned ? " after pruning" : "") + " -> " + output;
}

std::string BoundsLine(const autonav::smt::Problem& p) {
  auto text = [](const autonav::core::Rect& r) {
    using autonav::core::FormatFixed;
    return FormatFixed(r.xmin, 9) + "," + FormatFixed(r.ymin, 9) + "," + FormatFixed(r.xmax, 9) +
           "," + FormatFixed(r.ymax, 9);
  };
  return "bounds " + text(p.map_bounds) + " (" + p.bounds_origin + "), way-points in " +
         text(p.waypoint_bounds);
}

}  // namespace

int main(int argc, char** argv) {
  autonav::app::Tool tool(
      "an-encode",
      "Encode a safe way-point path among obstacle rectangles as an SMT-LIB formula: way-points\n"
      "x_t, y_t for t = 0..steps start at --start, reach --goal and stay, move less than\n"
      "--max-step per axis, keep a disc of radius --inflate (+ --margin) inside the bounds and\n"
      "off every obstacle. Solve it with an-solve, z3 or cvc5; read it back with an-extract.",
      "  an-encode obstacles.csv --start 1,1 --goal 9,9 --steps 8 --max-step 1.5 --inflate 0.2 "
      "-o plan.smt2\n"
      "  an-encode obstacles.csv --start 1,1 --goal 9,9 --steps 8 --max-step 1.5 --inflate 0.2 "
      "--encoding nra-paper | z3 -in\n");
  Flags flags;
  flags.Register(tool.app());

  return tool.Run(argc, argv, [&] {
    tool.CheckPaths({{"the obstacles", flags.obstacles_path}}, {{"-o", flags.output}});
    autonav::smt::EncodeOptions options = flags.Resolve();
    autonav::io::InputFile in(flags.obstacles_path);
    autonav::core::Obstacles obstacles = autonav::io::ReadObstacles(in.stream(), in.name());
    autonav::smt::EncodeResult result = autonav::smt::Encode(options, obstacles, in.name());

    autonav::io::OutputFile out(flags.output);
    autonav::io::WriteSmtLib(out.stream(), result.formula);
    out.Commit();
    for (const std::string& w : result.warnings) tool.Warn(w);
    autonav::core::Stats stats;
    autonav::smt::AddEncodeStats(result, &stats);
    tool.WriteStats(stats);
    if (tool.verbose()) tool.Info(BoundsLine(result.problem));
    tool.Info(Summary(result, flags.output));
    return ExitCode::kSuccess;
  });
}
