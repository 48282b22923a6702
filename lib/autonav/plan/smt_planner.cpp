// SPDX-License-Identifier: MIT
#include "autonav/plan/smt_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include "autonav/analyze/map_analyzer.h"
#include "autonav/check/plan_checker.h"
#include "autonav/core/error.h"
#include "autonav/core/format.h"
#include "autonav/core/saturate.h"
#include "autonav/io/files.h"
#include "autonav/io/formula_header.h"
#include "autonav/io/obstacles_csv.h"
#include "autonav/io/smt_response.h"
#include "autonav/io/smtlib_writer.h"
#include "autonav/plan/path.h"
#include "autonav/smt/encode.h"
#include "autonav/smt/extract.h"
#include "autonav/smt/path_sections.h"
#include "autonav/smt/problem.h"
#include "autonav/smt/solver.h"

namespace autonav::plan {
namespace {

using core::Vec2;

// A coordinate as the plan file prints it (io::WritePlan), so that every check judges the plan
// that the user gets, as an-check would after reading it back.
double Printed(double v) {
  double r = v;
  core::ParseDouble(core::FormatFixed(v), &r);
  return r;
}

// The plan's length in an-encode's --metric: euclid, l1 or linf.
double MetricLength(const core::Plan& plan, const std::string& metric) {
  if (metric == "euclid") return PlanLength(plan);
  double length = 0;
  for (size_t i = 1; i < plan.points.size(); ++i) {
    double dx = std::fabs(plan.points[i].x - plan.points[i - 1].x);
    double dy = std::fabs(plan.points[i].y - plan.points[i - 1].y);
    length += metric == "l1" ? dx + dy : std::max(dx, dy);
  }
  return length;
}

// Whether segment [a, b] passes through the open interior of `box`: touching a face is allowed,
// as the encodings' non-strict faces allow it.
bool Hits(Vec2 a, Vec2 b, const core::Rect& box) {
  core::Rect inner = box.Inflated(-1e-9);
  if (inner.xmin >= inner.xmax || inner.ymin >= inner.ymax) return false;
  return core::SegmentRectDistance(a, b, inner) == 0;
}

void WriteText(const std::string& path, const std::string& text) {
  io::OutputFile out(path);
  out.stream() << text;
  out.Commit();
}

// The formula with (get-unsat-core) in place of get-value; the option goes first, before
// set-logic, as the standard requires.
std::string CoreQuery(const std::string& text) {
  std::string out = "(set-option :produce-unsat-cores true)\n";
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("(get-value", 0) == 0) line = "(get-unsat-core)";
    out += line + "\n";
  }
  return out;
}

// Obstacle k of a core name "<family>_<t>_<k>" (free_t_k, and the per-pair families of other
// encodings); -1 for other names.
int CoreObstacle(const std::string& name) {
  size_t b = name.rfind('_');
  if (b == std::string::npos || b == 0) return -1;
  size_t a = name.rfind('_', b - 1);
  if (a == std::string::npos) return -1;
  auto digits = [](const std::string& s) {
    return !s.empty() && s.size() < 9 &&
           std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  std::string t = name.substr(a + 1, b - a - 1), k = name.substr(b + 1);
  if (!digits(t) || !digits(k)) return -1;
  return std::stoi(k);
}

std::string Joined(const std::vector<int>& ids) {
  std::string text;
  for (int id : ids) text += (text.empty() ? "" : ", ") + std::to_string(id);
  return text;
}

using Model = std::map<std::string, double>;
constexpr double kHolds = 1e-7;  // a constraint violated by less holds (the model's rounding)

// An arithmetic term's value under `model`; NaN when a constant has no value.
double Value(const smt::Term& t, const Model& model) {
  using Op = smt::Term::Op;
  double v = 0;
  switch (t.op) {
    case Op::kVar: {
      auto it = model.find(t.name);
      return it == model.end() ? std::nan("") : it->second;
    }
    case Op::kConst:
      return t.value;
    case Op::kAdd:
      for (const smt::Term& a : t.args) v += Value(a, model);
      return v;
    case Op::kSub:
      return Value(t.args[0], model) - Value(t.args[1], model);
    case Op::kMul:
      v = 1;
      for (const smt::Term& a : t.args) v *= Value(a, model);
      return v;
    default:
      return std::nan("");
  }
}

// How far `t` is from holding under `model`: 0 when it holds, NaN when it cannot be evaluated.
double Violation(const smt::Term& t, const Model& model) {
  using Op = smt::Term::Op;
  const double nan = std::nan("");
  if (t.IsAtom()) {
    double d = Value(t.args[0], model) - Value(t.args[1], model);
    if (std::isnan(d)) return nan;
    if (t.op == Op::kEq) return std::fabs(d);
    return std::max(0.0, t.op == Op::kLt || t.op == Op::kLe ? d : -d);
  }
  switch (t.op) {
    case Op::kAnd:
    case Op::kOr: {
      bool all = t.op == Op::kAnd;
      double v = all ? 0 : HUGE_VAL;
      for (const smt::Term& a : t.args) {
        double va = Violation(a, model);
        if (std::isnan(va)) return nan;
        v = all ? std::max(v, va) : std::min(v, va);
      }
      return v;
    }
    case Op::kImplies: {
      double premise = Violation(t.args[0], model);
      return std::isnan(premise) || premise <= kHolds ? Violation(t.args[1], model) : 0;
    }
    case Op::kNot: {
      double v = Violation(t.args[0], model);
      return std::isnan(v) ? nan : v > kHolds ? 0 : 1;
    }
    default:
      return nan;
  }
}

// `t` with every disjunction replaced by the disjunct that holds under `model` (the least
// violated): a conjunction of linear atoms, whose models are a convex set holding `model`. False
// when `t` has anything else (a negation, a nested implication) or a disjunction that fails.
bool Convex(const smt::Term& t, const Model& model, smt::Term* out) {
  using Op = smt::Term::Op;
  if (t.IsAtom()) {
    *out = t;
    return true;
  }
  if (t.op == Op::kAnd) {
    std::vector<smt::Term> args;
    for (const smt::Term& a : t.args) {
      args.emplace_back();
      if (!Convex(a, model, &args.back())) return false;
    }
    *out = smt::And(std::move(args));
    return true;
  }
  if (t.op != Op::kOr || t.args.empty()) return false;
  size_t best = 0;
  double least = HUGE_VAL;
  for (size_t i = 0; i < t.args.size(); ++i) {
    double v = Violation(t.args[i], model);
    if (std::isnan(v)) return false;
    if (v < least) {
      least = v;
      best = i;
    }
  }
  return least <= kHolds && Convex(t.args[best], model, out);
}

// The formula restricted to the convex cell of `model`: each top-level disjunction fixed to its
// holding disjunct, an implication whose premise holds replaced by its conclusion, one whose
// premise fails left out (the "stay at the goal" steps before the goal). Every model of the
// result satisfies the original's constraints on segments and way-points; `model` is one of
// them. False when the formula is not of that form (e.g. Booleans).
bool ConvexCell(smt::Formula* f, const Model& model) {
  if (f->logic != "QF_LRA") return false;
  for (smt::Section& section : f->sections) {
    if (!section.bool_declarations.empty()) return false;
    std::vector<smt::Assertion> kept;
    for (smt::Assertion& a : section.assertions) {
      smt::Term fixed;
      const smt::Term* term = &a.term;
      if (a.term.op == smt::Term::Op::kImplies) {
        double premise = Violation(a.term.args[0], model);
        if (std::isnan(premise)) return false;
        if (premise > kHolds) continue;
        term = &a.term.args[1];
      }
      if (!Convex(*term, model, &fixed)) return false;
      kept.push_back({a.name, std::move(fixed)});
    }
    section.assertions = std::move(kept);
  }
  return true;
}
}  // namespace

