// SPDX-License-Identifier: MIT
#include "autonav/smt/model_check.h"

#include <algorithm>
#include <climits>
#include <unordered_map>
#include <utility>

#include "autonav/core/error.h"
#include "autonav/io/rational_formula.h"
#include "autonav/io/rational_terms.h"

namespace autonav::smt {
namespace {

using io::LinearFormula;
using io::Sexpr;

// Work limits against a hostile formula: evaluation steps per byte of it (an encoder's formula
// takes well under one step per byte; nested lets and define-funs may take exponentially many),
// and case-split search steps, per group of assertions sharing unknowns and in all.
constexpr long kStepsPerByte = 16;
constexpr long kMinSteps = 1'000'000;
constexpr long kSearchPerGroup = 200'000;
constexpr long kSearchInAll = 20'000'000;

enum class Sort { kBool, kReal, kInt };

// An assertion that the model's values alone do not decide.
struct Open {
  int index = 0;
  std::string label;
  int line = 0;
  LinearFormula formula;
};

// Reads a formula command by command (nothing but function bodies is kept), evaluating each
// assertion as it comes, and decides the ones left open at the end.
class ModelChecker {
 public:
  ModelChecker(const std::string& text, const std::string& formula_name,
               const io::SmtResponse& response, const std::string& response_name)
      : formula_(formula_name),
        response_(response),
        response_name_(response_name),
        terms_(formula_name, std::max(kMinSteps, kStepsPerByte * static_cast<long>(text.size()))) {}

  ModelCheck Run(const std::string& text);

 private:
  [[noreturn]] void Fail(int line, const std::string& what) const {
    throw core::InputError(formula_, line, what);
  }
  [[noreturn]] void Unsupported(const Sexpr& e, const std::string& what) const {
    Fail(e.line, "the model check does not support " + what + ": " + io::ShowSexpr(e));
  }
  [[noreturn]] void BadValue(const io::SmtValue& v, const std::string& what) const {
    throw core::InputError(response_name_, v.line, what);
  }

  void Command(const Sexpr& c);
  void Declare(const Sexpr& name, const Sexpr& sort);
  void Define(const Sexpr& c);
  void Assert(const Sexpr& c);
  Sort SortOf(const Sexpr& e) const;
  void CheckValues();
  void CheckDefinedValue(const std::string& name, const io::SmtValue& v);
  void Decide(ModelCheck* result);
  std::string Describe(int index, const std::string& label, int line) const;

