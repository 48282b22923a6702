// SPDX-License-Identifier: MIT
// External solver back-end: fork/exec of any command, with the formula file on stdin and as an
// argument, stdout and stderr captured in unlinked temporary files, and a time limit enforced
// on the process (its group, when it has one).
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "autonav/core/cleanup.h"
#include "autonav/core/error.h"
#include "autonav/smt/solver.h"

namespace autonav::smt {
namespace {

std::string TempDir() {
  const char* dir = std::getenv("TMPDIR");
  return dir && *dir ? dir : "/tmp";
}

// Blocks SIGINT, SIGTERM and SIGHUP while alive: a file is created and registered for removal
// with no moment in between at which the signal handler would not know it.
class HoldSignals {
 public:
  HoldSignals() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, s);
    sigprocmask(SIG_BLOCK, &set, &previous_);
  }
  ~HoldSignals() { sigprocmask(SIG_SETMASK, &previous_, nullptr); }
  HoldSignals(const HoldSignals&) = delete;
  HoldSignals& operator=(const HoldSignals&) = delete;

 private:
  sigset_t previous_;
};

// A temporary file that is already unlinked: it disappears with the descriptor.
class ScratchFile {
 public:
  ScratchFile() {
    const std::string dir = TempDir();
    // A file without a name where the file system allows it, so that nothing is ever left.
    fd_ = open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
    if (fd_ >= 0) return;
    std::string name = dir + "/autonav-solve.XXXXXX";
    fd_ = mkostemp(name.data(), O_CLOEXEC);
    if (fd_ < 0) throw core::IoError(name, std::string("cannot create: ") + std::strerror(errno));
    unlink(name.c_str());
  }
  ~ScratchFile() { close(fd_); }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  int fd() const { return fd_; }
  std::string ReadAll() const {
    std::string text;
    char buf[65536];
    ssize_t n;
    off_t offset = 0;
    while ((n = pread(fd_, buf, sizeof buf, offset)) > 0) {
      text.append(buf, static_cast<size_t>(n));
      offset += n;
    }
    return text;
  }

 private:
  int fd_ = -1;
};

// In the child: wires stdin/stdout/stderr and execs; on failure reports errno on `report`.
// Only async-signal-safe calls here: everything else was prepared before fork().
[[noreturn]] void ExecChild(char* const* argv, int in_fd, int out_fd, int err_fd, int report,
                            pid_t parent, bool own_group) {
  if (own_group) setpgid(0, 0);
  core::ForgetInheritedCleanup();
  core::DieWithParent(parent);
  if (dup2(in_fd, 0) >= 0 && dup2(out_fd, 1) >= 0 && dup2(err_fd, 2) >= 0) execvp(argv[0], argv);
  int e = errno;
  (void)!write(report, &e, sizeof e);
  _exit(127);
}