// One solved formula: its text and answer, the obstacle ids it encoded and, when sat, the plan.
struct SmtPlanner::Attempt {
  bool sat = false;
  bool unknown = false;  // timed out or unknown, in the --steps auto search only
  int steps = 0;
  int round = 0;
  std::vector<int> ids;
  std::string text;
  std::string stem;  // the kept files' name without extension
  core::Plan plan;
  std::string refinement;               // SmtQuery::refinement
  smt::Formula formula;                 // kept for the objective query (its refinements)
  std::map<std::string, double> model;  // the values of the sat answer
};

SmtPlanner::SmtPlanner(SmtPlanOptions options) : options_(std::move(options)) {
  params_.Declare("steps", &options_.steps, 0, "moves M; 0 = the smallest with a plan");
  params_.Declare("max_step", &options_.max_step, 0, "per-axis move limit V in m, required");
  params_.Declare("max_steps", &options_.max_steps, 1, "largest M that steps=0 tries");
  params_.Declare("margin", &options_.margin, 0, "clearance beyond the radius, m");
  params_.Declare("timeout", &options_.timeout, 0, "seconds per solver query, 0 = none");
  params_.Declare("hint", &options_.hint, 0, "1 = steps=0 asks first at the visgraph path's M");
  params_.Declare("incremental", &options_.incremental, 0,
                  "1 = steps=0 asks one formula by assumptions (built-in z3)");
  params_.Declare("lazy", &options_.lazy, 0, "1 = add obstacles as plans hit them");
  params_.Declare("near", &options_.near, 0, "lazy: first obstacles within this of A*, 0 = V");
  params_.Declare("shortcut", &options_.shortcut, 0, "1 = drop way-points an-check allows");
  params_.Declare("explain", &options_.explain, 0, "1 = unsat core when there is no plan");
  params_.Declare("objective_steps", &options_.objective_steps, 0,
                  "--objective: moves beyond the minimal M for the objective query");
  params_.Declare("refine", &options_.refine, 0, "--objective: convex refinement rounds, 0 = none");
  params_.Declare("tighten", &options_.tighten, 0,
                  "--objective: bound-tightening queries, 0 = none");
  params_.Declare("tighten_step", &options_.tighten_step, 0,
                  "--objective: each bound's factor below 1");
  params_.Declare("tighten_timeout", &options_.tighten_timeout, 0,
                  "--objective: seconds per tightening query, 0 = --timeout");
}

void SmtPlanner::Setup(const Environment& env) {
  if (env.grid == nullptr) throw core::UsageError("smt needs a map");
  grid_ = env.grid;
  SetMap(env.grid->map(), env.grid->options().inflate, env.grid->options().unknown_blocks);
}

void SmtPlanner::SetMap(const grid::Map& map, double inflate, bool unknown_blocks) {
  map_ = &map;
  inflate_ = inflate;
  unknown_blocks_ = unknown_blocks;
  if (grid_ && &grid_->map() != &map) grid_ = nullptr;
  own_grid_.reset();
  analyze::AnalyzeOptions analyze;
  analyze.unknown = unknown_blocks ? "obstacle" : "free";
  obstacles_ = analyze::Analyze(map, analyze, options_.map_name).obstacles;
}

std::string SmtPlanner::Stem(int steps, int round) const {
  return "m" + std::to_string(steps) + (round > 0 ? "-r" + std::to_string(round) : "");
}

