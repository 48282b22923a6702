// SPDX-License-Identifier: MIT
// The lra-faces variants, the length objective and solver portability (z3 and cvc5 processes).
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "autonav/core/error.h"
#include "autonav/core/geometry.h"
#include "autonav/io/formula_header.h"
#include "autonav/io/smtlib_writer.h"
#include "autonav/smt/encode.h"
#include "autonav/smt/encoder.h"
#include "autonav/smt/extract.h"
#include "autonav/smt/objective.h"
#include "autonav/smt/portfolio.h"
#include "autonav/smt/solver.h"
#include "smt_fixtures.h"

namespace autonav::smt {
namespace {

const char* const kLinear[] = {"lra-faces", "lra-goal", "lra-sym", "lra-bool"};

using testing::Block;
using testing::Query;
using testing::Stopped;
using testing::Text;

bool HaveProgram(const std::string& name) {
  return system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

struct Solved {
  SolveStatus status = SolveStatus::kUnknown;
  core::Plan plan;
  std::string message;
};

// Writes, solves (an-solve's path) and extracts (an-extract's path).
Solved SolveAndExtract(const EncodeResult& r, const std::string& solver = "z3") {
  std::string text = Text(r);
  SolveOptions options;
  options.solver = solver;
  options.timeout = 30;
  SolveResult s = Solve(options, "-", text);
  Solved out;
  out.status = s.status;
  out.message = s.message;
  if (s.status != SolveStatus::kSat) return out;
  std::istringstream in(text);
  io::FormulaHeader header = io::ReadFormulaHeader(in, "f.smt2");
  ExtractResult e = ExtractPlan(header, io::ParseSmtResponse(s.response, "response"), "response");
  out.plan = e.plan;
  return out;
}

double Length(const core::Plan& plan, const std::string& metric) {
  double sum = 0;
  for (size_t i = 0; i + 1 < plan.points.size(); ++i) {
    double dx = std::fabs(plan.points[i + 1].x - plan.points[i].x);
    double dy = std::fabs(plan.points[i + 1].y - plan.points[i].y);
    sum += metric == "l1" ? dx + dy : metric == "linf" ? std::max(dx, dy) : std::hypot(dx, dy);
  }
  return sum;
}

void ExpectSafe(const core::Plan& plan, const core::Obstacles& obstacles, double radius,
                const std::string& what) {
  ASSERT_GE(plan.points.size(), 2u) << what;
  EXPECT_EQ(plan.points.front(), (core::Vec2{1, 1})) << what;
  EXPECT_EQ(plan.points.back(), (core::Vec2{9, 1})) << what;
  for (size_t t = 0; t + 1 < plan.points.size(); ++t) {
    for (const core::Rect& r : obstacles.rects) {
      EXPECT_GE(core::SegmentRectDistance(plan.points[t], plan.points[t + 1], r), radius)
          << what << " segment " << t;
    }
  }
}

TEST(SmtEncodingsTest, VariantsAreRegisteredAfterTheDefault) {
  std::vector<std::string> names = EncoderNames();
  ASSERT_GE(names.size(), 5u);
  EXPECT_EQ(names.front(), "lra-faces");
  for (const char* e : kLinear) {
    EXPECT_EQ(MakeEncoder(e)->logic(), "QF_LRA") << e;
    EXPECT_TRUE(MakeEncoder(e)->prunes_by_default()) << e;
  }
}

TEST(SmtEncodingsTest, CountsFollowTheDocumentedShapes) {
  // M = 2, one obstacle, both pairs constrained (P = 2).
  auto counts = [](const char* encoding) {
    EncodeOptions o = Query(encoding, 2);
    o.prune = false;
    return Encode(o, Block(), "block.csv").counts;
  };
  FormulaCounts goal = counts("lra-goal");  // 2M + 3 + P assertions, 8M + 8 + 8P atoms
  EXPECT_EQ(goal.variables, 6);
  EXPECT_EQ(goal.assertions, 2 * 2 + 3 + 2);
  EXPECT_EQ(goal.atoms, 8 * 2 + 8 + 8 * 2);
  FormulaCounts sym = counts("lra-sym");  // M - 1 idle assertions of 4 atoms more
  EXPECT_EQ(sym.assertions, goal.assertions + 1);
  EXPECT_EQ(sym.atoms, goal.atoms + 4);
  FormulaCounts boolean = counts("lra-bool");  // 4 Booleans per pair
  EXPECT_EQ(boolean.variables, 6 + 4 * 2);
  EXPECT_EQ(boolean.assertions, goal.assertions);
  EXPECT_EQ(boolean.atoms, goal.atoms);
}

TEST(SmtEncodingsTest, TextOfTheVariants) {
  std::string goal = Text(Encode(Query("lra-goal"), Block(), "b.csv"));
  EXPECT_NE(goal.find("(assert (! (and (= x_6 9.0) (= y_6 1.0)) :named goal))"), std::string::npos);
  EXPECT_EQ(goal.find("stay_"), std::string::npos);
  std::string sym = Text(Encode(Query("lra-sym"), Block(), "b.csv"));
  EXPECT_NE(sym.find("(assert (! (=> (and (= x_0 x_1) (= y_0 y_1)) (and (= x_1 x_2) (= y_1 y_2))) "
                     ":named idle_0))"),
            std::string::npos);
  EXPECT_NE(sym.find(":named idle_4))"), std::string::npos);
  EXPECT_EQ(sym.find(":named idle_5))"), std::string::npos);
  std::string boolean = Text(Encode(Query("lra-bool"), Block(), "b.csv"));
  EXPECT_NE(boolean.find("(declare-const f_1_0_l Bool)"), std::string::npos);
  EXPECT_NE(boolean.find("(=> f_1_0_l (and (<= x_1 3.799) (<= x_2 3.799)))"), std::string::npos);
  EXPECT_NE(boolean.find("(not (and f_1_0_b f_1_0_a))"), std::string::npos);
}

TEST(SmtEncodingsTest, AllEncodingsAgreeWithLraFacesOnTinyCases) {
  core::Obstacles gap = Block();
  gap.rects = {{4, 0, 6, 4}, {4, 5, 6, 10}};  // 1 m gap at y in [4, 5]
  core::Obstacles wall = Block();
  wall.rects = {{4, 0, 6, 10}};
  struct Case {
    int steps;
    core::Obstacles obstacles;
    double inflate;
    SolveStatus expected;
  };
  std::vector<Case> cases = {{3, Block(), 0.2, SolveStatus::kUnsat},
                             {6, Block(), 0.2, SolveStatus::kSat},
                             {6, gap, 0.2, SolveStatus::kSat},
                             {6, gap, 0.6, SolveStatus::kUnsat},
                             {6, wall, 0.2, SolveStatus::kUnsat}};
  for (const char* encoding : kLinear) {
    for (const Case& c : cases) {
      EncodeOptions o = Query(encoding, c.steps);
      o.inflate = c.inflate;
      Solved s = SolveAndExtract(Encode(o, c.obstacles, "c.csv"));
      std::string what = std::string(encoding) + " steps " + std::to_string(c.steps);
      EXPECT_EQ(s.status, c.expected) << what << " " << s.message;
      if (s.status == SolveStatus::kSat) ExpectSafe(s.plan, c.obstacles, c.inflate, what);
    }
  }
}

// Seeded worlds: random boxes and a wall with one door, in a 12 m x 12 m map.
core::Obstacles RandomWorld(unsigned seed) {
  std::srand(seed);
  auto uniform = [](double lo, double hi) {
    return lo + (hi - lo) * (std::rand() / (RAND_MAX + 1.0));
  };
  core::Obstacles o;
  o.bounds = core::Rect{0, 0, 12, 12};
  double door = uniform(2, 9);
  o.rects = {{5.8, 0, 6.2, door}, {5.8, door + 1.2, 6.2, 12}};
  for (int i = 0; i < 14; ++i) {
    double x = uniform(0, 11), y = uniform(0, 11);
    core::Rect r{x, y, x + uniform(0.2, 1.0), y + uniform(0.2, 1.0)};
    if (r.Inflated(0.5).Contains({1, 1}) || r.Inflated(0.5).Contains({11, 11})) continue;
    o.rects.push_back(r);
  }
  return o;
}

// Geodesic pruning is exact: the same answers as the reachable boxes alone, a subset of their
// pairs, and every plan meets the constraint of every (segment, obstacle) pair, pruned or not.
TEST(SmtEncodingsTest, GeodesicPruningIsExact) {
  int fewer = 0, sat = 0, unsat = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    core::Obstacles world = RandomWorld(seed);
    for (int steps : {6, 8, 11, 14}) {
      EncodeOptions o = Query("lra-faces", steps);
      o.start = {1, 1};
      o.goal = {11, 11};
      o.max_step = 2;
      EncodeOptions box = o;
      box.geodesic = false;
      EncodeResult g = Encode(o, world, "w.csv");
      EncodeResult b = Encode(box, world, "w.csv");
      std::string what = "seed " + std::to_string(seed) + " steps " + std::to_string(steps);
      ASSERT_LE(g.problem.pairs.size(), b.problem.pairs.size()) << what;
      EXPECT_EQ(g.problem.box_pairs, static_cast<long long>(b.problem.pairs.size())) << what;
      fewer += g.problem.pairs.size() < b.problem.pairs.size();
      Solved sg = SolveAndExtract(g);
      Solved sb = SolveAndExtract(b);
      EXPECT_EQ(sg.status, sb.status) << what;
      if (sg.status != SolveStatus::kSat) {
        unsat += sg.status == SolveStatus::kUnsat;
        continue;
      }
      ++sat;
      const std::vector<core::Vec2>& pts = sg.plan.points;
      for (size_t t = 0; t + 1 < pts.size(); ++t) {
        for (const core::Rect& r : g.problem.inflated) {
          // The plan's printed decimals: a 1e-6 tolerance.
          double e = 1e-6;
          bool beyond = (pts[t].x <= r.xmin + e && pts[t + 1].x <= r.xmin + e) ||
                        (pts[t].x >= r.xmax - e && pts[t + 1].x >= r.xmax - e) ||
                        (pts[t].y <= r.ymin + e && pts[t + 1].y <= r.ymin + e) ||
                        (pts[t].y >= r.ymax - e && pts[t + 1].y >= r.ymax - e);
          EXPECT_TRUE(beyond) << what << " segment " << t;
        }
      }
    }
  }
  EXPECT_GT(fewer, 12);
  EXPECT_GT(sat, 4);
  EXPECT_GT(unsat, 4);
}

// The geodesic band keeps a subset of the exact pairs plus the forced ones: a relaxation, so an
// unsat band formula means an unsat exact one, and a sat exact one a sat band one.
TEST(SmtEncodingsTest, GeodesicBandIsARelaxationWithItsForcedPairs) {
  int smaller = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    core::Obstacles world = RandomWorld(seed);
    for (int steps : {8, 14}) {
      EncodeOptions o = Query("lra-faces", steps);
      o.start = {1, 1};
      o.goal = {11, 11};
      o.max_step = 2;
      EncodeOptions band = o;
      band.geodesic_band = true;
      EncodeResult exact = Encode(o, world, "w.csv");
      EncodeResult banded = Encode(band, world, "w.csv");
      std::string what = "seed " + std::to_string(seed) + " steps " + std::to_string(steps);
      std::set<std::pair<int, int>> kept;
      for (const SegmentObstacle& q : exact.problem.pairs) kept.insert({q.t, q.k});
      for (const SegmentObstacle& q : banded.problem.pairs) {
        EXPECT_TRUE(kept.count({q.t, q.k})) << what << " pair " << q.t << "," << q.k;
      }
      smaller += banded.problem.pairs.size() < exact.problem.pairs.size();
      SolveStatus es = SolveAndExtract(exact).status, bs = SolveAndExtract(banded).status;
      if (bs == SolveStatus::kUnsat) {
        EXPECT_EQ(es, SolveStatus::kUnsat) << what;
      }
      if (es == SolveStatus::kSat) {
        EXPECT_EQ(bs, SolveStatus::kSat) << what;
      }
      // A forced pair is kept even where the band drops it.
      band.forced = {{0, 0}, {steps - 1, static_cast<int>(world.rects.size()) - 1}};
      EncodeResult forced = Encode(band, world, "w.csv");
      std::set<std::pair<int, int>> with;
      for (const SegmentObstacle& q : forced.problem.pairs) with.insert({q.t, q.k});
      for (const auto& f : band.forced) EXPECT_TRUE(with.count(f)) << what;
    }
  }
  EXPECT_GT(smaller, 3);
}

// No plan has fewer moves than GeodesicStepBound. Behind a wall the bound is far above the
// L-inf one (11 moves here), one move fewer is unsat, and a few more are sat; in free space the
// bound is at most the L-inf one.
TEST(SmtEncodingsTest, GeodesicStepBoundIsALowerBound) {
  core::Obstacles wall;
  wall.bounds = core::Rect{0, 0, 12, 12};
  wall.rects = {core::Rect{0, 5.8, 10, 6.2}};  // the way from (1, 1) to (1, 11) rounds x = 10
  EncodeOptions o = Query("lra-faces", 1);
  o.start = {1, 1};
  o.goal = {1, 11};
  o.max_step = 1;
  std::optional<int> bound = GeodesicStepBound(MakeProblem(o, wall, "wall.csv", false));
  ASSERT_TRUE(bound.has_value());
  EXPECT_GE(*bound, 17);  // about 20 m of L-inf path, at most 8 cells per move + 2
  o.steps = *bound - 1;
  EXPECT_EQ(SolveAndExtract(Encode(o, wall, "wall.csv")).status, SolveStatus::kUnsat);
  o.steps = *bound + 6;
  EXPECT_EQ(SolveAndExtract(Encode(o, wall, "wall.csv")).status, SolveStatus::kSat);

  core::Obstacles none;
  none.bounds = wall.bounds;
  o.goal = {11, 11};
  std::optional<int> free_bound = GeodesicStepBound(MakeProblem(o, none, "none.csv", false));
  ASSERT_TRUE(free_bound.has_value());
  EXPECT_LE(*free_bound, 11);
  EXPECT_GE(*free_bound, 9);

  // Sealed off: no path of cells, no bound.
  wall.rects = {core::Rect{-1, 5.8, 13, 6.2}};
  o.goal = {1, 11};
  EXPECT_FALSE(GeodesicStepBound(MakeProblem(o, wall, "wall.csv", false)).has_value());
}

TEST(SmtEncodingsTest, ObjectiveIsWrittenAsMinimize) {
  EncodeOptions o = Query("lra-faces");
  o.objective = "length";
  o.metric = "l1";
  EncodeResult r = Encode(o, Block(), "b.csv");
  std::string text = Text(r);
  EXPECT_NE(text.find("(declare-const l_0 Real)"), std::string::npos);
  EXPECT_NE(text.find("(minimize (+ l_0 l_1 l_2 l_3 l_4 l_5))\n\n(check-sat)"), std::string::npos);
  EXPECT_NE(text.find("(>= l_0 (+ (- x_1 x_0) (- y_1 y_0)))"), std::string::npos);
  EXPECT_NE(text.find("(>= l_0 (+ (- x_0 x_1) (- y_0 y_1)))"), std::string::npos);
  EXPECT_TRUE(HasObjective(text));
  EXPECT_FALSE(HasObjective(Text(Encode(Query("lra-faces"), Block(), "b.csv"))));
  EXPECT_FALSE(HasObjective("; (minimize x)\n(check-sat)\n"));
  o.metric = "euclid";
  text = Text(Encode(o, Block(), "b.csv"));
  EXPECT_NE(text.find("(>= l_0 (- x_1 x_0))"), std::string::npos);  // a = 0: exactly (1, 0)
  EXPECT_NE(text.find("(* 0.9238795325112867 (- x_1 x_0))"), std::string::npos);  // cos(pi/8)
  EXPECT_NEAR(LengthObjectiveError(o), 1 / std::cos(std::numbers::pi / 16) - 1, 1e-15);
  EXPECT_NEAR(LengthObjectiveError(o), 0.0196, 1e-4);
}

TEST(SmtEncodingsTest, ObjectiveFindsTheShortestPlanOfTheFormula) {
  // Free space: the L1 and Linf optimum is 8 m; the Euclidean plan is within 1/cos(pi/16) of 8.
  core::Obstacles none;
  none.bounds = core::Rect{0, 0, 10, 10};
  for (const char* metric : {"l1", "linf", "euclid"}) {
    EncodeOptions o = Query("lra-goal", 4);
    o.objective = "length";
    o.metric = metric;
    Solved s = SolveAndExtract(Encode(o, none, "none.csv"));
    ASSERT_EQ(s.status, SolveStatus::kSat) << metric << " " << s.message;
    double length = Length(s.plan, metric);
    if (std::string(metric) == "euclid") {
      EXPECT_GE(length, 8 - 1e-9);
      EXPECT_LE(length, 8 / std::cos(std::numbers::pi / 16) + 1e-6);
    } else {
      EXPECT_NEAR(length, 8, 1e-6) << metric;
    }
  }
  // Over the block (top face y = 6.201 after inflation): the L1 optimum climbs to the top face
  // and back down, 2 * 5.201 + 8 = 18.402 m, whatever the encoding.
  for (const char* encoding : kLinear) {
    EncodeOptions o = Query(encoding, 6);
    o.objective = "length";
    o.metric = "l1";
    Solved s = SolveAndExtract(Encode(o, Block(), "b.csv"));
    ASSERT_EQ(s.status, SolveStatus::kSat) << encoding << " " << s.message;
    EXPECT_NEAR(Length(s.plan, "l1"), 18.402, 1e-6) << encoding;
    ExpectSafe(s.plan, Block(), 0.2, encoding);
  }
  // Euclidean: within 1/cos(pi/K) of the corner-to-corner path that lra-faces allows (each
  // corner of the inflated block is a way-point): 1..(3.799, 6.201)..(6.201, 6.201)..(9, 1).
  double best = std::hypot(2.799, 5.201) + 2.402 + std::hypot(2.799, 5.201);
  EncodeOptions o = Query("lra-faces", 6);
  o.objective = "length";
  Solved s = SolveAndExtract(Encode(o, Block(), "b.csv"));
  ASSERT_EQ(s.status, SolveStatus::kSat) << s.message;
  EXPECT_LE(Length(s.plan, "euclid"), best / std::cos(std::numbers::pi / 16) + 1e-6);
  EXPECT_GE(Length(s.plan, "euclid"), best - 1e-3);
}

TEST(SmtEncodingsTest, BadObjectiveOptionsAreRejected) {
  auto bad = [](void (*edit)(EncodeOptions*)) {
    EncodeOptions o = Query("lra-faces");
    edit(&o);
    EXPECT_THROW(Encode(o, Block(), "b.csv"), core::UsageError);
  };
  bad([](EncodeOptions* o) { o->objective = "time"; });
  bad([](EncodeOptions* o) { o->metric = "l2"; });
  bad([](EncodeOptions* o) { o->polygon = 3; });
  bad([](EncodeOptions* o) { o->polygon = 2000; });
}

TEST(SmtEncodingsTest, OnlyZ3SolvesObjectives) {
  EXPECT_TRUE(SupportsObjectives("z3"));
  EXPECT_TRUE(SupportsObjectives("z3 -in"));
  EXPECT_TRUE(SupportsObjectives("/usr/bin/z3 -T:5"));
  EXPECT_FALSE(SupportsObjectives("cvc5"));
  EXPECT_FALSE(SupportsObjectives("yices-smt2 {}"));
}

// Solver portability: every encoding's formula, solved by the z3 and cvc5 processes, gives the
// built-in z3's answer and a safe plan (nra-paper only by z3: Debian's cvc5 has no complete
// nonlinear procedure, smt/encodings.md).
TEST(SmtEncodingsTest, EveryEncodingRunsOnTheZ3AndCvc5Processes) {
  for (const char* program : {"z3", "cvc5"}) {
    if (!HaveProgram(program)) GTEST_SKIP() << program << " is not installed";
  }
  for (const std::string& encoding : EncoderNames()) {
    for (const char* solver : {"z3 -in", "cvc5"}) {
      if (encoding == "nra-paper" && std::string(solver) == "cvc5") continue;
      for (int steps : {3, 6}) {
        EncodeResult r = Encode(Query(encoding, steps), Block(), "b.csv");
        Solved s = SolveAndExtract(r, solver);
        std::string what = encoding + " on " + solver + " steps " + std::to_string(steps);
        EXPECT_EQ(s.status, steps == 3 ? SolveStatus::kUnsat : SolveStatus::kSat)
            << what << " " << s.message;
        if (s.status == SolveStatus::kSat) ExpectSafe(s.plan, Block(), 0.2, what);
      }
    }
  }
}

}  // namespace
}  // namespace autonav::smt

