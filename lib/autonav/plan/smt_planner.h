// SPDX-License-Identifier: MIT
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "autonav/core/obstacles.h"
#include "autonav/core/stats.h"
#include "autonav/grid/map.h"
#include "autonav/plan/grid_graph.h"
#include "autonav/plan/planner.h"
#include "autonav/smt/formula.h"
#include "autonav/smt/problem.h"
#include "autonav/smt/solver.h"

namespace autonav::plan {

// How the SMT planner runs (docs/smt-planner.md). The numeric fields are doubles so that
// `--param KEY=VALUE` can set them through the planner's ParamSet.
struct SmtPlanOptions {
  std::string encoding = "lra-faces";
  std::string solver = "z3";  // smt::MakeSolver name: built-in z3 or a command
  std::string keep_formulas;  // directory for every formula and response tried; "" for none
  std::string map_name = "map";
  std::string objective = "none";  // "length": the plan's M formula again, minimising length
  std::string metric = "euclid";   // an-encode --metric for --objective length
  double timeout = 0;              // seconds per solver query; 0 for none
  double max_step = 0;             // V: each move is shorter than this along both axes (required)
  double steps = 0;                // M; 0 searches the smallest M with a plan (--steps auto)
  double max_steps = 64;           // --steps auto gives up above this M
  double margin = 1e-3;            // clearance beyond the robot radius, as an-encode --margin
  // --steps auto: 1 asks first at the M of the visibility-graph path (its segments cut into
  // moves), which is usually sat and close to the minimum, so that the search bisects from there
  // instead of doubling past the minimum into formulas twice the size.
  double hint = 1;
  // --steps auto from the hint with the built-in z3 (not lazy): 1 encodes once, at the hint plus
  // 2 + hint/32 moves, and asks "at most M moves" of that formula in one z3 context by
  // assumptions (check-sat-assuming), which keeps what z3 learnt from one M to the next; a
  // larger M than that formula's gets a formula of its own. 0: one formula per M.
  double incremental = 1;
  double lazy = 0;      // 1: encode only the obstacles near a candidate path, add hit ones
  double near = 0;      // lazy: "near" is within this distance; 0 means max_step
  double shortcut = 1;  // 1: drop way-points while an-check stays green
  double explain = 1;   // 1: ask for an unsat core when there is no plan
  // --objective length: the objective query has M + objective_steps moves (M the minimal M),
  // so that the plan has way-points to spare for the corners of the shortest path.
  double objective_steps = 2;
  // --objective length: up to this many convex refinements, each the objective query with every
  // disjunction fixed to the disjunct the previous plan satisfies (an LP); 0 for none.
  double refine = 20;
  // --objective length: up to this many bound-tightening queries after the OMT answer, each the
  // objective query plus "length < (1 - tighten_step) * the best plan's length", until unsat or
  // a query takes longer than tighten_timeout seconds (z3's OMT can stop above the optimum).
  double tighten = 10;
  double tighten_step = 0.01;
  double tighten_timeout = 2;
};

// One formula the planner solved.
struct SmtQuery {
  int steps = 0;
  int round = 0;           // lazy round, from 1; 0 when not lazy
  bool optimize = false;   // with the --objective
  std::string refinement;  // "bound<i>" or "lp<i>" after --objective's query; "" otherwise
  int obstacles = 0;       // rectangles in this formula
  smt::FormulaCounts counts;
  std::string answer;   // smt::StatusName
  double seconds = 0;   // the solver's wall-clock time
  std::string formula;  // the kept file, "" without --keep-formulas
};

// What the last Solve() did, for --stats and messages.
struct SmtReport {
  std::vector<SmtQuery> queries;
  int obstacles = 0;          // rectangles of the map (an-analyze --method cover)
  int linf_bound = 0;         // the smallest M with M * max_step > L-inf(start, goal)
  int lower_bound = 0;        // the larger of linf_bound and smt::GeodesicStepBound
  int upper_hint = 0;         // M of the visibility-graph path (SmtPlanOptions::hint); 0 for none
  int incremental_steps = 0;  // M of the formula asked by assumptions (incremental); 0: none
  int steps = -1;             // M of the plan; -1 when there is none
  bool minimal = false;       // M - 1 moves have no plan: unsat was proved or M is the lower bound
  int rounds = 0;             // lazy rounds at the final M
  int refinements = 0;        // lazy: times a plan hit unencoded obstacles and they were added
  int encoded = 0;            // rectangles in the final formula
  int waypoints_before_shortcut = 0;
  bool optimized = false;       // the plan came from the --objective length query
  int objective_steps = 0;      // M of the objective query
  double objective_length = 0;  // length of the objective query's plan, before refinement
  int refinements_lp = 0;       // convex refinements that shortened the plan
  int tightenings = 0;          // bound-tightening queries that found a shorter plan
  std::string tighten_end;      // how the tightening ended: "unsat", "timeout", "rounds", ...
  double refined_length = 0;    // length after them, before the shortcut
  std::string check;            // an-check's verdict on the plan: "valid" or its message
  // When there is no plan: the unsat core of the decisive query and what its names stand for.
  std::vector<std::string> core;
  std::vector<int> core_obstacles;  // indices into obstacles()
  bool core_bounds = false;         // a map-boundary assertion is in the core
  bool core_moves = false;          // a step-length assertion is in the core
  bool core_minimized = false;      // no obstacle can be left out (deletion-checked)
  std::string explanation;          // one line
};

// The SMT planner as a Planner: an-analyze --method cover, then an-encode, an-solve, an-extract
// and an-check's test, in-process with the same library code; with --steps auto it searches the
// smallest M, with lazy=1 it adds obstacles as the candidate plans hit them. Solve() throws
// core::SolverError when the solver gives no answer and core::UsageError when it cannot run.
class SmtPlanner : public Planner {
 public:
  explicit SmtPlanner(SmtPlanOptions options = {});
  std::string name() const override { return "smt"; }
  long long graph_nodes() const override { return static_cast<long long>(obstacles_.rects.size()); }
  long long graph_edges() const override { return -1; }
  // Takes the map from env.grid (its inflate is the robot radius).
  void Setup(const Environment& env) override;
  PlanResult Solve(const Query& query) override;