SmtPlanner::Attempt SmtPlanner::SolveSubset(int steps, int round, const Query& query,
                                            const std::vector<int>& ids, const std::string& stem) {
  Attempt a;
  a.steps = steps;
  a.round = round;
  a.ids = ids;
  a.stem = (stem.empty() ? Stem(steps, round) : stem) + (optimizing_ ? "-opt" : "");
  bool subset_file = lazy_files_ || !stem.empty();
  const std::string& dir = options_.keep_formulas;
  core::Obstacles subset;
  subset.bounds = obstacles_.bounds;
  subset.comments = obstacles_.comments;
  for (int id : ids) subset.rects.push_back(obstacles_.rects[id]);
  std::string source = source_;
  if (subset_file) {
    subset.comments.push_back(
        (stem.empty() ? "lazy round " + std::to_string(round) : "unsat core minimisation " + stem) +
        " for " + std::to_string(steps) + " steps: obstacles " + Joined(ids) + " of obstacles.csv");
    if (!dir.empty()) {
      source = dir + "/" + a.stem + ".obstacles.csv";
      io::OutputFile out(source);
      io::WriteObstacles(out.stream(), subset);
      out.Commit();
    }
  }
  smt::EncodeOptions eo = EncodeOptionsFor(steps, query);
  if (optimizing_) {
    eo.objective = options_.objective;
    eo.metric = options_.metric;
  }
  // The lazy search's own queries keep only the geodesic band's pairs plus those its plans broke
  // (Try checks every plan against every obstacle); core minimisation stays exact.
  if (options_.lazy && stem.empty() && !optimizing_) {
    eo.geodesic_band = true;
    for (const auto& [t, id] : forced_[steps]) {
      auto at = std::lower_bound(ids.begin(), ids.end(), id);
      if (at != ids.end() && *at == id)
        eo.forced.push_back({t, static_cast<int>(at - ids.begin())});
    }
  }
  smt::EncodeResult encoded = smt::Encode(eo, subset, source);
  if (optimizing_) a.formula = encoded.formula;
  SolveFormula(encoded.formula, encoded.counts, &a);
  return a;
}

void SmtPlanner::SolveFormula(const smt::Formula& formula, const smt::FormulaCounts& counts,
                              Attempt* a) {
  const std::string& dir = options_.keep_formulas;
  std::ostringstream text;
  io::WriteSmtLib(text, formula);
  a->text = text.str();

  std::string path = "-";
  if (!dir.empty()) {
    path = dir + "/" + a->stem + ".smt2";
    WriteText(path, a->text);
  }
  smt::SolveOptions so;
  so.solver = options_.solver;
  so.timeout = options_.timeout;
  Record(smt::Solve(so, path, a->text), counts, path, a);
}

smt::EncodeOptions SmtPlanner::EncodeOptionsFor(int steps, const Query& query) const {
  smt::EncodeOptions eo;
  eo.start = query.start;
  eo.goal = query.goal;
  eo.steps = steps;
  eo.max_step = options_.max_step;
  eo.inflate = inflate_;
  eo.margin = options_.margin;
  eo.encoding = options_.encoding;
  return eo;
}

// "Way-point m is the goal": every model stays at the goal once it is reached (the Goal family),
// so this is "at most m moves".
smt::Term SmtPlanner::WithinSteps(int m) const {
  return smt::And({smt::Eq(smt::X(m), smt::Num(session_goal_.x)),
                   smt::Eq(smt::Y(m), smt::Num(session_goal_.y))});
}

void SmtPlanner::StartSession(int steps, const Query& query) {
  smt::EncodeResult encoded = smt::Encode(EncodeOptionsFor(steps, query), obstacles_, source_);
  std::ostringstream head;
  io::WriteSmtLibAssertions(head, encoded.formula);
  session_head_ = head.str();
  session_get_value_ = io::SmtLibGetValue(encoded.formula);
  session_steps_ = steps;
  session_goal_ = query.goal;
  session_counts_ = encoded.counts;
  std::string prefix = session_head_ + "\n";
  for (int m = 1; m < steps; ++m) {
    const std::string within = "within_" + std::to_string(m);
    prefix += io::SmtLibDeclareBool(within) + "\n" +
              io::SmtLibAssert(smt::Implies(smt::Var(within), WithinSteps(m))) + "\n";
  }
  session_ = std::make_unique<smt::Z3Session>(std::move(prefix));
  report_.incremental_steps = steps;
}

SmtPlanner::Attempt SmtPlanner::SessionTry(int steps) {
  Attempt a;
  a.steps = steps;
  a.stem = Stem(steps, 0);
  a.ids = AllObstacleIds();
  // The file a reader replays (and Explain's core query reads): the session's formula with this
  // query's assumption asserted.
  const std::string within = "within_" + std::to_string(steps);
  a.text = session_head_;
  if (steps < session_steps_)
    a.text += io::SmtLibComment("incremental: asked of the " + std::to_string(session_steps_) +
                                "-move formula as (check-sat-assuming (" + within + "))") +
              "\n" + io::SmtLibAssert(WithinSteps(steps), within) + "\n";
  a.text += "\n(check-sat)\n" + session_get_value_ + "\n(exit)\n";
  std::string path = "-";
  if (!options_.keep_formulas.empty()) {
    path = options_.keep_formulas + "/" + a.stem + ".smt2";
    WriteText(path, a.text);
  }
  smt::SolverRun run = session_->Run(
      steps < session_steps_ ? "(check-sat-assuming (" + within + "))\n" : "(check-sat)\n",
      options_.timeout);
  // The values only after a sat answer (z3 prints an error for get-value after unsat).
  if (run.end == smt::SolverRun::End::kExited && run.output.rfind("sat\n", 0) == 0) {
    smt::SolverRun values = session_->Run(session_get_value_ + "\n", 0);
    run.output += values.output;
    run.seconds += values.seconds;
  }
  smt::SolveResult solved = smt::Classify("z3", run, options_.timeout);
  // An interrupted context is not reused: later queries get formulas of their own.
  if (run.end == smt::SolverRun::End::kTimedOut) session_.reset();
  Record(solved, session_counts_, path, &a);
  return a;
}

