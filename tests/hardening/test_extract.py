#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""an-extract checks the model against the formula it answers (issue 24, "Confident wrong
answers"): a response to another formula, one with more steps, a value no double can hold, a
missing value or one for an undeclared name is refused (exit 2, one error line naming the
response and what is wrong, no plan and no temporary left, an existing plan untouched); the
right model gives exit 0 and its plan. The formulas and responses come from the real tools
(an-encode, an-solve with the built-in z3), and from tests/data for the nonlinear cases.

  test_extract.py BIN_DIR
"""

import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import DATA, Sandbox, check, expect_error, finish, inputs, run  # noqa: E402

OBSTACLES = """# map=tiny 10 m x 10 m, two blocks
# bounds=0,0,10,10
id,xmin,ymin,xmax,ymax
0,4,0,6,6
1,2,7,3,8
"""
QUERY = ["--max-step", "3", "--inflate", "0.2"]


def encode_and_solve(box, name, start="1,1", goal="9,1", steps="6", extra=()):
    """NAME.smt2 from an-encode and NAME.txt from an-solve, in the sandbox."""
    box.write("obstacles.csv", OBSTACLES)
    r = run(box, ["an-encode", "-q", "obstacles.csv", "--start", start, "--goal", goal,
                  "--steps", steps, "-o", name + ".smt2"] + QUERY + list(extra))
    assert r.code == 0, r.err
    r = run(box, ["an-solve", "-q", name + ".smt2", "-o", name + ".txt"])
    assert r.code == 0, r.err
    return box.path(name + ".txt")


def read(path):
    with open(path) as f:
        return f.read()


def plan_rows(text):
    lines = text.strip().split("\n")
    return lines[0], [tuple(float(v) for v in l.split(",")[1:]) for l in lines[1:]]


def right_models():
    """The right model: exit 0 and a plan from the start to the goal, for every encoding."""
    for encoding in ("lra-faces", "lra-bool", "nra-paper"):
        box = Sandbox("extract-right-" + encoding)
        encode_and_solve(box, "plan", extra=["--encoding", encoding])
        r = run(box, ["an-extract", "plan.smt2", "plan.txt", "-o", "plan.csv"])
        ok = r.code == 0 and os.path.exists(box.path("plan.csv"))
        detail = "exit %d: %s" % (r.code, r.err)
        if ok:
            header, rows = plan_rows(read(box.path("plan.csv")))
            ok = header == "i,x,y" and rows[0] == (1, 1) and rows[-1] == (9, 1) and \
                "warning" not in r.err
            detail = "plan %r, stderr %r" % (rows, r.err)
        check("right model (%s): exit 0 and a plan from start to goal" % encoding, ok, detail)
        box.remove()
    # Irrational way-points (z3's root-obj): decided exactly, so no warning either.
    box = Sandbox("extract-right-sqrt2")
    box.copy("formulas/nra-sqrt2.smt2", "plan.smt2")
    box.copy("responses/z3-nra-sqrt2.txt", "response.txt")
    r = run(box, ["an-extract", "plan.smt2", "response.txt", "-o", "plan.csv"])
    check("right model (root-obj): exit 0, no warning", r.code == 0 and "warning" not in r.err,
          r.err)
    box.remove()


def refuse(name, box, argv, message, stdin=None):
    """Exit 2 with `message`; no plan, no temporary; a plan.csv there before is untouched."""
    box.write("plan.csv", "old plan\n")
    keep = inputs(box)
    r = run(box, argv, stdin=stdin)
    expect_error(name, r, 2, message, keep=keep)
    check(name + ": the old plan is untouched", read(box.path("plan.csv")) == "old plan\n")


def wrong_models():
    box = Sandbox("extract-wrong")
    encode_and_solve(box, "plan")
    encode_and_solve(box, "other-start", start="1,2")
    encode_and_solve(box, "other-goal", goal="9,2")
    encode_and_solve(box, "ten", steps="10")
    extract = ["an-extract", "plan.smt2"]
    out = ["-o", "plan.csv"]

    refuse("another formula's model (other start)", box, extract + ["other-start.txt"] + out,
           r"^an-extract: error: other-start\.txt: the model violates assertion 'init' "
           r"\(line \d+ of the formula\) with x_0 = 1\.0, y_0 = 2\.0$")
    refuse("another formula's model (other goal)", box, extract + ["other-goal.txt"] + out,
           r"^an-extract: error: other-goal\.txt: the model violates assertion 'goal' ")
    refuse("another formula's model on stdin", box, extract + ["-"] + out,
           r"^an-extract: error: <stdin>: the model violates assertion 'init' ",
           stdin=read(box.path("other-start.txt")))
    refuse("a 10-step response on a 6-step formula", box, extract + ["ten.txt"] + out,
           r"^an-extract: error: ten\.txt:\d+: a value for 'x_7', which the formula does "
           r"not declare: the response answers another formula$")

    right = read(box.path("plan.txt"))
    big = "1" + "0" * 400
    box.write("huge.txt", re.sub(r"\(x_2 [^\n]*\)\n", "(x_2 %s)\n" % big, right, count=1))
    refuse("10^400 in a bounded formula", box, extract + ["huge.txt"] + out,
           r"^an-extract: error: huge\.txt: the model violates assertion 'mov_1' ")
    box.write("missing.txt", re.sub(r" ?\(y_3 [^\n]*\)\n", "", right, count=1))
    refuse("a missing value", box, extract + ["missing.txt"] + out,
           r"^an-extract: error: missing\.txt: no value for 'y_3', which the get-value "
           r"on line \d+ of the formula asks for$")
    box.write("extra.txt", right.rstrip().rstrip(")") + ")\n (z 1.0))\n")
    refuse("a value for an undeclared name", box, extract + ["extra.txt"] + out,
           r"^an-extract: error: extra\.txt:\d+: a value for 'z', which the formula does not "
           r"declare")
    box.write("sort.txt", re.sub(r"\(x_1 [^\n]*\)\n", "(x_1 true)\n", right, count=1))
    refuse("a Boolean for a real", box, extract + ["sort.txt"] + out,
           r"^an-extract: error: sort\.txt:\d+: 'x_1' is not a real number$")
    box.remove()

    # 10^400 where the formula allows it (x_1 y_1 = 1, exactly): no double holds it.
    box = Sandbox("extract-huge")
    box.copy("formulas/nra-hyperbola.smt2", "plan.smt2")
    box.copy("responses/huge-nra-hyperbola.txt", "response.txt")
    refuse("10^400 that satisfies the formula", box,
           ["an-extract", "plan.smt2", "response.txt", "-o", "plan.csv"],
           r"^an-extract: error: response\.txt:3: 'x_1' is 1000000000\d*\.\.\., beyond the range "
           r"of a double: no plan can hold it$")
    box.remove()

    # nra-paper: a way-point moved into obstacle 0 leaves no separating line a, b, c (which the
    # response does not give: they are solved for).
    box = Sandbox("extract-inside")
    box.copy("formulas/nra-detour.smt2", "plan.smt2")
    box.write("response.txt", read(os.path.join(DATA, "responses", "z3-nra-detour.txt"))
              .replace("(y_2 (/ 13.0 2.0))", "(y_2 5.0)"))
    refuse("a way-point inside an obstacle (nra-paper)", box,
           ["an-extract", "plan.smt2", "response.txt", "-o", "plan.csv"],
           r"^an-extract: error: response\.txt: the model violates assertion 'free_1_0' \(line "
           r"\d+ of the formula\) whatever the values of a_1_0, b_1_0, c_1_0 \(not in the "
           r"response\)$")
    box.remove()

    # A nonlinear model that misses its curve by 10^-7.
    box = Sandbox("extract-nonlinear")
    box.copy("formulas/nra-product.smt2", "plan.smt2")
    box.write("response.txt", read(os.path.join(DATA, "responses", "cvc5-nra-product.txt"))
              .replace("(y_1 (/ 3 2))", "(y_1 1.5000001)"))
    refuse("a nonlinear model off its curve", box,
           ["an-extract", "plan.smt2", "response.txt", "-o", "plan.csv"],
           r"^an-extract: error: response\.txt: the model violates assertion 'hyperbola' ")
    box.remove()


def main():
    right_models()
    wrong_models()
    finish()


if __name__ == "__main__":
    main()
