// SPDX-License-Identifier: MIT
#pragma once

#include <gmpxx.h>

#include <memory>
#include <optional>

#include "autonav/io/rational_poly.h"

namespace autonav::io {

// A real algebraic number held exactly, as solvers print them in models of nonlinear formulas:
// a rational, or the one root of a square-free rational polynomial inside an isolating interval
// (lo, hi] whose ends are not roots. Root() and RootIn() find rational roots as such. Signs of
// polynomials at it are decided exactly (a common factor with its polynomial, else a refinement of
// the interval until the other polynomial has no root in it), so a model check needs no rounding.
// The interval only narrows; copies share the polynomial's Sturm sequence.
class RealAlgebraic {
 public:
  RealAlgebraic() = default;  // 0
  explicit RealAlgebraic(const mpq_class& q) : value_(q) {}

  // The k-th (1-based, increasing) distinct real root of `p`; nullopt when it has fewer.
  static std::optional<RealAlgebraic> Root(const RationalPoly& p, int k);
  // The only root of `p` between lo and hi (each end open or closed); nullopt when there are
  // none or several.
  static std::optional<RealAlgebraic> RootIn(const RationalPoly& p, const mpq_class& lo,
                                             bool lo_open, const mpq_class& hi, bool hi_open);

  bool IsRational() const { return !sturm_; }
  // The value when IsRational(); otherwise a point of the isolating interval.
  const mpq_class& rational() const { return IsRational() ? value_ : hi_; }
  // Irrational only: the square-free polynomial it is a root of.
  const RationalPoly& poly() const { return sturm_->squarefree(); }

  // The sign of q(this): -1, 0 or 1.
  int SignOf(const RationalPoly& q) const;
  int Sign() const { return SignOf(RationalPoly::X()); }
  // Bounds lo <= this <= hi at most `width` apart (equal when rational); width > 0.
  void Bounds(const mpq_class& width, mpq_class* lo, mpq_class* hi) const;
  // The nearest double (ties to even); ±inf beyond the double range.
  double ToDouble() const;

  // -this, this + q, this * q and 1 / this (non-zero): numbers of the same degree. The
  // polynomial's coefficients may grow: check WithinRootLimits(poly()) after.
  RealAlgebraic Negated() const;
  RealAlgebraic Plus(const mpq_class& q) const;
  RealAlgebraic Times(const mpq_class& q) const;
  RealAlgebraic Inverse() const;

 private:
  RealAlgebraic(const RationalPoly& p, const mpq_class& lo, const mpq_class& hi);
  // Halves the interval once; becomes rational when the midpoint is the root.
  void Bisect() const;
  // Moves the ends off roots of the polynomial (the open end may sit on another root).
  void Settle() const;
  // Becomes rational when the root is (a polynomial of degree 2 or more may have such roots).
  void FindRational() const;

  // The interval is a cache of how far the root has been isolated: narrowing it changes no
  // value, so it narrows inside const methods.
  mutable mpq_class value_;  // the value when rational
  mutable std::shared_ptr<const SturmSequence> sturm_;
  mutable mpq_class lo_, hi_;
};

}  // namespace autonav::io