std::vector<int> SmtPlanner::AllObstacleIds() const {
  std::vector<int> all(obstacles_.rects.size());
  for (size_t k = 0; k < all.size(); ++k) all[k] = static_cast<int>(k);
  return all;
}

void SmtPlanner::Record(const smt::SolveResult& solved, const smt::FormulaCounts& counts,
                        const std::string& path, Attempt* a) {
  const std::string& dir = options_.keep_formulas;
  const std::string response_path = (dir.empty() ? "" : dir + "/") + a->stem + ".response.txt";
  SmtQuery q;
  q.steps = a->steps;
  q.round = a->round;
  q.optimize = optimizing_;
  q.refinement = a->refinement;
  q.obstacles = static_cast<int>(a->ids.size());
  q.counts = counts;
  q.answer = smt::StatusName(solved.status);
  q.seconds = solved.seconds;
  q.formula = dir.empty() ? "" : path;
  report_.queries.push_back(q);
  if (!dir.empty() && !solved.response.empty()) WriteText(response_path, solved.response);
  switch (solved.status) {
    case smt::SolveStatus::kSat:
    case smt::SolveStatus::kUnsat:
      break;
    case smt::SolveStatus::kFormulaError:
      throw core::InputError(path == "-" ? a->stem + ".smt2" : path, 0, solved.message);
    case smt::SolveStatus::kNotFound:
      throw core::UsageError(solved.message);
    case smt::SolveStatus::kUnknown:
    case smt::SolveStatus::kTimeout:
      if (search_tolerates_unknown_) {
        a->unknown = true;
        return;
      }
      [[fallthrough]];
    case smt::SolveStatus::kCrash:
      throw core::SolverError(solved.message + " (" + std::to_string(a->steps) + " steps)");
  }
  if (solved.status == smt::SolveStatus::kUnsat) return;

  // an-extract on the response, exactly as the pipeline reads it back.
  std::istringstream formula_in(a->text);
  io::FormulaHeader header = io::ReadFormulaHeader(formula_in, path);
  io::SmtResponse response = io::ParseSmtResponse(solved.response, response_path);
  smt::ExtractResult extracted = smt::ExtractPlan(header, response, response_path);
  if (extracted.status != smt::ExtractStatus::kPlan) {
    throw core::SolverError(response_path + ": the solver's answer has no plan");
  }
  a->sat = true;
  for (Vec2 p : extracted.plan.points) a->plan.points.push_back({Printed(p.x), Printed(p.y)});
  for (const io::SmtValue& v : response.values) {
    if (v.number) a->model[v.name] = *v.number;
  }
}

std::vector<char> SmtPlanner::InitialSet(const Query& query) {
  std::vector<char> active(inflated_.size(), 0);
  // The candidate path: A* on the inflated grid, else the straight line.
  core::Plan candidate{{query.start, query.goal}};
  if (!grid_) {
    GridOptions go;
    go.inflate = inflate_;
    go.unknown_blocks = unknown_blocks_;
    own_grid_ = std::make_unique<GridGraph>(*map_, go);
    grid_ = own_grid_.get();
  }
  std::unique_ptr<Planner> astar = MakeAStarPlanner();
  Environment env;
  env.grid = grid_;
  astar->Setup(env);
  PlanResult r = astar->Solve(query);
  if (r.status == Status::kSolved && r.plan.points.size() >= 2) candidate = r.plan;
  double near = options_.near > 0 ? options_.near : options_.max_step;
  for (size_t k = 0; k < inflated_.size(); ++k) {
    for (size_t i = 1; i < candidate.points.size(); ++i) {
      if (core::SegmentRectDistance(candidate.points[i - 1], candidate.points[i], inflated_[k]) <=
          near) {
        active[k] = 1;
        break;
      }
    }
  }
  return active;
}

std::optional<int> SmtPlanner::UpperHint(const Query& query, const core::Rect& bounds) const {
  std::unique_ptr<Planner> visgraph = MakeVisibilityGraphPlanner();
  Environment env;
  env.obstacles = &obstacles_;
  // A hair beyond the formula's own inflation, so that the path is strictly clear of it.
  env.inflate = inflate_ + options_.margin + 1e-3;
  env.bounds = bounds;
  visgraph->Setup(env);
  PlanResult r = visgraph->Solve(query);
  if (r.status != Status::kSolved) return std::nullopt;
  long long moves = 0;
  for (size_t i = 1; i < r.plan.points.size(); ++i) {
    const core::Vec2 &a = r.plan.points[i - 1], &b = r.plan.points[i];
    const double linf = std::max(std::fabs(b.x - a.x), std::fabs(b.y - a.y));
    if (!(linf > 0)) continue;
    // Equal moves, each strictly shorter than max_step along both axes.
    moves += static_cast<long long>(std::floor(linf / options_.max_step)) + 1;
  }
  // Not a proof: the faces encoding wants each move beyond one face of every rectangle, which a
  // move passing a corner diagonally is not (the solver places its way-points better than equal
  // cuts do, so the hint is mostly within a move or two of the minimum, above or below it).
  // Counting an extra way-point per such pass gives a true bound, but one 40-70% above the
  // minimum on the bench worlds, which cost more queries than it saved.
  return static_cast<int>(std::clamp<long long>(moves, 1, 100000));
}

