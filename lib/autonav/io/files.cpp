// SPDX-License-Identifier: MIT
#include "autonav/io/files.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <sstream>
#include <vector>

#include "autonav/core/cleanup.h"
#include "autonav/core/error.h"

namespace autonav::io {
namespace {

// The open batch's finished temporaries: (temporary, final path, cleanup slot).
struct Pending {
  std::string temp, path;
  int slot;
};
std::mutex g_batch_mutex;
bool g_batch_open = false;
std::vector<Pending> g_pending;

// The temporary's name beside `path`: the final name cut so that name + suffix fits NAME_MAX
// (a legal 254-character output name must not fail for the 11 characters added).
std::string TempTemplate(const std::string& path) {
  const char suffix[] = ".tmp.XXXXXX";
  const size_t slash = path.rfind('/');
  const size_t base = slash == std::string::npos ? 0 : slash + 1;
  const size_t room = NAME_MAX - (sizeof suffix - 1);
  std::string name = path.substr(0, base + std::min(path.size() - base, room));
  // Not inside a UTF-8 sequence: a cut one would make a name that is not valid text.
  while (name.size() > base && (static_cast<unsigned char>(name.back()) & 0xc0) == 0x80)
    name.pop_back();
  if (name.size() > base && static_cast<unsigned char>(name.back()) >= 0xc0) name.pop_back();
  return name + suffix;
}

}  // namespace

InputFile::InputFile(const std::string& path) : name_(InputName(path)) {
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
  const std::string pattern = TempTemplate(path);
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  int fd = mkstemp(name.data());
  if (fd < 0) throw core::IoError(path, std::string("cannot create: ") + std::strerror(errno));
  // mkstemp creates the file 0600; an output gets the permissions a plain create would give.
  mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  close(fd);
  temp_path_ = name.data();
  temp_slot_ = core::RegisterTemp(temp_path_);
  file_.open(temp_path_, std::ios::binary | std::ios::trunc);
  if (!file_) {
    std::remove(temp_path_.c_str());
    core::ReleaseTemp(temp_slot_);
    throw core::IoError(path, "cannot write");
  }
  stream_ = &file_;
}

OutputFile::~OutputFile() {
  if (!committed_ && !temp_path_.empty()) {
    file_.close();
    std::remove(temp_path_.c_str());
    core::ReleaseTemp(temp_slot_);
  }
}

void OutputFile::Finish() {
  stream_->flush();
  if (!*stream_) throw core::IoError(path_, "write failed");
  if (!temp_path_.empty()) {
    file_.close();
    if (!file_) throw core::IoError(path_, std::string("cannot write: ") + std::strerror(errno));
  }
}

void OutputFile::CommitNow() {
  if (committed_) return;
  Finish();
  if (!temp_path_.empty()) {
    if (std::rename(temp_path_.c_str(), path_.c_str()) != 0)
      throw core::IoError(path_, std::string("cannot write: ") + std::strerror(errno));
    core::ReleaseTemp(temp_slot_);
  }
  committed_ = true;
}

void OutputFile::Commit() {
  if (committed_) return;
  {
    std::lock_guard<std::mutex> lock(g_batch_mutex);
    if (g_batch_open && !temp_path_.empty()) {
      Finish();
      // Written twice in one run: the later version wins, as it would without a batch.
      for (Pending& p : g_pending) {
        if (p.path != path_) continue;
        std::remove(p.temp.c_str());
        core::ReleaseTemp(p.slot);
        p = {temp_path_, path_, temp_slot_};
        committed_ = true;
        return;
      }
      g_pending.push_back({temp_path_, path_, temp_slot_});
      committed_ = true;
      return;
    }
  }
  CommitNow();
}

OutputBatch::OutputBatch() {
  std::lock_guard<std::mutex> lock(g_batch_mutex);
  g_batch_open = true;
}

OutputBatch::~OutputBatch() {
  std::lock_guard<std::mutex> lock(g_batch_mutex);
  for (const Pending& p : g_pending) {
    std::remove(p.temp.c_str());
    core::ReleaseTemp(p.slot);
  }
  g_pending.clear();
  g_batch_open = false;
}

void OutputBatch::Commit() {
  std::lock_guard<std::mutex> lock(g_batch_mutex);
  // Every temporary is written and closed: a rename within its own folder is all that is left.
  while (!g_pending.empty()) {
    const Pending p = g_pending.front();
    g_pending.erase(g_pending.begin());
    const bool ok = std::rename(p.temp.c_str(), p.path.c_str()) == 0;
    const int error = errno;
    core::ReleaseTemp(p.slot);
    if (!ok) {
      std::remove(p.temp.c_str());
      throw core::IoError(p.path, std::string("cannot write: ") + std::strerror(error));
    }
  }
  g_batch_open = false;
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

namespace {

// A path's identity: device and inode when it exists, and its resolved text (the folder resolved,
// the name as given) either way.
struct Identity {
  bool exists = false;
  dev_t dev = 0;
  ino_t ino = 0;
  std::string resolved;
};

Identity IdentityOf(const std::string& path) {
  Identity id;
  struct stat st;
  if (stat(path.c_str(), &st) == 0) {
    id.exists = true;
    id.dev = st.st_dev;
    id.ino = st.st_ino;
  }
  const size_t slash = path.rfind('/');
  const std::string dir = DirName(path);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  char* real = realpath(dir.c_str(), nullptr);
  id.resolved = (real != nullptr ? std::string(real) : dir) + "/" + name;
  std::free(real);
  return id;
}

bool Same(const Identity& a, const Identity& b) {
  if (a.exists && b.exists) return a.dev == b.dev && a.ino == b.ino;
  return a.resolved == b.resolved;
}

bool Skipped(const std::string& path) {
  if (path.empty() || path == "-") return true;
  struct stat st;
  return stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

}  // namespace

void CheckDistinctPaths(const std::vector<NamedPath>& inputs,
                        const std::vector<NamedPath>& outputs) {
  std::vector<std::pair<const NamedPath*, Identity>> seen;
  for (const NamedPath& out : outputs) {
    if (Skipped(out.path)) continue;
    const Identity id = IdentityOf(out.path);
    for (const auto& [other, other_id] : seen)
      if (Same(id, other_id))
        throw core::UsageError(out.path + ": given as both " + other->role + " and " + out.role +
                               "; each output needs a file of its own");
    for (const NamedPath& in : inputs) {
      if (in.path.empty() || in.path == "-") continue;
      if (Same(id, IdentityOf(in.path)))
        throw core::UsageError(out.path + ": " + out.role + " would overwrite the input " +
                               in.role);
    }
    seen.push_back({&out, id});
  }
}

std::string ReadAll(const std::string& path, size_t max_bytes, const std::string& limit_option) {
  InputFile in(path);
  std::string text;
  char buffer[65536];
  while (in.stream()) {
    in.stream().read(buffer, sizeof buffer);
    text.append(buffer, static_cast<size_t>(in.stream().gcount()));
    if (text.size() > max_bytes) {
      const std::string limit = max_bytes >= (size_t{1} << 20)
                                    ? std::to_string(max_bytes >> 20) + " MiB"
                                    : std::to_string(max_bytes) + " bytes";
      throw core::IoError(in.name(), "larger than " + limit + ", the limit for this input" +
                                         (limit_option.empty() ? "" : " (" + limit_option + ")"));
    }
  }
  if (in.stream().bad()) throw core::IoError(in.name(), "read failed");
  return text;
}

bool ReadLine(std::istream& in, std::string* line, const std::string& file, long line_number) {
  line->clear();
  std::streambuf* buffer = in.rdbuf();
  if (!in.good() || buffer == nullptr) {
    in.setstate(std::ios::failbit);
    return false;
  }
  for (;;) {
    const int c = buffer->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in.setstate(line->empty() ? std::ios::eofbit | std::ios::failbit : std::ios::eofbit);
      return !line->empty();
    }
    if (c == '\n') return true;
    if (line->size() >= kMaxLineBytes)
      throw core::InputError(file, static_cast<int>(std::min<long>(line_number, INT_MAX)),
                             "line longer than " + std::to_string(kMaxLineBytes >> 20) +
                                 " MiB, the limit for one line");
    line->push_back(static_cast<char>(c));
  }
}

}  // namespace autonav::io