// Waits for `pid` to end (without reaping it) until `deadline`; false then.
bool WaitUntil(pid_t pid, Clock::time_point deadline) {
  for (;;) {
    siginfo_t info{};
    if (waitid(P_PID, pid, &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid) {
      return true;
    }
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

class ExternalSolver : public Solver {
 public:
  ExternalSolver(std::string command, bool own_group)
      : command_(std::move(command)), words_(SplitCommand(command_)), own_group_(own_group) {}

  std::string name() const override { return command_; }

  SolverRun Run(const std::string& path, const std::string& text, double timeout) override {
    FormulaFile formula(path, text);
    const std::string& file = formula.path();
    std::vector<std::string> words = words_;
    bool placed = false, reads_stdin = false;
    for (auto& w : words) {
      if (w == "{}") {
        w = file;
        placed = true;
      }
      reads_stdin = reads_stdin || w == "-in";
    }
    if (!placed && !reads_stdin) words.push_back(file);
    return Execute(words, file, timeout);
  }

 private:
  SolverRun Execute(const std::vector<std::string>& words, const std::string& file, double timeout);

  std::string command_;
  std::vector<std::string> words_;
  bool own_group_;
};

SolverRun ExternalSolver::Execute(const std::vector<std::string>& words, const std::string& file,
                                  double timeout) {
  SolverRun run;
  ScratchFile out, err;
  int in_fd = open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (in_fd < 0) throw core::IoError(file, std::string("cannot open: ") + std::strerror(errno));
  std::vector<char*> argv;
  for (const auto& w : words) argv.push_back(const_cast<char*>(w.c_str()));
  argv.push_back(nullptr);
  int report[2];
  if (pipe2(report, O_CLOEXEC) != 0) throw core::IoError("pipe", std::strerror(errno));
  const pid_t parent = getpid();
  const auto start = Clock::now();
  pid_t pid = fork();
  if (pid < 0) throw core::IoError("fork", std::strerror(errno));
  if (pid == 0) ExecChild(argv.data(), in_fd, out.fd(), err.fd(), report[1], parent, own_group_);
  if (own_group_) setpgid(pid, pid);  // also here, so the group exists before any kill below
  const int slot = core::RegisterChild(pid, own_group_);
  const pid_t target = own_group_ ? -pid : pid;
  close(in_fd);
  close(report[1]);
  int child_errno = 0;
  bool exec_failed = read(report[0], &child_errno, sizeof child_errno) == sizeof child_errno;
  close(report[0]);

  if (!WaitUntil(pid, Deadline(start, timeout))) {
    // A short grace after SIGTERM, so that the limit holds to a tenth of a second.
    run.end = SolverRun::End::kTimedOut;
    kill(target, SIGTERM);
    if (!WaitUntil(pid, Clock::now() + std::chrono::milliseconds(100))) kill(target, SIGKILL);
  }
  if (own_group_) kill(target, SIGKILL);  // whatever the solver left running in its group
  core::ReleaseChild(slot);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  run.output = out.ReadAll();
  run.diagnostics = err.ReadAll();
  if (exec_failed) {
    run.end = child_errno == ENOENT ? SolverRun::End::kNotFound : SolverRun::End::kCannotRun;
    run.diagnostics = std::strerror(child_errno);
  } else if (run.end != SolverRun::End::kTimedOut) {
    if (WIFSIGNALED(status)) {
      run.end = SolverRun::End::kSignaled;
      run.signal = WTERMSIG(status);
    } else {
      run.exit_status = WEXITSTATUS(status);
    }
  }
  return run;
}

}  // namespace

std::vector<std::string> SplitCommand(const std::string& command) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  char quote = 0;
  for (char c : command) {
    if (quote) {
      if (c == quote) {
        quote = 0;
      } else {
        word += c;
      }
    } else if (c == '\'' || c == '"') {
      quote = c;
      in_word = true;
    } else if (c == ' ' || c == '\t') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else {
      word += c;
      in_word = true;
    }
  }
  if (quote) throw core::UsageError("--solver: unterminated quote in '" + command + "'");
  if (in_word) words.push_back(word);
  if (words.empty()) throw core::UsageError("--solver: empty command");
  return words;
}

std::unique_ptr<Solver> MakeExternalSolver(const std::string& command, bool own_group) {
  return std::make_unique<ExternalSolver>(command, own_group);
}

FormulaFile::FormulaFile(const std::string& path, const std::string& text) : path_(path) {
  if (path != "-") return;
  path_ = TempDir() + "/autonav-formula.XXXXXX.smt2";
  int fd = -1;
  {
    HoldSignals hold;
    fd = mkstemps(path_.data(), 5);
    if (fd >= 0) slot_ = core::RegisterTemp(path_);
  }
  if (fd < 0) throw core::IoError(path_, std::string("cannot create: ") + std::strerror(errno));
  size_t done = 0;
  std::string failure;
  while (done < text.size() && failure.empty()) {
    ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n > 0) done += static_cast<size_t>(n);
    if (n < 0 && errno != EINTR) failure = std::strerror(errno);
    if (n == 0) failure = "nothing written";
  }
  if (close(fd) != 0 && failure.empty()) failure = std::strerror(errno);
  if (!failure.empty()) {
    unlink(path_.c_str());
    core::ReleaseTemp(slot_);
    throw core::IoError(path_, "cannot write: " + failure);
  }
  copy_ = true;
}

FormulaFile::~FormulaFile() {
  if (!copy_) return;
  unlink(path_.c_str());
  core::ReleaseTemp(slot_);
}

}  // namespace autonav::smt
