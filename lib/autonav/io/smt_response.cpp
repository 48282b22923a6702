// SPDX-License-Identifier: MIT
#include "autonav/io/smt_response.h"

#include <cctype>
#include <istream>
#include <sstream>
#include <string_view>
#include <utility>

#include "autonav/core/error.h"
#include "autonav/io/rational.h"
#include "autonav/io/rational_poly.h"

namespace autonav::io {
namespace {

// One s-expression of solver output. kAngle is the `<...>` payload that cvc5 (through
// libpoly) prints inside `(_ real_algebraic_number <...>)`, which is not SMT-LIB syntax.
struct Sexpr {
  enum class Kind { kAtom, kString, kList, kAngle };
  Kind kind = Kind::kAtom;
  std::string text;
  std::vector<Sexpr> items;
  int line = 0;

  bool IsAtom(const char* s) const { return kind == Kind::kAtom && text == s; }
  bool IsList() const { return kind == Kind::kList; }
};

// A short rendering of `e` for messages.
std::string Show(const Sexpr& e) {
  std::string s;
  switch (e.kind) {
    case Sexpr::Kind::kAtom:
      s = e.text;
      break;
    case Sexpr::Kind::kString:
      s = "\"" + e.text + "\"";
      break;
    case Sexpr::Kind::kAngle:
      s = "<" + e.text + ">";
      break;
    case Sexpr::Kind::kList:
      s = "(";
      for (size_t i = 0; i < e.items.size(); ++i) s += (i ? " " : "") + Show(e.items[i]);
      s += ")";
      break;
  }
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

// Reads top-level s-expressions from solver output, counting lines for error messages.
class Reader {
 public:
  Reader(const std::string& text, const std::string& source) : text_(text), source_(source) {}

  // The next top-level expression; false at the end of the text.
  bool Next(Sexpr* out) {
    for (;;) {
      SkipBlank();
      // z3 prints "WARNING: ..." lines on stdout; they are not part of the answer.
      if (line_start_ && text_.compare(pos_, 8, "WARNING:") == 0) {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        continue;
      }
      break;
    }
    if (pos_ >= text_.size()) return false;
    *out = Read(0);
    return true;
  }

  [[noreturn]] void Fail(int line, const std::string& what) const {
    throw core::InputError(source_, line, what);
  }

 private:
  static constexpr int kMaxDepth = 200;

  void SkipBlank() {
    while (pos_ < text_.size()) {
      char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        line_start_ = true;
      } else if (c == ';') {
        while (pos_ + 1 < text_.size() && text_[pos_ + 1] != '\n') ++pos_;
      } else if (c != ' ' && c != '\t' && c != '\r') {
        return;
      }
      ++pos_;
    }
  }

  Sexpr Read(int depth) {
    if (depth > kMaxDepth) Fail(line_, "expression nested too deeply");
    line_start_ = false;
    Sexpr e;
    e.line = line_;
    char c = text_[pos_];
    if (c == ')') Fail(line_, "unexpected ')'");
    if (c == '(') {
      e.kind = Sexpr::Kind::kList;
      ++pos_;
      for (;;) {
        SkipBlank();
        if (pos_ >= text_.size()) Fail(e.line, "'(' is never closed");
        if (text_[pos_] == ')') break;
        if (text_[pos_] == '<' && !e.items.empty() &&
            e.items.back().IsAtom("real_algebraic_number")) {
          e.items.push_back(ReadDelimited(Sexpr::Kind::kAngle, '>'));
        } else {
          e.items.push_back(Read(depth + 1));
        }
      }
      ++pos_;
      return e;
    }
    if (c == '"') return ReadDelimited(Sexpr::Kind::kString, '"');
    if (c == '|') return ReadDelimited(Sexpr::Kind::kAtom, '|');
    size_t begin = pos_;
    while (pos_ < text_.size() &&
           std::string_view(" \t\r\n()\";|").find(text_[pos_]) == std::string_view::npos) {
      ++pos_;
    }
    e.text = text_.substr(begin, pos_ - begin);
    return e;
  }

  // A string ("" is an escaped quote), a |quoted symbol| or a <...> payload.
  Sexpr ReadDelimited(Sexpr::Kind kind, char close) {
    Sexpr e;
    e.kind = kind;
    e.line = line_;
    for (++pos_;; ++pos_) {
      if (pos_ >= text_.size()) {
        Fail(e.line, kind == Sexpr::Kind::kString  ? "unterminated string"
                     : kind == Sexpr::Kind::kAngle ? "unterminated '<...>'"
                                                   : "unterminated '|symbol|'");
      }
      char c = text_[pos_];
      if (c == close) {
        if (kind == Sexpr::Kind::kString && pos_ + 1 < text_.size() && text_[pos_ + 1] == '"') {
          e.text += '"';
          ++pos_;
          continue;
        }
        break;
      }
      if (c == '\n') ++line_;
      e.text += c;
    }
    ++pos_;
    return e;
  }

  const std::string& text_;
  const std::string& source_;
  size_t pos_ = 0;
  int line_ = 1;
  bool line_start_ = true;
};

// ---- Numbers ----

// A real value: exact, or the close rational approximation of an irrational algebraic number.
struct Number {
  mpq_class value;
  bool algebraic = false;
};

bool IsInteger(const Sexpr& e, long max, long* out) {
  if (e.kind != Sexpr::Kind::kAtom || e.text.empty() || e.text.size() > 9) return false;
  for (char c : e.text) {
    if (c < '0' || c > '9') return false;
  }
  *out = std::stol(e.text);
  return *out <= max;
}

// An algebraic number beyond io::kMaxRootDegree or io::kMaxRootBits.
[[noreturn]] void TooLarge(const Sexpr& e, const Reader& r) {
  r.Fail(e.line, "algebraic number beyond degree " + std::to_string(kMaxRootDegree) + " or " +
                     std::to_string(kMaxRootBits) + "-bit coefficients (unsupported): " + Show(e));
}

// The polynomial in `x` of a root-obj: numerals, x, +, -, *, (^ p n) and division by constants.
// Degrees above kMaxRootDegree are refused before they are computed.
RationalPoly EvalPoly(const Sexpr& e, const Reader& r) {
  mpq_class q;
  if (e.kind == Sexpr::Kind::kAtom) {
    if (e.text == "x") return RationalPoly::X();
    if (ParseRational(e.text, &q)) return RationalPoly::Constant(q);
    r.Fail(e.line, "root-obj polynomial: unexpected '" + e.text + "'");
  }
  if (!e.IsList() || e.items.size() < 2 || e.items[0].kind != Sexpr::Kind::kAtom) {
    r.Fail(e.line, "root-obj polynomial: unexpected " + Show(e));
  }
  const std::string& op = e.items[0].text;
  long exponent = 0;
  if (op == "^") {
    if (e.items.size() != 3 || !IsInteger(e.items[2], 1000, &exponent)) {
      r.Fail(e.line, "root-obj polynomial: bad power " + Show(e));
    }
    RationalPoly base = EvalPoly(e.items[1], r);
    if (base.degree() * exponent > kMaxRootDegree) TooLarge(e, r);
    return base.Pow(static_cast<int>(exponent));
  }
  RationalPoly acc = EvalPoly(e.items[1], r);
  if (op == "-" && e.items.size() == 2) return acc.Scaled(-1);
  for (size_t i = 2; i < e.items.size(); ++i) {
    RationalPoly arg = EvalPoly(e.items[i], r);
    if (op == "*" && acc.degree() + arg.degree() > kMaxRootDegree) TooLarge(e, r);
    if (op == "+") {
      acc = acc + arg;
    } else if (op == "-") {
      acc = acc - arg;
    } else if (op == "*") {
      acc = acc * arg;
    } else if (op == "/" && arg.degree() == 0) {
      acc = acc.Scaled(1 / arg.coefficients()[0]);
    } else {
      r.Fail(e.line, "root-obj polynomial: unexpected " + Show(e));
    }
  }
  return acc;
}

// cvc5's `<poly, (lo, hi)>`.
Number EvalLibpolyAlgebraic(const Sexpr& e, const Reader& r) {
  mpq_class root;
  switch (ParseLibpolyRoot(e.text, &root)) {
    case LibpolyRoot::kRoot:
      break;
    case LibpolyRoot::kMalformed:
      r.Fail(e.line, "malformed algebraic number <" + e.text + ">");
    case LibpolyRoot::kNotOneRoot:
      r.Fail(e.line, "algebraic number <" + e.text + "> does not isolate one root");
    case LibpolyRoot::kTooLarge:
      r.Fail(e.line, "algebraic number beyond degree " + std::to_string(kMaxRootDegree) + " or " +
                         std::to_string(kMaxRootBits) + "-bit numbers (unsupported): <" + e.text +
                         ">");
  }
  return {root, true};
}

std::optional<Number> EvalNumber(const Sexpr& e, const Reader& r);

// (root-obj <poly> <k>): the k-th real root, counted from the smallest.
Number EvalRootObj(const Sexpr& e, const Reader& r) {
  long k = 0;
  if (e.items.size() != 3 || !IsInteger(e.items[2], 100000, &k) || k < 1) {
    r.Fail(e.line, "malformed root-obj " + Show(e));
  }
  RationalPoly p = EvalPoly(e.items[1], r);
  if (!WithinRootLimits(p)) TooLarge(e, r);
  auto root = RealRoot(p, static_cast<int>(k));
  if (!root) r.Fail(e.line, "root-obj " + Show(e) + " has no such real root");
  return {*root, true};
}

// Arithmetic on numbers: (- a), (- a b ...), (+ ...), (* ...), (/ a b ...).
Number EvalArithmetic(const Sexpr& e, const std::string& op, const Reader& r) {
  auto arg = [&](size_t i) {
    auto n = EvalNumber(e.items[i], r);
    if (!n) r.Fail(e.items[i].line, "not a number: " + Show(e.items[i]));
    return *n;
  };
  Number acc = arg(1);
  if (op == "-" && e.items.size() == 2) return {-acc.value, acc.algebraic};
  for (size_t i = 2; i < e.items.size(); ++i) {
    Number b = arg(i);
    acc.algebraic = acc.algebraic || b.algebraic;
    if (op == "+") {
      acc.value += b.value;
    } else if (op == "-") {
      acc.value -= b.value;
    } else if (op == "*") {
      acc.value *= b.value;
    } else {
      if (b.value == 0) r.Fail(e.line, "division by zero in " + Show(e));
      acc.value /= b.value;
    }
  }
  return acc;
}

// The value of a get-value entry; nullopt when it is not a real number at all (true, a
// bit-vector...). Malformed numbers throw.
std::optional<Number> EvalNumber(const Sexpr& e, const Reader& r) {
  if (e.kind == Sexpr::Kind::kAtom) {
    mpq_class q;
    if (ParseRational(e.text, &q)) return Number{q, false};
    if (!e.text.empty() && (std::isdigit(static_cast<unsigned char>(e.text[0])) ||
                            e.text[0] == '-' || e.text[0] == '.')) {
      r.Fail(e.line, "malformed number '" + e.text + "'");
    }
    return std::nullopt;
  }
  if (!e.IsList() || e.items.empty() || e.items[0].kind != Sexpr::Kind::kAtom) return std::nullopt;
  const std::string& op = e.items[0].text;
  if (op == "-" || op == "+" || op == "*" || op == "/") {
    if (e.items.size() < 2 || (op == "/" && e.items.size() < 3)) {
      r.Fail(e.line, "malformed arithmetic " + Show(e));
    }
    return EvalArithmetic(e, op, r);
  }
  if (op == "root-obj") return EvalRootObj(e, r);
  if (op == "_" && e.items.size() >= 2 && e.items[1].IsAtom("real_algebraic_number")) {
    if (e.items.size() != 3 || e.items[2].kind != Sexpr::Kind::kAngle) {
      r.Fail(e.line, "malformed algebraic number " + Show(e));
    }
    return EvalLibpolyAlgebraic(e.items[2], r);
  }
  return std::nullopt;
}

// ---- The response ----

// The first non-blank line of a solver's error message: cvc5's messages quote the offending
// formula line and a caret on further lines.
std::string FirstLine(const std::string& message) {
  std::istringstream lines(message);
  std::string line;
  while (std::getline(lines, line)) {
    size_t b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos) continue;
    return line.substr(b, line.find_last_not_of(" \t\r") + 1 - b);
  }
  return "(no message)";
}

// `(name ...)` of symbols, what (get-unsat-core) prints; `()` too.
bool IsSymbolList(const Sexpr& e) {
  for (const auto& item : e.items) {
    if (item.kind != Sexpr::Kind::kAtom) return false;
  }
  return true;
}

bool IsValueList(const Sexpr& e) {
  for (const auto& item : e.items) {
    if (!item.IsList() || item.items.size() != 2) return false;
  }
  return true;
}

void ReadValues(const Sexpr& list, const Reader& r, SmtResponse* response) {
  for (const auto& item : list.items) {
    SmtValue v;
    v.name = item.items[0].kind == Sexpr::Kind::kAtom ? item.items[0].text : Show(item.items[0]);
    v.line = item.line;
    if (response->Find(v.name)) r.Fail(item.line, "second value for '" + v.name + "'");
    if (auto n = EvalNumber(item.items[1], r)) {
      v.number = ToDouble(n->value);
      v.algebraic = n->algebraic;
    }
    response->values.push_back(std::move(v));
  }
}

}  // namespace

