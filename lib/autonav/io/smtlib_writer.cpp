// SPDX-License-Identifier: MIT
#include "autonav/io/smtlib_writer.h"

#include <charconv>
#include <ostream>
#include <stdexcept>

#include "autonav/core/format.h"

namespace autonav::io {
namespace {

const char* OpName(smt::Term::Op op) {
  using Op = smt::Term::Op;
  switch (op) {
    case Op::kAnd:
      return "and";
    case Op::kOr:
      return "or";
    case Op::kImplies:
      return "=>";
    case Op::kNot:
      return "not";
    case Op::kEq:
      return "=";
    case Op::kLt:
      return "<";
    case Op::kLe:
      return "<=";
    case Op::kGt:
      return ">";
    case Op::kGe:
      return ">=";
    case Op::kAdd:
      return "+";
    case Op::kSub:
      return "-";
    case Op::kMul:
      return "*";
    case Op::kVar:
    case Op::kConst:
      break;
  }
  throw std::logic_error("smtlib_writer: not an operator");
}

void AppendTerm(const smt::Term& t, std::string* out) {
  if (t.op == smt::Term::Op::kVar) {
    *out += t.name;
    return;
  }
  if (t.op == smt::Term::Op::kConst) {
    *out += SmtLibReal(t.value);
    return;
  }
  *out += '(';
  *out += OpName(t.op);
  for (const smt::Term& a : t.args) {
    *out += ' ';
    AppendTerm(a, out);
  }
  *out += ')';
}

// A quoted-symbol body may not contain '|' or '\' (they would end it); control bytes are
// replaced too, so that the :source line stays one line.
std::string QuotedSymbolText(const std::string& s) {
  std::string r = s;
  for (char& c : r) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '|' || c == '\\' || u < 0x20 || u == 0x7f) c = '_';
  }
  return r;
}

void WriteSection(std::ostream& out, const smt::Section& s) {
  out << "\n" << SmtLibComment("---- " + s.title + " ----") << "\n";
  for (const std::string& line : s.comment) out << SmtLibComment(line) << "\n";
  for (const std::string& d : s.declarations) out << "(declare-const " << d << " Real)\n";
  for (const std::string& d : s.bool_declarations) out << SmtLibDeclareBool(d) << "\n";
  for (const smt::Assertion& a : s.assertions) out << SmtLibAssert(a.term, a.name) << "\n";
}

}  // namespace

std::string SmtLibReal(double value) {
  if (value == 0) return "0.0";  // also -0
  bool negative = value < 0;
  char buf[400];  // fixed notation of any finite double fits
  auto [end, ec] =
      std::to_chars(buf, buf + sizeof buf, negative ? -value : value, std::chars_format::fixed);
  if (ec != std::errc()) throw std::invalid_argument("smtlib_writer: constant not finite");
  std::string digits(buf, end);
  if (digits.find('.') == std::string::npos) digits += ".0";
  return negative ? "(- " + digits + ")" : digits;
}

std::string SmtLibTerm(const smt::Term& term) {
  std::string text;
  AppendTerm(term, &text);
  return text;
}

// A comment ends at the line's end: a newline in a file name (an obstacles CSV named
// "x.csv\n(assert false)\n; ") would start a command.
std::string SmtLibComment(const std::string& line) {
  return line.empty() ? ";" : "; " + core::EscapeControl(line);
}

std::string SmtLibDeclareBool(const std::string& name) {
  return "(declare-const " + name + " Bool)";
}

std::string SmtLibAssert(const smt::Term& term, const std::string& name) {
  const std::string text = SmtLibTerm(term);
  return name.empty() ? "(assert " + text + ")" : "(assert (! " + text + " :named " + name + "))";
}

void WriteSmtLibAssertions(std::ostream& out, const smt::Formula& f) {
  out << "(set-option :produce-models true)\n";
  out << "(set-info :smt-lib-version 2.6)\n";
  out << "(set-logic " << f.logic << ")\n";
  out << "(set-info :source |" << QuotedSymbolText(f.source) << "|)\n";
  out << "(set-info :status unknown)\n";
  if (!f.header.empty()) out << f.header << "\n";
  for (const std::string& line : f.comments) out << SmtLibComment(line) << "\n";
  for (const smt::Section& s : f.sections) WriteSection(out, s);
  if (!f.minimize.empty()) out << "\n";
  for (const smt::Term& t : f.minimize) out << "(minimize " << SmtLibTerm(t) << ")\n";
}

std::string SmtLibGetValue(const smt::Formula& f) {
  std::string text = "(get-value (";
  for (size_t i = 0; i < f.get_values.size(); ++i) text += (i ? " " : "") + f.get_values[i];
  return text + "))";
}

void WriteSmtLib(std::ostream& out, const smt::Formula& f) {
  WriteSmtLibAssertions(out, f);
  out << "\n(check-sat)\n" << SmtLibGetValue(f) << "\n(exit)\n";
}

}  // namespace autonav::io
