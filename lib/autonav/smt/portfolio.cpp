// SPDX-License-Identifier: MIT
// Worker (a forked child serving requests over a socket pair) and the solver portfolio: one
// worker per solver, first answer wins.
#include "autonav/smt/portfolio.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>

#include "autonav/core/cleanup.h"
#include "autonav/core/error.h"
#include "autonav/io/files.h"

namespace autonav::smt {
namespace {

// Milliseconds for poll() until `deadline`, at most a second (so "never" cannot overflow).
int PollMs(Clock::time_point deadline) {
  const Clock::time_point now = Clock::now();
  if (now >= deadline) return 0;
  auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count() + 1;
  return static_cast<int>(std::min<long long>(left, 1000));
}

// "<length>\n" and the bytes: one request or reply.
std::string Frame(const std::string& body) { return std::to_string(body.size()) + "\n" + body; }

// Reads whole frames from the front of `buffer`: the body, or nullopt until one is complete.
std::optional<std::string> TakeFrame(std::string* buffer) {
  size_t nl = buffer->find('\n');
  if (nl == std::string::npos) return std::nullopt;
  char* end = nullptr;
  unsigned long long n = std::strtoull(buffer->c_str(), &end, 10);
  if (end != buffer->c_str() + nl || buffer->size() - nl - 1 < n) return std::nullopt;
  std::string body = buffer->substr(nl + 1, n);
  buffer->erase(0, nl + 1 + n);
  return body;
}

bool WriteAll(int fd, const std::string& data) {
  size_t done = 0;
  while (done < data.size()) {
    ssize_t n = send(fd, data.data() + done, data.size() - done, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<size_t>(n);
  }
  return true;
}

// The child's life: a reply for every request until the parent goes.
[[noreturn]] void Serve(int fd, const Worker::Handler& handler) {
  std::string buffer;
  char chunk[65536];
  for (;;) {
    std::optional<std::string> request = TakeFrame(&buffer);
    if (!request) {
      ssize_t n = recv(fd, chunk, sizeof chunk, 0);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) _exit(0);
      buffer.append(chunk, static_cast<size_t>(n));
      continue;
    }
    std::string reply;
    try {
      reply = handler(*request);
    } catch (...) {
      _exit(Worker::kFailedStatus);
    }
    if (!WriteAll(fd, Frame(reply))) _exit(0);
  }
}

}  // namespace

Worker::Worker(Handler handler, bool group) : group_(group) {
  int ends[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0) {
    throw core::IoError("socketpair", std::strerror(errno));
  }
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    close(ends[0]);
    close(ends[1]);
    throw core::IoError("fork", std::strerror(errno));
  }
  if (pid == 0) {
    close(ends[0]);
    if (group) setpgid(0, 0);
    core::ForgetInheritedCleanup();
    // SIGTERM: the worker's handler then kills the external solver it may be running.
    core::DieWithParent(parent, SIGTERM);
    Serve(ends[1], handler);
  }
  close(ends[1]);
  if (group) setpgid(pid, pid);  // also here, so the group exists before any kill
  pid_ = pid;
  fd_ = ends[0];
  slot_ = core::RegisterChild(pid, group);
  fcntl(fd_, F_SETFL, fcntl(fd_, F_GETFL) | O_NONBLOCK);
}

Worker::~Worker() { Kill(); }

bool Worker::Post(const std::string& request, Clock::time_point deadline) {
  replied_ = false;
  buffer_.clear();
  if (pid_ <= 0 || ended_) return false;
  const std::string frame = Frame(request);
  size_t done = 0;
  while (done < frame.size()) {
    ssize_t n = send(fd_, frame.data() + done, frame.size() - done, MSG_NOSIGNAL);
    if (n > 0) {
      done += static_cast<size_t>(n);
    } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      if (Clock::now() >= deadline) return false;
      pollfd p{fd_, POLLOUT, 0};
      poll(&p, 1, PollMs(deadline));
    } else if (n == 0 || errno != EINTR) {
      return false;  // the child is gone
    }
  }
  return true;
}

bool Worker::ReadAvailable() {
  if (replied_ || ended_) return true;
  char chunk[65536];
  for (;;) {
    ssize_t n = recv(fd_, chunk, sizeof chunk, MSG_DONTWAIT);
    if (n > 0) {
      buffer_.append(chunk, static_cast<size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK)) ended_ = true;
    break;
  }
  if (std::optional<std::string> reply = TakeFrame(&buffer_)) {
    reply_ = std::move(*reply);
    replied_ = true;
  }
  return replied_ || ended_;
}

Worker::Outcome Worker::Call(const std::string& request, Clock::time_point deadline,
                             std::string* reply) {
  if (Post(request, deadline)) {
    while (!ReadAvailable()) {
      if (Clock::now() >= deadline) break;
      pollfd p{fd_, POLLIN, 0};
      poll(&p, 1, PollMs(deadline));
    }
  }
  if (replied_) {
    *reply = std::move(reply_);
    return Outcome::kReplied;
  }
  const bool late = !ended_ && Clock::now() >= deadline;
  Kill();
  return late ? Outcome::kTimedOut : Outcome::kEnded;
}

void Worker::Kill() {
  if (pid_ > 0) {
    kill(group_ ? -pid_ : pid_, SIGKILL);
    core::ReleaseChild(slot_);  // before the pid can be reused
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    wait_status_ = status;
    pid_ = -1;
  }
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  ended_ = true;
}

