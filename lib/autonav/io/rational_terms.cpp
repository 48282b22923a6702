// SPDX-License-Identifier: MIT
#include "autonav/io/rational_terms.h"

#include <map>
#include <set>

#include "autonav/core/error.h"
#include "autonav/io/rational.h"

namespace autonav::io {
namespace {

using Relation = LinearConstraint::Relation;

// Nesting through define-fun calls, nodes of a formula over unknowns, monomials and powers of
// an expanded product: beyond them a term is refused or left opaque, never slow.
constexpr int kMaxDepth = 2000;
constexpr long kMaxNodes = 100'000;
constexpr size_t kMaxMonomials = 10'000;
constexpr int kMaxPower = 64;

TermValue Bool(LinearFormula holds, LinearFormula fails, long size) {
  TermValue v;
  v.boolean = true;
  if (size > kMaxNodes) {
    holds = fails = LinearFormula::Opaque("a formula too large to expand");
    size = 1;
  }
  v.holds = std::move(holds);
  v.fails = std::move(fails);
  v.size = size;
  return v;
}

// A number that cannot be expanded into a polynomial, and why.
TermValue Opaque(std::string why) {
  TermValue v;
  v.opaque = std::move(why);
  return v;
}

TermValue Arith(MultiPoly p) {
  if (p.size() > kMaxMonomials || p.MaxPower() > kMaxPower) {
    return Opaque("a polynomial too large to expand");
  }
  TermValue v;
  v.poly = std::move(p);
  return v;
}

TermValue Not(TermValue v) {
  std::swap(v.holds, v.fails);
  return v;
}

TermValue Connect(bool conjunction, std::vector<TermValue> args) {
  std::vector<LinearFormula> holds, fails;
  long size = 1;
  for (auto& a : args) {
    holds.push_back(std::move(a.holds));
    fails.push_back(std::move(a.fails));
    size += a.size;
  }
  if (conjunction) {
    return Bool(LinearFormula::And(std::move(holds)), LinearFormula::Or(std::move(fails)), size);
  }
  return Bool(LinearFormula::Or(std::move(holds)), LinearFormula::And(std::move(fails)), size);
}

// (ite c a b) on Booleans; (= a b) is (ite a b (not b)).
TermValue IteBool(const TermValue& c, const TermValue& a, const TermValue& b) {
  using LF = LinearFormula;
  return Bool(LF::Or({LF::And({c.holds, a.holds}), LF::And({c.fails, b.holds})}),
              LF::Or({LF::And({c.holds, a.fails}), LF::And({c.fails, b.fails})}),
              2 * (c.size + a.size + b.size));
}

TermValue Iff(const TermValue& a, const TermValue& b) { return IteBool(a, b, Not(b)); }

// A numeral or a decimal, as SMT-LIB writes them (no sign, no fraction).
bool IsNumeral(const std::string& s) {
  auto digits = [](const std::string& t) {
    return !t.empty() && t.find_first_not_of("0123456789") == std::string::npos;
  };
  size_t dot = s.find('.');
  if (dot == std::string::npos) return digits(s);
  return digits(s.substr(0, dot)) && digits(s.substr(dot + 1));
}

TermValue Arithmetic(const std::string& op, std::vector<TermValue> args) {
  for (const TermValue& a : args) {
    if (!a.opaque.empty()) return a;
  }
  if (op == "to_real") return std::move(args[0]);
  if (op == "-" && args.size() == 1) return Arith(args[0].poly.Scaled(-1));
  MultiPoly acc = std::move(args[0].poly);
  for (size_t i = 1; i < args.size(); ++i) {
    const MultiPoly& b = args[i].poly;
    if (op == "+") {
      acc = acc + b;
    } else if (op == "-") {
      acc = acc - b;
    } else if (op == "*") {
      if (acc.size() * b.size() > kMaxMonomials) return Opaque("a polynomial too large to expand");
      acc = acc * b;
    } else if (!b.IsConstant()) {
      return Opaque("a division by a term that is not a rational number");
    } else if (b.constant() == 0) {
      return Opaque("a division by zero, whose value is the solver's choice");
    } else {
      acc = acc.Scaled(1 / b.constant());
    }
  }
  return Arith(std::move(acc));
}

}  // namespace

void TermEvaluator::Fail(int line, const std::string& what) const {
  throw core::InputError(source_, line, what);
}

void TermEvaluator::Unsupported(const Sexpr& e, const std::string& what) const {
  Fail(e.line, "the model check does not support " + what + ": " + ShowSexpr(e));
}

void TermEvaluator::Charge(const Sexpr& e, long steps) {
  if ((steps_ += steps) > max_steps_) Fail(e.line, "the formula is too large to check");
}

int TermEvaluator::NewSymbol(const std::string& name, const RealAlgebraic* value) {
  symbols_.push_back(value);
  symbol_names_.push_back(name);
  return static_cast<int>(symbols_.size()) - 1;
}

void TermEvaluator::BindTruth(const std::string& name, bool value, std::string shown) {
  Constant& c = constants_[name];
  c.boolean = c.known = true;
  c.truth = value;
  c.shown = std::move(shown);
}

void TermEvaluator::BindNumber(const std::string& name, const RealAlgebraic& value,
                               std::string shown) {
  Constant& c = constants_[name];
  c.known = value.IsRational();
  if (c.known) c.rational = value.rational();
  if (!c.known) c.symbol = NewSymbol(name, &value);
  c.shown = std::move(shown);
}

void TermEvaluator::BindUnknown(const std::string& name, bool boolean) {
  Constant& c = constants_[name];
  c.boolean = boolean;
  c.symbol = NewSymbol(name, nullptr);
}

void TermEvaluator::Define(const std::string& name,
                           std::vector<std::pair<std::string, bool>> params, bool boolean,
                           Sexpr body) {
  int index = static_cast<int>(functions_.size());
  functions_[name] = Function{std::move(params), boolean, std::move(body), index};
}

TermValue TermEvaluator::Truth(bool value) {
  return Bool(LinearFormula::Constant(value), LinearFormula::Constant(!value), 1);
}

TermValue TermEvaluator::Number(const std::string& name, const RealAlgebraic& value) {
  return Arith(value.IsRational() ? MultiPoly(value.rational())
                                  : MultiPoly::Symbol(NewSymbol(name, &value)));
}

TermValue TermEvaluator::Eval(const Sexpr& e) {
  used_.clear();
  return Eval(e, 0);
}

TermValue TermEvaluator::EvalConstantFunction(const std::string& name) {
  const Function& f = functions_.at(name);
  return Apply(f, f.body, {}, 0);
}

const TermValue& TermEvaluator::Need(const Sexpr& e, const TermValue& v, bool boolean) const {
  if (v.boolean != boolean) {
    Fail(e.line,
         std::string(boolean ? "a Boolean" : "a number") + " was expected: " + ShowSexpr(e));
  }
  return v;
}

const TermEvaluator::Function* TermEvaluator::Visible(const std::string& name) const {
  auto f = functions_.find(name);
  if (f == functions_.end()) return nullptr;
  return visible_functions_ < 0 || f->second.index < visible_functions_ ? &f->second : nullptr;
}

TermValue TermEvaluator::Eval(const Sexpr& e, int depth) {
  Charge(e, 1);
  if (depth > kMaxDepth) Fail(e.line, "terms nested too deeply to check");
  if (e.kind == Sexpr::Kind::kAtom) {
    mpq_class q;
    if (IsNumeral(e.text) && ParseRational(e.text, &q)) return Arith(MultiPoly(q));
    if (e.text == "true" || e.text == "false") return Truth(e.text == "true");
    return Symbol(e, depth);
  }
  if (!e.IsList() || e.items.empty() || e.items[0].kind != Sexpr::Kind::kAtom) {
    Unsupported(e, "this term");
  }
  const std::string& op = e.items[0].text;
  if (op == "!") {
    if (e.items.size() < 2) Fail(e.line, "malformed " + ShowSexpr(e));
    return Eval(e.items[1], depth + 1);
  }
  if (op == "let") return Let(e, depth);
  static const std::set<std::string> kBuiltin = {
      "not", "and", "or", "=>", "xor", "ite", "=", "distinct", "<",
      "<=",  ">",   ">=", "+",  "-",   "*",   "/", "to_real"};
  const Function* f = Visible(op);
  if (!f && !kBuiltin.count(op)) Unsupported(e, "'" + op + "'");
  std::vector<TermValue> args;
  for (size_t i = 1; i < e.items.size(); ++i) args.push_back(Eval(e.items[i], depth + 1));
  if (f) return Apply(*f, e, std::move(args), depth);
  return Operator(e, op, std::move(args));
}

TermValue TermEvaluator::Symbol(const Sexpr& e, int depth) {
  for (auto it = scope_.rbegin(); it != scope_.rend(); ++it) {
    Charge(e, 1);
    if (it->first == e.text) return it->second;
  }
  auto k = constants_.find(e.text);
  if (k != constants_.end()) {
    const Constant& c = k->second;
    if (!c.shown.empty() && used_.size() < 4) used_.push_back(e.text + " = " + c.shown);
    if (c.boolean && c.known) return Truth(c.truth);
    if (c.boolean) {
      return Bool(LinearFormula::Literal(c.symbol, true), LinearFormula::Literal(c.symbol, false),
                  1);
    }
    return Arith(c.known ? MultiPoly(c.rational) : MultiPoly::Symbol(c.symbol));
  }
  if (const Function* f = Visible(e.text)) return Apply(*f, e, {}, depth);
  Fail(e.line, "unknown symbol '" + e.text + "'");
}

TermValue TermEvaluator::Apply(const Function& f, const Sexpr& call, std::vector<TermValue> args,
                               int depth) {
  if (args.size() != f.params.size()) Fail(call.line, "wrong arity: " + ShowSexpr(call));
  std::vector<std::pair<std::string, TermValue>> scope;
  for (size_t i = 0; i < args.size(); ++i) {
    Need(call, args[i], f.params[i].second);
    scope.emplace_back(f.params[i].first, std::move(args[i]));
  }
  // The body sees its parameters and the functions defined before it, nothing of the caller.
  std::swap(scope, scope_);
  int visible = std::exchange(visible_functions_, f.index);
  TermValue v = Eval(f.body, depth + 1);
  visible_functions_ = visible;
  std::swap(scope, scope_);
  Need(f.body, v, f.boolean);
  return v;
}

TermValue TermEvaluator::Let(const Sexpr& e, int depth) {
  if (e.items.size() != 3 || !e.items[1].IsList()) Fail(e.line, "malformed " + ShowSexpr(e));
  std::vector<std::pair<std::string, TermValue>> bound;  // parallel: all see the outer scope
  for (const Sexpr& b : e.items[1].items) {
    if (!b.IsList() || b.items.size() != 2 || b.items[0].kind != Sexpr::Kind::kAtom) {
      Fail(b.line, "malformed binding " + ShowSexpr(b));
    }
    bound.emplace_back(b.items[0].text, Eval(b.items[1], depth + 1));
  }
  size_t outer = scope_.size();
  for (auto& b : bound) scope_.push_back(std::move(b));
  TermValue v = Eval(e.items[2], depth + 1);
  scope_.resize(outer);
  return v;
}

TermValue TermEvaluator::Operator(const Sexpr& e, const std::string& op,
                                  std::vector<TermValue> args) {
  auto need = [&](size_t least, size_t most) {
    if (args.size() < least || args.size() > most) Fail(e.line, "wrong arity: " + ShowSexpr(e));
  };
  auto all = [&](bool boolean) {
    for (size_t i = 0; i < args.size(); ++i) Need(e.items[i + 1], args[i], boolean);
  };
  if (op == "not" || op == "and" || op == "or" || op == "=>" || op == "xor") {
    need(op == "=>" || op == "xor" ? 2 : 1, op == "not" ? 1 : SIZE_MAX);
    all(true);
    if (op == "not") return Not(std::move(args[0]));
    if (op == "and" || op == "or") return Connect(op == "and", std::move(args));
    TermValue acc = std::move(args.back());  // => is right-associative; xor is associative
    for (size_t i = args.size() - 1; i-- > 0;) {
      acc = op == "=>" ? Connect(false, {Not(std::move(args[i])), std::move(acc)})
                       : Not(Iff(args[i], acc));
    }
    return acc;
  }
  if (op == "ite") {
    need(3, 3);
    Need(e.items[1], args[0], true);
    Need(e.items[3], args[2], args[1].boolean);
    if (args[1].boolean) return IteBool(args[0], args[1], args[2]);
    if (args[0].holds.IsConstant()) {
      return args[0].holds.kind == LinearFormula::Kind::kTrue ? args[1] : args[2];
    }
    return Opaque("a number chosen by a condition on constants the response leaves out");
  }
  if (op == "=" || op == "distinct") {  // chained: pairs in a row; distinct: every pair
    need(2, SIZE_MAX);
    all(args[0].boolean);
    std::vector<TermValue> parts;  // the pairs that the known values do not decide
    for (size_t i = 0; i + 1 < args.size(); ++i) {
      size_t end = op == "=" ? i + 2 : args.size();
      Charge(e, 4 * static_cast<long>(end - i));
      for (size_t j = i + 1; j < end; ++j) {
        TermValue eq = Equal(args[i], args[j]);
        if (op == "distinct") eq = Not(std::move(eq));
        if (eq.holds.kind == LinearFormula::Kind::kFalse) return Truth(false);
        if (eq.holds.kind != LinearFormula::Kind::kTrue) parts.push_back(std::move(eq));
      }
    }
    return Connect(true, std::move(parts));
  }
  static const std::map<std::string, std::pair<Relation, bool>> kRelations = {
      {"<", {Relation::kLess, false}},
      {"<=", {Relation::kLessEqual, false}},
      {">", {Relation::kLess, true}},
      {">=", {Relation::kLessEqual, true}}};
  if (auto r = kRelations.find(op); r != kRelations.end()) {
    need(2, SIZE_MAX);
    all(false);
    std::vector<TermValue> parts;
    for (size_t i = 0; i + 1 < args.size(); ++i) {
      parts.push_back(Compare(r->second.first, r->second.second, args[i], args[i + 1]));
    }
    return Connect(true, std::move(parts));
  }
  need(op == "/" ? 2 : 1, op == "to_real" ? 1 : SIZE_MAX);  // + - * / to_real
  all(false);
  return Arithmetic(op, std::move(args));
}

TermValue TermEvaluator::Equal(const TermValue& a, const TermValue& b) const {
  return a.boolean ? Iff(a, b) : Compare(Relation::kEqual, false, a, b);
}

// a REL b (b REL a when `flip`).
TermValue TermEvaluator::Compare(Relation rel, bool flip, const TermValue& a,
                                 const TermValue& b) const {
  const std::string& why = !a.opaque.empty() ? a.opaque : b.opaque;
  if (!why.empty()) return Bool(LinearFormula::Opaque(why), LinearFormula::Opaque(why), 1);
  Comparison c = CompareWithZero(flip ? b.poly - a.poly : a.poly - b.poly, rel, symbols_);
  return Bool(std::move(c.holds), std::move(c.fails), 3);
}

}  // namespace autonav::io
