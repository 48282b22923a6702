// SPDX-License-Identifier: MIT
#include "autonav/io/csv.h"
#include "autonav/io/files.h"

#include <cmath>
#include <istream>

#include "autonav/core/error.h"
#include "autonav/core/format.h"

namespace autonav::io {
namespace {

std::string Trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

}  // namespace

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  size_t pos = 0;
  for (;;) {
    size_t comma = line.find(',', pos);
    out.push_back(
        Trim(line.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos)));
    if (comma == std::string::npos) return out;
    pos = comma + 1;
  }
}

CsvReader::CsvReader(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {}

void CsvReader::Fail(const std::string& what) const {
  throw core::InputError(source_, line_, what);
}

bool CsvReader::ReadLine(std::string* line) {
  while (io::ReadLine(in_, line, source_, line_ + 1)) {
    ++line_;
    if (!Trim(*line).empty()) return true;
  }
  return false;
}

void CsvReader::ReadHeader(const std::vector<std::string>& required) {
  std::string line;
  for (;;) {
    if (!ReadLine(&line)) {
      line_ = std::max(line_, 1);
      Fail("empty file: expected a header row");
    }
    std::string t = Trim(line);
    if (t[0] != '#') break;
    size_t b = t.find_first_not_of("# ");
    comments_.push_back(b == std::string::npos ? "" : t.substr(b));
  }
  header_ = SplitCsvLine(line);
  for (const auto& name : required) {
    if (Column(name) < 0) Fail("missing column '" + name + "' in header");
  }
}

int CsvReader::Column(const std::string& name) const {
  for (size_t k = 0; k < header_.size(); ++k) {
    if (header_[k] == name) return static_cast<int>(k);
  }
  return -1;
}

bool CsvReader::Next() {
  std::string line;
  for (;;) {
    if (!ReadLine(&line)) return false;
    if (Trim(line)[0] != '#') break;
  }
  fields_ = SplitCsvLine(line);
  if (fields_.size() != header_.size()) {
    Fail("expected " + std::to_string(header_.size()) + " fields, got " +
         std::to_string(fields_.size()));
  }
  return true;
}

double CsvReader::Number(int column) const {
  double v;
  if (!core::ParseDouble(fields_.at(column), &v)) {
    Fail("column '" + header_.at(column) + "': '" + fields_.at(column) + "' is not a number");
  }
  return v;
}

long long CsvReader::Integer(int column) const {
  double v = Number(column);
  if (v != std::floor(v) || std::fabs(v) > 9e15) {
    Fail("column '" + header_.at(column) + "': '" + fields_.at(column) + "' is not an integer");
  }
  return static_cast<long long>(v);
}

}  // namespace autonav::io
