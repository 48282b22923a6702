// SPDX-License-Identifier: MIT
#pragma once

#include <optional>
#include <string>

#include "autonav/io/rational_algebraic.h"
#include "autonav/io/smt_response.h"

namespace autonav::io {

// The exact value of a number as solvers print it in a model: numerals, decimals, a/b
// (yices), (- x), (+ ...), (- ...), (* ...), (/ a b ...), z3's (root-obj <poly> <k>) and cvc5's
// (_ real_algebraic_number <poly, (lo, hi)>). Arithmetic may mix one irrational number with
// rationals; two irrationals are refused (no solver prints that). nullopt when `e` is not a
// number at all (true, a bit-vector, ...); a malformed or unsupported number throws
// core::InputError naming `source` and the line.
std::optional<RealAlgebraic> EvalSolverNumber(const Sexpr& e, const std::string& source);

}  // namespace autonav::io
