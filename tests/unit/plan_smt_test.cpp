// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "autonav/analyze/map_analyzer.h"
#include "autonav/check/plan_checker.h"
#include "autonav/core/error.h"
#include "autonav/io/formula_header.h"
#include "autonav/io/map_io.h"
#include "autonav/io/obstacles_csv.h"
#include "autonav/io/smt_response.h"
#include "autonav/io/smtlib_writer.h"
#include "autonav/plan/planner.h"
#include "autonav/plan/smt_planner.h"
#include "autonav/smt/encode.h"
#include "autonav/smt/extract.h"
#include "autonav/smt/solver.h"
#include "error_of.h"
#include "scratch_dir.h"

namespace autonav::plan {
namespace {

using core::Vec2;

std::string Data(const std::string& name) { return std::string(AUTONAV_TEST_DATA) + "/" + name; }

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh directory under the build's temporary folder.
std::string TempDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("autonav-plan-smt-" + name);
  std::filesystem::remove_all(dir);
  return dir.string();
}

bool Valid(const grid::Map& map, const core::Plan& plan, double inflate, Vec2 start, Vec2 goal) {
  check::CheckOptions co;
  co.inflate = inflate;
  co.start = start;
  co.goal = goal;
  return check::CheckPlan(map, plan, co).verdict == check::Verdict::kValid;
}

TEST(SmtPlanner, SameFormulaAndPlanAsThePipeline) {
  grid::Map map = io::ReadMap(Data("maps/door.yaml"));
  std::string dir = TempDir("pipeline");
  SmtPlanOptions o;
  o.max_step = 1;
  o.steps = 4;
  o.shortcut = 0;
  o.keep_formulas = dir;
  o.map_name = "door.yaml";
  SmtPlanner planner(o);
  planner.SetMap(map, 0.15, true);
  Vec2 start{0.5, 0.5}, goal{1.6, 1.5};
  PlanResult r = planner.Solve({start, goal});
  ASSERT_EQ(r.status, Status::kSolved);

  // The separate tools' library calls: an-analyze, an-encode, an-solve, an-extract.
  auto analyzed = analyze::Analyze(map, analyze::AnalyzeOptions{}, "door.yaml");
  EXPECT_EQ(Slurp(dir + "/obstacles.csv"), [&] {
    std::ostringstream s;
    io::WriteObstacles(s, analyzed.obstacles);
    return s.str();
  }());
  smt::EncodeOptions eo;
  eo.start = start;
  eo.goal = goal;
  eo.steps = 4;
  eo.max_step = 1;
  eo.inflate = 0.15;
  auto encoded = smt::Encode(eo, analyzed.obstacles, dir + "/obstacles.csv");
  std::ostringstream text;
  io::WriteSmtLib(text, encoded.formula);
  EXPECT_EQ(Slurp(dir + "/m4.smt2"), text.str());
  smt::SolveResult solved = smt::Solve({}, "-", text.str());
  ASSERT_EQ(solved.status, smt::SolveStatus::kSat);
  EXPECT_EQ(Slurp(dir + "/m4.response.txt"), solved.response);
  std::istringstream formula_in(text.str());
  auto header = io::ReadFormulaHeader(formula_in, "plan.smt2");
  auto extracted = smt::ExtractPlan(header, io::ParseSmtResponse(solved.response, "r"), "r");
  std::ostringstream a, b;
  io::WritePlan(a, extracted.plan);
  io::WritePlan(b, r.plan);
  EXPECT_EQ(a.str(), b.str());
  EXPECT_EQ(planner.report().check, "valid");
  std::filesystem::remove_all(dir);
}

TEST(SmtPlanner, AutoStepsFindsTheMinimalM) {
  grid::Map map = io::ReadMap(Data("maps/door.yaml"));
  Vec2 start{0.5, 0.5}, goal{1.6, 1.5};
  SmtPlanOptions o;
  o.max_step = 0.5;
  SmtPlanner planner(o);
  planner.SetMap(map, 0.15, true);
  PlanResult r = planner.Solve({start, goal});
  ASSERT_EQ(r.status, Status::kSolved);
  const SmtReport& rep = planner.report();
  EXPECT_TRUE(rep.minimal);
  EXPECT_GE(rep.steps, rep.lower_bound);
  EXPECT_EQ(rep.lower_bound, 3);  // L-inf 1.1 m, moves < 0.5 m
  EXPECT_TRUE(Valid(map, r.plan, 0.15, start, goal));
  // M is a plan, M - 1 is not (when M is above the lower bound).
  if (rep.steps > rep.lower_bound) {
    SmtPlanOptions fixed = o;
    fixed.steps = rep.steps - 1;
    fixed.explain = 0;
    SmtPlanner p2(fixed);
    p2.SetMap(map, 0.15, true);
    EXPECT_EQ(p2.Solve({start, goal}).status, Status::kNoPath);
  }
}

// The visibility-graph hint changes which M are asked, not the answer: the same minimal M, proved
// by an unsat M - 1, with fewer queries than doubling from the lower bound.
TEST(SmtPlanner, AutoStepsFromTheVisgraphHintFindsTheSameMinimalM) {
  struct Case {
    const char* map;
    Vec2 start, goal;
    double inflate, max_step;
  };
  for (const Case& c : {Case{"maps/door.yaml", {0.5, 0.5}, {1.6, 1.5}, 0.15, 0.5},
                        Case{"maps/door.yaml", {0.5, 0.5}, {1.6, 1.5}, 0.15, 0.2},
                        Case{"maps/shapes.yaml", {0.45, 0.1}, {0.7, 0.7}, 0.03, 0.2}}) {
    grid::Map map = io::ReadMap(Data(c.map));
    SmtPlanOptions o;
    o.max_step = c.max_step;
    o.explain = 0;
    int steps[2], queries[2];
    for (int hint : {0, 1}) {
      o.hint = hint;
      SmtPlanner planner(o);
      planner.SetMap(map, c.inflate, true);
      PlanResult r = planner.Solve({c.start, c.goal});
      ASSERT_EQ(r.status, Status::kSolved) << c.map << " hint " << hint;
      const SmtReport& rep = planner.report();
      EXPECT_TRUE(rep.minimal) << c.map << " hint " << hint;
      EXPECT_TRUE(Valid(map, r.plan, c.inflate, c.start, c.goal));
      EXPECT_EQ(rep.upper_hint > 0, hint == 1);
      steps[hint] = rep.steps;
      queries[hint] = static_cast<int>(rep.queries.size());
    }
    EXPECT_EQ(steps[0], steps[1]) << c.map << " V " << c.max_step;
    EXPECT_LE(queries[1], queries[0]) << c.map << " V " << c.max_step;
  }
}

// The incremental search (one formula, "at most M moves" by assumptions in one z3 context)
// proves the same minimal M as one formula per M, and every query it kept replays: the file of
// an assumption query, solved on its own by z3, gives the same answer.
TEST(SmtPlanner, IncrementalSearchFindsTheSameMinimalMAndItsFilesReplay) {
  grid::Map map = io::ReadMap(Data("maps/door.yaml"));
  Vec2 start{0.5, 0.5}, goal{1.6, 1.5};
  SmtPlanOptions o;
  o.max_step = 0.2;
  o.explain = 0;
  int steps[2];
  for (int incremental : {0, 1}) {
    o.incremental = incremental;
    const autonav::testing::ScratchDir kept("plan-smt-incremental-" + std::to_string(incremental));
    o.keep_formulas = kept.path();
    SmtPlanner planner(o);
    planner.SetMap(map, 0.15, true);
    PlanResult r = planner.Solve({start, goal});
    ASSERT_EQ(r.status, Status::kSolved);
    const SmtReport& rep = planner.report();
    EXPECT_TRUE(rep.minimal);
    EXPECT_TRUE(Valid(map, r.plan, 0.15, start, goal));
    EXPECT_EQ(rep.incremental_steps > 0, incremental == 1);
    if (incremental == 1) {
      EXPECT_GE(rep.incremental_steps, rep.steps);
      int asked = 0;
      for (const SmtQuery& q : rep.queries) {
        if (q.steps >= rep.incremental_steps) continue;
        ++asked;
        smt::SolveResult alone = smt::Solve({}, q.formula, Slurp(q.formula));
        EXPECT_EQ(smt::StatusName(alone.status), q.answer) << q.formula;
        EXPECT_NE(Slurp(q.formula).find("within_" + std::to_string(q.steps)), std::string::npos);
      }
      EXPECT_GE(asked, 2);  // the minimal M and M - 1, at least
    }
    steps[incremental] = rep.steps;
  }
  EXPECT_EQ(steps[0], steps[1]);
}

// A query that times out in the --steps auto search is not fatal: a solver that answers
// "unknown" for M - 1 (and z3 otherwise) leaves the same M, reported as not proved minimal; one
// that never answers makes the search fail with a solver error (exit 3).
TEST(SmtPlanner, AutoStepsSurvivesAnUnknownAnswer) {
  grid::Map map = io::ReadMap(Data("maps/door.yaml"));
  Vec2 start{0.5, 0.5}, goal{1.6, 1.5};
  SmtPlanOptions o;
  o.max_step = 0.5;
  SmtPlanner exact(o);
  exact.SetMap(map, 0.15, true);
  ASSERT_EQ(exact.Solve({start, goal}).status, Status::kSolved);
  int m = exact.report().steps;
  ASSERT_GT(m, exact.report().lower_bound);

  const autonav::testing::ScratchDir scratch("plan-smt-unknown");
  const std::string dir = scratch.path();
  std::string script = dir + "/solver.sh";
  std::ofstream(script) << "if grep -q ' in " << m - 1
                        << " moves ' \"$1\"; then echo unknown; else z3 \"$1\"; fi\n";
  SmtPlanOptions u = o;
  u.solver = "sh " + script + " {}";
  u.explain = 0;
  SmtPlanner planner(u);
  planner.SetMap(map, 0.15, true);
  PlanResult r = planner.Solve({start, goal});
  ASSERT_EQ(r.status, Status::kSolved);
  EXPECT_EQ(planner.report().steps, m);
  EXPECT_FALSE(planner.report().minimal);
  EXPECT_TRUE(Valid(map, r.plan, 0.15, start, goal));

  SmtPlanOptions never = o;
  never.solver = "sh -c 'echo unknown'";
  never.max_steps = 8;
  SmtPlanner stuck(never);
  stuck.SetMap(map, 0.15, true);
  EXPECT_THROW(stuck.Solve({start, goal}), core::SolverError);
}

TEST(SmtPlanner, SealedRoomIsUnsatAndTheCoreNamesTheWall) {
  grid::Map map = io::ReadMap(Data("maps/sealed.yaml"));
  SmtPlanOptions o;
  o.max_step = 1;
  o.max_steps = 16;
  SmtPlanner planner(o);
  planner.SetMap(map, 0.15, true);
  PlanResult r = planner.Solve({{0.5, 1}, {1.6, 1}});
  EXPECT_EQ(r.status, Status::kNoPath);
  const SmtReport& rep = planner.report();
  ASSERT_EQ(rep.core_obstacles.size(), 1u);
  EXPECT_EQ(rep.core_obstacles[0], 0);
  EXPECT_TRUE(rep.core_bounds);  // the wall seals only together with the map's edges
  EXPECT_NE(rep.explanation.find("obstacle 0"), std::string::npos) << rep.explanation;
  core::Obstacles core = CoreObstacles(planner);
  ASSERT_EQ(core.rects.size(), 1u);
  EXPECT_EQ(core.rects[0], planner.obstacles().rects[0]);
}

TEST(SmtPlanner, NarrowButOpenDoorIsSat) {
  // door.yaml's door is 0.6 m wide: a robot of radius 0.25 m passes it.
  grid::Map map = io::ReadMap(Data("maps/door.yaml"));
  Vec2 start{0.4, 1.1}, goal{1.6, 1.1};
  SmtPlanOptions o;
  o.max_step = 1;
  SmtPlanner planner(o);
  planner.SetMap(map, 0.25, true);
  PlanResult r = planner.Solve({start, goal});
  ASSERT_EQ(r.status, Status::kSolved) << planner.report().explanation;
  EXPECT_TRUE(Valid(map, r.plan, 0.25, start, goal));
}

TEST(SmtPlanner, LazyEncodesFewerObstaclesAndStaysValid) {
  grid::Map map = io::ReadMap(Data("../../maps/environment-1.yaml"));
  Vec2 start{1, 1}, goal{9, 9};
  SmtPlanOptions o;
  o.max_step = 2;
  o.steps = 8;
  o.lazy = 1;
  SmtPlanner planner(o);
  planner.SetMap(map, 0.2, true);
  PlanResult r = planner.Solve({start, goal});
  ASSERT_EQ(r.status, Status::kSolved);
  const SmtReport& rep = planner.report();
  EXPECT_GE(rep.rounds, 1);
  EXPECT_LT(rep.encoded, rep.obstacles);
  EXPECT_TRUE(Valid(map, r.plan, 0.2, start, goal));
}

TEST(SmtPlanner, ShortcutKeepsThePlanValid) {
  grid::Map map = io::ReadMap(Data("maps/door.yaml"));
  Vec2 start{0.5, 0.5}, goal{1.6, 1.5};
  SmtPlanOptions o;
  o.max_step = 0.3;
  SmtPlanner planner(o);
  planner.SetMap(map, 0.15, true);
  PlanResult r = planner.Solve({start, goal});
  ASSERT_EQ(r.status, Status::kSolved);
  EXPECT_LE(static_cast<int>(r.plan.points.size()), planner.report().waypoints_before_shortcut);
  EXPECT_LT(static_cast<int>(r.plan.points.size()), planner.report().waypoints_before_shortcut);
  EXPECT_TRUE(Valid(map, r.plan, 0.15, start, goal));
}

TEST(SmtPlanner, BadInputs) {
  grid::Map map = io::ReadMap(Data("maps/door.yaml"));
  SmtPlanner planner;
  planner.SetMap(map, 0.15, true);
  EXPECT_NE(testing::ErrorOf([&] {
              planner.Solve({{0.5, 0.5}, {1.6, 1.5}});
            }).find("max-step"),
            std::string::npos);
  planner.options().max_step = 1;
  // (1.1, 0.3) lies in the wall.
  EXPECT_NE(testing::ErrorOf([&] {
              planner.Solve({{1.1, 0.3}, {1.6, 1.5}});
            }).find("inside"),
            std::string::npos);
  planner.options().solver = "no-such-solver-xyz";
  EXPECT_NE(testing::ErrorOf([&] {
              planner.Solve({{0.5, 0.5}, {1.6, 1.5}});
            }).find("not found"),
            std::string::npos);
}

TEST(SmtPlanner, ObjectiveWithSpareStepsIsNoLongerAndValid) {
  grid::Map map = io::ReadMap(Data("maps/door.yaml"));
  Vec2 start{0.5, 0.5}, goal{1.6, 1.5};
  auto length = [&](double objective_steps, double refine, double tighten, SmtReport* report) {
    SmtPlanOptions o;
    o.max_step = 0.4;
    o.objective = "length";
    o.objective_steps = objective_steps;
    o.refine = refine;
    o.tighten = tighten;
    SmtPlanner planner(o);
    planner.SetMap(map, 0.15, true);
    PlanResult r = planner.Solve({start, goal});
    EXPECT_EQ(r.status, Status::kSolved);
    EXPECT_TRUE(Valid(map, r.plan, 0.15, start, goal));
    *report = planner.report();
    return r.length;
  };
  SmtReport plain, spare;
  double l0 = length(0, 0, 0, &plain);
  double l2 = length(2, 20, 10, &spare);
  // The plan's M is the search's, the objective query has two moves more.
  EXPECT_EQ(spare.steps, plain.steps);
  EXPECT_EQ(spare.objective_steps, plain.steps + 2);
  // Refinement and tightening only keep shorter plans, and the search's plan is the fallback.
  EXPECT_LE(spare.refined_length, spare.objective_length + 1e-9);
  EXPECT_LE(l2, l0 + 1e-6);
  bool lp = false, bound = false;
  for (const SmtQuery& q : spare.queries) {
    lp = lp || q.refinement.find("lp") != std::string::npos;
    bound = bound || q.refinement.find("bound") != std::string::npos;
  }
  EXPECT_TRUE(lp);
  EXPECT_TRUE(bound);
}

TEST(SmtPlanner, BadObjectiveOptions) {
  grid::Map map = io::ReadMap(Data("maps/door.yaml"));
  SmtPlanner planner;
  planner.SetMap(map, 0.15, true);
  planner.options().max_step = 1;
  planner.options().objective = "length";
  auto error = [&] { return testing::ErrorOf([&] { planner.Solve({{0.5, 0.5}, {1.6, 1.5}}); }); };
  planner.options().objective_steps = 1.5;
  EXPECT_NE(error().find("objective_steps"), std::string::npos);
  planner.options().objective_steps = 2;
  planner.options().refine = 0.5;
  EXPECT_NE(error().find("refine"), std::string::npos);
  planner.options().refine = 20;
  planner.options().tighten_step = 1;
  EXPECT_NE(error().find("tighten_step"), std::string::npos);
  planner.options().tighten_step = 0.01;
  planner.options().tighten = 2.5;
  EXPECT_NE(error().find("tighten"), std::string::npos);
  // Below the declared minimum 0: the ParamSet refuses it.
  EXPECT_THROW(planner.params().Set("smt", "objective_steps", "-1"), core::UsageError);
}

TEST(SmtPlanner, Registered) {
  auto p = MakePlanner("smt");
  EXPECT_EQ(p->name(), "smt");
  p->params().Set("smt", "max_step", "1");
}

TEST(SmtResponse, ReadsAnUnsatCore) {
  auto r = io::ParseSmtResponse("unsat\n(free_0_0 bounds_1 mov_2)\n", "r");
  EXPECT_EQ(r.answer, io::SmtAnswer::kUnsat);
  ASSERT_TRUE(r.unsat_core);
  EXPECT_EQ(r.unsat_core->size(), 3u);
  EXPECT_EQ((*r.unsat_core)[0], "free_0_0");
  auto e = io::ParseSmtResponse("unsat\n()\n", "r");
  ASSERT_TRUE(e.unsat_core);
  EXPECT_TRUE(e.unsat_core->empty());
}

}  // namespace
}  // namespace autonav::plan
