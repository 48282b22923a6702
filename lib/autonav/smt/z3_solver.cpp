// SPDX-License-Identifier: MIT
// The built-in z3 back-end: the formula text goes through z3's SMT-LIB front end
// (Z3_eval_smtlib2_string) in a forked child (smt::Worker), so the output is what the z3
// executable prints, and the parent stops it at the time limit by killing it.
//
// One difference has to be undone for that. Through the API, z3 4.8.12 creates the solver
// before it reads `(set-logic ...)` and never recreates it, so the logic is ignored: a QF_LRA
// formula of difference constraints gets z3's difference-logic set-up instead of the QF_LRA
// tactic, and a different (equally valid) model. Measured on 39 an-encode formulas: 23 models
// differed from `z3 file.smt2`. Setting the global parameter tactic.default_tactic to the
// tactic the executable picks for that logic, with the logic passed on to the SMT core,
// makes all 39 byte-identical (tests/unit/smt_solve_test.cpp checks it).
//
// A formula with `(minimize ...)` (an-encode --objective length) is another matter: the API's
// SMT-LIB front end has no optimisation commands (it prints "unsupported"). Such a text goes to
// z3's optimiser instead (Z3_optimize_from_string on everything before `(check-sat)`), and the
// answer is printed as the executable prints it: sat, unsat or unknown, then the get-value list.
#include <fcntl.h>
#include <linux/audit.h>
#include <linux/filter.h>
#include <linux/seccomp.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>
#include <z3.h>

#include <cerrno>
#include <cstddef>
#include <cstring>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "autonav/io/files.h"
#include "autonav/smt/objective.h"
#include "autonav/smt/portfolio.h"
#include "autonav/smt/solver.h"

namespace autonav::smt {
namespace {

// Owns one Z3 context.
class Z3Context {
 public:
  Z3Context() {
    Z3_config config = Z3_mk_config();
    context_ = Z3_mk_context(config);
    Z3_del_config(config);
    // Errors are reported in the output text, as the executable prints them; without a
    // handler z3 would abort the process on some of them.
    Z3_set_error_handler(context_, nullptr);
  }
  ~Z3Context() { Z3_del_context(context_); }
  Z3Context(const Z3Context&) = delete;
  Z3Context& operator=(const Z3Context&) = delete;

  Z3_context get() const { return context_; }

 private:
  Z3_context context_;
};

// The logic of the first `(set-logic L)` command that starts a line outside comments.
std::string LogicOf(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  const std::string command = "(set-logic ";
  while (std::getline(lines, line)) {
    size_t b = line.find_first_not_of(" \t");
    if (b == std::string::npos || line.compare(b, command.size(), command) != 0) continue;
    size_t start = b + command.size(), end = line.find(')', start);
    if (end == std::string::npos) return "";
    std::string logic = line.substr(start, end - start);
    size_t e = logic.find_last_not_of(' ');
    return e == std::string::npos ? "" : logic.substr(0, e + 1);
  }
  return "";
}

// While alive, makes z3's solver factory use the tactic that the z3 executable uses for
// `logic` (mk_tactic_for_logic in z3 4.8.12), with the logic set, instead of the logic-less
// default. Only the logics autonav writes, each checked against the executable.
//
// With `simplex`, a QF_LRA satisfiability query also gets z3's older simplex-based arithmetic
// solver (smt.arith.solver=2): on an-encode's face formulas it is 2-4x faster than 4.8.12's
// default (smt/encodings.md, "Solver configuration"), so the built-in z3 answers as
// `z3 smt.arith.solver=2 FILE` does. Optimisation queries keep the default.
class LogicTactic {
 public:
  LogicTactic(const std::string& logic, bool simplex) {
    static const std::map<std::string, std::string> kTactics = {
        {"QF_LRA", "qflra"}, {"QF_NRA", "qfnra"}, {"QF_LIA", "qflia"}, {"QF_NIA", "qfnia"}};
    auto it = kTactics.find(logic);
    if (it == kTactics.end()) return;
    Set(kTacticParam, "(using-params " + it->second + " :logic " + logic + ")");
    if (logic == "QF_LRA" && simplex) Set(kArithParam, "2");
  }
  ~LogicTactic() {
    for (auto it = previous_.rbegin(); it != previous_.rend(); ++it) {
      Z3_global_param_set(it->first.c_str(), it->second.c_str());
    }
  }
  LogicTactic(const LogicTactic&) = delete;
  LogicTactic& operator=(const LogicTactic&) = delete;