  // The same without a grid graph: the map (outliving the planner) and the robot radius.
  void SetMap(const grid::Map& map, double inflate, bool unknown_blocks);
  SmtPlanOptions& options() { return options_; }
  const SmtReport& report() const { return report_; }
  const core::Obstacles& obstacles() const { return obstacles_; }

 private:
  struct Attempt;
  Attempt Try(int steps, const Query& query, std::vector<char>* active);
  // `stem` names the kept files; "" for the search's own m<M>[-r<R>].
  Attempt SolveSubset(int steps, int round, const Query& query, const std::vector<int>& ids,
                      const std::string& stem = "");
  // Writes and solves `formula` (kept as `a.stem`.smt2); fills a.sat, a.plan and a.model.
  void SolveFormula(const smt::Formula& formula, const smt::FormulaCounts& counts, Attempt* a);
  // Books a solver's answer to a->text (kept as `path`, "-" when not kept): the query record,
  // the response file, a.sat, a.plan and a.model.
  void Record(const smt::SolveResult& solved, const smt::FormulaCounts& counts,
              const std::string& path, Attempt* a);
  smt::EncodeOptions EncodeOptionsFor(int steps, const Query& query) const;
  // SmtPlanOptions::incremental: the formula of `steps` moves over every obstacle, read into one
  // z3 context with an assumption within_<m> (way-point m is the goal) for each smaller m.
  void StartSession(int steps, const Query& query);
  Attempt SessionTry(int steps);
  smt::Term WithinSteps(int m) const;
  std::vector<int> AllObstacleIds() const;
  // --objective length's convex refinements of the objective query's plan.
  Attempt Refine(Attempt best);
  Attempt Tighten(Attempt best);
  void Explain(const Attempt& unsat, const Query& query);
  bool Core(const Attempt& unsat);
  std::vector<char> InitialSet(const Query& query);
  // The moves the visibility-graph path among the inflated rectangles needs, if there is one.
  std::optional<int> UpperHint(const Query& query, const core::Rect& bounds) const;
  core::Plan Shortcut(const core::Plan& plan) const;
  std::string Stem(int steps, int round) const;

  SmtPlanOptions options_;
  const grid::Map* map_ = nullptr;
  double inflate_ = 0;
  bool unknown_blocks_ = true;
  const GridGraph* grid_ = nullptr;
  std::unique_ptr<GridGraph> own_grid_;
  core::Obstacles obstacles_;
  std::vector<core::Rect> inflated_;  // every rectangle as the formula inflates it
  std::string source_;                // the obstacle file name formulas record
  bool lazy_files_ = false;
  bool search_tolerates_unknown_ = false;  // --steps auto: a timed-out query is not fatal
  // Lazy search: per M, the (segment, obstacle id) pairs kept beyond the geodesic band.
  std::map<int, std::set<std::pair<int, int>>> forced_;
  bool optimizing_ = false;                  // SolveSubset adds the objective
  std::unique_ptr<smt::Z3Session> session_;  // SmtPlanOptions::incremental
  int session_steps_ = 0;
  core::Vec2 session_goal_;
  std::string session_head_;       // the session's formula up to its last assertion
  std::string session_get_value_;  // and its get-value command
  smt::FormulaCounts session_counts_;
  SmtReport report_;
};

std::unique_ptr<Planner> MakeSmtPlanner();

// --stats entries of the last Solve(): smt_queries, smt_steps, smt_minimal, ...
void AddSmtStats(const SmtReport& report, core::Stats* stats);

// The rectangles an unsat core names, as an obstacle file for an-render --obstacles.
core::Obstacles CoreObstacles(const SmtPlanner& planner);

}  // namespace autonav::plan
