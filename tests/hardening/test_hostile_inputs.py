#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Hostile and extreme inputs: file names that would inject SMT commands, lines and files that
would fill the memory, counts that disagree with their data, values that overflow.

  test_hostile_inputs.py BIN_DIR
"""

import gzip
import os
import resource
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402
from common import Sandbox, check, expect_error, inputs, run  # noqa: E402

OBSTACLES = ("# map=door.yaml method=cover\n# bounds=0,0,2,2\nid,xmin,ymin,xmax,ymax\n"
             "0,1,0,1.1,0.8\n1,1,1.4,1.1,2\n")


def injected_name():
    """An obstacles CSV whose name ends a comment and asserts false: the formula stays sat."""
    box = Sandbox("inject")
    name = "x.csv\n(assert false)\n; "
    box.write(name, OBSTACLES)
    r = run(box, ["an-encode", name, "--start", "0.5,0.5", "--goal", "1.5,1.5", "--steps", "4",
                  "--max-step", "1", "--inflate", "0.05", "-o", "f.smt2", "-q"])
    check("an-encode with an injecting file name", r.code == 0, r.err[-300:])
    text = open(box.path("f.smt2")).read() if os.path.exists(box.path("f.smt2")) else ""
    lines = text.splitlines()
    check("no command from the file name", "(assert false)" not in lines and
          all(not l.startswith("(assert false)") for l in lines))
    r = run(box, ["an-solve", "f.smt2", "-o", "r.txt", "-q"])
    check("the formula is still sat", r.code == 0 and open(box.path("r.txt")).read().startswith("sat"),
          "exit %d: %s" % (r.code, r.err[-300:]))
    box.remove()


def huge_line():
    """A small gzip that inflates to one 40 MB line: refused at the 16 MiB line limit."""
    box = Sandbox("line")
    for f in ("localize/room.yaml", "localize/room.pgm"):
        box.copy(f)
    with gzip.open(box.path("bomb.clf.gz"), "wb", compresslevel=9) as g:
        g.write(b"FLASER 3 ")
        chunk = b"1" * (1 << 20)
        for _ in range(40):
            g.write(chunk)
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    r = run(box, ["an-localize", "room.yaml", "bomb.clf.gz", "--initial", "0.6,0.6,0", "-o",
                  "o.csv"])
    expect_error("an-localize on a gzip bomb line", r, 2,
                 r"bomb\.clf\.gz:1: line longer than 16 MiB, the limit for one line",
                 keep=inputs(box))
    peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    check("... read with bounded memory", peak < 400 * 1024 or peak == before,
          "peak %d MB" % (peak // 1024))
    r = run(box, ["an-slam", "/dev/zero", "-o", "m.yaml"], timeout=60)
    expect_error("an-slam /dev/zero", r, 2, r"/dev/zero:1: line longer than 16 MiB",
                 keep=inputs(box))
    box.copy("formulas/lra-detour.smt2", "f.smt2")
    for argv in (["f.smt2", "/dev/zero"], ["/dev/zero", "f.smt2"]):
        r = run(box, ["an-extract"] + argv + ["-o", "p.csv", "--max-input-mb", "16"], timeout=60)
        expect_error("an-extract " + " ".join(argv), r, 2,
                     r"/dev/zero: larger than 16 MiB, the limit for this input \(--max-input-mb\)",
                     keep=inputs(box))
    box.remove()


def miscounted_flaser():
    """A FLASER count one too small: every later field would shift; refused with file:line."""
    box = Sandbox("flaser")
    text = open(os.path.join(common.DATA, "carmen", "intel-head.log")).read().splitlines()
    out, changed = [], None
    for k, line in enumerate(text):
        f = line.split()
        if f and f[0] == "FLASER" and changed is None:
            f[1] = str(int(f[1]) - 1)
            changed = k + 1
            line = " ".join(f)
        out.append(line)
    box.write("bad.log", "\n".join(out) + "\n")
    r = run(box, ["an-slam", "bad.log", "-o", "m.yaml"])
    expect_error("an-slam, FLASER count one too small", r, 2,
                 r"bad\.log:%d: FLASER: 10 fields after the \d+ readings, expected 7 or 9" % changed,
                 keep=inputs(box))
    box.remove()


def overflowing_radius():
    """A robot radius of 2.2e8 m on a 0.1 m map: no plan may pass, no check may say valid."""
    box = Sandbox("radius")
    for f in ("maps/door.yaml", "maps/door.pgm"):
        box.copy(f)
    box.copy(os.path.join(common.SOURCE, "tests", "golden", "inputs", "door-plan.csv"), "plan.csv")
    for radius in ("2.2e8", "1e9"):
        r = run(box, ["an-check", "door.yaml", "plan.csv", "--inflate", radius])
        check("an-check --inflate %s is not valid" % radius, r.code == 1,
              "exit %d: %s" % (r.code, r.err[-300:]))
        r = run(box, ["an-plan", "door.yaml", "--start", "0.5,0.5", "--goal", "1.5,1.5",
                      "--inflate", radius, "-o", "p.csv"])
        check("an-plan --inflate %s gives no plan" % radius, r.code in (1, 2) and
              not os.path.exists(box.path("p.csv")), "exit %d: %s" % (r.code, r.err[-300:]))
    r = run(box, ["an-check", "door.yaml", "plan.csv", "--inflate", "1e300"])
    expect_error("an-check --inflate 1e300", r, 2, "--inflate: must be 0 or between 1e-9 and 1e9",
                 keep=inputs(box))
    box.remove()


def subnormal():
    """1e-320 is a valid (subnormal) number, not 'not a number'."""
    box = Sandbox("subnormal")
    for f in ("maps/door.yaml", "maps/door.pgm"):
        box.copy(f)
    box.write("plan.csv", "i,x,y\n0,0.5,0.5\n1,0.5,1e-320\n")
    r = run(box, ["an-check", "door.yaml", "plan.csv"])
    check("a plan with 1e-320 is read", "not a number" not in r.err and r.code in (0, 1),
          "exit %d: %s" % (r.code, r.err[-300:]))
    box.remove()


injected_name()
huge_line()
miscounted_flaser()
overflowing_radius()
subnormal()
common.finish()
