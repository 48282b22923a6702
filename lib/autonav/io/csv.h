// SPDX-License-Identifier: MIT
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace autonav::io {

// Reads simple comma-separated files with a header row, leading '#' comment lines and no quoting.
// Every error names the source and line.
class CsvReader {
 public:
  CsvReader(std::istream& in, std::string source);

  // Reads comments and the header; throws if a required column is missing.
  void ReadHeader(const std::vector<std::string>& required);
  // Column index by name, or -1.
  int Column(const std::string& name) const;
  // Advances to the next record (blank lines skipped); false at the end.
  bool Next();
  // The field of the current record in `column`, parsed as a finite number.
  double Number(int column) const;
  // The same, required to be a whole number.
  long long Integer(int column) const;
  const std::string& Field(int column) const { return fields_.at(column); }

  const std::vector<std::string>& comments() const { return comments_; }
  const std::string& source() const { return source_; }
  int line() const { return line_; }
  [[noreturn]] void Fail(const std::string& what) const;

 private:
  bool ReadLine(std::string* line);

  std::istream& in_;
  std::string source_;
  int line_ = 0;
  std::vector<std::string> header_;
  std::vector<std::string> fields_;
  std::vector<std::string> comments_;
};

// Splits `line` at commas, trimming blanks around each field.
std::vector<std::string> SplitCsvLine(const std::string& line);

}  // namespace autonav::io
