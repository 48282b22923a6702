#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The solver layer (an-solve, an-plan --algo smt): time limits that hold while z3 parses and
for any value, children that die with their parent, answers cut off at the limit, formulas that
ask twice or reach for files, formula temporaries, formulas without end.

  test_solver.py BIN_DIR

Timing bounds are generous (limit + 5 s): a loaded machine is slow, and what they catch is a
limit that does not hold at all (before: minutes, or for ever). The measured wall times are
printed for the record.
"""

import os
import signal
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402
from common import Sandbox, check, expect_error, inputs, run  # noqa: E402

FORMULAS = os.path.join(common.DATA, "formulas")
RESPONSE = os.path.join(common.DATA, "responses", "z3-lra-detour.txt")
SLACK = 5.0


def slow_to_parse(box, n=80000):
    """A QF_NIA formula that z3 takes seconds to parse (3.7 s here, 5.5 MB), then cannot solve."""
    lines = ["(set-logic QF_NIA)", "(declare-const p Int)", "(declare-const q Int)"]
    lines += ["(declare-const v%d Int)" % i for i in range(n)]
    lines += ["(assert (< (+ v%d (* 2 v%d)) %d))" % (i, i + 1, i) for i in range(n - 1)]
    lines += ["(assert (and (> p 1) (> q 1) (= (* p q) 1000000016000000063)))", "(check-sat)",
              "(get-value (p q))"]
    return box.write("slow.smt2", "\n".join(lines) + "\n")


def within(name, r, limit):
    print("      %s: %.3f s for a limit of %s s" % (name, r.seconds, limit))
    return check(name + " ends near its limit", r.seconds < limit + SLACK,
                 "took %.1f s for a limit of %s s" % (r.seconds, limit))


def limits_while_parsing():
    box = Sandbox("parse")
    slow_to_parse(box)
    for name, extra in (("an-solve", []), ("an-solve --portfolio z3", ["--portfolio", "z3"])):
        r = run(box, ["an-solve", "slow.smt2", "--timeout", "0.5", "-o", "r.txt"] + extra)
        expect_error(name + " --timeout 0.5 while z3 parses", r, 3, r"timed out after 0\.5 s",
                     keep=inputs(box))
        within(name, r, 0.5)
    r = run(box, ["an-solve", os.path.join(FORMULAS, "hard.smt2"), "--timeout", "0.01"])
    expect_error("an-solve --timeout 0.01 (before check-sat starts)", r, 3, r"timed out",
                 keep=inputs(box))
    within("an-solve --timeout 0.01", r, 0.01)
    box.remove()


def planner_limits():
    """an-plan --algo smt: one slow query (the NRA encoding, fixed M) stops at its limit, and a
    limit of 1e19 s is none (it hung after z3 answered)."""
    box = Sandbox("plan")
    maps = os.path.join(common.SOURCE, "maps")
    plan = ["an-plan", "--algo", "smt", "--inflate", "0.2", "-o", "p.csv"]
    r = run(box, plan + [os.path.join(maps, "environment-2.yaml"), "--encoding", "nra-paper",
                         "--start", "1,10", "--goal", "24,10", "--max-step", "3", "--param",
                         "steps=12", "--timeout", "0.5"])
    expect_error("an-plan --algo smt --timeout 0.5", r, 3, r"timed out after 0\.5 s",
                 keep=inputs(box))
    within("an-plan --algo smt", r, 0.5)
    r = run(box, plan + [os.path.join(maps, "environment-1.yaml"), "--start", "1,1", "--goal",
                         "9,9", "--max-step", "1", "--timeout", "1e19"], timeout=60)
    check("an-plan --algo smt --timeout 1e19 answers", r.code == 0,
          "exit %d after %.1f s: %s" % (r.code, r.seconds, r.err.strip()))
    box.remove()


def limits_of_any_size():
    detour = os.path.join(FORMULAS, "lra-detour.smt2")
    slow_solver = "sh -c 'sleep 0.3; cat %s'" % RESPONSE
    for limit in ("1e19", "1e10", "inf"):
        for label, solver in (("built-in", []), ("external", ["--solver", slow_solver])):
            box = Sandbox("limit")
            r = run(box, ["an-solve", detour, "--timeout", limit, "-o", "r.txt"] + solver,
                    timeout=60)
            check("an-solve --timeout %s (%s) answers" % (limit, label),
                  r.code == 0 and os.path.exists(box.path("r.txt")),
                  "exit %d after %.1f s: %s" % (r.code, r.seconds, r.err.strip()))
            box.remove()


def interrupted_portfolio():
    """SIGTERM or SIGINT to an-solve: its workers, the built-in z3's child, the external solver
    and what that started all go, and the formula's copy in $TMPDIR too."""
    for sig, code in ((signal.SIGTERM, 143), (signal.SIGINT, 130)):
        box = Sandbox("portfolio")
        box.write("spin.sh", "#!/bin/sh\nsh -c 'while :; do :; done' &\nwait\n")
        os.chmod(box.path("spin.sh"), 0o755)
        with open(os.path.join(FORMULAS, "hard.smt2")) as f:
            formula = f.read()
        for label, argv in (("--portfolio z3,spin.sh", ["--portfolio", "z3," + box.path("spin.sh")]),
                            ("--solver spin.sh", ["--solver", box.path("spin.sh")])):
            r = common.interrupt(box, ["an-solve", "-", "-o", "r.txt"] + argv, after=1.0,
                                 sig=sig, stdin=formula.encode())
            problems = [] if r.code == code else ["exit %d, expected %d" % (r.code, code)]
            problems += common.leftovers(r, keep=inputs(box))
            alive = common.survivors(r.tag)
            if alive:
                problems.append("processes survived: %s" % alive)
            check("an-solve %s interrupted by %s" % (label, signal.Signals(sig).name),
                  not problems, "; ".join(problems))
        box.remove()


