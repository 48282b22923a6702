// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "autonav/io/rational_algebraic.h"
#include "autonav/io/rational_formula.h"
#include "autonav/io/rational_multipoly.h"
#include "autonav/io/smt_response.h"

namespace autonav::io {

// The value of an SMT-LIB term under a partial model. A Boolean term is the formula over the
// unknowns that remains once the known values are substituted, and its negation (both in
// negation normal form, so that `not` is a swap); `size` counts its nodes, which ite and
// Boolean = copy. An arithmetic term is a polynomial in the symbols (irrational values and
// unknowns), or `opaque` says why it cannot be expanded.
struct TermValue {
  bool boolean = false;
  LinearFormula holds, fails;
  long size = 1;
  MultiPoly poly;
  std::string opaque;
};

// Evaluates the terms of a formula as an-encode writes it, or a person edits it, in exact
// arithmetic: the core theory (true, false, not, and, or, =>, xor, ite, =, distinct), real and
// integer arithmetic (numerals, decimals, + - * /, to_real, <, <=, >, >=; products of variables
// too), let, (! t :named n), and functions defined with define-fun. Anything else (quantifiers,
// div, mod, uninterpreted functions, ...) throws core::InputError naming `source` and the line,
// as do sort errors and unknown symbols. Constants are bound first: to a value, or to a new
// unknown. Work is bounded: evaluation steps (`max_steps`), nesting, formula nodes, monomials.
class TermEvaluator {
 public:
  TermEvaluator(std::string source, long max_steps)
      : source_(std::move(source)), max_steps_(max_steps) {}

  // Whether `name` is a bound constant, or a defined function (of any arity).
  bool IsConstant(const std::string& name) const { return constants_.count(name) > 0; }
  bool IsFunction(const std::string& name) const { return functions_.count(name) > 0; }

  // Constants: a known Boolean or number (`shown` is how the model printed it, for messages;
  // `value` must outlive the evaluator), or an unknown.
  void BindTruth(const std::string& name, bool value, std::string shown);
  void BindNumber(const std::string& name, const RealAlgebraic& value, std::string shown);
  void BindUnknown(const std::string& name, bool boolean);
  // (define-fun name ((p S) ...) S body): each parameter's name and whether it is Bool; a body
  // sees its parameters and the functions defined before it.
  void Define(const std::string& name, std::vector<std::pair<std::string, bool>> params,
              bool boolean, Sexpr body);

  // The value of `e`; used() then lists the known values it read ("x_0 = 1.0"), up to 4.
  TermValue Eval(const Sexpr& e);
  // The value of the nullary function `name`, and `value` as a term, for comparing them.
  TermValue EvalConstantFunction(const std::string& name);
  TermValue Number(const std::string& name, const RealAlgebraic& value);
  static TermValue Truth(bool value);
  TermValue Equal(const TermValue& a, const TermValue& b) const;
  // Throws unless `v` is a Boolean (`boolean`) or a number, naming `e`.
  const TermValue& Need(const Sexpr& e, const TermValue& v, bool boolean) const;

  const std::vector<std::string>& used() const { return used_; }
  // Symbols: the irrational value bound to each, or nullptr for an unknown; and its name.
  const std::vector<const RealAlgebraic*>& symbols() const { return symbols_; }
  const std::string& symbol_name(int s) const { return symbol_names_[s]; }

 private:
  struct Constant {
    bool boolean = false;
    bool known = false;  // a Boolean's value, or a rational number's
    bool truth = false;
    mpq_class rational;
    int symbol = -1;  // an unknown, or an irrational number
    std::string shown;
  };
  struct Function {
    std::vector<std::pair<std::string, bool>> params;
    bool boolean = false;
    Sexpr body;
    int index = 0;
  };

  [[noreturn]] void Fail(int line, const std::string& what) const;
  [[noreturn]] void Unsupported(const Sexpr& e, const std::string& what) const;
  void Charge(const Sexpr& e, long steps);
  int NewSymbol(const std::string& name, const RealAlgebraic* value);
  const Function* Visible(const std::string& name) const;
  TermValue Eval(const Sexpr& e, int depth);
  TermValue Symbol(const Sexpr& e, int depth);
  TermValue Apply(const Function& f, const Sexpr& call, std::vector<TermValue> args, int depth);
  TermValue Let(const Sexpr& e, int depth);
  TermValue Operator(const Sexpr& e, const std::string& op, std::vector<TermValue> args);
  TermValue Compare(LinearConstraint::Relation rel, bool flip, const TermValue& a,
                    const TermValue& b) const;

  std::string source_;
  long steps_ = 0, max_steps_;
  std::unordered_map<std::string, Constant> constants_;
  std::unordered_map<std::string, Function> functions_;
  std::vector<std::pair<std::string, TermValue>> scope_;  // let and parameters, innermost last
  int visible_functions_ = -1;                            // all, when negative
  std::vector<const RealAlgebraic*> symbols_;
  std::vector<std::string> symbol_names_;
  std::vector<std::string> used_;
};

}  // namespace autonav::io