SmtPlanner::Attempt SmtPlanner::Try(int steps, const Query& query, std::vector<char>* active) {
  if (session_ && steps <= session_steps_ && !optimizing_) {
    report_.rounds = 1;
    report_.encoded = static_cast<int>(obstacles_.rects.size());
    return SessionTry(steps);
  }
  if (!options_.lazy) {
    std::vector<int> all = AllObstacleIds();
    Attempt a = SolveSubset(steps, 0, query, all);
    report_.rounds = 1;
    report_.encoded = static_cast<int>(all.size());
    return a;
  }
  for (int round = 1;; ++round) {
    std::vector<int> ids;
    for (size_t k = 0; k < active->size(); ++k) {
      if ((*active)[k]) ids.push_back(static_cast<int>(k));
    }
    Attempt a = SolveSubset(steps, round, query, ids);
    report_.rounds = round;
    report_.encoded = static_cast<int>(ids.size());
    if (!a.sat) return a;  // fewer constraints unsat: the whole formula is unsat too
    // Segment t of the plan hitting obstacle k: an obstacle not encoded joins the set; an encoded
    // one whose pair the band left out gets that pair and its neighbours' (the next model tends
    // to slide the crossing one segment along). A pair hit again gets every segment.
    bool added = false;
    std::set<std::pair<int, int>>& forced = forced_[steps];
    for (size_t k = 0; k < inflated_.size(); ++k) {
      for (size_t i = 1; i < a.plan.points.size(); ++i) {
        if (!Hits(a.plan.points[i - 1], a.plan.points[i], inflated_[k])) continue;
        added = true;
        int id = static_cast<int>(k), t = static_cast<int>(i) - 1;
        if (!(*active)[k]) {
          (*active)[k] = 1;
          break;
        }
        bool again = forced.count({t, id}) > 0;
        for (int u = again ? 0 : t - 2; u <= (again ? steps - 1 : t + 2); ++u) {
          if (u >= 0 && u < steps) forced.insert({u, id});
        }
      }
    }
    if (!added) return a;
    ++report_.refinements;
  }
}

void SmtPlanner::Explain(const Attempt& unsat, const Query& query) {
  if (!Core(unsat)) return;
  // Deletion-based minimisation: drop each named obstacle whose formula stays unsat without it,
  // so that every obstacle left is needed (the core the solver gives need not be minimal).
  std::vector<int> kept = report_.core_obstacles;
  if (kept.size() > 1) {
    for (size_t i = 0; i < kept.size();) {
      std::vector<int> without = kept;
      without.erase(without.begin() + static_cast<long>(i));
      Attempt a = SolveSubset(unsat.steps, 0, query, without,
                              unsat.stem + "-without-" + std::to_string(kept[i]));
      if (a.sat) {
        ++i;
      } else {
        kept = without;
      }
    }
    if (kept != report_.core_obstacles) {
      Attempt minimal = SolveSubset(unsat.steps, 0, query, kept, unsat.stem + "-minimal");
      if (!minimal.sat && Core(minimal)) report_.core_minimized = true;
      return;
    }
  }
  report_.core_minimized = true;
}

bool SmtPlanner::Core(const Attempt& unsat) {
  report_.core.clear();
  report_.core_obstacles.clear();
  report_.core_bounds = report_.core_moves = false;
  std::string text = CoreQuery(unsat.text);
  std::string path = "-", response_path = unsat.stem + "-core.response.txt";
  if (!options_.keep_formulas.empty()) {
    path = options_.keep_formulas + "/" + unsat.stem + "-core.smt2";
    response_path = options_.keep_formulas + "/" + response_path;
    WriteText(path, text);
  }
  smt::SolveOptions so;
  so.solver = options_.solver;
  so.timeout = options_.timeout;
  smt::SolveResult solved = smt::Solve(so, path, text);
  if (!options_.keep_formulas.empty() && !solved.response.empty()) {
    WriteText(response_path, solved.response);
  }
  std::string why = "no plan with " + std::to_string(unsat.steps) + " steps";
  if (solved.status != smt::SolveStatus::kUnsat) {
    report_.explanation =
        why + " (no unsat core: the solver answered " + smt::StatusName(solved.status) + ")";
    return false;
  }
  io::SmtResponse response = io::ParseSmtResponse(solved.response, response_path);
  if (!response.unsat_core) {
    report_.explanation = why + " (the solver printed no unsat core)";
    return false;
  }
  report_.core = *response.unsat_core;
  std::set<int> ids;
  for (const std::string& name : report_.core) {
    int k = CoreObstacle(name);
    if (k >= 0 && k < static_cast<int>(unsat.ids.size())) {
      ids.insert(unsat.ids[k]);
    } else if (name.rfind("bounds", 0) == 0) {
      report_.core_bounds = true;
    } else if (name.rfind("mov", 0) == 0) {
      report_.core_moves = true;
    }
  }
  report_.core_obstacles.assign(ids.begin(), ids.end());
  std::vector<std::string> parts;
  if (!ids.empty()) {
    parts.push_back(std::string(ids.size() == 1 ? "obstacle " : "obstacles ") +
                    Joined(report_.core_obstacles) + " (of " +
                    std::to_string(obstacles_.rects.size()) + ")");
  }
  if (report_.core_bounds) parts.push_back("the map boundary");
  if (report_.core_moves) {
    parts.push_back("the move limit (" + std::to_string(unsat.steps) + " moves < " +
                    core::FormatFixed(options_.max_step) + " m per axis)");
  }
  std::string named;
  for (size_t i = 0; i < parts.size(); ++i) {
    named += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
  }
  report_.explanation = why + ": blocked by " + (named.empty() ? "start and goal alone" : named) +
                        " (unsat core of " + std::to_string(report_.core.size()) + " assertions)";
  return true;
}

