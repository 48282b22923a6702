// SPDX-License-Identifier: MIT
#pragma once

#include <gmpxx.h>

#include <map>
#include <utility>
#include <vector>

#include "autonav/io/rational_poly.h"

namespace autonav::io {

// A polynomial with exact rational coefficients in symbols numbered 0, 1, ...: what an
// arithmetic term of a formula becomes once the constants a model gives rational values are
// substituted, the others (irrational values, constants the model leaves out) staying symbols.
// A constant term is kept apart, so that a fully evaluated term costs one rational.
class MultiPoly {
 public:
  // Symbols and their powers, ordered by symbol; never a zero power.
  using Monomial = std::vector<std::pair<int, int>>;

  MultiPoly() = default;
  explicit MultiPoly(const mpq_class& constant) : constant_(constant) {}
  static MultiPoly Symbol(int symbol);

  bool IsConstant() const { return terms_.empty(); }
  const mpq_class& constant() const { return constant_; }
  // The non-constant monomials and their non-zero coefficients.
  const std::map<Monomial, mpq_class>& terms() const { return terms_; }
  // Number of monomials, the constant included.
  size_t size() const { return terms_.size() + 1; }
  // The highest power of any one symbol (0 for a constant).
  int MaxPower() const;
  // The symbols that occur, in increasing order.
  std::vector<int> Symbols() const;

  MultiPoly operator+(const MultiPoly& o) const;
  MultiPoly operator-(const MultiPoly& o) const;
  MultiPoly operator*(const MultiPoly& o) const;
  MultiPoly Scaled(const mpq_class& k) const;

  // The polynomial in its one symbol, when it has at most one (`symbol` is set to it, or -1).
  bool AsUnivariate(int* symbol, RationalPoly* out) const;

  // Bounds [lo, hi] on its values when every symbol s lies in [box[s].first, box[s].second]
  // (interval arithmetic: sound, not tight).
  void Range(const std::vector<std::pair<mpq_class, mpq_class>>& box, mpq_class* lo,
             mpq_class* hi) const;

 private:
  void AddTerm(const Monomial& m, const mpq_class& c);

  mpq_class constant_;
  std::map<Monomial, mpq_class> terms_;
};

}  // namespace autonav::io
