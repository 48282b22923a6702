// SPDX-License-Identifier: MIT
#include "autonav/smt/encode.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "autonav/core/format.h"
#include "autonav/io/formula_header.h"
#include "autonav/smt/encoder.h"
#include "autonav/smt/objective.h"

namespace autonav::smt {
namespace {

std::string Num(double v) { return core::FormatFixed(v); }
std::string Point(core::Vec2 p) { return "(" + Num(p.x) + ", " + Num(p.y) + ")"; }

io::FormulaHeader Header(const Problem& p, const std::string& encoding) {
  io::FormulaHeader h;
  h.encoding = encoding;
  h.steps = p.options.steps;
  h.start = p.options.start;
  h.goal = p.options.goal;
  h.max_step = p.options.max_step;
  h.inflate = p.options.inflate;
  h.margin = p.options.margin;
  h.bounds = p.map_bounds;
  h.obstacles = p.obstacle_count;
  return h;
}

std::string InfeasibleWarning(const Problem& p) {
  const EncodeOptions& o = p.options;
  double linf = std::max(std::fabs(o.goal.x - o.start.x), std::fabs(o.goal.y - o.start.y));
  return "the goal is " + Num(linf) + " m away along one axis but " + std::to_string(o.steps) +
         " moves of less than " + Num(o.max_step) + " m cover less than " +
         Num(o.steps * o.max_step) + " m: the formula is unsatisfiable (raise --steps)";
}

std::vector<std::string> Comments(const Problem& p, const FormulaCounts& c) {
  const EncodeOptions& o = p.options;
  std::vector<std::string> lines = {
      "Safe way-point path for a disc of radius " + Num(o.inflate) + " m, kept " + Num(o.margin) +
          " m further from obstacles,",
      "from " + Point(o.start) + " to " + Point(o.goal) + " in " + std::to_string(o.steps) +
          " moves of less than " + Num(o.max_step) + " m along each axis, among " +
          std::to_string(p.obstacle_count) + " obstacles of " + p.source + ".",
      "Counts: " + std::to_string(c.variables) + " variables, " + std::to_string(c.assertions) +
          " assertions, " + std::to_string(c.atoms) + " atoms (comparisons, each occurrence once).",
      "Constraints: " + std::to_string(p.pairs.size()) + " of " + std::to_string(p.pair_total()) +
          " (segment, obstacle) pairs" +
          (!p.pruned ? " (no pruning)."
           : o.geodesic_band
               ? " in the geodesic band (a relaxation: a plan is checked against every pair)."
               : " after reachability pruning."),
  };
  if (o.objective == "length") {
    std::string metric = o.metric == "euclid"
                             ? "Euclidean, bounded by a " + std::to_string(o.polygon) +
                                   "-gon (within a factor 1 + " +
                                   core::FormatFixed(LengthObjectiveError(o), 6) + ")"
                             : o.metric + ", exact";
    lines.push_back("Objective: minimise the path length (" + metric + "); OMT, for z3.");
  }
  if (p.trivially_infeasible) lines.push_back("Warning: " + InfeasibleWarning(p) + ".");
  return lines;
}

}  // namespace

EncodeResult Encode(const EncodeOptions& options, const core::Obstacles& obstacles,
                    const std::string& source) {
  std::unique_ptr<Encoder> encoder = MakeEncoder(options.encoding);
  bool prune = options.prune.value_or(encoder->prunes_by_default());
  EncodeResult result;
  result.problem = MakeProblem(options, obstacles, source, prune);
  result.formula = encoder->Encode(result.problem);
  AddLengthObjective(result.problem, &result.formula);
  result.formula.source = "Autonav an-encode: safe way-point path among axis-aligned obstacles (" +
                          source + "), encoding " + encoder->name();
  result.formula.header = io::FormatFormulaHeader(Header(result.problem, encoder->name()));
  result.counts = CountFormula(result.formula);
  result.formula.comments = Comments(result.problem, result.counts);
  if (result.problem.trivially_infeasible) {
    result.warnings.push_back(InfeasibleWarning(result.problem));
  }
  return result;
}

void AddEncodeStats(const EncodeResult& r, core::Stats* stats) {
  const Problem& p = r.problem;
  stats->Set("encoding", p.options.encoding);
  stats->Set("logic", r.formula.logic);
  stats->Set("steps", static_cast<long long>(p.options.steps));
  stats->Set("obstacles", static_cast<long long>(p.obstacle_count));
  stats->Set("pruned", p.pruned);
  stats->Set("pairs_total", static_cast<long long>(p.pair_total()));
  stats->Set("pairs_constrained", static_cast<long long>(p.pairs.size()));
  if (p.pruned) stats->Set("pairs_box_pruned", p.box_pairs);
  if (p.geodesic_cell > 0) {
    stats->Set("geodesic_cell", p.geodesic_cell);
    stats->Set("geodesic_split", static_cast<long long>(p.geodesic_split));
  }
  stats->Set("variables", r.counts.variables);
  stats->Set("assertions", r.counts.assertions);
  stats->Set("atoms", r.counts.atoms);
  stats->Set("trivially_unsat", p.trivially_infeasible);
  if (p.options.objective == "length") {
    stats->Set("objective", p.options.objective);
    stats->Set("metric", p.options.metric);
  }
}

}  // namespace autonav::smt
