// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "autonav/io/rational_algebraic.h"
#include "autonav/io/rational_linear.h"
#include "autonav/io/rational_multipoly.h"

namespace autonav::io {

// A quantifier-free formula in negation normal form over unknowns numbered in one space, some
// Boolean (kLiteral), some rational (kConstraint): what an assertion of a formula becomes once
// a model's values are substituted into it. kOpaque stands for an atom that cannot be decided
// exactly (`why` says what it holds: irrational values, a product of unknowns, ...).
struct LinearFormula {
  enum class Kind { kTrue, kFalse, kAnd, kOr, kLiteral, kConstraint, kOpaque };
  Kind kind = Kind::kTrue;
  std::vector<LinearFormula> args;  // kAnd, kOr: two or more
  int symbol = -1;                  // kLiteral: the Boolean unknown...
  bool positive = true;             // ...or its negation
  LinearConstraint constraint;      // kConstraint
  std::string why;                  // kOpaque

  static LinearFormula Constant(bool value);
  static LinearFormula Literal(int symbol, bool positive);
  static LinearFormula Constraint(LinearConstraint c);
  static LinearFormula Opaque(std::string why);
  // Flattened, with true and false folded in: And({}) is true, And({x}) is x.
  static LinearFormula And(std::vector<LinearFormula> args);
  static LinearFormula Or(std::vector<LinearFormula> args);
  bool IsConstant() const { return kind == Kind::kTrue || kind == Kind::kFalse; }
  // The first `why` of a kOpaque inside, or "".
  std::string FirstOpaque() const;
};

// Whether some values of the unknowns make every formula of `conjuncts` true, by case splits
// on disjunctions with Fourier-Motzkin on the constraints chosen, using up at most `*budget`
// steps (what is left stays in it). kOpaque atoms are taken as true when `opaque_holds` and as
// false otherwise, so kYes without it and kNo with it are definite answers.
enum class Satisfiable { kYes, kNo, kBudget };
Satisfiable CheckSatisfiable(const std::vector<const LinearFormula*>& conjuncts, bool opaque_holds,
                             long* budget);

// `d REL 0`, for the relations of LinearConstraint, and its negation as formulas over the
// symbols of `d`: symbol s is the irrational number *irrational[s] when that is set, an unknown
// otherwise. Decided exactly when `d` has no unknown and one irrational number (the sign of a
// polynomial at an algebraic number), or several whose narrowed intervals keep `d` off zero
// (which decides no equality); a constraint when `d` is linear in the unknowns with rational
// coefficients; kOpaque otherwise.
struct Comparison {
  LinearFormula holds, fails;
};
Comparison CompareWithZero(const MultiPoly& d, LinearConstraint::Relation rel,
                           const std::vector<const RealAlgebraic*>& irrational);

// Decides formulas whose unknowns (numbered below `unknowns`) are existential: the formulas that
// share an unknown must all hold for the same values of it, so they are decided together. Per
// formula: kHolds; kViolated, for the one formula of a group that no values satisfy (the first
// that fails on its own, else the group's first), the rest of the group being kUndecided; or
// kUndecided, when a kOpaque atom matters or the budget runs out (`per_group` search steps for
// each group, `in_all` for all of them).
enum class Verdict { kHolds, kViolated, kUndecided };
std::vector<Verdict> DecideTogether(const std::vector<const LinearFormula*>& formulas, int unknowns,
                                    long per_group, long in_all);

// The unknowns that occur in `f`, with repetitions.
void CollectUnknowns(const LinearFormula& f, std::vector<int>* out);

}  // namespace autonav::io
