// SPDX-License-Identifier: MIT
// External solver back-end: fork/exec of any command, with the formula file on stdin and as an
// argument, stdout and stderr captured in unlinked temporary files, and a time limit enforced
// on the whole process group.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "autonav/core/error.h"
#include "autonav/smt/solver.h"

namespace autonav::smt {
namespace {

using Clock = std::chrono::steady_clock;

// A temporary file that is already unlinked: it disappears with the descriptor.
class ScratchFile {
 public:
  ScratchFile() {
    const char* dir = std::getenv("TMPDIR");
    std::string name = std::string(dir && *dir ? dir : "/tmp") + "/autonav-solve.XXXXXX";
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

// A named copy of a formula read from stdin, for solvers that want a path.
class FormulaCopy {
 public:
  explicit FormulaCopy(const std::string& text) {
    const char* dir = std::getenv("TMPDIR");
    path_ = std::string(dir && *dir ? dir : "/tmp") + "/autonav-formula.XXXXXX.smt2";
    int fd = mkstemps(path_.data(), 5);
    if (fd < 0) throw core::IoError(path_, std::string("cannot create: ") + std::strerror(errno));
    bool ok = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
    close(fd);
    if (!ok) throw core::IoError(path_, "cannot write");
  }
  ~FormulaCopy() { unlink(path_.c_str()); }
  FormulaCopy(const FormulaCopy&) = delete;
  FormulaCopy& operator=(const FormulaCopy&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// In the child: wires stdin/stdout/stderr and execs; on failure reports errno on `report`.
// Only async-signal-safe calls here: everything else was prepared before fork().
[[noreturn]] void ExecChild(char* const* argv, int in_fd, int out_fd, int err_fd, int report) {
  setpgid(0, 0);
  if (dup2(in_fd, 0) >= 0 && dup2(out_fd, 1) >= 0 && dup2(err_fd, 2) >= 0) execvp(argv[0], argv);
  int e = errno;
  (void)!write(report, &e, sizeof e);
  _exit(127);
}

// The solver runs in its own process group, so a Ctrl-C on the terminal does not reach it.
// While a solver runs, SIGINT, SIGTERM and SIGHUP are caught: the wait stops, the solver's
// group is killed, and the signal is raised again with the previous handling restored.
volatile std::sig_atomic_t g_caught_signal = 0;

void CatchSignal(int signal) { g_caught_signal = signal; }

class ForwardSignals {
 public:
  ForwardSignals() {
    g_caught_signal = 0;
    struct sigaction action {};
    action.sa_handler = CatchSignal;
    sigemptyset(&action.sa_mask);
    for (size_t i = 0; i < kCount; ++i) {
      sigaction(kSignals[i], nullptr, &previous_[i]);
      // An ignored signal (a background job's SIGINT) stays ignored.
      if (previous_[i].sa_handler != SIG_IGN) sigaction(kSignals[i], &action, nullptr);
    }
  }
  ~ForwardSignals() {
    for (size_t i = 0; i < kCount; ++i) sigaction(kSignals[i], &previous_[i], nullptr);
    if (g_caught_signal) raise(g_caught_signal);
  }
  ForwardSignals(const ForwardSignals&) = delete;
  ForwardSignals& operator=(const ForwardSignals&) = delete;

 private:
  static constexpr size_t kCount = 3;
  static constexpr int kSignals[kCount] = {SIGINT, SIGTERM, SIGHUP};
  struct sigaction previous_[kCount];
};

// Waits for `pid` to end (without reaping it) until `deadline` or a caught signal; false then.
bool WaitUntil(pid_t pid, Clock::time_point deadline) {
  for (;;) {
    siginfo_t info{};
    if (waitid(P_PID, pid, &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid) {
      return true;
    }
    if (Clock::now() >= deadline || g_caught_signal) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

class ExternalSolver : public Solver {
 public:
  explicit ExternalSolver(std::string command)
      : command_(std::move(command)), words_(SplitCommand(command_)) {}

  std::string name() const override { return command_; }

  SolverRun Run(const std::string& path, const std::string& text, double timeout) override {
    std::unique_ptr<FormulaCopy> copy;
    if (path == "-") copy = std::make_unique<FormulaCopy>(text);
    const std::string& file = copy ? copy->path() : path;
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
  ForwardSignals forward_signals;
  auto start = Clock::now();
  pid_t pid = fork();
  if (pid < 0) throw core::IoError("fork", std::strerror(errno));
  if (pid == 0) ExecChild(argv.data(), in_fd, out.fd(), err.fd(), report[1]);
  setpgid(pid, pid);  // also here, so the group exists before any kill below
  close(in_fd);
  close(report[1]);
  int child_errno = 0;
  bool exec_failed = read(report[0], &child_errno, sizeof child_errno) == sizeof child_errno;
  close(report[0]);

  auto deadline = timeout > 0 ? start + std::chrono::duration_cast<Clock::duration>(
                                            std::chrono::duration<double>(timeout))
                              : Clock::time_point::max();
  if (!WaitUntil(pid, deadline)) {
    run.end = SolverRun::End::kTimedOut;
    kill(-pid, SIGTERM);
    if (!WaitUntil(pid, Clock::now() + std::chrono::seconds(1))) kill(-pid, SIGKILL);
  }
  kill(-pid, SIGKILL);  // whatever the solver left running in its group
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

std::unique_ptr<Solver> MakeExternalSolver(const std::string& command) {
  return std::make_unique<ExternalSolver>(command);
}

}  // namespace autonav::smt
