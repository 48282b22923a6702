// SPDX-License-Identifier: MIT
#pragma once

#include <gmpxx.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace autonav::io {

// sum of coefficients[u] * u + constant, compared with 0, over rational unknowns u.
struct LinearConstraint {
  enum class Relation { kLess, kLessEqual, kEqual };
  std::map<int, mpq_class> coefficients;  // never a zero coefficient
  mpq_class constant;
  Relation relation = Relation::kEqual;

  bool operator<(const LinearConstraint& o) const;
  bool operator==(const LinearConstraint& o) const;
};

// Whether the constraints have a common rational solution: exact, by substituting equalities
// and Fourier-Motzkin elimination (strict stays strict). Each derived constraint costs one step
// of `budget`; nullopt when it runs out.
std::optional<bool> Feasible(std::vector<LinearConstraint> constraints, long* budget);

}  // namespace autonav::io