 private:
  void Set(const char* name, const std::string& value) {
    Z3_string old = nullptr;
    std::string before = Z3_global_param_get(name, &old) && old ? old : "";
    if (before.empty() && std::string(name) == kArithParam) before = "6";  // 4.8.12's default
    previous_.emplace_back(name, before);
    Z3_global_param_set(name, value.c_str());
  }

  static constexpr const char* kTacticParam = "tactic.default_tactic";
  static constexpr const char* kArithParam = "smt.arith.solver";
  std::vector<std::pair<std::string, std::string>> previous_;
};

// The symbols of the first `(get-value (a b ...))` command.
std::vector<std::string> GetValueNames(const std::string& text) {
  std::vector<std::string> names;
  size_t at = text.find("(get-value (");
  if (at == std::string::npos) return names;
  size_t end = text.find(')', at);
  std::istringstream words(text.substr(at + 12, end - at - 12));
  for (std::string w; words >> w;) names.push_back(w);
  return names;
}

// The optimiser's answer to a text with objectives, in the executable's output format.
std::string Optimize(Z3_context c, const std::string& text) {
  Z3_optimize opt = Z3_mk_optimize(c);
  Z3_optimize_inc_ref(c, opt);
  size_t check = text.find("\n(check-sat)");
  Z3_optimize_from_string(c, opt, text.substr(0, check).c_str());
  std::string out;
  if (Z3_get_error_code(c) != Z3_OK) {
    out = "(error \"" + std::string(Z3_get_error_msg(c, Z3_get_error_code(c))) + "\")\n";
    Z3_optimize_dec_ref(c, opt);
    return out;
  }
  Z3_lbool answer = Z3_optimize_check(c, opt, 0, nullptr);
  if (answer != Z3_L_TRUE) {
    Z3_optimize_dec_ref(c, opt);
    return answer == Z3_L_FALSE ? "unsat\n" : "unknown\n";
  }
  Z3_model model = Z3_optimize_get_model(c, opt);
  Z3_model_inc_ref(c, model);
  out = "sat\n(";
  std::vector<std::string> names = GetValueNames(text);
  for (size_t i = 0; i < names.size(); ++i) {
    Z3_ast var = Z3_mk_const(c, Z3_mk_string_symbol(c, names[i].c_str()), Z3_mk_real_sort(c));
    Z3_ast value = nullptr;
    Z3_model_eval(c, model, var, true, &value);
    out += std::string(i ? "\n " : "") + "(" + names[i] + " " +
           (value ? Z3_ast_to_string(c, value) : "0.0") + ")";
  }
  out += ")\n";
  Z3_model_dec_ref(c, model);
  Z3_optimize_dec_ref(c, opt);
  return out;
}

std::string Evaluate(Z3_context c, const std::string& text) {
  Z3_string output = Z3_eval_smtlib2_string(c, text.c_str());
  return output ? output : "";
}

// In the child, before z3 reads a formula: from here on every system call that opens, creates,
// renames, removes or links a file, opens a socket or starts a program fails with EACCES, so no
// formula reaches a file, whatever CheckBuiltinFormula let through (a lexer corner z3 reads
// otherwise). z3 itself needs none of them. Where seccomp is missing the check is all there is.
// stdout goes to /dev/null first: the output travels on the worker's socket, and z3 falls back
// to the real stdout when it cannot open an output channel. stderr stays (z3's warnings).
void ForbidFiles() {
  const int null = open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null >= 0) {
    dup2(null, STDOUT_FILENO);
    close(null);
  }
#if defined(__x86_64__)
  constexpr unsigned kArch = AUDIT_ARCH_X86_64;
#elif defined(__aarch64__)
  constexpr unsigned kArch = AUDIT_ARCH_AARCH64;
#else
  constexpr unsigned kArch = 0;
#endif
  static const unsigned kDenied[] = {
      SYS_openat,   SYS_truncate, SYS_renameat,  SYS_renameat2, SYS_unlinkat,
      SYS_mkdirat,  SYS_linkat,   SYS_symlinkat, SYS_mknodat,   SYS_fchmodat,
      SYS_fchownat, SYS_execve,   SYS_execveat,  SYS_socket,    SYS_open_by_handle_at,
#ifdef SYS_openat2
      SYS_openat2,
#endif
#ifdef __x86_64__
      SYS_open,     SYS_creat,    SYS_rename,    SYS_unlink,    SYS_mkdir,
      SYS_rmdir,    SYS_link,     SYS_symlink,   SYS_mknod,     SYS_chmod,
      SYS_chown,    SYS_lchown,
#endif
  };
  if (kArch == 0) return;
  const sock_filter kDeny = BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ERRNO | EACCES);
  std::vector<sock_filter> f = {
      BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, arch)),
      BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, kArch, 1, 0), kDeny,
      BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, nr)),
      // x32 system calls share x86-64's arch value: their numbers have bit 30 set.
      BPF_JUMP(BPF_JMP | BPF_JGE | BPF_K, 0x40000000u, 0, 1), kDeny};
  for (unsigned nr : kDenied) {
    f.push_back(BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, nr, 0, 1));
    f.push_back(kDeny);
  }
  f.push_back(BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ALLOW));
  sock_fprog program{static_cast<unsigned short>(f.size()), f.data()};
  if (prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) == 0)
    prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, &program);
}

