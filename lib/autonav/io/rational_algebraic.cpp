// SPDX-License-Identifier: MIT
#include "autonav/io/rational_algebraic.h"

#include <stdexcept>
#include <utility>
#include <vector>

#include "autonav/io/rational.h"

namespace autonav::io {
namespace {

// Bisections after which a sign is taken for a bug rather than a slow refinement: every step
// halves the interval, and a root of a degree-16 polynomial is far more than 2^-100000 away
// from any number that is not itself.
constexpr int kMaxBisections = 100000;

// p(-x).
RationalPoly Mirrored(const RationalPoly& p) {
  std::vector<mpq_class> c = p.coefficients();
  for (size_t i = 1; i < c.size(); i += 2) c[i] = -c[i];
  return RationalPoly(std::move(c));
}

// p(x - q), by Horner's rule.
RationalPoly Shifted(const RationalPoly& p, const mpq_class& q) {
  RationalPoly x_minus_q({mpq_class(-q), mpq_class(1)}), r;
  const auto& c = p.coefficients();
  for (size_t i = c.size(); i-- > 0;) r = r * x_minus_q + RationalPoly::Constant(c[i]);
  return r;
}

// The rational with the smallest denominator in [lo, hi], by continued fractions.
mpq_class Simplest(const mpq_class& lo, const mpq_class& hi) {
  if (lo <= 0 && hi >= 0) return 0;
  if (hi < 0) return -Simplest(-hi, -lo);
  mpz_class whole;
  mpz_fdiv_q(whole.get_mpz_t(), lo.get_num_mpz_t(), lo.get_den_mpz_t());
  if (whole == lo) return lo;
  if (whole + 1 <= hi) return mpq_class(whole + 1);
  return whole + 1 / Simplest(1 / (hi - whole), 1 / (lo - whole));
}

}  // namespace

RealAlgebraic::RealAlgebraic(const RationalPoly& p, const mpq_class& lo, const mpq_class& hi)
    : sturm_(std::make_shared<SturmSequence>(p)), lo_(lo), hi_(hi) {
  const auto& c = sturm_->squarefree().coefficients();
  if (c.size() == 2) {  // degree 1: the rational -c0 / c1
    value_ = -c[0] / c[1];
    sturm_.reset();
  }
}

std::optional<RealAlgebraic> RealAlgebraic::Root(const RationalPoly& p, int k) {
  if (p.degree() < 1) return std::nullopt;
  SturmSequence s(p);
  mpq_class lo, hi;
  if (!IsolateRoot(s, k, &lo, &hi)) return std::nullopt;
  if (s.squarefree().SignAt(hi) == 0) return RealAlgebraic(hi);
  RealAlgebraic a(p, lo, hi);
  a.Settle();
  a.FindRational();
  return a;
}

std::optional<RealAlgebraic> RealAlgebraic::RootIn(const RationalPoly& p, const mpq_class& lo,
                                                   bool lo_open, const mpq_class& hi,
                                                   bool hi_open) {
  if (p.degree() < 1) return std::nullopt;
  SturmSequence s(p);
  if (CountRoots(s, lo, lo_open, hi, hi_open) != 1) return std::nullopt;
  if (!lo_open && s.squarefree().SignAt(lo) == 0) return RealAlgebraic(lo);
  if (!hi_open && s.squarefree().SignAt(hi) == 0) return RealAlgebraic(hi);
  RealAlgebraic a(p, lo, hi);  // the root is inside (lo, hi); either end may be another one
  a.Settle();
  a.FindRational();
  return a;
}

void RealAlgebraic::FindRational() const {
  // A rational root a/b of an integer polynomial has b dividing its leading coefficient L, and
  // two fractions with denominators up to L are at least 1/L^2 apart: once the interval is
  // narrower than that, the simplest fraction in it is the root if any is. Not tried beyond
  // 2 kMaxRootBits-bit leading coefficients (the signs stay exact either way).
  if (IsRational()) return;
  mpz_class lcm = 1;
  for (const mpq_class& c : poly().coefficients()) {
    mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), c.get_den_mpz_t());
  }
  mpq_class scaled = abs(poly().coefficients().back() * lcm);
  mpz_class leading = scaled.get_num();  // an integer: lcm clears the denominator
  if (mpz_sizeinbase(leading.get_mpz_t(), 2) > 2 * kMaxRootBits) return;
  mpq_class width(mpz_class(1), 2 * leading * leading);
  mpq_class lo, hi;
  Bounds(width, &lo, &hi);
  if (IsRational()) return;
  mpq_class candidate = Simplest(lo, hi);
  if (poly().SignAt(candidate) == 0) {
    value_ = candidate;
    sturm_.reset();
  }
}

