// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include "error_of.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "autonav/core/error.h"
#include "autonav/io/rational.h"
#include "autonav/io/rational_algebraic.h"
#include "autonav/io/rational_poly.h"
#include "autonav/io/smt_response.h"

namespace autonav::io {
namespace {

const std::string kResponses = std::string(AUTONAV_TEST_DATA) + "/responses/";

using autonav::testing::ErrorOf;

SmtResponse Parse(const std::string& text) { return ParseSmtResponse(text, "r.txt"); }

SmtResponse ReadSample(const std::string& name) {
  std::ifstream in(kResponses + name);
  EXPECT_TRUE(in.good()) << name;
  return ReadSmtResponse(in, name);
}

double Value(const SmtResponse& r, const std::string& name) {
  const SmtValue* v = r.Find(name);
  EXPECT_NE(v, nullptr) << name;
  EXPECT_TRUE(v && v->number) << name;
  return v && v->number ? *v->number : NAN;
}

TEST(RationalTest, ParsesSolverNumerals) {
  mpq_class q;
  ASSERT_TRUE(ParseRational("2.50", &q));
  EXPECT_EQ(q, mpq_class(5, 2));
  ASSERT_TRUE(ParseRational("-3/12", &q));
  EXPECT_EQ(q, mpq_class(-1, 4));
  ASSERT_TRUE(ParseRational("007", &q));
  EXPECT_EQ(q, 7);
  for (const char* bad : {"", "-", "1.", ".5", "1e5", "1/0", "3.2O1", "x", "1/-2", "--1"}) {
    EXPECT_FALSE(ParseRational(bad, &q)) << bad;
  }
}

TEST(RationalTest, ToDoubleRoundsToNearest) {
  EXPECT_EQ(ToDouble(mpq_class(1, 3)), 1.0 / 3.0);
  EXPECT_EQ(ToDouble(mpq_class(-2, 3)), -2.0 / 3.0);
  mpq_class tenth;
  ASSERT_TRUE(ParseRational("0.1", &tenth));
  EXPECT_EQ(ToDouble(tenth), 0.1);
  // 2^53 + 1 lies halfway between two doubles: ties go to the even one, 2^53.
  mpz_class big = (mpz_class(1) << 53) + 1;
  EXPECT_EQ(ToDouble(mpq_class(big)), 9007199254740992.0);
  EXPECT_EQ(ToDouble(mpq_class((mpz_class(1) << 53) + 3)), 9007199254740996.0);
}

TEST(RationalPolyTest, RootsOfXSquaredMinusTwo) {
  RationalPoly p({-2, 0, 1});
  EXPECT_EQ(CountRealRoots(p), 2);
  EXPECT_EQ(ToDouble(*RealRoot(p, 1)), -std::sqrt(2.0));
  EXPECT_EQ(ToDouble(*RealRoot(p, 2)), std::sqrt(2.0));
  EXPECT_FALSE(RealRoot(p, 3));
  EXPECT_FALSE(RealRoot(RationalPoly({1, 0, 1}), 1));  // x^2 + 1
  EXPECT_FALSE(RealRoot(RationalPoly::Constant(3), 1));
}

TEST(RationalPolyTest, RationalAndRepeatedRootsAreExact) {
  // (x - 1)^2 (x + 2) = x^3 - 3x + 2: distinct roots -2 and 1.
  RationalPoly p({2, -3, 0, 1});
  EXPECT_EQ(CountRealRoots(p), 2);
  EXPECT_EQ(*RealRoot(p, 1), -2);
  EXPECT_EQ(*RealRoot(p, 2), 1);
  // 4x^2 - 1: roots ±1/2 met exactly.
  EXPECT_EQ(*RealRoot(RationalPoly({-1, 0, 4}), 1), mpq_class(-1, 2));
  EXPECT_EQ(*RealRoot(RationalPoly({0, 1}), 1), 0);
}

TEST(RationalPolyTest, TinyAndLargeRoots) {
  mpz_class big;
  mpz_ui_pow_ui(big.get_mpz_t(), 10, 200);
  RationalPoly tiny({mpq_class(-1), mpq_class(big)});  // 10^200 x - 1
  EXPECT_EQ(ToDouble(*RealRoot(tiny, 1)), 1e-200);
  RationalPoly large({mpq_class(-big), mpq_class(1)});  // x - 10^200
  EXPECT_EQ(ToDouble(*RealRoot(large, 1)), 1e200);
}

TEST(RationalPolyTest, RootInInterval) {
  RationalPoly p({-2, 0, 1});
  EXPECT_EQ(ToDouble(*RootInInterval(p, mpq_class(5, 4), true, mpq_class(3, 2), true)),
            std::sqrt(2.0));
  EXPECT_FALSE(RootInInterval(p, -2, true, 2, true));  // two roots
  EXPECT_FALSE(RootInInterval(p, 0, true, 1, true));   // none
  RationalPoly q({-1, 0, 1});                          // roots ±1
  EXPECT_FALSE(RootInInterval(q, 1, true, 2, true));   // open end excludes the root
  EXPECT_EQ(*RootInInterval(q, 1, false, 2, true), 1);
  EXPECT_EQ(*RootInInterval(q, 0, true, 1, false), 1);
  EXPECT_EQ(*RootInInterval(q, -1, false, -1, false), -1);  // a point
}

TEST(RationalPolyTest, LibpolySyntax) {
  mpq_class root;
  ASSERT_EQ(ParseLibpolyRoot("1*x^2 + (-2), (-3/2, -5/4)", &root), LibpolyRoot::kRoot);
  EXPECT_EQ(ToDouble(root), -std::sqrt(2.0));
  ASSERT_EQ(ParseLibpolyRoot("(-3)*x^3 + 1*x + 7, [1, 2]", &root), LibpolyRoot::kRoot);
  EXPECT_NEAR(ToDouble(root), 1.41001994891, 1e-10);
  EXPECT_EQ(ParseLibpolyRoot("1*x^2 + (-2), (-2, 2)", &root), LibpolyRoot::kNotOneRoot);
  EXPECT_EQ(ParseLibpolyRoot("1*x^2 + (-2)", &root), LibpolyRoot::kMalformed);
  EXPECT_EQ(ParseLibpolyRoot("1*y^2, (1, 2)", &root), LibpolyRoot::kMalformed);
  EXPECT_EQ(ParseLibpolyRoot("1*x^2 + (-2), (a, 2)", &root), LibpolyRoot::kMalformed);
}

TEST(SmtResponseTest, EveryNumberSyntax) {
  SmtResponse r = Parse(
      "sat\n((a 1.0) (b (- 2.5)) (c (/ 7.0 2.0)) (d (- (/ 1.0 3.0))) (e (/ (- 3) 2))\n"
      " (f 42) (g (/ (- (/ 1 2)) (- 4))) (h (+ 1 (* 2 3) (- 1 0.5))) (i -1/8) (|j k| 0))\n");
  EXPECT_EQ(r.answer, SmtAnswer::kSat);
  EXPECT_EQ(r.answer_line, 1);
  EXPECT_EQ(Value(r, "a"), 1.0);
  EXPECT_EQ(Value(r, "b"), -2.5);
  EXPECT_EQ(Value(r, "c"), 3.5);
  EXPECT_EQ(Value(r, "d"), -1.0 / 3.0);
  EXPECT_EQ(Value(r, "e"), -1.5);
  EXPECT_EQ(Value(r, "f"), 42.0);
  EXPECT_EQ(Value(r, "g"), 0.125);
  EXPECT_EQ(Value(r, "h"), 7.5);
  EXPECT_EQ(Value(r, "i"), -0.125);
  EXPECT_EQ(Value(r, "j k"), 0.0);
  EXPECT_EQ(r.Find("e")->line, 2);
  EXPECT_EQ(r.Find("f")->line, 3);
  EXPECT_FALSE(r.Find("c")->algebraic);
}

TEST(SmtResponseTest, NonNumbersAreKeptWithoutValue) {
  SmtResponse r = Parse("sat\n((b true) (v (_ bv5 8)) (x 1))\n");
  ASSERT_NE(r.Find("b"), nullptr);
  EXPECT_FALSE(r.Find("b")->number);
  EXPECT_FALSE(r.Find("v")->number);
  EXPECT_EQ(Value(r, "x"), 1.0);
}

TEST(SmtResponseTest, Z3RootObjects) {
  SmtResponse r = Parse(
      "sat\n((x_1 (root-obj (+ (^ x 2) (- 2)) 1))\n (x_2 (root-obj (+ (^ x 2) (- 2)) 2))\n"
      " (y (root-obj (+ (^ x 3) (* (- 3) x) 1) 3))\n (z (root-obj (+ (* 4 (^ x 2)) (- 1)) 2)))\n");
  EXPECT_EQ(Value(r, "x_1"), -std::sqrt(2.0));
  EXPECT_EQ(Value(r, "x_2"), std::sqrt(2.0));
  EXPECT_TRUE(r.Find("x_1")->algebraic);
  // The roots of y^3 - 3y + 1 are 2 cos(40, 160, 280 degrees); the largest is 2 cos(2 pi / 9).
  EXPECT_NEAR(Value(r, "y"), 2 * std::cos(2 * M_PI / 9), 4e-16);
  EXPECT_EQ(Value(r, "z"), 0.5);
  EXPECT_NE(ErrorOf([] { Parse("sat\n((x (root-obj (+ (^ x 2) 1) 1)))"); }), "");
  EXPECT_EQ(ErrorOf([] { Parse("sat\n((x (root-obj (+ (^ x 2) (- 2)) 3)))"); }),
            "r.txt:2: root-obj (root-obj (+ (^ x 2) (- 2)) 3) has no such real root");
  EXPECT_EQ(ErrorOf([] { Parse("sat\n((x (root-obj (+ (^ y 2) 1) 1)))"); }),
            "r.txt:2: root-obj polynomial: unexpected 'y'");
}

TEST(SmtResponseTest, SampleZ3AndCvc5AlgebraicAgree) {
  SmtResponse z3 = ReadSample("z3-nra-sqrt2.txt");
  SmtResponse cvc5 = ReadSample("cvc5-algebraic-nra-sqrt2.txt");
  EXPECT_EQ(z3.answer, SmtAnswer::kSat);
  EXPECT_EQ(cvc5.answer, SmtAnswer::kSat);
  for (const char* name : {"x_0", "y_0", "x_1", "y_1", "x_2", "y_2", "x_3", "y_3"}) {
    EXPECT_EQ(Value(z3, name), Value(cvc5, name)) << name;
  }
  EXPECT_EQ(Value(z3, "x_1"), std::sqrt(2.0));
  EXPECT_EQ(Value(z3, "x_2"), -std::sqrt(2.0));
  EXPECT_NEAR(Value(z3, "y_1"), 2 * std::cos(8 * M_PI / 9), 4e-16);
  EXPECT_NEAR(Value(z3, "y_2"), 2 * std::cos(4 * M_PI / 9), 4e-16);
}

TEST(SmtResponseTest, SampleLraAnswers) {
  SmtResponse z3 = ReadSample("z3-lra-detour.txt");
  SmtResponse cvc5 = ReadSample("cvc5-lra-detour.txt");
  ASSERT_EQ(z3.values.size(), 14u);
  ASSERT_EQ(cvc5.values.size(), 14u);
  EXPECT_EQ(Value(z3, "x_1"), 3.201);
  EXPECT_EQ(Value(cvc5, "y_1"), 3.866);
  EXPECT_EQ(z3.Find("y_6")->line, 15);
  EXPECT_EQ(cvc5.Find("y_6")->line, 2);
  EXPECT_EQ(Value(ReadSample("cvc5-nra-product.txt"), "y_1"), 1.5);
}

TEST(SmtResponseTest, UnsatIgnoresTheGetValueError) {
  for (const char* name : {"z3-lra-unsat.txt", "cvc5-lra-unsat.txt"}) {
    SmtResponse r = ReadSample(name);
    EXPECT_EQ(r.answer, SmtAnswer::kUnsat) << name;
    EXPECT_TRUE(r.values.empty());
  }
}

TEST(SmtResponseTest, UnknownAndTimeout) {
  SmtResponse r = ReadSample("cvc5-nra-sqrt2.txt");
  EXPECT_EQ(r.answer, SmtAnswer::kUnknown);
  EXPECT_EQ(r.values.size(), 8u);
  r = Parse("unknown\n(error \"line 9 column 20: model is not available\")\n");
  EXPECT_EQ(r.answer, SmtAnswer::kUnknown);
  r = Parse("timeout\n");
  EXPECT_EQ(r.answer, SmtAnswer::kUnknown);
  EXPECT_EQ(r.reason, "timeout");
}

TEST(SmtResponseTest, AnyErrorBeforeOrAfterSatIsAFailure) {
  SmtResponse r = ReadSample("z3-typo.txt");
  EXPECT_EQ(r.answer, SmtAnswer::kError);
  EXPECT_EQ(r.error, "line 14 column 35: unknown constant y_9");
  EXPECT_EQ(r.error_line, 1);
  r = ReadSample("cvc5-typo.txt");
  EXPECT_EQ(r.answer, SmtAnswer::kError);
  EXPECT_EQ(r.error, "Parse Error: typo.smt2:14.38: Symbol y_9 is not declared.");
  r = Parse("sat\n((x 1))\n(error \"line 9: oops\")\n");
  EXPECT_EQ(r.answer, SmtAnswer::kError);
  EXPECT_EQ(r.error, "line 9: oops");
  EXPECT_EQ(r.error_line, 3);
  r = Parse("(error \"he said \"\"no\"\"\")\nunsat\n");
  EXPECT_EQ(r.answer, SmtAnswer::kError);
  EXPECT_EQ(r.error, "he said \"no\"");
}

TEST(SmtResponseTest, GarbageNamesFileAndLine) {
  EXPECT_EQ(ErrorOf([] { ReadSample("garbage.txt"); }), "garbage.txt:4: malformed number '3.2O1'");
  EXPECT_EQ(ErrorOf([] { Parse("sat\n((x_0 1.0)\n (y_0 2.0)\n"); }),
            "r.txt:2: '(' is never closed");
  EXPECT_EQ(ErrorOf([] { Parse("sat\n\nhello world\n"); }),
            "r.txt:3: not solver output: unexpected hello");
  EXPECT_EQ(ErrorOf([] { Parse("sat\n((x 1)))\n"); }), "r.txt:2: unexpected ')'");
  EXPECT_EQ(ErrorOf([] { Parse("((x 1))\nsat\n"); }),
            "r.txt:1: values before any sat/unsat/unknown answer");
  EXPECT_EQ(ErrorOf([] { Parse("sat\nunsat\n"); }), "r.txt:2: a second answer 'unsat'");
  EXPECT_EQ(ErrorOf([] { Parse("sat\n((x 1) (x 2))\n"); }), "r.txt:2: second value for 'x'");
  EXPECT_EQ(ErrorOf([] { Parse("sat\n((x (/ 1 0)))\n"); }), "r.txt:2: division by zero in (/ 1 0)");
  EXPECT_EQ(ErrorOf([] { Parse("sat\n((x (- true)))\n"); }), "r.txt:2: not a number: true");
  EXPECT_EQ(ErrorOf([] { Parse("sat\n(error \"no end\n\n"); }), "r.txt:2: unterminated string");
  EXPECT_EQ(ErrorOf([] { Parse(""); }), "r.txt: no answer: expected sat, unsat or unknown");
  EXPECT_EQ(ErrorOf([] { Parse("; only a comment\n"); }),
            "r.txt: no answer: expected sat, unsat or unknown");
  EXPECT_EQ(ErrorOf([] { Parse("sat\n((x (_ real_algebraic_number <1*x^2, (1, 2)>)))"); }),
            "r.txt:2: algebraic number <1*x^2, (1, 2)> does not isolate one root");
  EXPECT_EQ(ErrorOf([] { Parse(std::string(1000, '(')); }),
            "r.txt:1: expression nested too deeply");
}

TEST(SmtResponseTest, SkipsZ3WarningsAndSuccess) {
  SmtResponse r = Parse("success\nWARNING: something odd (ignored)\nsat\n((x 1))\n");
  EXPECT_EQ(r.answer, SmtAnswer::kSat);
  EXPECT_EQ(r.answer_line, 3);
}

TEST(RealAlgebraicTest, SignsOfPolynomialsAreExact) {
  RealAlgebraic root2 = *RealAlgebraic::Root(RationalPoly({-2, 0, 1}), 2);  // sqrt(2)
  EXPECT_FALSE(root2.IsRational());
  EXPECT_EQ(root2.Sign(), 1);
  EXPECT_EQ(root2.SignOf(RationalPoly({-2, 0, 1})), 0);
  EXPECT_EQ(root2.SignOf(RationalPoly({-4, 0, 0, 0, 1})), 0);  // x^4 - 4, another multiple
  mpq_class nearest;  // the double nearest sqrt(2) is above it
  ASSERT_TRUE(ParseRational("1.4142135623730951454746218587388284504413604736328125", &nearest));
  EXPECT_EQ(root2.SignOf(RationalPoly({mpq_class(-nearest), 1})), -1);
  EXPECT_EQ(root2.ToDouble(), std::sqrt(2.0));
  // -sqrt(2), 1 + sqrt(2), 3 sqrt(2) and 1 / sqrt(2), by the polynomials they are roots of.
  RealAlgebraic minus = root2.Negated(), plus = root2.Plus(1), times = root2.Times(3);
  RealAlgebraic inverse = root2.Inverse();
  EXPECT_EQ(minus.ToDouble(), -std::sqrt(2.0));
  EXPECT_EQ(plus.SignOf(RationalPoly({-1, -2, 1})), 0);
  EXPECT_EQ(plus.Sign(), 1);
  EXPECT_EQ(times.SignOf(RationalPoly({-18, 0, 1})), 0);
  EXPECT_EQ(inverse.SignOf(RationalPoly({-1, 0, 2})), 0);
  EXPECT_EQ(inverse.Sign(), 1);
  EXPECT_EQ(root2.Times(-1).ToDouble(), -std::sqrt(2.0));
  // Rational roots are found as such.
  RealAlgebraic half = *RealAlgebraic::Root(RationalPoly({-1, 0, 4}), 2);
  ASSERT_TRUE(half.IsRational());
  EXPECT_EQ(half.rational(), mpq_class(1, 2));
  EXPECT_EQ(RealAlgebraic::RootIn(RationalPoly({-1, 0, 1}), -1, true, 1, false)->rational(), 1);
  EXPECT_FALSE(RealAlgebraic::RootIn(RationalPoly({-1, 0, 1}), -1, false, 1, false));
  // The open end on another root: the root inside is found, and its interval moves off it.
  RationalPoly p({0, -2, 0, 1});  // x (x^2 - 2)
  RealAlgebraic inside = *RealAlgebraic::RootIn(p, 0, true, 2, true);
  EXPECT_EQ(inside.ToDouble(), std::sqrt(2.0));
  EXPECT_EQ(inside.SignOf(RationalPoly::X()), 1);
}

TEST(SmtResponseTest, ExactValuesBooleansAndText) {
  std::string big = "1" + std::string(400, '0');
  SmtResponse r = Parse("sat\n((x " + big + ") (p true) (q false) (y (/ 1 3)))\n");
  EXPECT_EQ(*r.Find("x")->number, INFINITY);
  EXPECT_EQ(r.Find("x")->exact->rational(), mpq_class(mpz_class(big, 10)));
  EXPECT_EQ(r.Find("x")->text, big.substr(0, 57) + "...");
  EXPECT_EQ(*r.Find("p")->boolean, true);
  EXPECT_EQ(*r.Find("q")->boolean, false);
  EXPECT_FALSE(r.Find("y")->boolean);
  EXPECT_EQ(r.Find("y")->exact->rational(), mpq_class(1, 3));
  EXPECT_EQ(r.Find("y")->text, "(/ 1 3)");
}

TEST(SmtResponseTest, GetModelAnswers) {
  // cvc5 and z3 >= 4.8: a list of define-fun; older z3: (model ...). Functions are skipped.
  SmtResponse r = Parse(
      "sat\n(\n(define-fun x_0 () Real 1.0)\n(define-fun p () Bool true)\n"
      "(define-fun f ((a Real)) Real a)\n(define-fun y_0 () Real (- (/ 1 2))))\n");
  ASSERT_EQ(r.values.size(), 3u);
  EXPECT_EQ(Value(r, "x_0"), 1.0);
  EXPECT_EQ(Value(r, "y_0"), -0.5);
  EXPECT_EQ(r.Find("x_0")->line, 3);
  EXPECT_TRUE(*r.Find("p")->boolean);
  EXPECT_EQ(r.Find("f"), nullptr);
  r = Parse("sat\n(model\n  (define-fun x () Real\n    2.0)\n)\n");
  EXPECT_EQ(Value(r, "x"), 2.0);
  EXPECT_EQ(ErrorOf([] { Parse("sat\n((define-fun x Real 1))\n"); }),
            "r.txt:2: malformed model entry (define-fun x Real 1)");
}

TEST(SmtResponseTest, OtherSolversSyntax) {
  // yices prints a/b and -a/b, MathSAT spaces inside the parentheses.
  SmtResponse r = Parse("sat\n((x_0 3/2) (y_0 -1/2))\n");
  EXPECT_EQ(Value(r, "x_0"), 1.5);
  EXPECT_EQ(Value(r, "y_0"), -0.5);
  r = Parse("sat\n( (x_0 (/ 3 2)) (y_0 (- 2)) )\n");
  EXPECT_EQ(Value(r, "y_0"), -2.0);
}

TEST(SmtResponseTest, ASecondValueOfANameMustBeTheSame) {
  // get-value and get-model may both print a constant.
  SmtResponse r = Parse("sat\n((x 1.5))\n((define-fun x () Real (/ 3 2)))\n");
  EXPECT_EQ(r.values.size(), 1u);
  EXPECT_EQ(ErrorOf([] { Parse("sat\n((x 1.5))\n((x 2.0))\n"); }), "r.txt:3: second value for 'x'");
}

TEST(SmtResponseTest, ArithmeticOnOneIrrationalNumber) {
  SmtResponse r = Parse(
      "sat\n((a (- (root-obj (+ (^ x 2) (- 2)) 2))) (b (+ 1 (root-obj (+ (^ x 2) (- 2)) 2)))\n"
      " (c (/ 1 (root-obj (+ (^ x 2) (- 2)) 2))))\n");
  EXPECT_EQ(Value(r, "a"), -std::sqrt(2.0));
  EXPECT_NEAR(Value(r, "b"), 1 + std::sqrt(2.0), 1e-15);
  EXPECT_EQ(Value(r, "c"), std::sqrt(0.5));
  EXPECT_TRUE(r.Find("c")->algebraic);
  EXPECT_NE(ErrorOf([] {
              Parse("sat\n((a (* (root-obj (+ (^ x 2) (- 2)) 2) (root-obj (+ (^ x 2) (- 3)) 2))))");
            }).find("r.txt:2: arithmetic on two irrational numbers (unsupported)"),
            std::string::npos);
}

TEST(SmtResponseTest, ManyValuesAreFoundByName) {
  std::string text = "sat\n(";
  for (int i = 0; i < 20000; ++i)
    text += "(v_" + std::to_string(i) + " " + std::to_string(i) + ")\n";
  SmtResponse r = Parse(text + ")\n");
  ASSERT_EQ(r.values.size(), 20000u);
  for (int i = 0; i < 20000; i += 997) EXPECT_EQ(Value(r, "v_" + std::to_string(i)), i);
  EXPECT_EQ(r.Find("v_20000"), nullptr);
}

}  // namespace
}  // namespace autonav::io
