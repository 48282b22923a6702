// SPDX-License-Identifier: MIT
#pragma once

#include <fstream>
#include <iostream>
#include <memory>
#include <string>

namespace autonav::io {

// An input named by path, or "-" for stdin. Throws core::IoError when it cannot be opened.
class InputFile {
 public:
  explicit InputFile(const std::string& path);
  std::istream& stream() { return *stream_; }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::ifstream file_;
  std::istream* stream_ = nullptr;
};

// An output that appears whole or not at all: the data goes to a temporary file beside `path`,
// and Commit() renames it into place. Destroying an uncommitted OutputFile removes the temporary,
// so an error never leaves a partial file. "-" writes to stdout; an existing non-regular file
// (a device such as /dev/null, or a fifo) is written in place.
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& stream() { return *stream_; }
  const std::string& path() const { return path_; }
  void Commit();

 private:
  std::string path_;
  std::string temp_path_;
  std::ofstream file_;
  std::ostream* stream_ = nullptr;
  bool committed_ = false;
};

// The directory part of `path` ("." when it has none), for resolving relative references.
std::string DirName(const std::string& path);
// `path` relative to `base_dir` unless it is absolute.
std::string JoinPath(const std::string& base_dir, const std::string& path);
// Reads a whole file or stdin ("-").
std::string ReadAll(const std::string& path);

}  // namespace autonav::io