const char* AnswerName(SmtAnswer answer) {
  switch (answer) {
    case SmtAnswer::kSat:
      return "sat";
    case SmtAnswer::kUnsat:
      return "unsat";
    case SmtAnswer::kUnknown:
      return "unknown";
    case SmtAnswer::kError:
      break;
  }
  return "error";
}

const SmtValue* SmtResponse::Find(const std::string& name) const {
  for (const auto& v : values) {
    if (v.name == name) return &v;
  }
  return nullptr;
}

SmtResponse ParseSmtResponse(const std::string& text, const std::string& source) {
  Reader reader(text, source);
  SmtResponse response;
  bool answered = false, valued = false;
  Sexpr e;
  while (reader.Next(&e)) {
    if (e.kind == Sexpr::Kind::kAtom && e.text == "success") continue;
    if (e.kind == Sexpr::Kind::kAtom &&
        (e.text == "sat" || e.text == "unsat" || e.text == "unknown" || e.text == "timeout")) {
      if (answered) reader.Fail(e.line, "a second answer '" + e.text + "'");
      answered = true;
      response.answer_line = e.line;
      response.answer = e.text == "sat"     ? SmtAnswer::kSat
                        : e.text == "unsat" ? SmtAnswer::kUnsat
                                            : SmtAnswer::kUnknown;
      if (e.text == "timeout") response.reason = "timeout";
    } else if (e.IsList() && !e.items.empty() && e.items[0].IsAtom("error")) {
      bool counts = !answered || response.answer == SmtAnswer::kSat;
      if (counts && response.error.empty()) {
        response.error = e.items.size() == 2 && e.items[1].kind == Sexpr::Kind::kString
                             ? FirstLine(e.items[1].text)
                             : Show(e);
        response.error_line = e.line;
      }
    } else if (e.IsList() && answered && response.answer == SmtAnswer::kUnsat && IsSymbolList(e)) {
      if (response.unsat_core) reader.Fail(e.line, "a second unsat core");
      response.unsat_core.emplace();
      for (const auto& item : e.items) response.unsat_core->push_back(item.text);
    } else if (e.IsList() && IsValueList(e)) {
      if (!answered) reader.Fail(e.line, "values before any sat/unsat/unknown answer");
      if (response.answer == SmtAnswer::kUnsat) reader.Fail(e.line, "values after 'unsat'");
      if (valued) reader.Fail(e.line, "a second list of values");
      valued = true;
      ReadValues(e, reader, &response);
    } else {
      reader.Fail(e.line, "not solver output: unexpected " + Show(e));
    }
  }
  if (!response.error.empty()) {
    response.answer = SmtAnswer::kError;
  } else if (!answered) {
    reader.Fail(0, "no answer: expected sat, unsat or unknown");
  }
  return response;
}

SmtResponse ReadSmtResponse(std::istream& in, const std::string& source) {
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw core::IoError(source, "read failed");
  return ParseSmtResponse(text.str(), source);
}

}  // namespace autonav::io