core::Plan SmtPlanner::Shortcut(const core::Plan& plan) const {
  check::CheckOptions co;
  co.inflate = inflate_;
  co.unknown_blocks = unknown_blocks_;
  core::Plan out;
  size_t n = plan.points.size();
  if (n == 0) return out;
  out.points.push_back(plan.points[0]);
  for (size_t i = 0; i + 1 < n;) {
    size_t j = n - 1;
    for (; j > i + 1; --j) {
      core::Plan segment{{plan.points[i], plan.points[j]}};
      if (check::CheckPlan(*map_, segment, co).verdict == check::Verdict::kValid) break;
    }
    out.points.push_back(plan.points[j]);
    i = j;
  }
  return out;
}

SmtPlanner::Attempt SmtPlanner::Tighten(Attempt best) {
  // OMT by linear search on top of z3's answer: ask for a plan whose objective is below the best
  // plan's length by tighten_step; unsat proves the best within that factor (and the metric's
  // own bound) of the shortest plan with this M.
  report_.tighten_end = "rounds";
  double bound = MetricLength(best.plan, options_.metric);
  for (int i = 1; i <= static_cast<int>(options_.tighten); ++i) {
    if (best.formula.minimize.empty()) {
      report_.tighten_end = "no objective";
      break;
    }
    smt::Formula bounded = best.formula;
    bound = (1 - options_.tighten_step) * std::min(bound, MetricLength(best.plan, options_.metric));
    smt::Section s;
    s.title = "Bound";
    s.comment = {"Tightening " + std::to_string(i) + ": the objective below " +
                 core::FormatFixed(bound) + ", (1 - " + core::FormatFixed(options_.tighten_step) +
                 ") times the last bound or the best plan's length so far (docs/smt-planner.md)."};
    smt::Term sum = bounded.minimize.size() == 1 ? bounded.minimize[0] : smt::Add(bounded.minimize);
    s.assertions.push_back({"bound", smt::Lt(sum, smt::Num(bound))});
    bounded.sections.push_back(std::move(s));
    bounded.minimize.clear();  // a plain check-sat; the convex refinement minimises
    Attempt a;
    a.steps = best.steps;
    a.round = best.round;
    a.ids = best.ids;
    a.refinement = "bound" + std::to_string(i);
    a.stem = Stem(best.steps, best.round) + "-opt-" + a.refinement;
    double timeout = options_.timeout;
    options_.timeout =
        options_.tighten_timeout > 0 && (timeout == 0 || options_.tighten_timeout < timeout)
            ? options_.tighten_timeout
            : timeout;
    try {
      SolveFormula(bounded, smt::CountFormula(bounded), &a);
    } catch (const core::SolverError&) {
      options_.timeout = timeout;
      report_.tighten_end = "timeout";
      break;
    }
    options_.timeout = timeout;
    if (!a.sat) {
      report_.tighten_end = "unsat";
      break;
    }
    a.formula = best.formula;
    a = Refine(std::move(a));
    if (PlanLength(a.plan) < PlanLength(best.plan)) {  // else below the bound, but not shorter
      best = std::move(a);
      ++report_.tightenings;
    }
  }
  return best;
}

SmtPlanner::Attempt SmtPlanner::Refine(Attempt best) {
  // Local search over the convex cells: each LP's optimum lies in the cell of the next, so the
  // length never grows; it stops when a round shortens the plan by less than 1e-6 of it.
  const std::string stem = best.stem, tag = best.refinement.empty() ? "" : best.refinement + "-";
  for (int i = 1; i <= static_cast<int>(options_.refine); ++i) {
    smt::Formula cell = best.formula;
    if (!ConvexCell(&cell, best.model)) break;
    cell.comments.push_back("Convex refinement " + std::to_string(i) +
                            ": every disjunction fixed to the disjunct that the previous plan "
                            "satisfies (an LP; docs/smt-planner.md).");
    Attempt a;
    a.steps = best.steps;
    a.round = best.round;
    a.ids = best.ids;
    a.refinement = tag + "lp" + std::to_string(i);
    a.stem = stem + "-lp" + std::to_string(i);
    SolveFormula(cell, smt::CountFormula(cell), &a);
    if (!a.sat || !(PlanLength(a.plan) < PlanLength(best.plan) * (1 - 1e-6))) break;
    a.formula = std::move(best.formula);
    best = std::move(a);
    ++report_.refinements_lp;
  }
  return best;
}

