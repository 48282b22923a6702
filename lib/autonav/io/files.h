// SPDX-License-Identifier: MIT
#pragma once

#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace autonav::io {

// How messages name an input: its path, or "<stdin>" for "-".
inline std::string InputName(const std::string& path) { return path == "-" ? "<stdin>" : path; }

// A size limit given in MiB (an option such as --max-formula-mb) in bytes, saturated.
inline size_t MebibytesToBytes(double mib) {
  return static_cast<size_t>(mib >= 0x1p42 ? 0x1p62 : mib * 1048576.0);
}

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
// (a device such as /dev/null, or a fifo) is written in place. While an OutputBatch is open,
// Commit() writes and closes the temporary but leaves the rename to the batch. The temporary is
// registered with core::RegisterTemp, so that an interrupted run removes it.
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& stream() { return *stream_; }
  const std::string& path() const { return path_; }
  void Commit();
  // Renames into place now, even inside a batch: for a file that is read back during the run.
  void CommitNow();

 private:
  void Finish();

  std::string path_;
  std::string temp_path_;
  int temp_slot_ = -1;
  std::ofstream file_;
  std::ostream* stream_ = nullptr;
  bool committed_ = false;
};

// All outputs of one run committed together: while the batch is open, every OutputFile::Commit()
// hands its finished temporary to it; Commit() renames them all into place, and a batch destroyed
// uncommitted (an error) removes them, so that a run that fails at its last write (a full disk
// under --stats) leaves none of its outputs, not only that one. At most one batch is open.
class OutputBatch {
 public:
  OutputBatch();
  ~OutputBatch();
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;
  void Commit();
};

// A path given to a tool, with what it was given as ("-o", "--stats", "the map image of -o").
struct NamedPath {
  std::string role;
  std::string path;
};
// Refuses (a usage error) two outputs that are one file, or an output that is one of the inputs,
// comparing resolved paths (and device and inode where the file exists), before any work: a map
// written over its own image, or --stats over the trajectory, gave broken files and exit 0.
// Empty paths, "-" and devices (/dev/null) are left out.
void CheckDistinctPaths(const std::vector<NamedPath>& inputs,
                        const std::vector<NamedPath>& outputs);

// The directory part of `path` ("." when it has none), for resolving relative references.
std::string DirName(const std::string& path);
// `path` relative to `base_dir` unless it is absolute.
std::string JoinPath(const std::string& base_dir, const std::string& path);
// The largest whole file ReadAll reads by default, and the longest line ReadLine reads: a small
// gzip or /dev/zero must not fill the memory. Documented in docs/reliability.md.
inline constexpr size_t kDefaultMaxFileBytes = size_t{1} << 30;  // 1 GiB
inline constexpr size_t kMaxLineBytes = size_t{16} << 20;        // 16 MiB

// Reads a whole file or stdin ("-"); a file longer than max_bytes is refused (core::IoError)
// after reading max_bytes + 1 bytes, not all of it; the message names `limit_option`, the
// option that raises the limit, when there is one.
std::string ReadAll(const std::string& path, size_t max_bytes = kDefaultMaxFileBytes,
                    const std::string& limit_option = "");

// std::getline with a limit: false at the end of the input; a line longer than kMaxLineBytes
// is refused as an input error naming `file` and `line_number`.
bool ReadLine(std::istream& in, std::string* line, const std::string& file, long line_number);

}  // namespace autonav::io
