// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

#include "autonav/io/smt_response.h"

namespace autonav::smt {

// What CheckModel found, when it found nothing wrong.
struct ModelCheck {
  int assertions = 0;  // in the formula
  // Assertions that hold exactly, and among them those that hold for some values of the
  // auxiliary constants the response leaves out (shown by Fourier-Motzkin and case splits).
  int held = 0;
  int completed = 0;
  // Assertions that could not be decided exactly, as "'label' (formula:line: why)": an equality
  // between several irrational numbers, a product of constants the response leaves out, a
  // division by zero (whose value is the solver's choice), a case split beyond the budget.
  std::vector<std::string> undecided;
};

// Evaluates every assertion of `formula_text` (SMT-LIB as an-encode writes it, or as a person
// may edit it) on the model in `response`, exactly: rationals of any size, and irrational
// algebraic numbers by the signs of polynomials at their roots.
//
// Constants the response gives no value for, that the formula's get-value does not ask for
// either (an encoding's auxiliaries: face Booleans, separating lines, path lengths), are
// existentially quantified: an assertion holds when some values of them make it true, which is
// decided exactly when they enter linearly once the model's values are substituted (every
// autonav encoding). (minimize ...) is ignored: a model check says whether the model satisfies
// the formula, not whether it is optimal.
//
// Throws core::InputError naming `response_name` (and the line of the value where there is one)
// when a value names something the formula does not declare (the answer to another formula),
// has the wrong sort, or is missing for a constant that get-value asks for, and when the model
// violates an assertion: the first one, by its :named label (or its number and line), with the
// values it uses. Throws core::InputError naming `formula_name` and the line for a formula that
// cannot be read, or that uses what the check does not support (quantifiers, uninterpreted
// functions, Int division, push/pop...), so that nothing is evaluated wrongly.
ModelCheck CheckModel(const std::string& formula_text, const std::string& formula_name,
                      const io::SmtResponse& response, const std::string& response_name);

}  // namespace autonav::smt
