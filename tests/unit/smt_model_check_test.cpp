// SPDX-License-Identifier: MIT
// smt::CheckModel (issue 24): every assertion evaluated exactly on the solver's model.
#include <gtest/gtest.h>

#include "error_of.h"

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "autonav/io/formula_header.h"
#include "autonav/io/rational_formula.h"
#include "autonav/io/smt_response.h"
#include "autonav/smt/encode.h"
#include "autonav/smt/extract.h"
#include "autonav/smt/model_check.h"
#include "autonav/smt/solver.h"
#include "smt_fixtures.h"

namespace autonav::smt {
namespace {

using autonav::testing::ErrorOf;
using testing::Block;
using testing::Query;
using testing::Text;

std::string Data(const std::string& name) {
  std::ifstream in(std::string(AUTONAV_TEST_DATA) + "/" + name);
  EXPECT_TRUE(in.good()) << name;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

ModelCheck Check(const std::string& formula, const std::string& response) {
  io::SmtResponse r = io::ParseSmtResponse(response, "r.txt");
  return CheckModel(formula, "f.smt2", r, "r.txt");
}

std::string Refusal(const std::string& formula, const std::string& response) {
  return ErrorOf([&] { Check(formula, response); });
}

// What an-extract does, for the whole path (model check, then the plan).
ExtractResult Extract(const std::string& formula, const std::string& response) {
  std::istringstream in(formula);
  io::FormulaHeader header = io::ReadFormulaHeader(in, "f.smt2");
  io::SmtResponse r = io::ParseSmtResponse(response, "r.txt");
  return ExtractCheckedPlan(formula, "f.smt2", header, r, "r.txt");
}

// The formula for `options` around Block() and the built-in z3's answer to it.
struct Solved {
  std::string formula, response;
};
Solved Solve(const EncodeOptions& options) {
  Solved s;
  s.formula = Text(Encode(options, Block(), "obstacles.csv"));
  SolveOptions so;
  so.timeout = 60;
  SolveResult r = smt::Solve(so, "f.smt2", s.formula);
  EXPECT_EQ(r.status, SolveStatus::kSat) << r.message;
  s.response = r.response;
  return s;
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A formula with only the way-points' header and declarations, then `body`.
std::string Formula(int steps, const std::string& body) {
  std::string f = "; autonav: encoding=hand-written steps=" + std::to_string(steps) +
                  " start=0,0 goal=1,1 max_step=3 inflate=0 margin=0 bounds=0,0,4,4 obstacles=0\n";
  for (int t = 0; t <= steps; ++t) {
    f += "(declare-const x_" + std::to_string(t) + " Real)\n(declare-const y_" + std::to_string(t) +
         " Real)\n";
  }
  return f + body + "(check-sat)\n";
}

TEST(ModelCheckTest, SolverModelsHoldForEveryEncoding) {
  for (const char* encoding : {"lra-faces", "lra-goal", "lra-sym", "lra-bool", "nra-paper"}) {
    Solved s = Solve(Query(encoding));
    ModelCheck c = Check(s.formula, s.response);
    EXPECT_GT(c.assertions, 10) << encoding;
    EXPECT_EQ(c.held, c.assertions) << encoding;
    EXPECT_TRUE(c.undecided.empty()) << encoding;
    // lra-bool's face Booleans and nra-paper's separating lines are not in the get-value: the
    // obstacle assertions hold for some values of them.
    bool auxiliary = std::string(encoding) == "lra-bool" || std::string(encoding) == "nra-paper";
    EXPECT_EQ(c.completed > 0, auxiliary) << encoding;
  }
  EncodeOptions length = Query("lra-faces");
  length.objective = "length";
  Solved s = Solve(length);
  ModelCheck c = Check(s.formula, s.response);
  EXPECT_EQ(c.held, c.assertions);  // the path lengths l_t are auxiliary
  EXPECT_GT(c.completed, 0);
}

TEST(ModelCheckTest, SampleResponsesOfZ3AndCvc5Hold) {
  std::string lra = Data("formulas/lra-detour.smt2");
  for (const char* r : {"responses/z3-lra-detour.txt", "responses/cvc5-lra-detour.txt"}) {
    ModelCheck c = Check(lra, Data(r));
    EXPECT_EQ(c.held, 31) << r;
    EXPECT_EQ(c.assertions, 31) << r;
  }
}

TEST(ModelCheckTest, AForeignModelNamesTheViolatedAssertion) {
  Solved mine = Solve(Query("lra-faces"));
  EncodeOptions other_start = Query("lra-faces");
  other_start.start = {1, 2};
  std::string error = Refusal(mine.formula, Solve(other_start).response);
  EXPECT_TRUE(Contains(error, "r.txt: the model violates assertion 'init' (line ")) << error;
  EXPECT_TRUE(Contains(error, "with x_0 = 1.0, y_0 = 2.0")) << error;
  EncodeOptions other_goal = Query("lra-faces");
  other_goal.goal = {9, 2};
  error = Refusal(mine.formula, Solve(other_goal).response);
  EXPECT_TRUE(Contains(error, "violates assertion 'goal'")) << error;
  EXPECT_EQ(ErrorOf([&] { Extract(mine.formula, Solve(other_goal).response); }), error);
}

TEST(ModelCheckTest, TenStepsOnASixStepFormulaAreRefused) {
  Solved six = Solve(Query("lra-faces", 6));
  Solved ten = Solve(Query("lra-faces", 10));
  std::string error = Refusal(six.formula, ten.response);
  EXPECT_TRUE(Contains(error, "a value for 'x_7', which the formula does not declare")) << error;
  EXPECT_EQ(error.rfind("r.txt:", 0), 0u) << error;
}

TEST(ModelCheckTest, TenToThe400IsRefused) {
  std::string big = "1" + std::string(400, '0');
  // Through the bounds of an encoded formula: the assertion says why.
  std::string lra = Data("formulas/lra-detour.smt2");
  std::string response = Replace(Data("responses/z3-lra-detour.txt"), "(/ 3201.0 1000.0)", big);
  EXPECT_TRUE(Contains(Refusal(lra, response), "violates assertion 'mov_0'"));
  // Where it satisfies every assertion (exactly), no plan can hold it.
  std::string f = Formula(2, "(assert (! (= (* x_1 y_1) 1.0) :named hyperbola))\n");
  std::string r =
      "sat\n((x_0 0) (y_0 0)\n (x_1 " + big + ")\n (y_1 (/ 1 " + big + ")) (x_2 1) (y_2 1))\n";
  EXPECT_EQ(Check(f, r).held, 1);
  std::string error = ErrorOf([&] { Extract(f, r); });
  EXPECT_EQ(error.rfind("r.txt:3: 'x_1' is 10000", 0), 0u) << error;
  EXPECT_TRUE(Contains(error, "beyond the range of a double: no plan can hold it")) << error;
}

TEST(ModelCheckTest, AMissingValueIsRefused) {
  std::string response =
      Replace(Data("responses/z3-lra-detour.txt"), " (y_3 (/ 6201.0 1000.0))\n", "");
  EXPECT_EQ(Refusal(Data("formulas/lra-detour.smt2"), response),
            "r.txt: no value for 'y_3', which the get-value on line 80 of the formula asks for");
}

TEST(ModelCheckTest, AValueForAnUndeclaredNameIsRefused) {
  std::string response =
      Replace(Data("responses/z3-lra-detour.txt"), " (y_6 1.0))", " (y_6 1.0)\n (z 1.0))");
  EXPECT_EQ(Refusal(Data("formulas/lra-detour.smt2"), response),
            "r.txt:16: a value for 'z', which the formula does not declare: the response answers "
            "another formula");
}

TEST(ModelCheckTest, ValuesOfTheWrongSortAreRefused) {
  std::string f = Formula(1, "(declare-const p Bool)\n(declare-const n Int)\n");
  EXPECT_EQ(Refusal(f, "sat\n((x_0 true))"), "r.txt:2: 'x_0' is not a real number");
  EXPECT_EQ(Refusal(f, "sat\n((p 1.0))"), "r.txt:2: 'p' is not a Boolean: 1.0");
  EXPECT_EQ(Refusal(f, "sat\n((n (/ 1 2)))"), "r.txt:2: 'n' is not an integer: (/ 1 2)");
}

TEST(ModelCheckTest, NonlinearFormulasAreEvaluatedExactly) {
  std::string product = Data("formulas/nra-product.smt2");
  for (const char* r : {"responses/z3-nra-product.txt", "responses/cvc5-nra-product.txt"}) {
    EXPECT_EQ(Check(product, Data(r)).held, 4) << r;
  }
  std::string wrong =
      Replace(Data("responses/cvc5-nra-product.txt"), "(y_1 (/ 3 2))", "(y_1 1.5000001)");
  EXPECT_TRUE(
      Contains(Refusal(product, wrong), "violates assertion 'hyperbola' (line 24 of the formula)"));

  // Irrational way-points: x_1 = sqrt(2) and roots of y^3 - 3y + 1, decided exactly.
  std::string sqrt2 = Data("formulas/nra-sqrt2.smt2");
  for (const char* r : {"responses/z3-nra-sqrt2.txt", "responses/cvc5-algebraic-nra-sqrt2.txt"}) {
    ModelCheck c = Check(sqrt2, Data(r));
    EXPECT_EQ(c.held, 6) << r;
    EXPECT_TRUE(c.undecided.empty()) << r;
  }
  std::string swapped =
      Replace(Data("responses/z3-nra-sqrt2.txt"), "(x_1 (root-obj (+ (^ x 2) (- 2)) 2))",
              "(x_1 (root-obj (+ (^ x 2) (- 2)) 1))");
  EXPECT_TRUE(Contains(Refusal(sqrt2, swapped), "violates assertion 'sqrt2'"));
  // 1.41421356237 is close to sqrt(2), and not it.
  std::string close = Replace(Data("responses/z3-nra-sqrt2.txt"),
                              "(x_1 (root-obj (+ (^ x 2) (- 2)) 2))", "(x_1 1.41421356237)");
  EXPECT_TRUE(Contains(Refusal(sqrt2, close), "violates assertion 'sqrt2'"));
}

TEST(ModelCheckTest, AuxiliaryConstantsAreExistential) {
  // nra-paper's separating lines a, b, c: a way-point moved into obstacle 0 has none.
  std::string nra = Data("formulas/nra-detour.smt2");
  ModelCheck c = Check(nra, Data("responses/z3-nra-detour.txt"));
  EXPECT_EQ(c.held, c.assertions);
  EXPECT_EQ(c.completed, 12);
  std::string inside =
      Replace(Data("responses/z3-nra-detour.txt"), "(y_2 (/ 13.0 2.0))", "(y_2 5.0)");
  EXPECT_EQ(Refusal(nra, inside),
            "r.txt: the model violates assertion 'free_1_0' (line 106 of the formula) whatever the "
            "values of "
            "a_1_0, b_1_0, c_1_0 (not in the response)");
  // Booleans: p must be false, and then the other side fails.
  std::string f = Formula(0,
                          "(declare-const p Bool)\n(declare-const a Real)\n"
                          "(assert (! (and (=> p (> x_0 2)) (or p (< x_0 0))) :named b))\n"
                          "(assert (! (and (< a x_0) (> a 0.5)) :named r))\n");
  EXPECT_EQ(Check(f, "sat\n((x_0 3) (y_0 0))").completed, 2);
  EXPECT_TRUE(Contains(Refusal(f, "sat\n((x_0 1) (y_0 0))"), "violates assertion 'b'"));
  EXPECT_TRUE(Contains(Refusal(f, "sat\n((x_0 -1) (y_0 0))"),
                       "violates assertion 'r' (line 7 of the formula) whatever the values of a "
                       "(not in the response)"));
  // A value the response does give is used, not guessed.
  EXPECT_TRUE(Contains(Refusal(f, "sat\n((x_0 3) (y_0 0) (a 0))"), "violates assertion 'r'"));
}

TEST(ModelCheckTest, TheTermLanguage) {
  std::string f = Formula(0,
                          "(declare-const n Int)\n(declare-const p Bool)\n"
                          "(define-fun twice ((v Real)) Real (* 2 v))\n"
                          "(define-fun big () Bool (> (twice x_0) 10))\n"
                          "(assert (! (let ((s (+ x_0 y_0)) (d (- x_0 y_0))) (= (* s d) 24.0)) "
                          ":named let))\n"
                          "(assert (= (ite big (to_real n) (- 1.5)) 3))\n"
                          "(assert (distinct x_0 y_0 (/ 1 3)))\n"
                          "(assert (xor p (<= 0 y_0 x_0) false))\n"
                          "(assert (=> p p big))\n");
  EXPECT_EQ(Check(f, "sat\n((x_0 5.5) (y_0 2.5) (n 3) (p false))").held, 5);
  // get-value may ask for a defined constant: its value must be the definition's.
  std::string g = f.substr(0, f.rfind("(check-sat)")) + "(check-sat)\n(get-value (big))\n";
  EXPECT_EQ(Check(g, "sat\n((x_0 5.5) (y_0 2.5) (n 3) (p false) (big true))").held, 5);
  EXPECT_EQ(Refusal(g, "sat\n((x_0 5.5) (y_0 2.5) (n 3) (p false)\n (big false))"),
            "r.txt:3: 'big' = false is not what the formula defines it to be");
  EXPECT_EQ(Refusal(g, "sat\n((x_0 5.5) (y_0 2.5) (n 3) (p false))"),
            "r.txt: no value for 'big', which the get-value on line 14 of the formula asks for");
  // The second assertion, unnamed: its number and line.
  EXPECT_EQ(Refusal(f, "sat\n((x_0 5.5) (y_0 2.5) (n 4) (p false))"),
            "r.txt: the model violates assertion 2 (line 9 of the formula) with x_0 = 5.5, n = 4");
}

TEST(ModelCheckTest, AFormulaWithoutCheckSatIsRefused) {
  const std::string f = Formula(0, "");
  EXPECT_EQ(Refusal(f.substr(0, f.rfind("(check-sat)")), "sat\n((x_0 0) (y_0 0))"),
            "f.smt2: the formula has no (check-sat): no response can answer it");
}

TEST(ModelCheckTest, WhatCannotBeDecidedExactlyIsSaid) {
  std::string f = Formula(0,
                          "(assert (! (= (* x_0 y_0) 2.0) :named product))\n"
                          "(assert (! (> (* x_0 y_0) 1.9) :named above))\n"
                          "(assert (! (> (/ 1 x_0) 0) :named inverse))\n");
  std::string root = "(root-obj (+ (^ x 2) (- 2)) 2)";
  ModelCheck c = Check(f, "sat\n((x_0 " + root + ") (y_0 " + root + "))");
  EXPECT_EQ(c.held, 1);  // 'above', by narrowing the intervals of both square roots
  ASSERT_EQ(c.undecided.size(), 2u);
  EXPECT_EQ(
      c.undecided[0],
      "'product' (line 4 of the formula): irrational values that the check cannot compare exactly");
  EXPECT_EQ(
      c.undecided[1],
      "'inverse' (line 6 of the formula): a division by a term that is not a rational number");
  std::string g = Formula(0, "(assert (! (> (/ 1 (- x_0 x_0)) 0) :named zero))\n");
  EXPECT_EQ(
      Check(g, "sat\n((x_0 1) (y_0 0))").undecided.front(),
      "'zero' (line 4 of the formula): a division by zero, whose value is the solver's choice");
}

TEST(ModelCheckTest, UnsupportedConstructsAreRefused) {
  auto refused = [](const std::string& body) {
    return Refusal(Formula(0, body), "sat\n((x_0 0) (y_0 0))");
  };
  EXPECT_EQ(refused("(assert (forall ((z Real)) (> z x_0)))\n"),
            "f.smt2:4: the model check does not support 'forall': (forall ((z Real)) (> z x_0))");
  EXPECT_TRUE(Contains(refused("(declare-fun f (Real) Real)\n"),
                       "f.smt2:4: the model check does not support functions"));
  EXPECT_TRUE(Contains(refused("(push 1)\n"), "does not support 'push'"));
  EXPECT_TRUE(Contains(refused("(assert (= (div 7 2) x_0))\n"), "does not support 'div'"));
  EXPECT_TRUE(Contains(refused("(declare-const s String)\n"), "does not support this sort"));
  EXPECT_TRUE(Contains(refused("(assert (> x_0 y_9))\n"), "f.smt2:4: unknown symbol 'y_9'"));
  EXPECT_TRUE(
      Contains(refused("(assert (and x_0 y_0))\n"), "f.smt2:4: a Boolean was expected: x_0"));
  EXPECT_TRUE(Contains(refused("(check-sat)\n(assert true)\n"), "commands after (check-sat)"));
  EXPECT_TRUE(Contains(refused("(assert (> x_0 -1))\n"), "unknown symbol '-1'"));
  EXPECT_TRUE(Contains(refused("(get-value ((+ x_0 1)))\n"),
                       "f.smt2:4: the model check does not support get-value of anything but "
                       "constants: (+ x_0 1)"));
}

TEST(ModelCheckTest, ABigResponseIsCheckedAndExtracted) {
  // 200 001 values: quadratic lookups took minutes; the check and the plan are linear.
  const int steps = 100000;
  std::string f = "; autonav: encoding=lra-faces steps=" + std::to_string(steps) +
                  " start=0,0 goal=" + std::to_string(steps) +
                  ",0 max_step=2 inflate=0 margin=0 bounds=-1,-1,200000,1 obstacles=0\n";
  std::string r = "sat\n(";
  for (int t = 0; t <= steps; ++t) {
    std::string i = std::to_string(t);
    f += "(declare-const x_" + i + " Real)\n(declare-const y_" + i + " Real)\n";
    if (t > 0) {
      std::string p = std::to_string(t - 1);
      f += "(assert (! (and (< (- x_" + i + " x_" + p + ") 2.0) (< (- x_" + p + " x_" + i +
           ") 2.0)) :named mov_" + p + "))\n";
    }
    r += "(x_" + i + " " + i + ".0) (y_" + i + " 0.0)\n";
  }
  f += "(assert (! (and (= x_0 0.0) (= y_0 0.0)) :named init))\n(check-sat)\n";
  ExtractResult e = Extract(f, r + ")\n");
  EXPECT_EQ(e.check.held, steps + 1);
  ASSERT_EQ(e.plan.points.size(), static_cast<size_t>(steps + 1));
  EXPECT_EQ(e.plan.points.back().x, steps);
  std::string wrong = Replace(r, "(x_77777 77777.0)", "(x_77777 77779.0)");
  EXPECT_TRUE(
      Contains(ErrorOf([&] { Extract(f, wrong + ")\n"); }), "violates assertion 'mov_77776'"));
}

TEST(ModelCheckTest, FourierMotzkinKeepsStrictness) {
  using io::LinearConstraint;
  using R = LinearConstraint::Relation;
  auto c = [](std::map<int, mpq_class> k, int constant, R r) {
    LinearConstraint x;
    x.coefficients = std::move(k);
    x.constant = constant;
    x.relation = r;
    return x;
  };
  long budget = 1000;
  // u < 1 and u >= 1 (1 - u <= 0): none; u <= 1 and u >= 1: u = 1.
  EXPECT_FALSE(*io::Feasible({c({{0, 1}}, -1, R::kLess), c({{0, -1}}, 1, R::kLessEqual)}, &budget));
  EXPECT_TRUE(
      *io::Feasible({c({{0, 1}}, -1, R::kLessEqual), c({{0, -1}}, 1, R::kLessEqual)}, &budget));
  // u + v = 2, u - v = 0, u > 1: none.
  EXPECT_FALSE(*io::Feasible({c({{0, 1}, {1, 1}}, -2, R::kEqual),
                              c({{0, 1}, {1, -1}}, 0, R::kEqual), c({{0, -1}}, 1, R::kLess)},
                             &budget));
  long none = 0;
  EXPECT_FALSE(io::Feasible({c({{0, 1}}, -1, R::kLess), c({{0, -1}}, 1, R::kLessEqual)}, &none));
}

}  // namespace
}  // namespace autonav::smt