  std::string formula_;
  const io::SmtResponse& response_;
  std::string response_name_;
  io::TermEvaluator terms_;
  std::unordered_map<std::string, bool> function_results_;  // defined name -> Bool result
  std::vector<std::pair<std::string, int>> get_values_;     // names and lines
  std::vector<Open> open_;
  std::string violation_;  // the first violated assertion's description
  int violation_index_ = INT_MAX;
  int assertions_ = 0, held_ = 0;
  bool checked_ = false;
};

ModelCheck ModelChecker::Run(const std::string& text) {
  io::SexprReader reader(text, formula_, false);
  Sexpr c;
  while (reader.Next(&c)) Command(c);
  // A formula that asks nothing (cut before its check-sat, or another file) has no model to
  // give: a response to it answers something else.
  if (!checked_) Fail(0, "the formula has no (check-sat): no response can answer it");
  CheckValues();
  ModelCheck result;
  Decide(&result);
  return result;
}

void ModelChecker::Command(const Sexpr& c) {
  if (!c.IsList() || c.items.empty() || c.items[0].kind != Sexpr::Kind::kAtom) {
    Fail(c.line, "not an SMT-LIB command: " + io::ShowSexpr(c));
  }
  const std::string& name = c.items[0].text;
  auto arity = [&](size_t n) {
    if (c.items.size() != n + 1) Fail(c.line, "malformed " + io::ShowSexpr(c));
  };
  static const char* kIgnored[] = {
      "set-option",     "set-info",       "set-logic",      "get-info",      "get-option",
      "get-model",      "exit",           "echo",           "minimize",      "maximize",
      "get-objectives", "get-unsat-core", "get-assignment", "get-assertions"};
  for (const char* ignored : kIgnored) {
    if (name == ignored) return;
  }
  if (checked_ && name != "get-value") Unsupported(c, "commands after (check-sat)");
  if (name == "declare-const") {
    arity(2);
    Declare(c.items[1], c.items[2]);
  } else if (name == "declare-fun") {
    arity(3);
    if (!c.items[2].IsList() || !c.items[2].items.empty()) Unsupported(c, "functions");
    Declare(c.items[1], c.items[3]);
  } else if (name == "define-fun") {
    arity(4);
    Define(c);
  } else if (name == "assert") {
    arity(1);
    Assert(c);
  } else if (name == "check-sat") {
    checked_ = true;
  } else if (name == "get-value") {
    arity(1);
    if (!c.items[1].IsList()) Fail(c.line, "malformed " + io::ShowSexpr(c));
    for (const Sexpr& t : c.items[1].items) {
      if (t.kind != Sexpr::Kind::kAtom ||
          (!terms_.IsConstant(t.text) && !function_results_.count(t.text))) {
        Unsupported(t, "get-value of anything but constants");
      }
      get_values_.emplace_back(t.text, t.line);
    }
  } else {
    Unsupported(c, "'" + name + "'");
  }
}

Sort ModelChecker::SortOf(const Sexpr& e) const {
  if (e.IsAtom("Real")) return Sort::kReal;
  if (e.IsAtom("Int")) return Sort::kInt;
  if (e.IsAtom("Bool")) return Sort::kBool;
  Unsupported(e, "this sort");
}

// A constant takes the response's value, checked against its sort; one without a value
// becomes an unknown.
void ModelChecker::Declare(const Sexpr& name, const Sexpr& sort_text) {
  if (name.kind != Sexpr::Kind::kAtom) Fail(name.line, "malformed name " + io::ShowSexpr(name));
  if (terms_.IsConstant(name.text) || terms_.IsFunction(name.text)) {
    Fail(name.line, "'" + name.text + "' is declared twice");
  }
  Sort sort = SortOf(sort_text);
  const io::SmtValue* v = response_.Find(name.text);
  if (!v) {
    terms_.BindUnknown(name.text, sort == Sort::kBool);
  } else if (sort == Sort::kBool) {
    if (!v->boolean) BadValue(*v, "'" + v->name + "' is not a Boolean: " + v->text);
    terms_.BindTruth(name.text, *v->boolean, v->text);
  } else {
    if (!v->exact) BadValue(*v, "'" + v->name + "' is not a real number");
    if (sort == Sort::kInt && (!v->exact->IsRational() || v->exact->rational().get_den() != 1)) {
      BadValue(*v, "'" + v->name + "' is not an integer: " + v->text);
    }
    terms_.BindNumber(name.text, *v->exact, v->text);
  }
}

void ModelChecker::Define(const Sexpr& c) {
  const Sexpr& name = c.items[1];
  if (name.kind != Sexpr::Kind::kAtom || !c.items[2].IsList()) {
    Fail(c.line, "malformed " + io::ShowSexpr(c));
  }
  if (terms_.IsConstant(name.text) || terms_.IsFunction(name.text)) {
    Fail(name.line, "'" + name.text + "' is declared twice");
  }
  std::vector<std::pair<std::string, bool>> params;
  for (const Sexpr& p : c.items[2].items) {
    if (!p.IsList() || p.items.size() != 2 || p.items[0].kind != Sexpr::Kind::kAtom) {
      Fail(p.line, "malformed parameter " + io::ShowSexpr(p));
    }
    params.emplace_back(p.items[0].text, SortOf(p.items[1]) == Sort::kBool);
  }
  bool boolean = SortOf(c.items[3]) == Sort::kBool;
  if (params.empty()) function_results_[name.text] = boolean;
  terms_.Define(name.text, std::move(params), boolean, c.items[4]);
}

void ModelChecker::Assert(const Sexpr& c) {
  const Sexpr& term = c.items[1];
  std::string label;
  if (term.IsList() && !term.items.empty() && term.items[0].IsAtom("!")) {
    for (size_t i = 2; i + 1 < term.items.size(); ++i) {
      if (term.items[i].IsAtom(":named")) label = term.items[i + 1].text;
    }
  }
  int index = assertions_++;
  io::TermValue v = terms_.Eval(term);
  terms_.Need(term, v, true);
  if (v.holds.kind == LinearFormula::Kind::kTrue) {
    ++held_;
  } else if (v.holds.kind == LinearFormula::Kind::kFalse) {
    if (index < violation_index_) {
      violation_index_ = index;
      violation_ = "the model violates assertion " + Describe(index, label, c.line);
      const auto& used = terms_.used();
      for (size_t i = 0; i < used.size(); ++i) violation_ += (i ? ", " : " with ") + used[i];
    }
  } else {
    open_.push_back({index, label, c.line, std::move(v.holds)});
  }
}

std::string ModelChecker::Describe(int index, const std::string& label, int line) const {
  std::string where = " (line " + std::to_string(line) + " of the formula)";
  return label.empty() ? std::to_string(index + 1) + where : "'" + label + "'" + where;
}

void ModelChecker::CheckValues() {
  for (const io::SmtValue& v : response_.values) {
    if (function_results_.count(v.name)) {
      CheckDefinedValue(v.name, v);
    } else if (!terms_.IsConstant(v.name)) {
      BadValue(v,
               "a value for '" + v.name +
                   "', which the formula does not declare: the response answers another formula");
    }
  }
  for (const auto& [name, line] : get_values_) {
    if (!response_.Find(name)) {
      throw core::InputError(response_name_, 0,
                             "no value for '" + name + "', which the get-value on line " +
                                 std::to_string(line) + " of the formula asks for");
    }
  }
}

// get-value may print a constant that define-fun defines: the value must be the definition's.
void ModelChecker::CheckDefinedValue(const std::string& name, const io::SmtValue& v) {
  bool boolean = function_results_.at(name);
  if (boolean ? !v.boolean : !v.exact) {
    BadValue(v, "'" + name + "' is not a " + (boolean ? "Boolean: " : "real number: ") + v.text);
  }
  io::TermValue given =
      boolean ? io::TermEvaluator::Truth(*v.boolean) : terms_.Number(name, *v.exact);
  if (terms_.Equal(terms_.EvalConstantFunction(name), given).holds.kind ==
      LinearFormula::Kind::kFalse) {
    BadValue(v, "'" + name + "' = " + v.text + " is not what the formula defines it to be");
  }
}

void ModelChecker::Decide(ModelCheck* result) {
  std::vector<const LinearFormula*> formulas;
  for (const Open& o : open_) formulas.push_back(&o.formula);
  std::vector<io::Verdict> verdicts = io::DecideTogether(
      formulas, static_cast<int>(terms_.symbols().size()), kSearchPerGroup, kSearchInAll);
  result->assertions = assertions_;
  result->held = held_;
  for (size_t i = 0; i < open_.size(); ++i) {
    const Open& o = open_[i];
    if (verdicts[i] == io::Verdict::kHolds) {
      ++result->held;
      ++result->completed;
    } else if (verdicts[i] == io::Verdict::kUndecided) {
      std::string why = o.formula.FirstOpaque();
      result->undecided.push_back(Describe(o.index, o.label, o.line) + ": " +
                                  (why.empty() ? "too many cases to try" : why));
    } else if (o.index < violation_index_) {
      violation_index_ = o.index;
      std::vector<int> unknowns;
      io::CollectUnknowns(o.formula, &unknowns);
      std::sort(unknowns.begin(), unknowns.end());
      unknowns.erase(std::unique(unknowns.begin(), unknowns.end()), unknowns.end());
      violation_ = "the model violates assertion " + Describe(o.index, o.label, o.line);
      for (size_t k = 0; k < unknowns.size() && k < 3; ++k) {
        violation_ += (k ? ", " : " whatever the values of ") + terms_.symbol_name(unknowns[k]);
      }
      if (unknowns.size() > 3) violation_ += ", ...";
      if (!unknowns.empty()) violation_ += " (not in the response)";
    }
  }
  if (!violation_.empty()) throw core::InputError(response_name_, 0, violation_);
}

}  // namespace

ModelCheck CheckModel(const std::string& formula_text, const std::string& formula_name,
                      const io::SmtResponse& response, const std::string& response_name) {
  return ModelChecker(formula_text, formula_name, response, response_name).Run(formula_text);
}

}  // namespace autonav::smt
