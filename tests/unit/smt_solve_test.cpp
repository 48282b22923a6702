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
#include "autonav/smt/portfolio.h"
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
  EXPECT_EQ(Classify("cvc5", run, 2.5).message,
            "solver 'cvc5' was cut off at the time limit (2.5 s) after it printed 'sat': no whole "
            "answer");
  run.output = "";
  EXPECT_EQ(Classify("cvc5", run, 2.5).message, "solver 'cvc5' timed out after 2.5 s");
  // A run stopped at the limit is never an answer, whatever it printed: the values may be cut.
  run.output = "sat\n";
  r = Classify("cvc5", run, 2.5);
  EXPECT_EQ(r.status, SolveStatus::kTimeout);
  EXPECT_EQ(r.message,
            "solver 'cvc5' was cut off at the time limit (2.5 s) after it printed 'sat': no whole "
            "answer");
  run.output = "sat\n((x_0 1.0))\n";
  EXPECT_EQ(Classify("cvc5", run, 2.5).status, SolveStatus::kTimeout);
  run.end = SolverRun::End::kExited;
  run.output = "sat\nunsat\n(error \"line 9 column 10: model is not available\")\n";
  r = Classify("z3", run, 0);
  EXPECT_EQ(r.status, SolveStatus::kFormulaError);
  EXPECT_EQ(r.message,
            "solver 'z3' printed two answers (sat, unsat): the formula must have one check-sat");
  run.output = "sat\n((x 1)\n unsat)\n";  // a value named unsat is not an answer
  EXPECT_EQ(Classify("z3", run, 0).status, SolveStatus::kCrash);
}

// ---- time limits, child processes, hostile formulas (issue 24) ----

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// A QF_NIA formula that z3 takes seconds to parse (3.7 s here for n = 80000, 5.5 MB) and then
// cannot solve (hard.smt2's factoring): a limit must stop it while it is still being read.
std::string SlowToParse(int n) {
  std::string text = "(set-logic QF_NIA)\n(declare-const p Int)\n(declare-const q Int)\n";
  for (int i = 0; i < n; ++i) text += "(declare-const v" + std::to_string(i) + " Int)\n";
  for (int i = 0; i + 1 < n; ++i) {
    text += "(assert (< (+ v" + std::to_string(i) + " (* 2 v" + std::to_string(i + 1) + ")) " +
            std::to_string(i) + "))\n";
  }
  return text + "(assert (and (> p 1) (> q 1) (= (* p q) 1000000016000000063)))\n(check-sat)\n";
}

TEST(TimeLimitTest, DeadlineSaturates) {
  const Clock::time_point now = Clock::now();
  for (double none : {0.0, -1.0, std::nan(""), HUGE_VAL, 1e10, 1e19, 1e300}) {
    EXPECT_EQ(Deadline(now, none), Clock::time_point::max()) << none;
  }
  EXPECT_EQ(Deadline(now, 1.5) - now, std::chrono::milliseconds(1500));
  EXPECT_EQ(Deadline(now, 1e8) - now, std::chrono::seconds(100000000));
  EXPECT_EQ(Deadline(Clock::time_point::max() - std::chrono::seconds(1), 10),
            Clock::time_point::max());
}

// The limit holds while z3 parses, before check-sat starts (where Z3_interrupt was lost), for
// the built-in z3, a session and the portfolio. Generous bounds: a loaded machine is slow, and
// the limit itself is what matters (an unbounded run would take minutes).
TEST(TimeLimitTest, HoldsWhileTheBuiltinZ3Parses) {
  const std::string text = SlowToParse(80000);
  SolveOptions options;
  options.timeout = 0.3;
  Clock::time_point start = Clock::now();
  SolveResult r = Solve(options, "slow.smt2", text);
  EXPECT_EQ(r.status, SolveStatus::kTimeout) << r.message;
  EXPECT_LT(SecondsSince(start), 0.3 + 5);
  start = Clock::now();
  r = SolvePortfolio({"z3"}, 0.3, "slow.smt2", text);
  EXPECT_EQ(r.status, SolveStatus::kTimeout) << r.message;
  EXPECT_LT(SecondsSince(start), 0.3 + 5);
  Z3Session session(text.substr(0, text.rfind("(check-sat)")));
  start = Clock::now();
  EXPECT_EQ(session.Run("(check-sat)\n", 0.3).end, SolverRun::End::kTimedOut);
  EXPECT_LT(SecondsSince(start), 0.3 + 5);
  // A limit shorter than the start of the child still holds.
  start = Clock::now();
  EXPECT_EQ(SolveFile("hard.smt2", "z3", 0.001).status, SolveStatus::kTimeout);
  EXPECT_LT(SecondsSince(start), 5);
}