def answers():
    detour = os.path.join(FORMULAS, "lra-detour.smt2")
    box = Sandbox("answers")
    r = run(box, ["an-solve", detour, "--solver", "sh -c 'echo sat; sleep 100'", "--timeout",
                  "0.5", "-o", "r.txt"])
    expect_error("a sat cut off at the limit is no answer", r, 3,
                 r"was cut off at the time limit \(0\.5 s\) after it printed 'sat'",
                 keep=inputs(box))
    box.write("two.smt2", "(set-logic QF_LIA)\n(declare-const x Int)\n(assert (> x 1))\n"
              "(check-sat)\n(assert (< x 0))\n(check-sat)\n")
    r = run(box, ["an-solve", "two.smt2", "-o", "r.txt"])
    expect_error("two check-sat commands", r, 2,
                 r"two\.smt2: solver 'z3' printed two answers \(sat, unsat\): the formula must "
                 r"have one check-sat", keep=inputs(box))
    box.remove()


def hostile_formulas():
    """Commands and options that reach for files: refused, naming the line; nothing written."""
    cases = [
        ("regular-output-channel", '(set-option :regular-output-channel "%s")\n(echo "x")',
         r":2: \(set-option :regular-output-channel \.\.\.\) is refused"),
        ("diagnostic-output-channel", '(set-option :diagnostic-output-channel "%s")',
         r":2: \(set-option :diagnostic-output-channel \.\.\.\) is refused"),
        ("z3 parameter sat.drat.file", '(set-option :sat.drat.file "%s")',
         r":2: \(set-option :sat\.drat\.file \.\.\.\) is refused"),
        ("include", '(include "%s")', r":2: \(include \.\.\.\) is refused"),
        ("quoted include", '(|include| "%s")', r":2: \(include \.\.\.\) is refused"),
        ("get-proof-graph", '; %s\n(get-proof-graph)', r":3: \(get-proof-graph \.\.\.\) is refused"),
    ]
    for name, command, message in cases:
        box = Sandbox("hostile")
        target = box.path("written.txt")
        box.write("f.smt2", "(set-logic QF_LRA)\n" + (command % target) +
                  "\n(declare-const x Real)\n(check-sat)\n")
        keep = inputs(box)
        r = run(box, ["an-solve", "f.smt2", "-o", "r.txt"])
        expect_error("hostile formula: " + name, r, 2, r"f\.smt2" + message, keep=keep)
        r = run(box, ["an-solve", "-", "--portfolio", "z3", "-o", "r.txt"],
                stdin=open(box.path("f.smt2")).read())
        expect_error("hostile formula from stdin, portfolio: " + name, r, 2, r"<stdin>" + message,
                     keep=keep)
        box.remove()


def endless_formulas():
    box = Sandbox("endless")
    r = run(box, ["an-solve", "/dev/zero", "-o", "r.txt"])
    expect_error("an-solve /dev/zero", r, 2, r"/dev/zero: larger than 256 MiB", keep=inputs(box))
    slow_to_parse(box)
    r = run(box, ["an-solve", "slow.smt2", "--max-formula-mb", "1", "-o", "r.txt"])
    expect_error("a formula over --max-formula-mb", r, 2, r"slow\.smt2: larger than 1 MiB",
                 keep=inputs(box))
    box.remove()


limits_while_parsing()
planner_limits()
limits_of_any_size()
interrupted_portfolio()
answers()
hostile_formulas()
endless_formulas()
common.finish()
