// SPDX-License-Identifier: MIT
#include "autonav/io/rational_multipoly.h"

#include <algorithm>
#include <set>

namespace autonav::io {
namespace {

// The product of two monomials: powers of a common symbol add up.
MultiPoly::Monomial Times(const MultiPoly::Monomial& a, const MultiPoly::Monomial& b) {
  MultiPoly::Monomial r;
  size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (j == b.size() || (i < a.size() && a[i].first < b[j].first)) {
      r.push_back(a[i++]);
    } else if (i == a.size() || b[j].first < a[i].first) {
      r.push_back(b[j++]);
    } else {
      r.emplace_back(a[i].first, a[i].second + b[j].second);
      ++i;
      ++j;
    }
  }
  return r;
}

// The product of two intervals.
std::pair<mpq_class, mpq_class> Product(const std::pair<mpq_class, mpq_class>& a,
                                        const std::pair<mpq_class, mpq_class>& b) {
  mpq_class p[4] = {a.first * b.first, a.first * b.second, a.second * b.first, a.second * b.second};
  return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}

// [lo, hi]^n; an even power of an interval around 0 starts at 0.
std::pair<mpq_class, mpq_class> Power(const std::pair<mpq_class, mpq_class>& x, int n) {
  std::pair<mpq_class, mpq_class> r{1, 1};
  for (int i = 0; i < n; ++i) r = Product(r, x);
  if (n % 2 == 0 && x.first < 0 && x.second > 0) r.first = 0;
  return r;
}

}  // namespace

MultiPoly MultiPoly::Symbol(int symbol) {
  MultiPoly p;
  p.terms_[{{symbol, 1}}] = 1;
  return p;
}

int MultiPoly::MaxPower() const {
  int most = 0;
  for (const auto& [m, c] : terms_) {
    for (const auto& [s, power] : m) most = std::max(most, power);
  }
  return most;
}

std::vector<int> MultiPoly::Symbols() const {
  std::set<int> found;
  for (const auto& [m, c] : terms_) {
    for (const auto& [s, power] : m) found.insert(s);
  }
  return {found.begin(), found.end()};
}

void MultiPoly::AddTerm(const Monomial& m, const mpq_class& c) {
  if (m.empty()) {
    constant_ += c;
    return;
  }
  auto [it, inserted] = terms_.emplace(m, c);
  if (!inserted) {
    it->second += c;
    if (it->second == 0) terms_.erase(it);
  }
}

MultiPoly MultiPoly::operator+(const MultiPoly& o) const {
  MultiPoly r = *this;
  r.constant_ += o.constant_;
  for (const auto& [m, c] : o.terms_) r.AddTerm(m, c);
  return r;
}

MultiPoly MultiPoly::operator-(const MultiPoly& o) const { return *this + o.Scaled(-1); }

MultiPoly MultiPoly::operator*(const MultiPoly& o) const {
  MultiPoly r(constant_ * o.constant_);
  if (constant_ != 0) {
    for (const auto& [m, c] : o.terms_) r.AddTerm(m, constant_ * c);
  }
  if (o.constant_ != 0) {
    for (const auto& [m, c] : terms_) r.AddTerm(m, c * o.constant_);
  }
  for (const auto& [ma, ca] : terms_) {
    for (const auto& [mb, cb] : o.terms_) r.AddTerm(Times(ma, mb), ca * cb);
  }
  return r;
}

MultiPoly MultiPoly::Scaled(const mpq_class& k) const {
  if (k == 0) return MultiPoly();
  MultiPoly r(constant_ * k);
  r.terms_ = terms_;
  for (auto& [m, c] : r.terms_) c *= k;
  return r;
}

bool MultiPoly::AsUnivariate(int* symbol, RationalPoly* out) const {
  *symbol = -1;
  std::vector<mpq_class> c{constant_};
  for (const auto& [m, coefficient] : terms_) {
    if (m.size() != 1 || (*symbol >= 0 && m[0].first != *symbol)) return false;
    *symbol = m[0].first;
    size_t power = static_cast<size_t>(m[0].second);
    if (c.size() <= power) c.resize(power + 1);
    c[power] += coefficient;
  }
  *out = RationalPoly(std::move(c));
  return true;
}

void MultiPoly::Range(const std::vector<std::pair<mpq_class, mpq_class>>& box, mpq_class* lo,
                      mpq_class* hi) const {
  *lo = *hi = constant_;
  for (const auto& [m, c] : terms_) {
    std::pair<mpq_class, mpq_class> r{c, c};
    for (const auto& [s, power] : m) r = Product(r, Power(box[s], power));
    *lo += r.first;
    *hi += r.second;
  }
}

}  // namespace autonav::io