TEST(TimeLimitTest, ASessionStartsAfreshAfterATimeout) {
  std::string hard = io::ReadAll(Formula("hard.smt2"));
  Z3Session session(hard.substr(0, hard.find("(check-sat)")));
  EXPECT_EQ(session.Run("(check-sat)\n", 0.2).end, SolverRun::End::kTimedOut);
  SolverRun run = session.Run("(echo \"again\")\n", 0);
  EXPECT_EQ(run.end, SolverRun::End::kExited);
  EXPECT_EQ(run.output, "again\n");
}

TEST(TimeLimitTest, HugeLimitsAreNoLimit) {
  for (double limit : {1e10, 1e19, HUGE_VAL}) {
    EXPECT_EQ(SolveFile("lra-detour.smt2", "z3", limit).status, SolveStatus::kSat) << limit;
    EXPECT_EQ(SolveFile("lra-detour.smt2", "sh -c 'sleep 0.2; echo unsat'", limit).status,
              SolveStatus::kUnsat)
        << limit;
  }
}

TEST(TimeLimitTest, ASatCutOffAtTheLimitIsNoAnswer) {
  SolveResult r = SolveFile("lra-detour.smt2", "sh -c 'echo sat; sleep 100'", 0.3);
  EXPECT_EQ(r.status, SolveStatus::kTimeout);
  EXPECT_NE(r.message.find("was cut off at the time limit (0.3 s) after it printed 'sat'"),
            std::string::npos)
      << r.message;
}

TEST(TimeLimitTest, TwoCheckSatsAreTheFormulasFault) {
  SolveOptions options;
  SolveResult r = Solve(options, "two.smt2",
                        "(declare-const x Int)\n(assert (> x 1))\n(check-sat)\n(assert (< x 0))\n"
                        "(check-sat)\n");
  EXPECT_EQ(r.status, SolveStatus::kFormulaError);
  EXPECT_EQ(r.message,
            "solver 'z3' printed two answers (sat, unsat): the formula must have one check-sat");
}

TEST(WorkerTest, RepliesCrashesAndDeadlines) {
  Worker echo([](const std::string& request) { return "<" + request + ">"; }, false);
  std::string reply;
  const Clock::time_point never = Clock::time_point::max();
  ASSERT_EQ(echo.Call("a", never, &reply), Worker::Outcome::kReplied);
  EXPECT_EQ(reply, "<a>");
  std::string big(1 << 20, 'x');  // more than a socket buffer, both ways
  ASSERT_EQ(echo.Call(big, never, &reply), Worker::Outcome::kReplied);
  EXPECT_EQ(reply.size(), big.size() + 2);
  Worker crash([](const std::string&) -> std::string { abort(); }, false);
  EXPECT_EQ(crash.Call("", never, &reply), Worker::Outcome::kEnded);
  EXPECT_TRUE(WIFSIGNALED(crash.wait_status()));
  EXPECT_EQ(WTERMSIG(crash.wait_status()), SIGABRT);
  Worker thrower([](const std::string&) -> std::string { throw std::runtime_error("x"); }, true);
  EXPECT_EQ(thrower.Call("", never, &reply), Worker::Outcome::kEnded);
  EXPECT_EQ(WEXITSTATUS(thrower.wait_status()), Worker::kFailedStatus);
  Worker slow(
      [](const std::string&) {
        sleep(100);
        return std::string();
      },
      false);
  const Clock::time_point start = Clock::now();
  EXPECT_EQ(slow.Call("", Deadline(start, 0.2), &reply), Worker::Outcome::kTimedOut);
  EXPECT_LT(SecondsSince(start), 5);
  EXPECT_EQ(WTERMSIG(slow.wait_status()), SIGKILL);
}

std::string Refusal(const std::string& text) {
  return ErrorOf([&] { CheckBuiltinFormula(text, "f.smt2"); });
}

