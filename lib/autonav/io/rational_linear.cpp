// SPDX-License-Identifier: MIT
#include "autonav/io/rational_linear.h"

#include <algorithm>
#include <utility>

namespace autonav::io {
namespace {

using Relation = LinearConstraint::Relation;

// c + k * d, dropping the coefficients that cancel.
LinearConstraint AddScaled(LinearConstraint c, const LinearConstraint& d, const mpq_class& k) {
  for (const auto& [u, a] : d.coefficients) {
    mpq_class& slot = c.coefficients[u];
    slot += k * a;
    if (slot == 0) c.coefficients.erase(u);
  }
  c.constant += k * d.constant;
  return c;
}

// Scaled so that the first coefficient is ±1: equal constraints then compare equal.
LinearConstraint Normalized(LinearConstraint c) {
  if (c.coefficients.empty()) return c;
  mpq_class k = 1 / mpq_class(abs(c.coefficients.begin()->second));
  for (auto& [u, a] : c.coefficients) a *= k;
  c.constant *= k;
  return c;
}

bool HoldsConstant(const LinearConstraint& c) {
  switch (c.relation) {
    case Relation::kLess:
      return c.constant < 0;
    case Relation::kLessEqual:
      return c.constant <= 0;
    case Relation::kEqual:
      break;
  }
  return c.constant == 0;
}

// Solves one equality for one of its unknowns and substitutes it everywhere; false when the
// constraints hold no equality with an unknown.
bool EliminateEquality(std::vector<LinearConstraint>* cs) {
  auto e = std::find_if(cs->begin(), cs->end(), [](const LinearConstraint& c) {
    return c.relation == Relation::kEqual && !c.coefficients.empty();
  });
  if (e == cs->end()) return false;
  LinearConstraint eq = *e;
  cs->erase(e);
  auto [u, a] = *eq.coefficients.begin();
  for (auto& c : *cs) {
    auto it = c.coefficients.find(u);
    if (it != c.coefficients.end()) c = AddScaled(c, eq, -it->second / a);
  }
  return true;
}

// The unknown whose elimination makes the fewest new constraints.
int Cheapest(const std::vector<LinearConstraint>& cs) {
  std::map<int, std::pair<long, long>> signs;
  for (const auto& c : cs) {
    for (const auto& [u, a] : c.coefficients) ++(a > 0 ? signs[u].first : signs[u].second);
  }
  int best = signs.begin()->first;
  long best_cost = -1;
  for (const auto& [u, n] : signs) {
    long cost = n.first * n.second;
    if (best_cost < 0 || cost < best_cost) best = u, best_cost = cost;
  }
  return best;
}

}  // namespace

bool LinearConstraint::operator<(const LinearConstraint& o) const {
  if (relation != o.relation) return relation < o.relation;
  if (constant != o.constant) return constant < o.constant;
  return coefficients < o.coefficients;
}

bool LinearConstraint::operator==(const LinearConstraint& o) const {
  return relation == o.relation && constant == o.constant && coefficients == o.coefficients;
}

std::optional<bool> Feasible(std::vector<LinearConstraint> cs, long* budget) {
  while (EliminateEquality(&cs)) {
    if ((*budget -= static_cast<long>(cs.size())) < 0) return std::nullopt;
  }
  for (;;) {
    std::vector<LinearConstraint> open;
    for (auto& c : cs) {
      if (!c.coefficients.empty()) {
        open.push_back(std::move(c));
      } else if (!HoldsConstant(c)) {
        return false;
      }
    }
    if (open.empty()) return true;
    if ((*budget -= static_cast<long>(open.size())) < 0) return std::nullopt;
    // Fourier-Motzkin: every pair of a lower and an upper bound on u gives one constraint
    // without u; the pair is strict when either is.
    int u = Cheapest(open);
    std::vector<LinearConstraint> lower, upper;
    cs.clear();
    for (auto& c : open) {
      auto it = c.coefficients.find(u);
      if (it == c.coefficients.end()) {
        cs.push_back(std::move(c));
      } else {
        (it->second > 0 ? upper : lower).push_back(std::move(c));
      }
    }
    for (const auto& up : upper) {
      for (const auto& low : lower) {
        if (--*budget < 0) return std::nullopt;
        LinearConstraint c = AddScaled(up, low, up.coefficients.at(u) / -low.coefficients.at(u));
        c.relation = up.relation == Relation::kLess || low.relation == Relation::kLess
                         ? Relation::kLess
                         : Relation::kLessEqual;
        cs.push_back(Normalized(std::move(c)));
      }
    }
    std::sort(cs.begin(), cs.end());
    cs.erase(std::unique(cs.begin(), cs.end()), cs.end());
  }
}

}  // namespace autonav::io
