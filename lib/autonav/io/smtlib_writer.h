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

// The same script up to its last assertion (and minimize commands), without check-sat,
// get-value and exit: what an incremental session reads before it asks anything.
void WriteSmtLibAssertions(std::ostream& out, const smt::Formula& formula);
// The formula's "(get-value (x_0 y_0 ...))" command.
std::string SmtLibGetValue(const smt::Formula& formula);

// Single commands, as WriteSmtLib prints them: "; line" (";" when empty), "(declare-const NAME
// Bool)", "(assert TERM)" or, with a name, "(assert (! TERM :named NAME))".
std::string SmtLibComment(const std::string& line);
std::string SmtLibDeclareBool(const std::string& name);
std::string SmtLibAssert(const smt::Term& term, const std::string& name = "");

// A term in SMT-LIB syntax, e.g. "(and (= x_0 1.0) (= y_0 (- 2.5)))".
std::string SmtLibTerm(const smt::Term& term);

// A real constant as an exact SMT-LIB decimal: the shortest decimal that reads back as the same
// double, with ".0" on whole numbers and negatives as "(- 1.5)".
std::string SmtLibReal(double value);

}  // namespace autonav::io
