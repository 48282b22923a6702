// SPDX-License-Identifier: MIT
#include "autonav/io/rational_formula.h"

#include <algorithm>
#include <map>
#include <optional>
#include <utility>

namespace autonav::io {

LinearFormula LinearFormula::Constant(bool value) {
  LinearFormula f;
  f.kind = value ? Kind::kTrue : Kind::kFalse;
  return f;
}

LinearFormula LinearFormula::Literal(int symbol, bool positive) {
  LinearFormula f;
  f.kind = Kind::kLiteral;
  f.symbol = symbol;
  f.positive = positive;
  return f;
}

LinearFormula LinearFormula::Constraint(LinearConstraint c) {
  LinearFormula f;
  f.kind = Kind::kConstraint;
  f.constraint = std::move(c);
  return f;
}

LinearFormula LinearFormula::Opaque(std::string why) {
  LinearFormula f;
  f.kind = Kind::kOpaque;
  f.why = std::move(why);
  return f;
}

namespace {

// And (`conjunction`) or Or of `args`, flattened, with the neutral constant dropped and the
// absorbing one returned.
LinearFormula Connect(bool conjunction, std::vector<LinearFormula> args) {
  using Kind = LinearFormula::Kind;
  const Kind self = conjunction ? Kind::kAnd : Kind::kOr;
  const Kind absorbing = conjunction ? Kind::kFalse : Kind::kTrue;
  LinearFormula f;
  f.kind = self;
  for (auto& a : args) {
    if (a.kind == absorbing) return a;
    if (a.IsConstant()) continue;
    if (a.kind == self) {
      for (auto& b : a.args) f.args.push_back(std::move(b));
    } else {
      f.args.push_back(std::move(a));
    }
  }
  if (f.args.empty()) return LinearFormula::Constant(conjunction);
  if (f.args.size() == 1) return std::move(f.args.front());
  return f;
}

struct State {
  std::map<int, bool> assigned;  // Boolean unknowns
  std::vector<LinearConstraint> constraints;
};

// Case splits nest at most this deep; a formula that needs more is beyond the budget.
constexpr int kMaxSplits = 1000;

// Depth-first: everything but disjunctions first (assignments and constraints prune early),
// then a case split on the last disjunction left. Copies are paid for from the budget.
Satisfiable Search(std::vector<const LinearFormula*> goals, State state, bool opaque_holds,
                   int depth, long* budget) {
  using Kind = LinearFormula::Kind;
  std::vector<const LinearFormula*> disjunctions;
  while (!goals.empty()) {
    if (--*budget < 0) return Satisfiable::kBudget;
    const LinearFormula* f = goals.back();
    goals.pop_back();
    switch (f->kind) {
      case Kind::kTrue:
        break;
      case Kind::kFalse:
        return Satisfiable::kNo;
      case Kind::kOpaque:
        if (!opaque_holds) return Satisfiable::kNo;
        break;
      case Kind::kAnd:
        for (const auto& a : f->args) goals.push_back(&a);
        break;
      case Kind::kOr:
        disjunctions.push_back(f);
        break;
      case Kind::kLiteral: {
        auto [it, added] = state.assigned.emplace(f->symbol, f->positive);
        if (!added && it->second != f->positive) return Satisfiable::kNo;
        break;
      }
      case Kind::kConstraint: {
        state.constraints.push_back(f->constraint);
        std::optional<bool> ok = Feasible(state.constraints, budget);
        if (!ok) return Satisfiable::kBudget;
        if (!*ok) return Satisfiable::kNo;
        break;
      }
    }
  }
  if (disjunctions.empty()) return Satisfiable::kYes;
  if (depth >= kMaxSplits) return Satisfiable::kBudget;
  const LinearFormula* split = disjunctions.back();
  disjunctions.pop_back();
  bool out_of_budget = false;
  for (const LinearFormula& option : split->args) {
    *budget -=
        static_cast<long>(disjunctions.size() + state.assigned.size() + state.constraints.size());
    if (*budget < 0) return Satisfiable::kBudget;
    std::vector<const LinearFormula*> next = disjunctions;
    next.push_back(&option);
    Satisfiable r = Search(std::move(next), state, opaque_holds, depth + 1, budget);
    if (r == Satisfiable::kYes) return r;
    out_of_budget = out_of_budget || r == Satisfiable::kBudget;
  }
  return out_of_budget ? Satisfiable::kBudget : Satisfiable::kNo;
}

}  // namespace

LinearFormula LinearFormula::And(std::vector<LinearFormula> args) {
  return Connect(true, std::move(args));
}

LinearFormula LinearFormula::Or(std::vector<LinearFormula> args) {
  return Connect(false, std::move(args));
}

std::string LinearFormula::FirstOpaque() const {
  if (kind == Kind::kOpaque) return why;
  for (const auto& a : args) {
    std::string w = a.FirstOpaque();
    if (!w.empty()) return w;
  }
  return "";
}

Satisfiable CheckSatisfiable(const std::vector<const LinearFormula*>& conjuncts, bool opaque_holds,
                             long* budget) {
  return Search(conjuncts, State{}, opaque_holds, 0, budget);
}

void CollectUnknowns(const LinearFormula& f, std::vector<int>* out) {
  if (f.kind == LinearFormula::Kind::kLiteral) out->push_back(f.symbol);
  for (const auto& [u, c] : f.constraint.coefficients) out->push_back(u);
  for (const auto& a : f.args) CollectUnknowns(a, out);
}

namespace {

// The sign of a polynomial in irrational numbers only: exact for one of them, by narrowing
// intervals for several.
std::optional<int> SignOfIrrational(const MultiPoly& d,
                                    const std::vector<const RealAlgebraic*>& irrational) {
  int symbol = -1;
  RationalPoly u;
  if (d.AsUnivariate(&symbol, &u)) return irrational[symbol]->SignOf(u);
  std::vector<std::pair<mpq_class, mpq_class>> box(irrational.size());
  for (int bits : {64, 256, 1024}) {
    mpq_class width(mpz_class(1), mpz_class(1) << bits);
    for (int s : d.Symbols()) irrational[s]->Bounds(width, &box[s].first, &box[s].second);
    mpq_class lo, hi;
    d.Range(box, &lo, &hi);
    if (lo > 0) return 1;
    if (hi < 0) return -1;
  }
  return std::nullopt;
}

Comparison Decided(LinearConstraint::Relation rel, int sign) {
  using R = LinearConstraint::Relation;
  bool holds = rel == R::kLess ? sign < 0 : rel == R::kLessEqual ? sign <= 0 : sign == 0;
  return {LinearFormula::Constant(holds), LinearFormula::Constant(!holds)};
}

LinearFormula With(LinearConstraint c, LinearConstraint::Relation rel) {
  c.relation = rel;
  return LinearFormula::Constraint(std::move(c));
}

}  // namespace

Comparison CompareWithZero(const MultiPoly& d, LinearConstraint::Relation rel,
                           const std::vector<const RealAlgebraic*>& irrational) {
  using R = LinearConstraint::Relation;
  if (d.IsConstant()) return Decided(rel, sgn(d.constant()));
  LinearConstraint c;
  c.constant = d.constant();
  bool unknowns = false, irrationals = false, product = false;
  for (const auto& [m, coefficient] : d.terms()) {
    bool linear = m.size() == 1 && m[0].second == 1 && !irrational[m[0].first];
    if (linear) c.coefficients[m[0].first] = coefficient;
    for (const auto& [s, power] : m) {
      (irrational[s] ? irrationals : unknowns) = true;
      product = product || (!linear && !irrational[s]);
    }
  }
  std::string why;
  if (!unknowns) {
    if (auto sign = SignOfIrrational(d, irrational)) return Decided(rel, *sign);
    why = "irrational values that the check cannot compare exactly";
  } else if (product) {
    why = "a product of constants the response leaves out";
  } else if (irrationals) {
    why = "irrational values beside constants the response leaves out";
  }
  if (!why.empty()) return {LinearFormula::Opaque(why), LinearFormula::Opaque(why)};
  // not (d < 0) is -d <= 0, not (d <= 0) is -d < 0, not (d = 0) is d < 0 or -d < 0.
  LinearConstraint minus = c;
  for (auto& [u, k] : minus.coefficients) k = -k;
  minus.constant = -minus.constant;
  switch (rel) {
    case R::kLess:
      return {With(c, R::kLess), With(minus, R::kLessEqual)};
    case R::kLessEqual:
      return {With(c, R::kLessEqual), With(minus, R::kLess)};
    case R::kEqual:
      break;
  }
  return {With(c, R::kEqual), LinearFormula::Or({With(c, R::kLess), With(minus, R::kLess)})};
}

std::vector<Verdict> DecideTogether(const std::vector<const LinearFormula*>& formulas, int unknowns,
                                    long per_group, long in_all) {
  // Union-find over the unknowns; a formula without any is a group of its own.
  std::vector<int> parent(static_cast<size_t>(unknowns));
  for (int i = 0; i < unknowns; ++i) parent[i] = i;
  auto find = [&](int s) {
    while (parent[s] != s) s = parent[s] = parent[parent[s]];
    return s;
  };
  std::vector<std::vector<int>> used(formulas.size());
  for (size_t i = 0; i < formulas.size(); ++i) {
    CollectUnknowns(*formulas[i], &used[i]);
    for (int u : used[i]) parent[find(u)] = find(used[i][0]);
  }
  std::map<long, std::vector<size_t>> groups;
  for (size_t i = 0; i < formulas.size(); ++i) {
    groups[used[i].empty() ? -1 - static_cast<long>(i) : find(used[i][0])].push_back(i);
  }
  std::vector<Verdict> verdicts(formulas.size(), Verdict::kUndecided);
  for (const auto& [key, members] : groups) {
    // The searches of a group share its per_group steps; every group draws on in_all.
    long budget = std::min(per_group, in_all);
    auto search = [&](const std::vector<const LinearFormula*>& conjuncts, bool opaque_holds) {
      long left = budget;
      Satisfiable r = CheckSatisfiable(conjuncts, opaque_holds, &left);
      in_all -= budget - left;
      budget = std::min(left, in_all);
      return r;
    };
    std::vector<const LinearFormula*> conjuncts;
    for (size_t i : members) conjuncts.push_back(formulas[i]);
    if (search(conjuncts, false) == Satisfiable::kYes) {
      for (size_t i : members) verdicts[i] = Verdict::kHolds;
      continue;
    }
    if (search(conjuncts, true) != Satisfiable::kNo) continue;
    size_t culprit = members[0];
    for (size_t i : members) {
      if (members.size() == 1) break;
      if (search({formulas[i]}, true) == Satisfiable::kNo) {
        culprit = i;
        break;
      }
    }
    verdicts[culprit] = Verdict::kViolated;
  }
  return verdicts;
}

}  // namespace autonav::io
