// SPDX-License-Identifier: MIT
#pragma once

#include <string>

#include "autonav/smt/formula.h"
#include "autonav/smt/problem.h"

namespace autonav::smt {

// For options.objective == "length": declares l_t for each segment t, asserts `length_t`,
// l_t >= w . (x_{t+1} - x_t, y_{t+1} - y_t) for every direction w of the metric, and minimises
// l_0 + ... + l_{M-1} (smt/encodings.md, "Shortest plans"). l1: w = (+-1, +-1), exact;
// linf: w = (+-1, 0), (0, +-1), exact; euclid: w = (cos a, sin a), a = 2 pi j / K, j < K, which
// bounds each norm from below by at most a factor cos(pi / K). Does nothing for "none".
void AddLengthObjective(const Problem& problem, Formula* formula);

// The objective's error bound for the Euclidean length: 1 / cos(pi / K) - 1 (0 for l1, linf).
double LengthObjectiveError(const EncodeOptions& options);

// Whether an SMT-LIB text asks for an optimum: a `(minimize` or `(maximize` command.
bool HasObjective(const std::string& text);

// Whether an SMT-LIB text asks anything at all: a `(check-sat` (or `(check-sat-assuming`) outside
// a comment. Without one a solver prints no answer, and the text is no formula to solve.
bool HasCheckSat(const std::string& text);

// Whether `solver` (an-solve --solver) reads OMT commands: the built-in z3 and any command whose
// program is z3. cvc5 1.0.3, yices and others reject `(minimize ...)`.
bool SupportsObjectives(const std::string& solver);

}  // namespace autonav::smt
