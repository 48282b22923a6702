// SPDX-License-Identifier: MIT
#pragma once

#include <gmpxx.h>

#include <optional>
#include <string>
#include <vector>

namespace autonav::io {

// A univariate polynomial with exact rational coefficients, as solvers use them to name
// algebraic numbers: z3's `(root-obj (+ (^ x 2) (- 2)) 1)` is the first real root of x^2 - 2,
// cvc5's `(_ real_algebraic_number <1*x^2 + (-2), (-3/2, -5/4)>)` its root in that interval.
// coefficients()[i] multiplies x^i; the list never ends in a zero (the zero polynomial is empty).
class RationalPoly {
 public:
  RationalPoly() = default;
  explicit RationalPoly(std::vector<mpq_class> coefficients);
  static RationalPoly Constant(const mpq_class& c);
  static RationalPoly X();

  const std::vector<mpq_class>& coefficients() const { return c_; }
  int degree() const { return static_cast<int>(c_.size()) - 1; }  // -1 for zero
  bool IsZero() const { return c_.empty(); }

  RationalPoly operator+(const RationalPoly& o) const;
  RationalPoly operator-(const RationalPoly& o) const;
  RationalPoly operator*(const RationalPoly& o) const;
  RationalPoly Scaled(const mpq_class& k) const;
  RationalPoly Pow(int exponent) const;
  RationalPoly Derivative() const;
  // Quotient and remainder of division by a non-zero `d`.
  void DivMod(const RationalPoly& d, RationalPoly* quotient, RationalPoly* remainder) const;

  mpq_class Evaluate(const mpq_class& x) const;
  int SignAt(const mpq_class& x) const;

 private:
  void Trim();
  std::vector<mpq_class> c_;
};

// Greatest common divisor, scaled so that its leading coefficient is 1 (zero when both are).
RationalPoly Gcd(const RationalPoly& a, const RationalPoly& b);

// The Sturm sequence of the square-free part of a non-constant polynomial: p0, p0', then
// negated remainders. For any x, Variations(x) is the number of sign changes along the
// sequence at x (zeros skipped), and the number of distinct roots in (a, b] is
// Variations(a) - Variations(b) (also when a or b is a root).
class SturmSequence {
 public:
  explicit SturmSequence(const RationalPoly& p);

  const RationalPoly& squarefree() const { return seq_[0]; }
  // Every real root lies strictly inside (-bound, bound); a power of two.
  const mpq_class& bound() const { return bound_; }
  int Variations(const mpq_class& x) const;
  // Distinct roots in (a, b].
  int Count(const mpq_class& a, const mpq_class& b) const { return Variations(a) - Variations(b); }

 private:
  std::vector<RationalPoly> seq_;
  mpq_class bound_;
};

// How close a root approximation gets: the returned rational lies within a relative 2^-64 of
// the true root (far below the 1e-15 a double can show), or is the root exactly when the
// bisection meets it.
//
// The k-th (1-based, increasing) distinct real root of `p`, isolated exactly with a Sturm
// sequence; nullopt when `p` has fewer than k real roots (or is constant).
std::optional<mpq_class> RealRoot(const RationalPoly& p, int k);

// The only root of `p` in the interval from `lo` to `hi` (each end open or closed); nullopt
// when the interval holds no root or more than one.
std::optional<mpq_class> RootInInterval(const RationalPoly& p, const mpq_class& lo, bool lo_open,
                                        const mpq_class& hi, bool hi_open);

// The interval (lo, hi] that holds the k-th (1-based, increasing) distinct real root of the
// sequence's polynomial and no other; false when it has fewer than k.
bool IsolateRoot(const SturmSequence& s, int k, mpq_class* lo, mpq_class* hi);
// Number of distinct roots between lo and hi, each end open or closed.
int CountRoots(const SturmSequence& s, const mpq_class& lo, bool lo_open, const mpq_class& hi,
               bool hi_open);

// The algebraic numbers the response reader isolates: degree at most kMaxRootDegree, and every
// coefficient and interval end a rational whose numerator and denominator have at most
// kMaxRootBits bits. Sturm sequences slow steeply with both (unsanitized: degree 16 with
// 200-digit coefficients 2.5 s, degree 32 with 100-digit ones 11 s), while z3 and cvc5 answer
// autonav's formulas with degrees 2 and 3 and one-digit coefficients (tests/data/responses),
// so larger ones are refused as bad input.
constexpr int kMaxRootDegree = 16;
constexpr int kMaxRootBits = 128;
bool WithinRootLimits(const RationalPoly& p);
bool WithinRootLimits(const mpq_class& q);

// cvc5's algebraic numbers as libpoly prints them, the payload of
// `(_ real_algebraic_number <1*x^2 + (-2), (-3/2, -5/4)>)` between the angle brackets: an
// integer polynomial and an interval ("(lo, hi)", '[' or ']' for a closed end, "[q]" a point)
// that holds exactly one of its roots. kTooLarge: beyond the limits above.
enum class LibpolyRoot { kRoot, kMalformed, kNotOneRoot, kTooLarge };
LibpolyRoot ParseLibpolyRoot(const std::string& payload, mpq_class* root);

// The parts of such a payload, read and checked against the limits, before any root is
// isolated: kRoot here only means that they are well-formed.
struct LibpolyParts {
  RationalPoly poly;
  mpq_class lo, hi;
  bool lo_open = true, hi_open = true;
};
LibpolyRoot ParseLibpolyParts(const std::string& payload, LibpolyParts* parts);

// Number of distinct real roots of `p` (0 for a constant).
int CountRealRoots(const RationalPoly& p);

}  // namespace autonav::io