PlanResult SmtPlanner::Solve(const Query& query) {
  if (map_ == nullptr) throw core::UsageError("smt: Setup() was not called");
  report_ = {};
  session_.reset();
  report_.obstacles = static_cast<int>(obstacles_.rects.size());
  const SmtPlanOptions& o = options_;
  if (!(o.max_step > 0)) {
    throw core::UsageError("smt needs --max-step V (or --param max_step=V), the move limit in m");
  }
  if (o.steps != std::floor(o.steps) || o.steps > 100000) {
    throw core::UsageError("--steps must be a whole number of moves from 1 to 100000, or auto");
  }
  if (o.max_steps != std::floor(o.max_steps) || o.max_steps > 100000) {
    throw core::UsageError("max_steps must be a whole number from 1 to 100000");
  }
  if (o.objective_steps != std::floor(o.objective_steps) || o.objective_steps > 100000) {
    throw core::UsageError("objective_steps must be a whole number of moves from 0 to 100000");
  }
  if (o.refine != std::floor(o.refine) || o.refine > 1000) {
    throw core::UsageError("refine must be a whole number of rounds from 0 to 1000");
  }
  if (o.tighten != std::floor(o.tighten) || o.tighten > 1000) {
    throw core::UsageError("tighten must be a whole number of queries from 0 to 1000");
  }
  if (!(o.tighten_step > 0 && o.tighten_step < 1)) {
    throw core::UsageError("tighten_step must lie strictly between 0 and 1");
  }
  lazy_files_ = o.lazy != 0;
  source_ = o.keep_formulas.empty() ? o.map_name : o.keep_formulas + "/obstacles.csv";

  double linf =
      std::max(std::fabs(query.goal.x - query.start.x), std::fabs(query.goal.y - query.start.y));
  report_.lower_bound = core::FloorToInt(linf / o.max_step) + 1;
  // The start and goal against every rectangle and the bounds (throws as an-encode does).
  smt::EncodeOptions eo;
  eo.start = query.start;
  eo.goal = query.goal;
  eo.steps = std::max(1, std::min(report_.lower_bound, 100000));
  eo.max_step = o.max_step;
  eo.inflate = inflate_;
  eo.margin = o.margin;
  eo.encoding = o.encoding;
  smt::Problem whole = smt::MakeProblem(eo, obstacles_, source_, false);
  inflated_ = whole.inflated;
  // The goal may lie far further than L-inf behind walls: the geodesic bound is often higher.
  report_.linf_bound = report_.lower_bound;
  if (std::optional<int> g = smt::GeodesicStepBound(whole)) {
    report_.lower_bound = std::max(report_.lower_bound, *g);
  }
  smt::MakeSolver(o.solver);  // a malformed command fails before any file is written
  if (!o.keep_formulas.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.keep_formulas, ec);
    if (ec) throw core::IoError(o.keep_formulas, "cannot create the directory: " + ec.message());
    io::OutputFile out(source_);
    io::WriteObstacles(out.stream(), obstacles_);
    out.Commit();
  }

  std::vector<char> active(inflated_.size(), 1);
  if (o.lazy) active = InitialSet(query);
  std::optional<Attempt> best, last_unsat;
  int fixed = static_cast<int>(o.steps);
  if (fixed > 0) {
    Attempt a = Try(fixed, query, &active);
    (a.sat ? best : last_unsat) = std::move(a);
  } else {
    // A query that times out (or is unknown) counts as "no plan found" for the search's
    // direction, but proves nothing: the M found is minimal only when M - 1 was answered unsat.
    search_tolerates_unknown_ = true;
    int cap = static_cast<int>(o.max_steps);
    int lo = report_.lower_bound - 1;  // fewer moves cannot reach the goal
    int m = report_.lower_bound;
    if (o.hint != 0) {
      std::optional<int> hint = UpperHint(query, whole.waypoint_bounds);
      report_.upper_hint = hint.value_or(0);
      if (hint && *hint > m) m = *hint;
      if (hint && o.incremental != 0 && !o.lazy && o.solver == "z3")
        StartSession(std::min(cap, std::max(m, *hint + 2 + *hint / 32)), query);
    }
    const bool from_hint = m > report_.lower_bound;
    int unsat_below = lo;  // the largest M answered unsat (or below the bound)
    int up = 1;            // the step above an unsat hint
    std::optional<Attempt> last_unknown;
    for (;;) {
      if (m > cap) {
        if (lo >= cap) break;
        m = cap;
      }
      Attempt a = Try(m, query, &active);
      if (a.sat) {
        best = std::move(a);
        break;
      }
      lo = m;
      if (a.unknown) {
        last_unknown = std::move(a);
      } else {
        unsat_below = m;
        last_unsat = std::move(a);
      }
      // Doubling, but by a quarter from 64 moves on: the formula grows with M times the
      // obstacles each segment can reach, and a long path's overshoot costs the most. Above an
      // unsat hint by 1, 2, 4, ... moves at any M: the hint's path is nearly a plan.
      if (from_hint) {
        m += up;
        up *= 2;
      } else {
        m = m < 64 ? 2 * m : m + (m + 3) / 4;
      }
    }
    if (best) {
      int hi = best->steps;
      // Down from a sat hint one move at a time (from the fourth by 2, 4, ...) while sat: the
      // hint is usually within a move or two of the minimum, and a query below the minimum is
      // the hardest kind, so the fewer of those the better. Then (and otherwise) bisection.
      bool gallop = from_hint && hi == report_.upper_hint;
      int step = 1, down = 0;
      while (hi - lo > 1) {
        int mid = gallop ? std::max(lo + 1, hi - step) : lo + (hi - lo) / 2;
        Attempt a = Try(mid, query, &active);
        if (a.sat) {
          hi = mid;
          best = std::move(a);
          if (++down >= 3) step *= 2;
        } else {
          gallop = false;
          lo = mid;
          if (!a.unknown) unsat_below = std::max(unsat_below, mid);
        }
      }
      report_.minimal = unsat_below == best->steps - 1;
    }
    search_tolerates_unknown_ = false;
    session_.reset();
    if (!best && last_unknown) {
      throw core::SolverError("no answer within the time limit (" +
                              std::to_string(last_unknown->steps) + " steps)");
    }
  }

  PlanResult result;
  result.steps = -1;
  if (!best) {
    result.status = Status::kNoPath;
    if (o.explain && last_unsat) {
      Explain(*last_unsat, query);
    } else if (last_unsat) {
      report_.explanation = "no plan with " + std::to_string(last_unsat->steps) + " steps";
    }
    return result;
  }
  report_.steps = best->steps;
  std::optional<Attempt> search_plan;
  if (o.objective != "none") {
    // A short plan: the query with the objective (OMT) and objective_steps more moves than the
    // plan's M, so that way-points are left for the shortest path's corners; then its convex
    // refinements and bound tightening. The plan's M stays the one the search proved; when the
    // objective query gives no answer in time, or its plan ends up longer after the shortcut,
    // the search's plan stands.
    optimizing_ = true;
    report_.objective_steps = best->steps + static_cast<int>(o.objective_steps);
    try {
      Attempt opt = Try(report_.objective_steps, query, &active);
      if (opt.sat) {
        report_.objective_length = PlanLength(opt.plan);
        opt = Refine(std::move(opt));
        report_.refined_length = PlanLength(opt.plan);
        search_plan = std::move(best);
        best = Tighten(std::move(opt));
        report_.optimized = true;
      }
    } catch (const core::SolverError& e) {
      report_.tighten_end = std::string("objective query: ") + e.what();
    }
    optimizing_ = false;
  }
  if (fixed > 0) report_.minimal = report_.steps == report_.lower_bound;
  // The rounds and size of the plan's own query (bisection may have ended on an unsat one).
  for (const SmtQuery& q : report_.queries) {
    if (q.steps == report_.steps && !q.optimize && q.answer == "sat") {
      report_.rounds = std::max(q.round, 1);
      report_.encoded = q.obstacles;
    }
  }
  core::Plan plan = best->plan;
  report_.waypoints_before_shortcut = static_cast<int>(plan.points.size());
  if (o.shortcut) plan = Shortcut(plan);
  if (search_plan) {
    core::Plan other = o.shortcut ? Shortcut(search_plan->plan) : search_plan->plan;
    if (PlanLength(other) < PlanLength(plan)) {
      plan = other;
      report_.optimized = false;
      report_.waypoints_before_shortcut = static_cast<int>(search_plan->plan.points.size());
    }
  }
  check::CheckOptions co;
  co.inflate = inflate_;
  co.unknown_blocks = unknown_blocks_;
  co.start = query.start;
  co.goal = query.goal;
  check::CheckResult checked = check::CheckPlan(*map_, plan, co);
  report_.check = checked.verdict == check::Verdict::kValid ? "valid" : checked.message;
  result.status = Status::kSolved;
  result.plan = plan;
  result.length = PlanLength(plan);
  result.expansions = static_cast<long long>(report_.queries.size());
  return result;
}