void RealAlgebraic::Settle() const {
  // Invariant: the number is the only root strictly between lo_ and hi_.
  for (int i = 0; sturm_ && i < kMaxBisections; ++i) {
    const RationalPoly& p = sturm_->squarefree();
    if (p.SignAt(lo_) != 0 && p.SignAt(hi_) != 0) return;
    mpq_class mid = (lo_ + hi_) / 2;
    if (CountRoots(*sturm_, lo_, true, mid, true) == 1) {
      hi_ = mid;
    } else if (CountRoots(*sturm_, mid, true, hi_, true) == 1) {
      lo_ = mid;
    } else {
      value_ = mid;  // the root is the midpoint itself
      sturm_.reset();
    }
  }
  if (sturm_) throw std::logic_error("RealAlgebraic: interval ends not settled");
}

void RealAlgebraic::Bisect() const {
  mpq_class mid = (lo_ + hi_) / 2;
  if (sturm_->squarefree().SignAt(mid) == 0) {
    value_ = mid;
    sturm_.reset();
  } else if (sturm_->Count(lo_, mid) == 1) {
    hi_ = mid;
  } else {
    lo_ = mid;
  }
}

int RealAlgebraic::SignOf(const RationalPoly& q) const {
  if (IsRational()) return q.SignAt(value_);
  // q and its remainder by poly() agree at this root, and the remainder's degree is lower.
  RationalPoly quotient, r;
  if (q.degree() >= poly().degree()) {
    q.DivMod(poly(), &quotient, &r);
    return SignOf(r);
  }
  if (q.degree() < 1) return q.IsZero() ? 0 : sgn(q.coefficients()[0]);
  // A root of both: q vanishes here exactly when their gcd has a root in the interval, since
  // the gcd's roots are roots of poly() and this is the only one in (lo_, hi_].
  RationalPoly g = Gcd(poly(), q);
  if (g.degree() >= 1 && SturmSequence(g).Count(lo_, hi_) > 0) return 0;
  SturmSequence sq(q);
  for (int i = 0; i < kMaxBisections; ++i) {
    if (sq.Count(lo_, hi_) == 0) return q.SignAt(hi_);  // q keeps one sign on (lo_, hi_]
    Bisect();
    if (IsRational()) return q.SignAt(value_);
  }
  throw std::logic_error("RealAlgebraic: sign not isolated");
}

void RealAlgebraic::Bounds(const mpq_class& width, mpq_class* lo, mpq_class* hi) const {
  for (int i = 0; !IsRational() && hi_ - lo_ > width && i < kMaxBisections; ++i) Bisect();
  *lo = IsRational() ? value_ : lo_;
  *hi = IsRational() ? value_ : hi_;
}

double RealAlgebraic::ToDouble() const {
  // Rounding is monotonic: once both ends round to one double, so does everything between.
  // An irrational number is never halfway between two doubles, so the ends meet.
  for (int i = 0; !IsRational() && i < kMaxBisections; ++i) {
    double lo = io::ToDouble(lo_), hi = io::ToDouble(hi_);
    if (lo == hi) return lo;
    Bisect();
  }
  return io::ToDouble(IsRational() ? value_ : hi_);
}

RealAlgebraic RealAlgebraic::Negated() const {
  if (IsRational()) return RealAlgebraic(mpq_class(-value_));
  return RealAlgebraic(Mirrored(poly()), -hi_, -lo_);
}

RealAlgebraic RealAlgebraic::Plus(const mpq_class& q) const {
  if (IsRational()) return RealAlgebraic(mpq_class(value_ + q));
  return RealAlgebraic(Shifted(poly(), q), lo_ + q, hi_ + q);
}

RealAlgebraic RealAlgebraic::Times(const mpq_class& q) const {
  if (IsRational()) return RealAlgebraic(mpq_class(value_ * q));
  if (q == 0) return RealAlgebraic();
  if (q < 0) return Times(-q).Negated();
  // p(x / q): coefficient i divided by q^i.
  std::vector<mpq_class> c = poly().coefficients();
  mpq_class power = 1;
  for (auto& coefficient : c) {
    coefficient /= power;
    power *= q;
  }
  return RealAlgebraic(RationalPoly(std::move(c)), lo_ * q, hi_ * q);
}

RealAlgebraic RealAlgebraic::Inverse() const {
  if (IsRational()) return RealAlgebraic(mpq_class(1 / value_));
  // An interval on one side of 0 (the number, irrational, is not 0).
  for (int i = 0; !IsRational() && lo_ <= 0 && hi_ >= 0 && i < kMaxBisections; ++i) Bisect();
  if (IsRational()) return RealAlgebraic(mpq_class(1 / value_));
  // x^n p(1 / x): the coefficients reversed; its roots are the inverses of p's.
  std::vector<mpq_class> c(poly().coefficients().rbegin(), poly().coefficients().rend());
  return RealAlgebraic(RationalPoly(std::move(c)), 1 / hi_, 1 / lo_);
}

}  // namespace autonav::io
