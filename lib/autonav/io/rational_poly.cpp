// SPDX-License-Identifier: MIT
#include "autonav/io/rational_poly.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "autonav/io/rational.h"

namespace autonav::io {

RationalPoly::RationalPoly(std::vector<mpq_class> coefficients) : c_(std::move(coefficients)) {
  Trim();
}

RationalPoly RationalPoly::Constant(const mpq_class& c) { return RationalPoly({c}); }

RationalPoly RationalPoly::X() { return RationalPoly({mpq_class(0), mpq_class(1)}); }

void RationalPoly::Trim() {
  while (!c_.empty() && c_.back() == 0) c_.pop_back();
}

RationalPoly RationalPoly::operator+(const RationalPoly& o) const {
  std::vector<mpq_class> r(std::max(c_.size(), o.c_.size()));
  for (size_t i = 0; i < c_.size(); ++i) r[i] += c_[i];
  for (size_t i = 0; i < o.c_.size(); ++i) r[i] += o.c_[i];
  return RationalPoly(std::move(r));
}

RationalPoly RationalPoly::operator-(const RationalPoly& o) const { return *this + o.Scaled(-1); }

RationalPoly RationalPoly::operator*(const RationalPoly& o) const {
  if (IsZero() || o.IsZero()) return {};
  std::vector<mpq_class> r(c_.size() + o.c_.size() - 1);
  for (size_t i = 0; i < c_.size(); ++i) {
    for (size_t j = 0; j < o.c_.size(); ++j) r[i + j] += c_[i] * o.c_[j];
  }
  return RationalPoly(std::move(r));
}

RationalPoly RationalPoly::Scaled(const mpq_class& k) const {
  std::vector<mpq_class> r = c_;
  for (auto& c : r) c *= k;
  return RationalPoly(std::move(r));
}

RationalPoly RationalPoly::Pow(int exponent) const {
  RationalPoly r = Constant(1);
  for (int i = 0; i < exponent; ++i) r = r * *this;
  return r;
}

RationalPoly RationalPoly::Derivative() const {
  std::vector<mpq_class> r;
  for (size_t i = 1; i < c_.size(); ++i) r.push_back(c_[i] * static_cast<unsigned long>(i));
  return RationalPoly(std::move(r));
}

void RationalPoly::DivMod(const RationalPoly& d, RationalPoly* quotient,
                          RationalPoly* remainder) const {
  if (d.IsZero()) throw std::invalid_argument("polynomial division by zero");
  std::vector<mpq_class> q(std::max(0, degree() - d.degree() + 1));
  std::vector<mpq_class> r = c_;
  for (int k = degree() - d.degree(); k >= 0; --k) {
    mpq_class f = r[k + d.degree()] / d.c_.back();
    q[k] = f;
    for (int i = 0; i <= d.degree(); ++i) r[k + i] -= f * d.c_[i];
  }
  *quotient = RationalPoly(std::move(q));
  *remainder = RationalPoly(std::move(r));
}

mpq_class RationalPoly::Evaluate(const mpq_class& x) const {
  mpq_class v = 0;
  for (size_t i = c_.size(); i-- > 0;) v = v * x + c_[i];
  return v;
}

int RationalPoly::SignAt(const mpq_class& x) const { return sgn(Evaluate(x)); }

namespace {

// `p` divided by its positive leading-coefficient magnitude: Sturm sign counts are unchanged
// and the coefficients stay small.
RationalPoly Normalized(const RationalPoly& p) {
  if (p.IsZero()) return p;
  return p.Scaled(1 / mpq_class(abs(p.coefficients().back())));
}

}  // namespace

RationalPoly Gcd(const RationalPoly& a_in, const RationalPoly& b_in) {
  RationalPoly a = a_in, b = b_in;
  while (!b.IsZero()) {
    RationalPoly q, r;
    a.DivMod(b, &q, &r);
    a = std::move(b);
    b = Normalized(r);
  }
  return Normalized(a);
}

SturmSequence::SturmSequence(const RationalPoly& p) {
  RationalPoly quotient, rest;
  p.DivMod(Gcd(p, p.Derivative()), &quotient, &rest);
  seq_.push_back(Normalized(quotient));
  seq_.push_back(Normalized(seq_[0].Derivative()));
  while (seq_.back().degree() > 0) {
    RationalPoly q, r;
    seq_[seq_.size() - 2].DivMod(seq_.back(), &q, &r);
    if (r.IsZero()) break;
    seq_.push_back(Normalized(r.Scaled(-1)));
  }
  // Cauchy bound rounded up to a power of two: every root lies strictly inside (-B, B).
  const auto& c = seq_[0].coefficients();
  mpq_class largest = 0;
  for (size_t i = 0; i + 1 < c.size(); ++i) {
    largest = std::max(largest, mpq_class(abs(c[i] / c.back())));
  }
  mpq_class bound = 1 + largest;
  bound_ = 1;
  while (bound_ <= bound) bound_ *= 2;
}

int SturmSequence::Variations(const mpq_class& x) const {
  int changes = 0, last = 0;
  for (const auto& s : seq_) {
    int sign = s.SignAt(x);
    if (sign == 0) continue;
    if (last != 0 && sign != last) ++changes;
    last = sign;
  }
  return changes;
}

namespace {

const mpq_class kTwoPow64 = mpq_class(mpz_class(1) << 64);

// Narrows (lo, hi], which holds exactly one root, until it is below the target width, and
// returns the root (exactly when a midpoint hits it).
mpq_class Refine(const SturmSequence& s, mpq_class lo, mpq_class hi) {
  if (s.squarefree().SignAt(hi) == 0) return hi;
  if (lo < 0 && hi > 0 && s.squarefree().SignAt(0) == 0) return 0;
  for (int iteration = 0; iteration < 20000; ++iteration) {
    mpq_class width = hi - lo;
    mpq_class scale = std::max(mpq_class(abs(lo)), mpq_class(abs(hi)));
    if ((lo >= 0 || hi <= 0) && width * kTwoPow64 <= scale) break;
    mpq_class mid = (lo + hi) / 2;
    if (s.squarefree().SignAt(mid) == 0) return mid;
    if (s.Count(lo, mid) == 1) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return (lo + hi) / 2;
}

}  // namespace

bool WithinRootLimits(const mpq_class& q) {
  return mpz_sizeinbase(q.get_num_mpz_t(), 2) <= kMaxRootBits &&
         mpz_sizeinbase(q.get_den_mpz_t(), 2) <= kMaxRootBits;
}

bool WithinRootLimits(const RationalPoly& p) {
  if (p.degree() > kMaxRootDegree) return false;
  for (const mpq_class& c : p.coefficients()) {
    if (!WithinRootLimits(c)) return false;
  }
  return true;
}

int CountRealRoots(const RationalPoly& p) {
  if (p.degree() < 1) return 0;
  SturmSequence s(p);
  return s.Count(-s.bound(), s.bound());
}

bool IsolateRoot(const SturmSequence& s, int k, mpq_class* lo, mpq_class* hi) {
  *lo = -s.bound();
  *hi = s.bound();
  if (k < 1 || s.Count(*lo, *hi) < k) return false;
  // Invariant: fewer than k roots are <= lo, at least k are <= hi.
  while (s.Count(*lo, *hi) > 1 || s.Count(-s.bound(), *lo) != k - 1) {
    mpq_class mid = (*lo + *hi) / 2;
    if (s.Count(-s.bound(), mid) >= k) {
      *hi = mid;
    } else {
      *lo = mid;
    }
  }
  return true;
}

int CountRoots(const SturmSequence& s, const mpq_class& lo, bool lo_open, const mpq_class& hi,
               bool hi_open) {
  if (hi < lo) return 0;
  bool lo_root = s.squarefree().SignAt(lo) == 0;
  bool hi_root = s.squarefree().SignAt(hi) == 0;
  if (lo == hi) return lo_root && !lo_open && !hi_open ? 1 : 0;
  return s.Count(lo, hi) + (lo_root && !lo_open ? 1 : 0) - (hi_root && hi_open ? 1 : 0);
}

std::optional<mpq_class> RealRoot(const RationalPoly& p, int k) {
  if (p.degree() < 1) return std::nullopt;
  SturmSequence s(p);
  mpq_class lo, hi;
  if (!IsolateRoot(s, k, &lo, &hi)) return std::nullopt;
  return Refine(s, lo, hi);
}

std::optional<mpq_class> RootInInterval(const RationalPoly& p, const mpq_class& lo, bool lo_open,
                                        const mpq_class& hi, bool hi_open) {
  if (p.degree() < 1) return std::nullopt;
  SturmSequence s(p);
  if (CountRoots(s, lo, lo_open, hi, hi_open) != 1) return std::nullopt;
  if (!lo_open && s.squarefree().SignAt(lo) == 0) return lo;
  return Refine(s, lo, hi);
}

namespace {

// libpoly's printing of a univariate integer polynomial: monomials from the highest degree,
// joined by " + ", negative coefficients in parentheses: "1*x^2 + (-2)", "(-3)*x^3 + 1*x + 1".
bool ParseLibpolyPoly(const std::string& text, RationalPoly* out, bool* too_large) {
  RationalPoly sum;
  std::string term;
  std::istringstream terms(text);
  while (std::getline(terms, term, '+')) {
    std::string t;
    for (char c : term) {
      if (c != ' ' && c != '(' && c != ')') t += c;
    }
    size_t star = t.find('*');
    std::string power = star == std::string::npos ? "" : t.substr(star + 1);
    mpq_class c;
    if (!ParseRational(t.substr(0, star), &c)) return false;
    int degree = 0;
    if (power == "x") {
      degree = 1;
    } else if (power.rfind("x^", 0) == 0 && power.size() > 2 && power.size() < 6 &&
               power.find_first_not_of("0123456789", 2) == std::string::npos) {
      degree = std::stoi(power.substr(2));
    } else if (!power.empty()) {
      return false;
    }
    if (degree > kMaxRootDegree) {
      *too_large = true;
      return false;
    }
    sum = sum + RationalPoly::X().Pow(degree).Scaled(c);
  }
  *out = sum;
  return !sum.IsZero();
}

std::string Trim(const std::string& s) {
  size_t b = s.find_first_not_of(' ');
  return b == std::string::npos ? "" : s.substr(b, s.find_last_not_of(' ') + 1 - b);
}

}  // namespace

LibpolyRoot ParseLibpolyParts(const std::string& payload, LibpolyParts* parts) {
  std::string s = Trim(payload);
  size_t open = s.find_last_of("([");
  if (open == std::string::npos || open == 0) return LibpolyRoot::kMalformed;
  size_t comma = s.find_last_not_of(' ', open - 1);
  bool too_large = false;
  if (comma == std::string::npos || s[comma] != ',' ||
      !ParseLibpolyPoly(s.substr(0, comma), &parts->poly, &too_large)) {
    return too_large ? LibpolyRoot::kTooLarge : LibpolyRoot::kMalformed;
  }
  char close = s.back();
  std::string interval = s.substr(open + 1, s.size() - open - 2);
  size_t mid = interval.find(',');
  if ((close != ')' && close != ']') || !ParseRational(Trim(interval.substr(0, mid)), &parts->lo) ||
      !ParseRational(Trim(mid == std::string::npos ? interval : interval.substr(mid + 1)),
                     &parts->hi)) {
    return LibpolyRoot::kMalformed;
  }
  if (!WithinRootLimits(parts->poly) || !WithinRootLimits(parts->lo) ||
      !WithinRootLimits(parts->hi)) {
    return LibpolyRoot::kTooLarge;
  }
  parts->lo_open = s[open] == '(';
  parts->hi_open = close == ')';
  return LibpolyRoot::kRoot;
}

LibpolyRoot ParseLibpolyRoot(const std::string& payload, mpq_class* root) {
  LibpolyParts parts;
  LibpolyRoot status = ParseLibpolyParts(payload, &parts);
  if (status != LibpolyRoot::kRoot) return status;
  auto found = RootInInterval(parts.poly, parts.lo, parts.lo_open, parts.hi, parts.hi_open);
  if (!found) return LibpolyRoot::kNotOneRoot;
  *root = *found;
  return LibpolyRoot::kRoot;
}

}  // namespace autonav::io