// Z3_eval_smtlib2_string refuses this option ("option value cannot be modified after
// initialization": the API context counts as initialised). For a formula that asks for unsat
// cores the option is blanked out (line numbers stay) and z3's global `unsat_core` parameter,
// which new contexts take, is set instead: in the child, so for this formula only.
std::string TakeCoreOption(std::string text) {
  static const std::string kCoreOption = "(set-option :produce-unsat-cores true)";
  size_t at = text.find(kCoreOption);
  if (at == std::string::npos) return text;
  text.replace(at, kCoreOption.size(), kCoreOption.size(), ' ');
  Z3_global_param_set("unsat_core", "true");
  return text;
}

// The one-shot child's work: the whole formula in a fresh context.
std::string EvaluateFormula(const std::string& formula) {
  ForbidFiles();
  const std::string text = TakeCoreOption(formula);
  const bool objective = HasObjective(text);
  LogicTactic logic_tactic(LogicOf(text), !objective);
  Z3Context context;
  return objective ? Optimize(context.get(), text) : Evaluate(context.get(), text);
}

// One request to a z3 worker, as a run: the reply is the output; a child killed at the deadline
// timed out; one that ended without a reply crashed (a signal) or failed (its exit status).
SolverRun Ask(Worker* worker, const std::string& request, Clock::time_point start, double timeout,
              bool* replied) {
  SolverRun run;
  std::string reply;
  Worker::Outcome outcome = worker->Call(request, Deadline(start, timeout), &reply);
  *replied = outcome == Worker::Outcome::kReplied;
  if (outcome == Worker::Outcome::kReplied) {
    run.output = std::move(reply);
  } else if (outcome == Worker::Outcome::kTimedOut) {
    run.end = SolverRun::End::kTimedOut;
  } else if (WIFSIGNALED(worker->wait_status())) {
    run.end = SolverRun::End::kSignaled;
    run.signal = WTERMSIG(worker->wait_status());
  } else {
    run.exit_status = WEXITSTATUS(worker->wait_status());
    run.diagnostics = "the built-in z3's process ended without printing";
  }
  run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return run;
}

class BuiltinZ3 : public Solver {
 public:
  std::string name() const override { return "z3"; }

  SolverRun Run(const std::string& path, const std::string& text, double timeout) override {
    CheckBuiltinFormula(text, io::InputName(path));
    const Clock::time_point start = Clock::now();
    // A fresh child per run, so no state leaks from one formula to the next.
    Worker worker([&text](const std::string&) { return EvaluateFormula(text); }, false);
    bool replied = false;
    return Ask(&worker, "", start, timeout, &replied);
  }
};

}  // namespace

std::unique_ptr<Solver> MakeBuiltinZ3() { return std::make_unique<BuiltinZ3>(); }

struct Z3Session::Impl {
  std::string prefix;
  std::string logic;
  std::unique_ptr<Worker> worker;  // started by the first Run, and again after a failed one
};

Z3Session::Z3Session(std::string prefix) : impl_(std::make_unique<Impl>()) {
  impl_->logic = LogicOf(prefix);
  impl_->prefix = std::move(prefix);
}

Z3Session::~Z3Session() = default;

SolverRun Z3Session::Run(const std::string& commands, double timeout) {
  const Clock::time_point start = Clock::now();
  if (!impl_->worker) {
    // The child's context, made under the logic's parameters on the first request, which also
    // reads the prefix; it lives as long as the child.
    const Impl* impl = impl_.get();
    auto context = std::make_shared<std::unique_ptr<Z3Context>>();
    impl_->worker = std::make_unique<Worker>(
        [impl, context](const std::string& request) {
          LogicTactic logic_tactic(impl->logic, true);
          if (*context) return Evaluate((*context)->get(), request);
          ForbidFiles();
          *context = std::make_unique<Z3Context>();
          return Evaluate((*context)->get(), impl->prefix + request);
        },
        false);
  }
  bool replied = false;
  SolverRun run = Ask(impl_->worker.get(), commands, start, timeout, &replied);
  if (!replied) impl_->worker.reset();
  return run;
}

}  // namespace autonav::smt
