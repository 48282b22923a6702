// SPDX-License-Identifier: MIT
// The built-in z3 back-end: the formula text goes through z3's SMT-LIB front end in this
// process (Z3_eval_smtlib2_string), so the output is what the z3 executable prints.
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
#include <z3.h>

#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "autonav/smt/objective.h"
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

// Calls Z3_interrupt on the context when `timeout` seconds pass before Stop().
class Watchdog {
 public:
  Watchdog(Z3_context context, double timeout) {
    if (timeout <= 0) return;
    thread_ = std::thread([this, context, timeout] {
      std::unique_lock<std::mutex> lock(mutex_);
      auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
      if (!done_cv_.wait_until(lock, deadline, [this] { return done_; })) {
        fired_ = true;
        Z3_interrupt(context);
      }
    });
  }
  ~Watchdog() { Stop(); }
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  // Ends the watch; true if the deadline had passed and z3 was interrupted.
  bool Stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    done_cv_.notify_all();
    if (thread_.joinable()) thread_.join();
    return fired_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable done_cv_;
  bool done_ = false;
  bool fired_ = false;
  std::thread thread_;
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

// z3's global parameters are process-wide: one built-in run at a time.
std::mutex& RunMutex() {
  static std::mutex mutex;
  return mutex;
}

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

// One evaluation on `*context` under the process-wide lock, with the global parameters of
// `logic` in force (the context is made here on first use, so that its solver is made under
// them too) and the timeout's watchdog: what BuiltinZ3 and Z3Session share.
template <typename Eval>
SolverRun RunLocked(std::unique_ptr<Z3Context>* context, const std::string& logic, bool simplex,
                    double timeout, Eval eval) {
  SolverRun run;
  auto start = std::chrono::steady_clock::now();
  std::lock_guard<std::mutex> lock(RunMutex());
  LogicTactic logic_tactic(logic, simplex);
  if (!*context) *context = std::make_unique<Z3Context>();
  Watchdog watchdog((*context)->get(), timeout);
  run.output = eval((*context)->get());
  if (watchdog.Stop()) run.end = SolverRun::End::kTimedOut;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

std::string Evaluate(Z3_context c, const std::string& text) {
  Z3_string output = Z3_eval_smtlib2_string(c, text.c_str());
  return output ? output : "";
}

class BuiltinZ3 : public Solver {
 public:
  std::string name() const override { return "z3"; }

  SolverRun Run(const std::string& /*path*/, const std::string& text, double timeout) override {
    // A fresh context per run, so no state leaks from one formula to the next.
    std::unique_ptr<Z3Context> context;
    const bool objective = HasObjective(text);
    return RunLocked(&context, LogicOf(text), !objective, timeout, [&](Z3_context c) {
      return objective ? Optimize(c, text) : Evaluate(c, text);
    });
  }
};

}  // namespace

std::unique_ptr<Solver> MakeBuiltinZ3() { return std::make_unique<BuiltinZ3>(); }

struct Z3Session::Impl {
  std::unique_ptr<Z3Context> context;  // made by the first Run
  std::string prefix;
  std::string logic;
};

Z3Session::Z3Session(std::string prefix) : impl_(std::make_unique<Impl>()) {
  impl_->logic = LogicOf(prefix);
  impl_->prefix = std::move(prefix);
}

Z3Session::~Z3Session() = default;

SolverRun Z3Session::Run(const std::string& commands, double timeout) {
  const bool first = !impl_->context;
  return RunLocked(&impl_->context, impl_->logic, true, timeout, [&](Z3_context c) {
    return Evaluate(c, first ? impl_->prefix + commands : commands);
  });
}

}  // namespace autonav::smt
