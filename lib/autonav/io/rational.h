// SPDX-License-Identifier: MIT
#pragma once

#include <gmpxx.h>

#include <string>

namespace autonav::io {

// Exact rational numbers for reading solver answers: every number a solver prints is read as
// an mpq_class and only the final value is rounded to a double, so `(/ 1.0 3.0)` and `0.1` give
// the double nearest the true value, not an accumulation of rounding errors.

// Parses an SMT-LIB numeral ("12"), decimal ("2.50") or "a/b" rational (as libpoly and some
// solvers print), each optionally with a leading '-'. False on anything else.
bool ParseRational(const std::string& text, mpq_class* out);

// The double nearest to `q` (ties to even); ±inf beyond the double range.
double ToDouble(const mpq_class& q);

}  // namespace autonav::io