namespace {

// A SolveResult through a worker's reply: "status seconds\n" then three length-prefixed strings.
std::string Serialize(const SolveResult& r) {
  std::string s =
      std::to_string(static_cast<int>(r.status)) + " " + std::to_string(r.seconds) + "\n";
  for (const std::string* part : {&r.solver, &r.message, &r.response}) s += Frame(*part);
  return s;
}

bool Deserialize(std::string s, SolveResult* r) {
  int status = 0;
  if (sscanf(s.c_str(), "%d %lf", &status, &r->seconds) != 2) return false;
  if (status < 0 || status > static_cast<int>(SolveStatus::kNotFound)) return false;
  r->status = static_cast<SolveStatus>(status);
  size_t nl = s.find('\n');
  if (nl == std::string::npos) return false;
  s.erase(0, nl + 1);
  for (std::string* part : {&r->solver, &r->message, &r->response}) {
    std::optional<std::string> body = TakeFrame(&s);
    if (!body) return false;
    *part = std::move(*body);
  }
  return true;
}

// A member's work, in its worker: an external solver stays in the worker's process group, which
// the parent kills as a whole.
SolveResult Member(const std::string& solver, double timeout, const std::string& path,
                   const std::string& text) {
  try {
    SolveOptions options;
    options.solver = solver;
    options.timeout = timeout;
    options.own_group = false;
    return Solve(options, path, text);
  } catch (const std::exception& e) {
    SolveResult r;
    r.status = SolveStatus::kCrash;
    r.solver = solver;
    r.message = "solver '" + solver + "': " + e.what();
    return r;
  }
}

struct Runner {
  std::string solver;
  std::unique_ptr<Worker> worker;
  bool done = false;
  SolveResult result;
};

bool Answered(const SolveResult& r) {
  return r.status == SolveStatus::kSat || r.status == SolveStatus::kUnsat;
}

// Reads what `r`'s worker sent; true when it is finished.
bool Collect(Runner* r) {
  if (!r->worker->ReadAvailable()) return false;
  r->done = true;
  if (r->worker->replied() && Deserialize(r->worker->reply(), &r->result)) return true;
  r->worker->Kill();
  const int status = r->worker->wait_status();
  r->result = SolveResult();
  r->result.status = SolveStatus::kCrash;
  r->result.solver = r->solver;
  r->result.message =
      "solver '" + r->solver + "' died without an answer" +
      (WIFSIGNALED(status) ? " (signal " + std::to_string(WTERMSIG(status)) + ")" : "");
  return true;
}

}  // namespace

std::vector<std::string> ParsePortfolio(const std::string& list) {
  std::vector<std::string> solvers;
  size_t from = 0;
  for (;;) {
    size_t comma = list.find(',', from);
    std::string name = list.substr(from, comma == std::string::npos ? comma : comma - from);
    if (name.find_first_not_of(" \t") == std::string::npos) {
      throw core::UsageError("--portfolio: expected solvers separated by commas, got '" + list +
                             "'");
    }
    solvers.push_back(name);
    if (comma == std::string::npos) return solvers;
    from = comma + 1;
  }
}

SolveResult SolvePortfolio(const std::vector<std::string>& solvers, double timeout,
                           const std::string& path, const std::string& text) {
  if (solvers.empty()) throw core::UsageError("--portfolio: no solvers");
  bool external = false;
  for (const std::string& s : solvers) {  // a bad member fails before anything runs
    if (s == "z3") {
      CheckBuiltinFormula(text, io::InputName(path));
    } else {
      SplitCommand(s);
      external = true;
    }
  }
  // One copy of a formula from stdin for all members, made here, where a signal removes it.
  std::optional<FormulaFile> file;
  if (external) file.emplace(path, text);
  const std::string& member_path = file ? file->path() : path;
  const Clock::time_point start = Clock::now();
  // Members stop at the limit themselves; this one, a second later, only guards against a stuck
  // member.
  const Clock::time_point deadline = Deadline(start, timeout > 0 ? timeout + 1 : 0);
  std::vector<Runner> runners(solvers.size());
  for (size_t i = 0; i < solvers.size(); ++i) {
    runners[i].solver = solvers[i];
    const std::string& solver = solvers[i];
    runners[i].worker = std::make_unique<Worker>(
        [&](const std::string&) { return Serialize(Member(solver, timeout, member_path, text)); },
        true);
    runners[i].worker->Post("", deadline);  // a member needs no request: "go"
  }
  Runner* winner = nullptr;
  size_t open = runners.size();
  while (!winner && open > 0 && Clock::now() < deadline) {
    std::vector<pollfd> fds;
    std::vector<Runner*> polled;
    for (Runner& r : runners) {
      if (r.done) continue;
      fds.push_back({r.worker->fd(), POLLIN, 0});
      polled.push_back(&r);
    }
    if (poll(fds.data(), fds.size(), PollMs(deadline)) < 0 && errno != EINTR) break;
    for (size_t i = 0; i < fds.size(); ++i) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR)) || !Collect(polled[i])) continue;
      --open;
      if (Answered(polled[i]->result) && !winner) winner = polled[i];
    }
  }
  for (Runner& r : runners) {
    r.worker->Kill();
    if (r.done) continue;
    r.result.status = SolveStatus::kTimeout;
    r.result.solver = r.solver;
    r.result.message = winner ? "solver '" + r.solver + "' stopped: another answered first"
                              : "solver '" + r.solver + "' timed out";
  }
  double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (winner) {
    SolveResult r = winner->result;
    r.seconds = seconds;
    return r;
  }
  SolveResult failure;
  bool found = false;
  std::string messages;
  for (const Runner& r : runners) {
    messages += (messages.empty() ? "" : "; ") + r.result.message;
    if (!found && r.result.status != SolveStatus::kNotFound) {
      failure = r.result;
      found = true;
    }
  }
  if (!found) failure = runners.front().result;
  failure.message = "no solver of the portfolio answered: " + messages;
  failure.seconds = seconds;
  return failure;
}

}  // namespace autonav::smt
