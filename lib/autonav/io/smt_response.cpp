// SPDX-License-Identifier: MIT
#include "autonav/io/smt_response.h"

#include <istream>
#include <sstream>
#include <string_view>
#include <utility>

#include "autonav/core/error.h"
#include "autonav/io/rational_value.h"

namespace autonav::io {

std::string ShowSexpr(const Sexpr& e) {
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
      for (size_t i = 0; i < e.items.size() && s.size() <= 60; ++i) {
        s += (i ? " " : "") + ShowSexpr(e.items[i]);
      }
      s += ")";
      break;
  }
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

SexprReader::SexprReader(const std::string& text, std::string source, bool solver_output)
    : text_(text), source_(std::move(source)), solver_output_(solver_output) {}

bool SexprReader::Next(Sexpr* out) {
  for (;;) {
    SkipBlank();
    // z3 prints "WARNING: ..." lines on stdout; they are not part of the answer.
    if (solver_output_ && line_start_ && text_.compare(pos_, 8, "WARNING:") == 0) {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      continue;
    }
    break;
  }
  if (pos_ >= text_.size()) return false;
  *out = Read(0);
  return true;
}

void SexprReader::Fail(int line, const std::string& what) const {
  throw core::InputError(source_, line, what);
}

void SexprReader::SkipBlank() {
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

Sexpr SexprReader::Read(int depth) {
  constexpr int kMaxDepth = 200;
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
      if (solver_output_ && text_[pos_] == '<' && !e.items.empty() &&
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
Sexpr SexprReader::ReadDelimited(Sexpr::Kind kind, char close) {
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

namespace {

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

// A get-model answer: `((define-fun ...) ...)`, or `(model (define-fun ...) ...)` as z3 printed
// it before 4.8.
bool IsModel(const Sexpr& e) {
  size_t first = !e.items.empty() && e.items[0].IsAtom("model") ? 1 : 0;
  if (e.items.size() <= first) return false;
  for (size_t i = first; i < e.items.size(); ++i) {
    const Sexpr& item = e.items[i];
    if (!item.IsList() || item.items.empty() || !item.items[0].IsAtom("define-fun")) return false;
  }
  return true;
}

SmtValue MakeValue(std::string name, const Sexpr& value, int line, const std::string& source) {
  SmtValue v;
  v.name = std::move(name);
  v.line = line;
  v.text = ShowSexpr(value);
  if (value.IsAtom("true") || value.IsAtom("false")) v.boolean = value.IsAtom("true");
  v.exact = EvalSolverNumber(value, source);
  if (v.exact) {
    v.number = v.exact->ToDouble();
    v.algebraic = !v.exact->IsRational();
  }
  return v;
}

// Adds `v`; a second value for a name must be the same (get-value and get-model may both print
// it).
void AddValue(SmtValue v, const SexprReader& r, SmtResponse* response) {
  const SmtValue* before = response->Find(v.name);
  if (!before) {
    response->Add(std::move(v));
    return;
  }
  bool same = before->text == v.text ||
              (before->exact && v.exact && before->exact->IsRational() && v.exact->IsRational() &&
               before->exact->rational() == v.exact->rational());
  if (!same) r.Fail(v.line, "second value for '" + v.name + "'");
}

void ReadValues(const Sexpr& list, const SexprReader& r, SmtResponse* response) {
  for (const auto& item : list.items) {
    const Sexpr& name = item.items[0];
    std::string text = name.kind == Sexpr::Kind::kAtom ? name.text : ShowSexpr(name);
    AddValue(MakeValue(std::move(text), item.items[1], item.line, r.source()), r, response);
  }
}

// (define-fun NAME () SORT VALUE) entries; functions with arguments are not values.
void ReadModel(const Sexpr& model, const SexprReader& r, SmtResponse* response) {
  for (const auto& item : model.items) {
    if (!item.IsList()) continue;  // the leading `model`
    if (item.items.size() != 5 || item.items[1].kind != Sexpr::Kind::kAtom ||
        !item.items[2].IsList()) {
      r.Fail(item.line, "malformed model entry " + ShowSexpr(item));
    }
    if (!item.items[2].items.empty()) continue;
    AddValue(MakeValue(item.items[1].text, item.items[4], item.line, r.source()), r, response);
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

bool SmtResponse::Add(SmtValue v) {
  if (!index_.emplace(v.name, values.size()).second) return false;
  values.push_back(std::move(v));
  return true;
}

const SmtValue* SmtResponse::Find(const std::string& name) const {
  auto it = index_.find(name);
  return it == index_.end() ? nullptr : &values[it->second];
}

SmtResponse ParseSmtResponse(const std::string& text, const std::string& source) {
  SexprReader reader(text, source, true);
  SmtResponse response;
  bool answered = false;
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
                             : ShowSexpr(e);
        response.error_line = e.line;
      }
    } else if (e.IsList() && answered && response.answer == SmtAnswer::kUnsat && IsSymbolList(e)) {
      if (response.unsat_core) reader.Fail(e.line, "a second unsat core");
      response.unsat_core.emplace();
      for (const auto& item : e.items) response.unsat_core->push_back(item.text);
    } else if (e.IsList() && (IsValueList(e) || IsModel(e))) {
      if (!answered) reader.Fail(e.line, "values before any sat/unsat/unknown answer");
      if (response.answer == SmtAnswer::kUnsat) reader.Fail(e.line, "values after 'unsat'");
      if (IsModel(e)) {
        ReadModel(e, reader, &response);
      } else {
        ReadValues(e, reader, &response);
      }
    } else {
      reader.Fail(e.line, "not solver output: unexpected " + ShowSexpr(e));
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
