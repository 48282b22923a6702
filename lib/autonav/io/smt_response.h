// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "autonav/io/rational_algebraic.h"

namespace autonav::io {

// What a solver answered for an autonav formula. kError means the solver printed an
// `(error ...)` that invalidates the answer: the formula (or the solver) is at fault.
enum class SmtAnswer { kSat, kUnsat, kUnknown, kError };

// "sat", "unsat", "unknown" or "error".
const char* AnswerName(SmtAnswer answer);

// One value of the model: a `(name value)` pair of the get-value list, or a constant's
// `(define-fun name () Sort value)` of a get-model list.
struct SmtValue {
  std::string name;
  // The value as the double nearest to it: numerals, decimals, a/b, (- x), (/ a b) and nested
  // arithmetic are read exactly as rationals; z3's (root-obj <poly> <k>) and cvc5's
  // (_ real_algebraic_number <poly, (lo, hi)>) by isolating the root. ±inf beyond the range of a
  // double. Empty when the value is not a real number (true, a bit-vector, ...).
  std::optional<double> number;
  std::optional<RealAlgebraic> exact;  // the same number, exactly
  std::optional<bool> boolean;         // for `true` and `false`
  std::string text;                    // the value as printed, shortened, for messages
  bool algebraic = false;              // irrational: the double is the nearest to the root
  int line = 0;                        // where the pair starts in the response
};

// A parsed solver response. The rules, for the formulas autonav writes (one check-sat, then
// one get-value):
//  - the answer is the one `sat`, `unsat` or `unknown` (z3's `timeout` counts as unknown,
//    with reason "timeout"); a second answer is an error of the response;
//  - an `(error "...")` before the answer or after `sat` makes the answer kError, whatever
//    else was printed (z3 prints an error and still answers sat for a formula with a typo);
//  - an error after `unsat` or `unknown` is ignored: it is the get-value that the standard
//    forbids after unsat (z3: "model is not available", cvc5: "Cannot get value unless after a
//    SAT or UNKNOWN response."), and the answer stands;
//  - values after `unknown` are kept but mean nothing;
//  - a list of symbols after `unsat` is the answer to (get-unsat-core): the names of a subset
//    of the named assertions that is unsatisfiable on its own;
//  - a model printed by (get-model), `((define-fun x () Real 1.0) ...)` or z3's older
//    `(model (define-fun ...) ...)`, gives values too; functions with arguments in it are
//    skipped. A name may have one value in all.
struct SmtResponse {
  SmtAnswer answer = SmtAnswer::kUnknown;
  int answer_line = 0;
  std::string reason;            // why unknown, when the solver said ("timeout")
  std::string error;             // the first line of the solver's error message, for kError
  int error_line = 0;            // where that error starts in the response
  std::vector<SmtValue> values;  // in the order printed; add them with Add()
  std::optional<std::vector<std::string>> unsat_core;  // when the response holds one

  // Appends `v` unless a value of that name is there already (then false).
  bool Add(SmtValue v);
  // The value named `name`, or nullptr; constant time.
  const SmtValue* Find(const std::string& name) const;

 private:
  std::unordered_map<std::string, size_t> index_;  // name -> position in values
};

// Reads a response; anything that is not SMT-LIB solver output throws core::InputError naming
// `source` and the line (unbalanced parentheses, stray words, a malformed number, no answer).
SmtResponse ReadSmtResponse(std::istream& in, const std::string& source);
SmtResponse ParseSmtResponse(const std::string& text, const std::string& source);

// One s-expression of SMT-LIB text: solver output, or a formula read back (smt/model_check).
// kAngle is the `<...>` payload that cvc5 (through libpoly) prints inside
// `(_ real_algebraic_number <...>)`, which is not SMT-LIB syntax. A |quoted symbol| is an atom
// without its bars; `line` is where the expression starts.
struct Sexpr {
  enum class Kind { kAtom, kString, kList, kAngle };
  Kind kind = Kind::kAtom;
  std::string text;
  std::vector<Sexpr> items;
  int line = 0;

  bool IsAtom(const char* s) const { return kind == Kind::kAtom && text == s; }
  bool IsList() const { return kind == Kind::kList; }
};

// A short rendering of `e` for messages (at most 60 characters).
std::string ShowSexpr(const Sexpr& e);

// Reads the top-level s-expressions of `text` (which must outlive the reader) one by one,
// skipping `;` comments and counting lines; errors throw core::InputError naming `source`.
// Lists nest at most 200 deep. With `solver_output`, lines that start with "WARNING:" are
// skipped (z3 prints them on stdout) and cvc5's `<...>` payloads are read.
class SexprReader {
 public:
  SexprReader(const std::string& text, std::string source, bool solver_output);

  // The next top-level expression; false at the end of the text.
  bool Next(Sexpr* out);
  [[noreturn]] void Fail(int line, const std::string& what) const;
  const std::string& source() const { return source_; }

 private:
  void SkipBlank();
  Sexpr Read(int depth);
  Sexpr ReadDelimited(Sexpr::Kind kind, char close);

  const std::string& text_;
  std::string source_;
  bool solver_output_;
  size_t pos_ = 0;
  int line_ = 1;
  bool line_start_ = true;
};

}  // namespace autonav::io