std::unique_ptr<Planner> MakeSmtPlanner() { return std::make_unique<SmtPlanner>(); }

void AddSmtStats(const SmtReport& r, core::Stats* stats) {
  stats->Set("smt_queries", static_cast<long long>(r.queries.size()));
  stats->Set("smt_obstacles", static_cast<long long>(r.obstacles));
  stats->Set("smt_lower_bound", static_cast<long long>(r.lower_bound));
  stats->Set("smt_linf_bound", static_cast<long long>(r.linf_bound));
  stats->Set("smt_upper_hint", static_cast<long long>(r.upper_hint));
  stats->Set("smt_incremental_steps", static_cast<long long>(r.incremental_steps));
  stats->Set("smt_steps", static_cast<long long>(r.steps));
  stats->Set("smt_minimal", r.minimal);
  stats->Set("smt_optimized", r.optimized);
  if (r.optimized) {
    stats->Set("smt_objective_steps", static_cast<long long>(r.objective_steps));
    stats->Set("smt_objective_length", r.objective_length);
    stats->Set("smt_refinements_lp", static_cast<long long>(r.refinements_lp));
    stats->Set("smt_refined_length", r.refined_length);
    stats->Set("smt_tightenings", static_cast<long long>(r.tightenings));
    stats->Set("smt_tighten_end", r.tighten_end);
  }
  stats->Set("smt_rounds", static_cast<long long>(r.rounds));
  stats->Set("smt_refinements", static_cast<long long>(r.refinements));
  stats->Set("smt_encoded", static_cast<long long>(r.encoded));
  stats->Set("smt_waypoints_before_shortcut", static_cast<long long>(r.waypoints_before_shortcut));
  double total = 0;
  std::vector<double> times;
  for (const SmtQuery& q : r.queries) {
    total += q.seconds;
    times.push_back(q.seconds);
  }
  stats->Set("smt_solver_seconds", total);
  double median = 0;
  if (!times.empty()) {
    std::sort(times.begin(), times.end());
    size_t n = times.size();
    median = n % 2 ? times[n / 2] : (times[n / 2 - 1] + times[n / 2]) / 2;
  }
  stats->Set("smt_median_query_seconds", median);
  std::string trace;
  for (const SmtQuery& q : r.queries) {
    trace += (trace.empty() ? "" : " ") + std::to_string(q.steps) +
             (q.round ? "r" + std::to_string(q.round) : "") + (q.optimize ? "opt" : "") +
             (q.refinement.empty() ? "" : "-" + q.refinement) + ":" + q.answer;
  }
  stats->Set("smt_trace", trace);
  // The size of the plan's formula (the last round at its M).
  for (const SmtQuery& q : r.queries) {
    if (q.steps == r.steps && !q.optimize && q.answer == "sat") {
      stats->Set("smt_variables", q.counts.variables);
      stats->Set("smt_assertions", q.counts.assertions);
      stats->Set("smt_atoms", q.counts.atoms);
      stats->Set("smt_plan_query_seconds", q.seconds);
    }
  }
  if (!r.check.empty()) stats->Set("smt_check", r.check);
  if (!r.explanation.empty()) stats->Set("smt_explanation", r.explanation);
  if (!r.core.empty()) {
    stats->Set("smt_core_minimal", r.core_minimized);
    std::string core;
    for (const std::string& n : r.core) core += (core.empty() ? "" : " ") + n;
    stats->Set("smt_unsat_core", core);
  }
}

core::Obstacles CoreObstacles(const SmtPlanner& planner) {
  core::Obstacles out;
  out.bounds = planner.obstacles().bounds;
  out.comments = planner.obstacles().comments;
  std::string ids;
  for (int k : planner.report().core_obstacles) {
    out.rects.push_back(planner.obstacles().rects[k]);
    ids += (ids.empty() ? "" : " ") + std::to_string(k);
  }
  out.comments.push_back("unsat core: obstacles " + (ids.empty() ? "(none)" : ids) +
                         " of the map's cover" +
                         (planner.report().core_bounds ? "; the map boundary too" : ""));
  return out;
}

}  // namespace autonav::plan
