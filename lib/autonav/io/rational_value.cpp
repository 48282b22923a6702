// SPDX-License-Identifier: MIT
#include "autonav/io/rational_value.h"

#include <cctype>

#include "autonav/core/error.h"
#include "autonav/io/rational.h"
#include "autonav/io/rational_poly.h"

namespace autonav::io {
namespace {

[[noreturn]] void Fail(const Sexpr& e, const std::string& source, const std::string& what) {
  throw core::InputError(source, e.line, what);
}

bool IsInteger(const Sexpr& e, long max, long* out) {
  if (e.kind != Sexpr::Kind::kAtom || e.text.empty() || e.text.size() > 9) return false;
  for (char c : e.text) {
    if (c < '0' || c > '9') return false;
  }
  *out = std::stol(e.text);
  return *out <= max;
}

// An algebraic number beyond io::kMaxRootDegree or io::kMaxRootBits.
[[noreturn]] void TooLarge(const Sexpr& e, const std::string& source, const char* what) {
  Fail(e, source,
       "algebraic number beyond degree " + std::to_string(kMaxRootDegree) + " or " +
           std::to_string(kMaxRootBits) + "-bit " + what + " (unsupported): " + ShowSexpr(e));
}

// The polynomial in `x` of a root-obj: numerals, x, +, -, *, (^ p n) and division by constants.
// Degrees above kMaxRootDegree are refused before they are computed.
RationalPoly EvalPoly(const Sexpr& e, const std::string& source) {
  mpq_class q;
  if (e.kind == Sexpr::Kind::kAtom) {
    if (e.text == "x") return RationalPoly::X();
    if (ParseRational(e.text, &q)) return RationalPoly::Constant(q);
    Fail(e, source, "root-obj polynomial: unexpected '" + e.text + "'");
  }
  if (!e.IsList() || e.items.size() < 2 || e.items[0].kind != Sexpr::Kind::kAtom) {
    Fail(e, source, "root-obj polynomial: unexpected " + ShowSexpr(e));
  }
  const std::string& op = e.items[0].text;
  long exponent = 0;
  if (op == "^") {
    if (e.items.size() != 3 || !IsInteger(e.items[2], 1000, &exponent)) {
      Fail(e, source, "root-obj polynomial: bad power " + ShowSexpr(e));
    }
    RationalPoly base = EvalPoly(e.items[1], source);
    if (base.degree() * exponent > kMaxRootDegree) TooLarge(e, source, "coefficients");
    return base.Pow(static_cast<int>(exponent));
  }
  RationalPoly acc = EvalPoly(e.items[1], source);
  if (op == "-" && e.items.size() == 2) return acc.Scaled(-1);
  for (size_t i = 2; i < e.items.size(); ++i) {
    RationalPoly arg = EvalPoly(e.items[i], source);
    if (op == "*" && acc.degree() + arg.degree() > kMaxRootDegree) {
      TooLarge(e, source, "coefficients");
    }
    if (op == "+") {
      acc = acc + arg;
    } else if (op == "-") {
      acc = acc - arg;
    } else if (op == "*") {
      acc = acc * arg;
    } else if (op == "/" && arg.degree() == 0) {
      acc = acc.Scaled(1 / arg.coefficients()[0]);
    } else {
      Fail(e, source, "root-obj polynomial: unexpected " + ShowSexpr(e));
    }
  }
  return acc;
}

// (root-obj <poly> <k>): the k-th real root, counted from the smallest.
RealAlgebraic EvalRootObj(const Sexpr& e, const std::string& source) {
  long k = 0;
  if (e.items.size() != 3 || !IsInteger(e.items[2], 100000, &k) || k < 1) {
    Fail(e, source, "malformed root-obj " + ShowSexpr(e));
  }
  RationalPoly p = EvalPoly(e.items[1], source);
  if (!WithinRootLimits(p)) TooLarge(e, source, "coefficients");
  auto root = RealAlgebraic::Root(p, static_cast<int>(k));
  if (!root) Fail(e, source, "root-obj " + ShowSexpr(e) + " has no such real root");
  return *root;
}

// cvc5's `<poly, (lo, hi)>`.
RealAlgebraic EvalLibpoly(const Sexpr& e, const std::string& source) {
  LibpolyParts parts;
  switch (ParseLibpolyParts(e.text, &parts)) {
    case LibpolyRoot::kRoot:
      break;
    case LibpolyRoot::kMalformed:
    case LibpolyRoot::kNotOneRoot:
      Fail(e, source, "malformed algebraic number <" + e.text + ">");
    case LibpolyRoot::kTooLarge:
      Fail(e, source,
           "algebraic number beyond degree " + std::to_string(kMaxRootDegree) + " or " +
               std::to_string(kMaxRootBits) + "-bit numbers (unsupported): <" + e.text + ">");
  }
  auto root = RealAlgebraic::RootIn(parts.poly, parts.lo, parts.lo_open, parts.hi, parts.hi_open);
  if (!root) Fail(e, source, "algebraic number <" + e.text + "> does not isolate one root");
  return *root;
}

// a op b where at most one of them is irrational.
RealAlgebraic Combine(const std::string& op, const RealAlgebraic& a, const RealAlgebraic& b,
                      const Sexpr& e, const std::string& source) {
  if (!a.IsRational() && !b.IsRational()) {
    Fail(e, source, "arithmetic on two irrational numbers (unsupported): " + ShowSexpr(e));
  }
  if (op == "/" && b.Sign() == 0) Fail(e, source, "division by zero in " + ShowSexpr(e));
  RealAlgebraic r;
  if (a.IsRational() && b.IsRational()) {
    const mpq_class &x = a.rational(), &y = b.rational();
    r = RealAlgebraic(op == "+"   ? mpq_class(x + y)
                      : op == "-" ? mpq_class(x - y)
                      : op == "*" ? mpq_class(x * y)
                                  : mpq_class(x / y));
    return r;
  }
  const RealAlgebraic& irrational = a.IsRational() ? b : a;
  const mpq_class& q = a.IsRational() ? a.rational() : b.rational();
  if (op == "+") {
    r = irrational.Plus(q);
  } else if (op == "-") {
    r = a.IsRational() ? b.Negated().Plus(q) : a.Plus(-q);
  } else if (op == "*") {
    r = irrational.Times(q);
  } else {
    r = a.IsRational() ? b.Inverse().Times(q) : a.Times(1 / q);
  }
  if (!r.IsRational() && !WithinRootLimits(r.poly())) TooLarge(e, source, "coefficients");
  return r;
}

// Arithmetic on numbers: (- a), (- a b ...), (+ ...), (* ...), (/ a b ...).
RealAlgebraic EvalArithmetic(const Sexpr& e, const std::string& op, const std::string& source) {
  auto arg = [&](size_t i) {
    auto n = EvalSolverNumber(e.items[i], source);
    if (!n) Fail(e.items[i], source, "not a number: " + ShowSexpr(e.items[i]));
    return *n;
  };
  RealAlgebraic acc = arg(1);
  if (op == "-" && e.items.size() == 2) return acc.Negated();
  for (size_t i = 2; i < e.items.size(); ++i) acc = Combine(op, acc, arg(i), e, source);
  return acc;
}

}  // namespace

std::optional<RealAlgebraic> EvalSolverNumber(const Sexpr& e, const std::string& source) {
  if (e.kind == Sexpr::Kind::kAtom) {
    mpq_class q;
    if (ParseRational(e.text, &q)) return RealAlgebraic(q);
    if (!e.text.empty() && (std::isdigit(static_cast<unsigned char>(e.text[0])) ||
                            e.text[0] == '-' || e.text[0] == '.')) {
      Fail(e, source, "malformed number '" + e.text + "'");
    }
    return std::nullopt;
  }
  if (!e.IsList() || e.items.empty() || e.items[0].kind != Sexpr::Kind::kAtom) return std::nullopt;
  const std::string& op = e.items[0].text;
  if (op == "-" || op == "+" || op == "*" || op == "/") {
    if (e.items.size() < 2 || (op == "/" && e.items.size() < 3)) {
      Fail(e, source, "malformed arithmetic " + ShowSexpr(e));
    }
    return EvalArithmetic(e, op, source);
  }
  if (op == "root-obj") return EvalRootObj(e, source);
  if (op == "_" && e.items.size() >= 2 && e.items[1].IsAtom("real_algebraic_number")) {
    if (e.items.size() != 3 || e.items[2].kind != Sexpr::Kind::kAngle) {
      Fail(e, source, "malformed algebraic number " + ShowSexpr(e));
    }
    return EvalLibpoly(e.items[2], source);
  }
  return std::nullopt;
}

}  // namespace autonav::io