namespace autonav::smt {
namespace {

std::string Detour() { return Text(Encode(Query("lra-faces"), Block(), "b.csv")); }

TEST(PortfolioTest, ParsesTheList) {
  EXPECT_EQ(ParsePortfolio("z3,cvc5"), (std::vector<std::string>{"z3", "cvc5"}));
  EXPECT_EQ(ParsePortfolio("z3 -in"), (std::vector<std::string>{"z3 -in"}));
  EXPECT_THROW(ParsePortfolio("z3,,cvc5"), core::UsageError);
  EXPECT_THROW(ParsePortfolio(""), core::UsageError);
  EXPECT_THROW(SolvePortfolio({}, 0, "-", Detour()), core::UsageError);
}

TEST(PortfolioTest, FirstAnswerWinsAndTheOthersAreStopped) {
  char dir_template[] = "/tmp/autonav-portfolio-test.XXXXXX";
  ASSERT_NE(mkdtemp(dir_template), nullptr);
  std::string pid_file = std::string(dir_template) + "/pids";
  std::string hang = "sh -c 'sleep 100 & echo $$ $! > " + pid_file + "; wait'";
  auto start = std::chrono::steady_clock::now();
  SolveResult r = SolvePortfolio({hang, "z3"}, 60, "-", Detour());
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status, SolveStatus::kSat) << r.message;
  EXPECT_EQ(r.solver, "z3");
  EXPECT_LT(seconds, 30);  // not the hanging solver's 100 s
  std::ifstream pids(pid_file);
  pid_t shell = 0, sleeper = 0;
  if (pids >> shell >> sleeper) {  // the shell may not have started before z3 answered
    EXPECT_TRUE(Stopped(shell));
    EXPECT_TRUE(Stopped(sleeper));
  }
  std::remove(pid_file.c_str());
  rmdir(dir_template);
}

TEST(PortfolioTest, Z3AndCvc5ProcessesAgree) {
  for (const char* program : {"z3", "cvc5"}) {
    if (!HaveProgram(program)) GTEST_SKIP() << program << " is not installed";
  }
  SolveResult r = SolvePortfolio({"z3 -in", "cvc5"}, 30, "-", Detour());
  EXPECT_EQ(r.status, SolveStatus::kSat) << r.message;
  EXPECT_TRUE(r.solver == "z3 -in" || r.solver == "cvc5") << r.solver;
  EncodeResult wall = Encode(Query("lra-faces", 3), Block(), "b.csv");
  EXPECT_EQ(SolvePortfolio({"z3 -in", "cvc5"}, 30, "-", Text(wall)).status, SolveStatus::kUnsat);
}

TEST(PortfolioTest, TimeoutsAndFailuresAreReported) {
  auto start = std::chrono::steady_clock::now();
  SolveResult r = SolvePortfolio({"sh -c 'sleep 100'", "no-such-solver-autonav"}, 1, "-", Detour());
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status, SolveStatus::kTimeout) << r.message;
  EXPECT_LT(seconds, 10);
  EXPECT_NE(r.message.find("no solver of the portfolio answered"), std::string::npos);
  EXPECT_NE(r.message.find("not found"), std::string::npos) << r.message;
  r = SolvePortfolio({"no-such-solver-autonav"}, 1, "-", Detour());
  EXPECT_EQ(r.status, SolveStatus::kNotFound);
}

}  // namespace
}  // namespace autonav::smt
