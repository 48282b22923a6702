// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>
#include "error_of.h"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include "autonav/core/error.h"
#include "autonav/io/files.h"
#include "autonav/io/formula_header.h"
#include "autonav/io/smt_response.h"
#include "autonav/smt/extract.h"
#include "autonav/smt/solver.h"
#include "smt_fixtures.h"

namespace autonav::smt {
namespace {

const std::string kData = AUTONAV_TEST_DATA;

std::string Formula(const std::string& name) { return kData + "/formulas/" + name; }

SolveResult SolveFile(const std::string& name, const std::string& solver, double timeout = 0) {
  SolveOptions options;
  options.solver = solver;
  options.timeout = timeout;
  return Solve(options, Formula(name), io::ReadAll(Formula(name)));
}

using autonav::testing::ErrorOf;

bool HaveProgram(const std::string& name) {
  return system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

using testing::Stopped;

TEST(SolverTest, SplitsCommandsLikeAShellWithoutExpanding) {
  EXPECT_EQ(SplitCommand("z3  -in"), (std::vector<std::string>{"z3", "-in"}));
  EXPECT_EQ(SplitCommand("sh -c 'kill -SEGV $$'"),
            (std::vector<std::string>{"sh", "-c", "kill -SEGV $$"}));
  EXPECT_EQ(SplitCommand("a \"b c\"d ''"), (std::vector<std::string>{"a", "b cd", ""}));
  EXPECT_NE(ErrorOf([] { SplitCommand("sh -c 'oops"); }), "");
  EXPECT_NE(ErrorOf([] { SplitCommand("   "); }), "");
}

TEST(SolverTest, BuiltinZ3AnswersEveryFormula) {
  EXPECT_EQ(SolveFile("lra-detour.smt2", "z3").status, SolveStatus::kSat);
  EXPECT_EQ(SolveFile("nra-sqrt2.smt2", "z3").status, SolveStatus::kSat);
  EXPECT_EQ(SolveFile("no-header.smt2", "z3").status, SolveStatus::kSat);
  SolveResult unsat = SolveFile("lra-unsat.smt2", "z3");
  EXPECT_EQ(unsat.status, SolveStatus::kUnsat);
  EXPECT_EQ(unsat.response.rfind("unsat\n", 0), 0u);
  SolveResult typo = SolveFile("typo.smt2", "z3");
  EXPECT_EQ(typo.status, SolveStatus::kFormulaError);
  EXPECT_EQ(typo.message, "z3: line 14 column 35: unknown constant y_9");
}

// The built-in z3 prints what a z3 process prints, byte for byte, also for the QF_LRA formulas
// of difference constraints where z3's API would otherwise ignore the logic. On QF_LRA the
// built-in uses the simplex-based arithmetic solver (z3_solver.cpp), as the process does with
// smt.arith.solver=2.
TEST(SolverTest, BuiltinOutputIsTheZ3ProcessOutput) {
  if (!HaveProgram("z3")) GTEST_SKIP() << "no z3 executable";
  for (const char* name : {"lra-detour.smt2", "lra-unsat.smt2", "nra-sqrt2.smt2",
                           "nra-product.smt2", "nra-detour.smt2", "no-header.smt2", "typo.smt2"}) {
    SolveResult builtin = SolveFile(name, "z3");
    SolveResult process = SolveFile(name, "z3 smt.arith.solver=2 {}");
    SolveResult piped = SolveFile(name, "z3 -in smt.arith.solver=2");
    EXPECT_EQ(builtin.response, process.response) << name;
    EXPECT_EQ(builtin.response, piped.response) << name;
    EXPECT_EQ(builtin.status, process.status) << name;
    std::ifstream sample(kData + "/responses/z3-" +
                         std::string(name).replace(std::string(name).find(".smt2"), 5, ".txt"));
    if (sample) {
      std::stringstream text;
      text << sample.rdbuf();
      // The samples were captured from the z3 executable with its default settings.
      EXPECT_EQ(SolveFile(name, "z3 {}").response, text.str()) << name << " against the sample";
    }
  }
}

TEST(SolverTest, FormulaFromStdinGoesToExternalSolversAsAFile) {
  if (!HaveProgram("z3")) GTEST_SKIP() << "no z3 executable";
  std::string text = io::ReadAll(Formula("lra-detour.smt2"));
  SolverRun run = MakeExternalSolver("z3 smt.arith.solver=2")->Run("-", text, 0);
  EXPECT_EQ(run.output, MakeBuiltinZ3()->Run("-", text, 0).output);
}

TEST(SolverTest, TimeoutStopsTheBuiltinZ3) {
  SolveResult r = SolveFile("hard.smt2", "z3", 1);
  EXPECT_EQ(r.status, SolveStatus::kTimeout);
  EXPECT_EQ(r.message, "solver 'z3' timed out after 1 s");
}

TEST(SolverTest, ExternalSolverPathPlaceholderAndStdin) {
  // {} is replaced by the path ($0 of the script); nothing is appended.
  SolveResult r = SolveFile(
      "lra-detour.smt2", "sh -c 'case $0 in *lra-detour.smt2) echo unsat;; *) echo sat;; esac' {}");
  EXPECT_EQ(r.status, SolveStatus::kUnsat) << r.message;
  // Without {} the path is appended.
  r = SolveFile("lra-detour.smt2", "sh -c 'case $0 in *.smt2) echo unsat;; esac'");
  EXPECT_EQ(r.status, SolveStatus::kUnsat) << r.message;
  // With -in nothing is appended ($0 is "-in") and stdin is the formula.
  r = SolveFile("lra-detour.smt2",
                "sh -c 'read -r l; case $0$l in -in\"(set-option\"*) echo unsat;; esac' -in");
  EXPECT_EQ(r.status, SolveStatus::kUnsat) << r.message;
}

TEST(SolverTest, MissingSolver) {
  SolveResult r = SolveFile("lra-detour.smt2", "no-such-solver-autonav --flag");
  EXPECT_EQ(r.status, SolveStatus::kNotFound);
  EXPECT_EQ(r.message, "solver 'no-such-solver-autonav --flag' not found");
}

TEST(SolverTest, CrashingSolver) {
  SolveResult r = SolveFile("lra-detour.smt2", "sh -c 'kill -SEGV $$'");
  EXPECT_EQ(r.status, SolveStatus::kCrash);
  EXPECT_EQ(r.message, "solver 'sh -c 'kill -SEGV $$'' crashed: killed by signal 11 (" +
                           std::string(strsignal(SIGSEGV)) + ")");
  r = SolveFile("lra-detour.smt2", "sh -c 'echo oops >&2; exit 4'");
  EXPECT_EQ(r.status, SolveStatus::kCrash);
  EXPECT_EQ(r.message,
            "solver 'sh -c 'echo oops >&2; exit 4'' gave no answer (exit status 4): oops");
  r = SolveFile("lra-detour.smt2", "cat");  // prints the formula: not an answer
  EXPECT_EQ(r.status, SolveStatus::kCrash);
}

TEST(SolverTest, HangingSolverIsKilledWithItsChildren) {
  char dir_template[] = "/tmp/autonav-solve-test.XXXXXX";
  ASSERT_NE(mkdtemp(dir_template), nullptr);
  std::string pid_file = std::string(dir_template) + "/pids";
  // The shell starts a background sleep (same process group) and waits: both must go.
  SolveResult r =
      SolveFile("lra-detour.smt2", "sh -c 'sleep 100 & echo $$ $! > " + pid_file + "; wait' ", 1);
  EXPECT_EQ(r.status, SolveStatus::kTimeout);
  EXPECT_EQ(r.message.substr(r.message.size() - 19), "timed out after 1 s");
  std::ifstream pids(pid_file);
  pid_t shell = 0, sleeper = 0;
  ASSERT_TRUE(pids >> shell >> sleeper);
  EXPECT_TRUE(Stopped(shell));
  EXPECT_TRUE(Stopped(sleeper));
  std::remove(pid_file.c_str());
  rmdir(dir_template);
}

TEST(SolverTest, ClassifiesWhatSolversPrint) {
  SolverRun run;
  run.output = "timeout\n";
  EXPECT_EQ(Classify("z3 -T:5", run, 0).status, SolveStatus::kTimeout);
  run.output = "unknown\n((x_0 1.0))\n";
  SolveResult r = Classify("cvc5", run, 0);
  EXPECT_EQ(r.status, SolveStatus::kUnknown);
  EXPECT_EQ(r.message, "solver 'cvc5' answered unknown");
  run.output = "sat\n((x_0 1.0)\n";  // cut off by the time limit
  run.end = SolverRun::End::kTimedOut;
  EXPECT_EQ(Classify("cvc5", run, 2.5).message, "solver 'cvc5' timed out after 2.5 s");
  run.output = "sat\n((x_0 1.0))\n";  // a whole answer just before the limit counts
  EXPECT_EQ(Classify("cvc5", run, 2.5).status, SolveStatus::kSat);
}

// ---- an-extract's library entry point ----

io::FormulaHeader Header(const std::string& name) {
  std::ifstream in(Formula(name));
  return io::ReadFormulaHeader(in, name);
}

io::SmtResponse Response(const std::string& name) {
  std::ifstream in(kData + "/responses/" + name);
  return io::ReadSmtResponse(in, name);
}

TEST(ExtractTest, Z3PlanDropsTheStayAtGoalTail) {
  ExtractResult r = ExtractPlan(Header("lra-detour.smt2"), Response("z3-lra-detour.txt"), "r");
  ASSERT_EQ(r.status, ExtractStatus::kPlan);
  ASSERT_EQ(r.plan.points.size(), 6u);  // x_5 = x_6 = goal: one dropped
  EXPECT_EQ(r.dropped, 1);
  EXPECT_EQ(r.plan.points.front(), (core::Vec2{1, 1}));
  EXPECT_EQ(r.plan.points[1], (core::Vec2{3.201, 3.25125}));
  EXPECT_EQ(r.plan.points.back(), (core::Vec2{9, 1}));
  EXPECT_FALSE(r.algebraic);
}

TEST(ExtractTest, Cvc5AndAlgebraicPlans) {
  ExtractResult r = ExtractPlan(Header("lra-detour.smt2"), Response("cvc5-lra-detour.txt"), "r");
  ASSERT_EQ(r.plan.points.size(), 7u);
  EXPECT_EQ(r.plan.points[1], (core::Vec2{3.201, 3.866}));
  r = ExtractPlan(Header("nra-sqrt2.smt2"), Response("z3-nra-sqrt2.txt"), "r");
  ASSERT_EQ(r.plan.points.size(), 4u);
  EXPECT_TRUE(r.algebraic);
  EXPECT_EQ(r.plan.points[1].x, std::sqrt(2.0));
  ExtractResult c =
      ExtractPlan(Header("nra-sqrt2.smt2"), Response("cvc5-algebraic-nra-sqrt2.txt"), "r");
  EXPECT_EQ(c.plan.points, r.plan.points);
}

TEST(ExtractTest, NegativeAndFailedAnswers) {
  EXPECT_EQ(ExtractPlan(Header("lra-unsat.smt2"), Response("cvc5-lra-unsat.txt"), "r").status,
            ExtractStatus::kUnsat);
  EXPECT_EQ(ExtractPlan(Header("nra-sqrt2.smt2"), Response("cvc5-nra-sqrt2.txt"), "r").status,
            ExtractStatus::kUnknown);
  EXPECT_EQ(ErrorOf([] { ExtractPlan(Header("typo.smt2"), Response("z3-typo.txt"), "r.txt"); }),
            "r.txt:1: the solver reported an error: line 14 column 35: unknown constant y_9");
}

TEST(ExtractTest, MissingOrNonNumericWayPoints) {
  io::FormulaHeader h = Header("lra-detour.smt2");
  io::SmtResponse cut = io::ParseSmtResponse("sat\n((x_0 1.0) (y_0 1.0) (x_1 2))\n", "cut");
  EXPECT_EQ(ErrorOf([&] { ExtractPlan(h, cut, "r.txt"); }),
            "r.txt: no value for 'y_1' (the formula has 6 steps: x_0 y_0 ... x_6 y_6)");
  io::SmtResponse odd = io::ParseSmtResponse("sat\n((x_0 1.0)\n (y_0 true))\n", "odd");
  EXPECT_EQ(ErrorOf([&] { ExtractPlan(h, odd, "r.txt"); }), "r.txt:3: 'y_0' is not a real number");
}

}  // namespace
}  // namespace autonav::smt