TEST(BuiltinFormulaTest, RefusesWhatReadsOrWritesFiles) {
  EXPECT_EQ(Refusal("(set-logic QF_LRA)\n(set-option :regular-output-channel \"/tmp/x\")\n"),
            "f.smt2:2: (set-option :regular-output-channel ...) is refused: the built-in z3 takes "
            "the standard SMT-LIB options only, and not the output channels (a file to write); "
            "an external solver (--solver 'z3 -in') runs it as it is");
  EXPECT_EQ(Refusal("(include \"other.smt2\")"),
            "f.smt2:1: (include ...) is refused: the built-in z3 runs the SMT-LIB 2.6 commands "
            "and z3's optimisation only, none that reads or writes a file; an external solver "
            "(--solver 'z3 -in') runs it as it is");
  // z3 reads a quoted symbol, or a comment before the name, as the same command.
  for (const char* text :
       {"(set-option :diagnostic-output-channel \"x\")", "(|include| \"x\")",
        "( ; a comment\n include \"x\")", "(get-proof-graph)", "(set-option :sat.drat.file \"x\")",
        "(set-option :trace true)", "(check-sat-using smt)",
        "(declare-const |a\\| (include \"x\")| Int)\n(include \"y\")",
        "(echo \"a\"\"\")(include \"y\")", "; c\r(echo \"x\")\n(include \"y\")"}) {
    EXPECT_NE(Refusal(text), "") << text;
  }
  EXPECT_EQ(
      Refusal("(echo \"x\")\n\n(declare-const |a\\\\| Int)\n(include \"y\")|)\n(include \"z\")")
          .substr(0, 9),
      "f.smt2:5:");
}

TEST(BuiltinFormulaTest, LetsEveryAutonavFormulaThrough) {
  for (const char* name :
       {"lra-detour.smt2", "lra-unsat.smt2", "nra-sqrt2.smt2", "nra-product.smt2",
        "nra-detour.smt2", "no-header.smt2", "typo.smt2", "hard.smt2"}) {
    EXPECT_EQ(Refusal(io::ReadAll(Formula(name))), "") << name;
  }
  // What only looks like a command: in a comment, a string, a quoted symbol, a nested term.
  for (const char* text :
       {"; (include \"x\")\n(check-sat)", "(echo \"(include \\\"x\\\")\")",
        "(declare-const |(include \"x\")| Int)", "(assert (! (> x 1) :named |(include|))",
        "(set-option :produce-unsat-cores true)(minimize x)(get-objectives)", ")) (check-sat)",
        "(assert (include x))"}) {
    EXPECT_EQ(Refusal(text), "") << text;
  }
}

// The built-in z3's child can open no file even when the check is bypassed (a session does not
// check its prefix, which the planner writes): the seccomp filter is the mechanism underneath.
TEST(BuiltinFormulaTest, TheChildCannotOpenFiles) {
  char dir[] = "/tmp/autonav-solve-test.XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  const std::string target = std::string(dir) + "/written.txt";
  std::ofstream(std::string(dir) + "/in.smt2") << "(echo \"read\")\n";
  const std::string hostile = "(set-option :regular-output-channel \"" + target +
                              "\")\n(include \"" + std::string(dir) +
                              "/in.smt2\")\n(echo \"hello\")\n";
  Z3Session session(hostile);
  SolverRun run = session.Run("", 5);
  EXPECT_EQ(run.output.find("read"), std::string::npos) << run.output;
  EXPECT_NE(access(target.c_str(), F_OK), 0) << "the formula wrote " << target;
  EXPECT_THROW(Solve(SolveOptions(), "f.smt2", hostile), core::InputError);
  std::remove((std::string(dir) + "/in.smt2").c_str());
  rmdir(dir);
}

TEST(FormulaFileTest, AStdinCopyLivesInTmpdirAsLongAsTheObject) {
  std::string path;
  {
    FormulaFile file("-", "(check-sat)\n");
    path = file.path();
    EXPECT_NE(path.find("autonav-formula."), std::string::npos);
    EXPECT_EQ(io::ReadAll(path), "(check-sat)\n");
  }
  EXPECT_NE(access(path.c_str(), F_OK), 0);
  FormulaFile named("plan.smt2", "ignored");
  EXPECT_EQ(named.path(), "plan.smt2");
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
