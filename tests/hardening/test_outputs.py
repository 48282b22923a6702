#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Outputs: committed together or not at all, never over each other or over an input, never
left half-written by an interruption, whatever the length of their names.

  test_outputs.py BIN_DIR
"""

import os
import signal
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common  # noqa: E402
from common import Sandbox, check, expect_error, inputs, run  # noqa: E402

DOOR = ["maps/door.yaml", "maps/door.pgm"]


def door(box):
    for f in DOOR:
        box.copy(f)


def slam_inputs(box):
    box.copy("carmen/intel-head.log", "log.clf")


def collisions():
    """Two outputs that are one file, or an output over an input: exit 2 before any work."""
    cases = [
        ("an-slam -o m.pgm (the YAML over its own image)", slam_inputs,
         ["an-slam", "log.clf", "-o", "m.pgm"], "given as both -o and the map image of -o"),
        ("an-slam --trajectory over the map image", slam_inputs,
         ["an-slam", "log.clf", "-o", "m.yaml", "--trajectory", "m.pgm"],
         "given as both the map image of -o and --trajectory"),
        ("an-slam -o X --stats X", slam_inputs,
         ["an-slam", "log.clf", "-o", "x.yaml", "--stats", "x.yaml"], "given as both -o and --stats"),
        ("an-slam -o over its own log", slam_inputs,
         ["an-slam", "log.clf", "-o", "log.clf"], "would overwrite the input the log"),
        ("an-slam through another spelling of the path", slam_inputs,
         ["an-slam", "log.clf", "-o", "m.yaml", "--trajectory", "./sub/../m.pgm"], "given as both"),
        ("an-localize -o X --particles-out X", None,
         ["an-localize", "room.yaml", "room.clf", "--initial", "0.6,0.6,0", "-o", "x.csv",
          "--particles-out", "x.csv"], "given as both -o and --particles-out"),
        ("an-sim -o X --truth X", door,
         ["an-sim", "explore", "door.yaml", "--start", "0.5,0.5,0", "--duration", "2", "-o", "x",
          "--truth", "x"], "given as both -o and --truth"),
        ("an-plan -o over the map's image", door,
         ["an-plan", "door.yaml", "--start", "0.5,0.5", "--goal", "1.5,1.5", "-o", "door.pgm"],
         "would overwrite the input the image of the map"),
        ("an-analyze -o over the map YAML", door,
         ["an-analyze", "door.yaml", "-o", "door.yaml"], "would overwrite the input the map"),
        ("an-render -o over a plan it draws", door,
         ["an-render", "door.yaml", "--plan", "door.pgm", "-o", "door.pgm"], "would overwrite"),
        ("an-solve -o over its formula", None,
         ["an-solve", "f.smt2", "-o", "f.smt2"], "would overwrite the input the formula"),
        ("an-extract -o over the response", None,
         ["an-extract", "f.smt2", "r.txt", "-o", "r.txt"], "would overwrite the input the response"),
        ("an-eval traj -o over the truth", None,
         ["an-eval", "traj", "est.csv", "truth.csv", "-o", "truth.csv"], "would overwrite"),
    ]
    for name, setup, argv, message in cases:
        box = Sandbox("collide")
        if setup:
            setup(box)
        if argv[0] == "an-localize":
            for f in ("localize/room.yaml", "localize/room.pgm", "localize/room.clf"):
                box.copy(f)
        if argv[0] == "an-eval":
            box.copy("eval/loc.csv", "est.csv")
            box.copy("eval/truth.csv")
        if argv[0] in ("an-solve", "an-extract"):
            box.copy("formulas/lra-detour.smt2", "f.smt2")
            box.copy("responses/cvc5-lra-detour.txt", "r.txt")
        os.makedirs(box.path("sub"), exist_ok=True)
        before = {n: open(box.path(n), "rb").read() for n in os.listdir(box.cwd)
                  if os.path.isfile(box.path(n))}
        r = run(box, argv)
        expect_error(name, r, 2, message, keep=inputs(box))
        after = {n: open(box.path(n), "rb").read() for n in before}
        check(name + ": inputs untouched", before == after)
        box.remove()


def failed_secondary_output():
    """A secondary output that fails at write time (/dev/full) leaves no main output either."""
    if not os.path.exists("/dev/full"):
        return
    cases = [
        ("an-slam --stats /dev/full", slam_inputs,
         ["an-slam", "log.clf", "-o", "m.yaml", "--trajectory", "t.csv", "--stats", "/dev/full"]),
        ("an-slam --trajectory /dev/full", slam_inputs,
         ["an-slam", "log.clf", "-o", "m.yaml", "--trajectory", "/dev/full"]),
        ("an-analyze --stats /dev/full", door,
         ["an-analyze", "door.yaml", "-o", "o.csv", "--stats", "/dev/full"]),
        ("an-plan --stats /dev/full", door,
         ["an-plan", "door.yaml", "--start", "0.5,0.5", "--goal", "1.5,1.5", "-o", "p.csv",
          "--stats", "/dev/full"]),
        ("an-solve --stats /dev/full", None,
         ["an-solve", "f.smt2", "-o", "r.txt", "--stats", "/dev/full"]),
        ("an-eval --transform-out /dev/full", None,
         ["an-eval", "traj", "est.csv", "truth.csv", "-o", "o.csv", "--transform-out",
          "/dev/full"]),
    ]
    for name, setup, argv in cases:
        box = Sandbox("full")
        if setup:
            setup(box)
        if argv[0] == "an-eval":
            box.copy("eval/loc.csv", "est.csv")
            box.copy("eval/truth.csv")
        if argv[0] == "an-solve":
            box.copy("formulas/lra-detour.smt2", "f.smt2")
        r = run(box, argv + ["-q"])  # quiet: the summary lines would come before the error
        expect_error(name, r, 2, r"/dev/full: (write failed|cannot write)", keep=inputs(box))
        box.remove()


def interrupted():
    """SIGINT and SIGTERM mid-run: exit 130/143 and no temporary left."""
    long_log = os.path.join(common.DATA, "carmen", "intel-200.log.gz")
    for sig, code in ((signal.SIGTERM, 143), (signal.SIGINT, 130)):
        box = Sandbox("interrupt")
        box.copy(long_log, "log.gz")
        r = common.interrupt(box, ["an-slam", "log.gz", "-o", "m.yaml", "--trajectory", "t.csv",
                                   "--stats", "s.json"], after=1.0, sig=sig, temporaries=True)
        problems = [] if r.code == code else ["exit %d, expected %d" % (r.code, code)]
        problems += common.leftovers(r, keep=inputs(box))
        check("an-slam interrupted by %s" % signal.Signals(sig).name, not problems,
              "; ".join(problems))
        box.remove()
    box = Sandbox("interrupt")
    for f in ("localize/room.yaml", "localize/room.pgm", "localize/room.clf"):
        box.copy(f)
    # A slow localisation: many particles, every cloud written.
    r = common.interrupt(box, ["an-localize", "room.yaml", "room.clf", "--global", "--max-particles",
                               "300000", "--min-particles", "300000", "-o", "o.csv", "--particles-out", "p.csv",
                               "--particles-every", "1", "--stats", "s.json"], after=1.0,
                         temporaries=True)
    problems = [] if r.code == 143 else ["exit %d, expected 143: %s" % (r.code, r.err[-300:])]
    problems += common.leftovers(r, keep=inputs(box))
    check("an-localize --particles-out interrupted by SIGTERM", not problems, "; ".join(problems))
    box.remove()
    box = Sandbox("interrupt")
    door(box)
    r = common.interrupt(box, ["an-sim", "explore", "door.yaml", "--start", "0.5,0.5,0",
                               "--policy", "random-walk", "--duration", "50000", "--dt", "0.001", "-o", "run.clf",
                               "--truth", "t.csv", "--stats", "s.json"], after=1.0,
                         temporaries=True)
    problems = [] if r.code == 143 else ["exit %d, expected 143: %s" % (r.code, r.err[-300:])]
    problems += common.leftovers(r, keep=inputs(box))
    check("an-sim -o interrupted by SIGTERM", not problems, "; ".join(problems))
    box.remove()


def long_names():
    """A legal 254-character output name works: the temporary's name must fit too."""
    box = Sandbox("names")
    door(box)
    name = "p" * 250 + ".csv"
    r = run(box, ["an-analyze", "door.yaml", "-o", name, "--stats", "s" * 249 + ".json"])
    ok = r.code == 0 and os.path.exists(box.path(name))
    check("an-analyze -o <254-character name>", ok, "exit %d: %s" % (r.code, r.err[-300:]))
    check("nothing else left", not common.leftovers(r, keep=inputs(box) + (name, "s" * 249 + ".json")),
          " ".join(common.leftovers(r, keep=inputs(box) + (name,))))
    box.remove()


def outputs_together():
    """A successful run renames every output into place (the map, its image, the trajectory)."""
    box = Sandbox("together")
    slam_inputs(box)
    r = run(box, ["an-slam", "log.clf", "-o", "m.yaml", "--trajectory", "t.csv", "--stats",
                  "s.json", "-q"])
    made = sorted(set(os.listdir(box.cwd)) - {"log.clf"})
    check("an-slam writes all its outputs", r.code == 0 and made == ["m.pgm", "m.yaml", "s.json",
                                                                      "t.csv"], str(made))
    box.remove()


collisions()
failed_secondary_output()
interrupted()
long_names()
outputs_together()
common.finish()
