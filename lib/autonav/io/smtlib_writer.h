// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <string>

// Only the plain data structs of smt/formula.h are used here (no smt functions), so io does not
// link against the smt module that sits above it.
#include "autonav/smt/formula.h"

namespace autonav::io {

// Writes `formula` as an SMT-LIB 2.6 script in the layout of DESIGN.md "Formula": options and
// infos, the header and comment lines, one commented section per constraint family with its
// declarations and named assertions, then check-sat, get-value and exit. Byte-deterministic.
void WriteSmtLib(std::ostream& out, const smt::Formula& formula);

// A term in SMT-LIB syntax, e.g. "(and (= x_0 1.0) (= y_0 (- 2.5)))".
std::string SmtLibTerm(const smt::Term& term);

// A real constant as an exact SMT-LIB decimal: the shortest decimal that reads back as the same
// double, with ".0" on whole numbers and negatives as "(- 1.5)".
std::string SmtLibReal(double value);

}  // namespace autonav::io
