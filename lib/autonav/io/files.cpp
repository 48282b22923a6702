// SPDX-License-Identifier: MIT
#include "autonav/io/files.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <vector>

#include "autonav/core/error.h"

namespace autonav::io {

InputFile::InputFile(const std::string& path) : name_(path == "-" ? "<stdin>" : path) {
  if (path == "-") {
    stream_ = &std::cin;
    return;
  }
  // A directory opens as a file that fails on the first read; say what it is instead.
  struct stat st;
  if (stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    throw core::IoError(path, std::string("cannot open: ") + std::strerror(EISDIR));
  }
  file_.open(path, std::ios::binary);
  if (!file_) throw core::IoError(path, std::string("cannot open: ") + std::strerror(errno));
  stream_ = &file_;
}

OutputFile::OutputFile(const std::string& path) : path_(path) {
  if (path == "-") {
    stream_ = &std::cout;
    return;
  }
  struct stat st;
  if (stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    // A device or pipe (/dev/null, a fifo) is written in place: renaming over it would replace it.
    file_.open(path, std::ios::binary);
    if (!file_) throw core::IoError(path, std::string("cannot write: ") + std::strerror(errno));
    stream_ = &file_;
    return;
  }
  std::vector<char> name(path.begin(), path.end());
  const char suffix[] = ".tmp.XXXXXX";
  name.insert(name.end(), suffix, suffix + sizeof suffix);
  int fd = mkstemp(name.data());
  if (fd < 0) throw core::IoError(path, std::string("cannot create: ") + std::strerror(errno));
  // mkstemp creates the file 0600; an output gets the permissions a plain create would give.
  mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  close(fd);
  temp_path_ = name.data();
  file_.open(temp_path_, std::ios::binary | std::ios::trunc);
  if (!file_) {
    std::remove(temp_path_.c_str());
    throw core::IoError(path, "cannot write");
  }
  stream_ = &file_;
}

OutputFile::~OutputFile() {
  if (!committed_ && !temp_path_.empty()) {
    file_.close();
    std::remove(temp_path_.c_str());
  }
}

void OutputFile::Commit() {
  if (committed_) return;
  stream_->flush();
  if (!*stream_) throw core::IoError(path_, "write failed");
  if (!temp_path_.empty()) {
    file_.close();
    if (!file_ || std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
      throw core::IoError(path_, std::string("cannot write: ") + std::strerror(errno));
    }
  }
  committed_ = true;
}

std::string DirName(const std::string& path) {
  size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string JoinPath(const std::string& base_dir, const std::string& path) {
  if (path.empty() || path[0] == '/' || base_dir.empty() || base_dir == ".") return path;
  return base_dir + "/" + path;
}

std::string ReadAll(const std::string& path) {
  InputFile in(path);
  std::ostringstream text;
  text << in.stream().rdbuf();
  if (in.stream().bad()) throw core::IoError(in.name(), "read failed");
  return text.str();
}

}  // namespace autonav::io
