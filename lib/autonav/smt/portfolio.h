// SPDX-License-Identifier: MIT
#pragma once

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

#include "autonav/smt/solver.h"

// The solver layer's child processes: Worker (library code in a forked child that its parent can
// kill at any moment) and the portfolio built on it.
namespace autonav::smt {

// A forked child process that serves requests for its parent with library code: the built-in
// z3, and each member of a portfolio. Killing it (SIGKILL) stops it whatever it is doing, so a
// time limit holds while z3 parses, and a crash or a runaway allocation ends the child, not the
// tool. While it lives, the child is registered with core::RegisterChild (the signal handler
// kills it); it dies with its parent (core::DieWithParent) and drops the parent's cleanup
// registrations (core::ForgetInheritedCleanup). Requests and replies are "<length>\n<bytes>"
// frames on a socket pair.
class Worker {
 public:
  // Runs in the child, once per request; what it returns is the reply. An exception ends the
  // child with exit status kFailedStatus.
  using Handler = std::function<std::string(const std::string& request)>;
  static constexpr int kFailedStatus = 70;

  // Forks the child. With `group` the child leads a process group of its own, everything it
  // starts stays in it, and Kill() kills the whole group (a portfolio member and its solver);
  // without, the child stays in this process's group (the built-in z3, which starts nothing).
  Worker(Handler handler, bool group);
  ~Worker();
  Worker(const Worker&) = delete;
  Worker& operator=(const Worker&) = delete;

  enum class Outcome { kReplied, kTimedOut, kEnded };
  // Sends `request` and waits for the reply until `deadline`. kTimedOut: the deadline came first
  // and the child was killed; kEnded: the child ended without a reply (see wait_status()).
  Outcome Call(const std::string& request, Clock::time_point deadline, std::string* reply);

  // For waiting on several workers at once: Post() a request, poll fd() for input, then
  // ReadAvailable() until it returns true (a whole reply is in, or the child ended: replied()
  // says which). Post returns false when the deadline passed or the child is gone.
  bool Post(const std::string& request, Clock::time_point deadline);
  int fd() const { return fd_; }
  bool ReadAvailable();
  bool replied() const { return replied_; }
  const std::string& reply() const { return reply_; }

  // Kills the child (its group) with SIGKILL unless it has ended, and reaps it. Idempotent.
  void Kill();
  // The child's wait status, once Kill() has reaped it.
  int wait_status() const { return wait_status_; }

 private:
  pid_t pid_ = -1;
  bool group_ = false;
  int fd_ = -1;
  int slot_ = -1;
  std::string buffer_;
  std::string reply_;
  bool replied_ = false;
  bool ended_ = false;
  int wait_status_ = 0;
};

// an-solve --portfolio: runs the formula on every solver of `solvers` (names as --solver takes
// them: "z3" is the built-in, anything else a command) at the same time, each in a Worker of its
// own (a process group: an external solver and what it starts stay in it), each under `timeout`
// seconds (<= 0 or infinite: none). The first sat or unsat answer wins; the other workers' groups
// are killed (SIGKILL) and reaped before this returns. The result is the winner's, with `solver`
// naming it. When no solver answers sat or unsat, the result is the first failure in list order
// that is not kNotFound (kNotFound when every solver is missing), its message listing every
// solver's. Throws core::UsageError for an empty list or a bad command line (SplitCommand), and
// core::InputError for a formula the built-in z3 refuses when "z3" is in the list.
SolveResult SolvePortfolio(const std::vector<std::string>& solvers, double timeout,
                           const std::string& path, const std::string& text);

// "z3,cvc5" -> {"z3", "cvc5"}; empty entries are a core::UsageError.
std::vector<std::string> ParsePortfolio(const std::string& list);

}  // namespace autonav::smt
