#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The bad-input matrix (issue 8): every an-* tool x every malformed-input class of the inputs it
reads, run against the real binaries. For each (tool, input slot, variant) it runs the tool in a
fresh folder and asserts what DESIGN.md's command-line conventions promise:

  * the documented exit status (2 for bad usage or input),
  * exactly one line on stderr, `an-<tool>: error: <file>[:<line>]: <what>`, naming the offending
    file (and line, where the class has one) and matching the row's message,
  * no crash (a status below 128, no sanitizer report) and nothing on stdout,
  * no output file and no leftover temporary in the folder.

The classes (the columns of the summary): missing, dir (a directory given as the file), empty,
binary (garbage), truncated (PGM data short, a CSV row or CARMEN line cut, a gzip cut), header
(wrong magic or header), nonnumber, nan (NaN/inf), range (values out of range, points outside the
map or in an obstacle), field (missing YAML or header fields), image (a map's image or a
scenario's map missing), huge (headers that promise 10^10 cells, --max-cells), option (bad option
values), output (an output that cannot be written: nothing else may be left either).

The table is SLOTS (a tool reading one format at one place of its command line: every variant of
that format in fixtures.py is a row) and OPTIONS (rows of their own). Every slot also runs once
with good inputs (class 'ok', exit 0), so that a bad row fails for its own reason. The golden
cases (tests/golden/cases/*-bad-*) pin exact messages; this is the systematic sweep.

  matrix.py --bin BUILD/bin [--tool an-plan]... [--class range]... [-v]
  matrix.py --bin BUILD/bin --list         the rows as TSV: tool, slot, class, variant, argv,
                                           exit, message regex (or why the row does not apply)
  matrix.py --bin BUILD/bin --check-tools  every cmd/an-*.cpp has rows

Exit status 0 when every row passes (a 'pending' row may fail: it reports XFAIL).
"""

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fixtures  # noqa: E402

CLASSES = ["ok", "missing", "dir", "empty", "binary", "truncated", "header", "nonnumber", "nan",
           "range", "field", "image", "huge", "option", "output"]

# An input slot: a tool reads format `fmt` where the template says {IN}; {name} are good inputs
# (fixtures.Fixtures.good). `na` lists the variants that do not apply to the slot, with the
# reason; `expect` overrides a variant's expectation as (exit, where, what).
@dataclass
class Slot:
    tool: str
    slot: str
    fmt: str
    args: str
    na: dict = None
    expect: dict = None
    good: str = ""  # the good input of the 'ok' run, when it is not the format's own
    pending: dict = None  # variants expected to fail until a fix lands: name -> what is missing


SOLVE_NA = "the '; autonav:' header is a comment to a solver"
NO_ROWS = "an empty result file is a sweep without rows yet (cat of no output): valid"
SLOTS = [
    Slot("an-analyze", "map", "map", "{IN} -o out.csv"),
    Slot("an-check", "map", "map", "{IN} {plan} --inflate 0.05 --stats out.json"),
    Slot("an-check", "plan", "plan", "{map} {IN} --inflate 0.05 --stats out.json"),
    Slot("an-encode", "obstacles", "obstacles",
         "{IN} --start 0.5,0.5 --goal 1.5,1.5 --steps 4 --max-step 1 --inflate 0.05 -o out.smt2"),
    Slot("an-eval", "traj estimate", "est",
         "traj {IN} {truth} -o out.csv --transform-out t.txt --stats s.json"),
    Slot("an-eval", "traj truth", "truth", "traj {est} {IN} -o out.csv --stats s.json"),
    Slot("an-eval", "map estimate", "map", "map {IN} {truthmap} --stats out.json", good="estmap"),
    Slot("an-eval", "map truth", "map", "map {estmap} {IN} --stats out.json", good="truthmap"),
    Slot("an-eval", "scans log", "log", "scans {IN} {poses} --stats out.json"),
    Slot("an-eval", "scans trajectory", "poses", "scans {log} {IN} --stats out.json"),
    Slot("an-extract", "formula", "formula", "{IN} {response} -o out.csv",
         expect={"cut": (2, fixtures._at("formula-cut.smt2"),
                         r"the formula has no \(check-sat\): no response can answer it")}),
    Slot("an-extract", "response", "response", "{formula} {IN} -o out.csv"),
    Slot("an-localize", "map", "map",
         "{IN} {roomlog} --initial 0.6,0.6,0 -o out.csv --particles-out p.csv", good="room"),
    Slot("an-localize", "log", "roomlog",
         "{room} {IN} --initial 0.6,0.6,0 -o out.csv --particles-out p.csv"),
    Slot("an-plan", "map", "map", "{IN} --start 0.5,0.5 --goal 1.5,1.5 -o out.csv --stats s.json"),
    Slot("an-plan", "obstacles", "obstacles",
         "--algo visgraph --obstacles {IN} --start 0.5,0.5 --goal 1.5,1.5 -o out.csv"),
    Slot("an-plan", "scen", "scen", "--scen {IN} --per-query out.csv --stats s.json"),
    Slot("an-render", "map", "map", "{IN} -o out.png"),
    Slot("an-render", "obstacles", "obstacles", "{map} --obstacles {IN} -o out.png"),
    Slot("an-render", "highlight", "obstacles", "{map} --highlight {IN} -o out.png"),
    Slot("an-render", "plan", "plan", "{map} --plan {IN} -o out.png"),
    Slot("an-render", "trajectory", "truth", "{map} --trajectory {IN} -o out.png"),
    Slot("an-render", "particles", "particles", "{map} --particles {IN} -o out.png"),
    Slot("an-sim", "explore world", "map",
         "explore {IN} --start 0.5,0.5,0 --duration 2 -o out.clf --truth t.csv"),
    Slot("an-sim", "follow world", "map",
         "follow {IN} {plan} --radius 0.05 -o out.clf --truth t.csv"),
    Slot("an-sim", "follow plan", "plan",
         "follow {map} {IN} --radius 0.05 -o out.clf --truth t.csv"),
    Slot("an-sim", "corrupt log", "log", "corrupt {IN} -o out.clf --truth t.csv"),
    Slot("an-sim", "corrupt world", "map", "corrupt {roomlog} --world {IN} -o out.clf --truth t.csv",
         good="room"),
    Slot("an-sim", "params", "params",
         "explore {map} --start 0.5,0.5,0 --duration 2 --params {IN} -o out.clf"),
    Slot("an-slam", "log", "log", "{IN} -o out.yaml --trajectory t.csv"),
    Slot("an-slam", "poses", "poses", "{log} --poses {IN} -o out.yaml"),
    Slot("an-bench", "jobs scen", "scen", "jobs --scen {IN} --algo astar -o out.txt"),
    Slot("an-bench", "jobs map", "map", "jobs --map {IN} --random 2 --algo astar -o out.txt"),
    Slot("an-bench", "jobs pairs", "pairs", "jobs --pairs {IN} --algo astar -o out.txt",
         na={"map-missing": "jobs only writes the lines: each job's run reads its map"}),
    Slot("an-bench", "run map", "map",
         "run --map {IN} --query 0 --start 0.5,0.5 --goal 1.5,1.5 --no-time -o out.csv"),
    Slot("an-bench", "merge rows", "rows", "merge {IN} -o out.csv", na={"empty file": NO_ROWS}),
    Slot("an-bench", "summary rows", "rows", "summary {IN} -o out.md", na={"empty file": NO_ROWS}),
    Slot("an-solve", "formula", "formula", "{IN} -o out.txt",
         na={n: SOLVE_NA for n in ("no-header", "steps-abc", "start-nan", "steps-0", "no-goal",
                                   "steps-999999")},
         expect={"empty file": (2, re.escape("in/formula-empty.smt2"), r"no \(check-sat\)"),
                 "binary garbage": (2, re.escape("in/formula-binary.smt2"), r"no \(check-sat\)"),
                 "cut": (2, re.escape("in/formula-cut.smt2"), r"no \(check-sat\)")}),
]

# Bad option values and values out of range that only the command line carries (or that only
# make sense to one tool): tool, class, name, arguments, exit, and the message after "an-X: ".
E = "error: "
OPTIONS = [
    ("an-analyze", "option", "unknown --method", "{map} --method bogus -o out.csv", 2,
     E + ".*--method.*bogus"),
    ("an-analyze", "option", "--max-overcover -0.5", "{map} --max-overcover -0.5 -o out.csv", 2,
     E + "--max-overcover: "),
    ("an-analyze", "option", "unknown --unknown", "{map} --unknown maybe -o out.csv", 2,
     E + "--unknown"),
    ("an-bench", "option", "unknown subcommand", "bogus -o out.txt", 2,
     E + "A subcommand is required"),
    ("an-bench", "option", "jobs unknown --algo", "jobs --scen {scen} --algo bogus -o out.txt", 2,
     E + ".*bogus"),
    ("an-bench", "option", "jobs --random -1", "jobs --map {map} --random -1 -o out.txt", 2,
     E + "--random"),
    ("an-bench", "option", "jobs --random 1e9", "jobs --map {map} --random 1000000000 -o out.txt",
     2, E + r"--random: must be a number in \[0, 100000\]"),
    ("an-bench", "option", "jobs --repeat 0", "jobs --scen {scen} --repeat 0 -o out.txt", 2,
     E + "--repeat"),
    ("an-bench", "option", "run --inflate -1", "run --map {map} --query 0 --start 0.5,0.5 "
     "--goal 1.5,1.5 --inflate -1 -o out.csv", 2, E + "--inflate"),
    ("an-bench", "nan", "run --start nan,0.5", "run --map {map} --query 0 --start nan,0.5 "
     "--goal 1.5,1.5 -o out.csv", 2, E + "--start"),
    ("an-bench", "option", "summary unknown --reference", "summary {rows} --reference bogus "
     "-o out.md", 2, E + ".*bogus"),
    ("an-check", "option", "--inflate -1", "{map} {plan} --inflate -1", 2, E + "--inflate"),
    ("an-check", "option", "--tolerance -1", "{map} {plan} --tolerance -1", 2, E + "--tolerance"),
    ("an-check", "nonnumber", "--start abc", "{map} {plan} --start abc", 2, E + "--start.*abc"),
    ("an-check", "nan", "--goal nan,1", "{map} {plan} --goal nan,1", 2, E + "--goal.*nan"),
    ("an-check", "range", "plan point outside the map",
     "{map} {IN:plan-outside.csv:i,x,y|0,0.5,0.5|1,5,5} --inflate 0.05", 1,
     re.escape("in/plan-outside.csv") + ": invalid: .*"),
    ("an-encode", "option", "--steps -1", "{obstacles} --start 0.5,0.5 --goal 1.5,1.5 --steps -1 "
     "--max-step 1 --inflate 0.05 -o out.smt2", 2, E + "--steps"),
    ("an-encode", "option", "--steps 0", "{obstacles} --start 0.5,0.5 --goal 1.5,1.5 --steps 0 "
     "--max-step 1 --inflate 0.05 -o out.smt2", 2, E + "--steps"),
    ("an-encode", "option", "--max-step 0", "{obstacles} --start 0.5,0.5 --goal 1.5,1.5 --steps 4 "
     "--max-step 0 --inflate 0.05 -o out.smt2", 2, E + "--max-step"),
    ("an-encode", "option", "--inflate -1", "{obstacles} --start 0.5,0.5 --goal 1.5,1.5 --steps 4 "
     "--max-step 1 --inflate -1 -o out.smt2", 2, E + "--inflate"),
    ("an-encode", "option", "--margin -1", "{obstacles} --start 0.5,0.5 --goal 1.5,1.5 --steps 4 "
     "--max-step 1 --inflate 0.05 --margin -1 -o out.smt2", 2, E + "--margin"),
    ("an-encode", "option", "unknown --encoding", "{obstacles} --start 0.5,0.5 --goal 1.5,1.5 "
     "--steps 4 --max-step 1 --inflate 0.05 --encoding bogus -o out.smt2", 2, E + ".*bogus"),
    ("an-encode", "option", "unknown --objective", "{obstacles} --start 0.5,0.5 --goal 1.5,1.5 "
     "--steps 4 --max-step 1 --inflate 0.05 --objective bogus -o out.smt2", 2,
     E + ".*(--objective|bogus)"),
    ("an-encode", "option", "--polygon 2", "{obstacles} --start 0.5,0.5 --goal 1.5,1.5 --steps 4 "
     "--max-step 1 --inflate 0.05 --objective length --polygon 2 -o out.smt2", 2, E + "--polygon"),
    ("an-encode", "nan", "--start nan,0.5", "{obstacles} --start nan,0.5 --goal 1.5,1.5 --steps 4 "
     "--max-step 1 --inflate 0.05 -o out.smt2", 2, E + "--start.*nan"),
    ("an-encode", "nonnumber", "--bounds a,b,c,d", "{obstacles} --start 0.5,0.5 --goal 1.5,1.5 "
     "--steps 4 --max-step 1 --inflate 0.05 --bounds a,b,c,d -o out.smt2", 2, E + "--bounds"),
    ("an-encode", "range", "--bounds inverted", "{obstacles} --start 0.5,0.5 --goal 1.5,1.5 "
     "--steps 4 --max-step 1 --inflate 0.05 --bounds 2,2,0,0 -o out.smt2", 2, E + ".*bounds"),
    ("an-encode", "range", "start inside an obstacle", "{obstacles} --start 1.05,0.5 --goal 1.5,1.5 "
     "--steps 4 --max-step 1 --inflate 0.05 -o out.smt2", 2, E + ".*start"),
    ("an-encode", "range", "goal outside the bounds", "{obstacles} --start 0.5,0.5 --goal 5,5 "
     "--steps 4 --max-step 1 --inflate 0.05 -o out.smt2", 2, E + ".*goal"),
    ("an-eval", "option", "unknown subcommand", "bogus {est} {truth}", 2,
     E + "A subcommand is required"),
    ("an-eval", "option", "unknown --align", "traj {est} {truth} --align bogus -o out.csv", 2,
     E + "--align"),
    ("an-eval", "option", "--delta 0", "traj {est} {truth} --delta 0 -o out.csv", 2, E + "--delta"),
    ("an-eval", "option", "--max-dt -1", "traj {est} {truth} --max-dt -1 -o out.csv", 2,
     E + "--max-dt"),
    ("an-eval", "nonnumber", "--converged abc", "traj {est} {truth} --converged abc -o out.csv", 2,
     E + "--converged"),
    ("an-eval", "option", "map --tolerance -1", "map {estmap} {truthmap} --tolerance -1", 2,
     E + "--tolerance"),
    ("an-eval", "nan", "map --transform nan,0,0", "map {estmap} {truthmap} --transform nan,0,0", 2,
     E + "--transform"),
    ("an-eval", "option", "scans --neighbours 0", "scans {log} {poses} --neighbours 0", 2,
     E + "--neighbours"),
    ("an-eval", "option", "scans --resolution 0", "scans {log} {poses} --resolution 0", 2,
     E + "--resolution"),
    ("an-eval", "option", "scans --max-dt -1", "scans {log} {poses} --max-dt -1", 2, E + "--max-dt"),
    ("an-extract", "option", "both stdin", "- - -o out.csv", 2, E + ".*stdin"),
    ("an-localize", "nonnumber", "--initial abc", "{room} {roomlog} --initial abc -o out.csv", 2,
     E + "--initial"),
    ("an-localize", "nan", "--initial nan,0.6,0", "{room} {roomlog} --initial nan,0.6,0 -o out.csv",
     2, E + "--initial"),
    ("an-localize", "range", "--initial outside the map",
     "{room} {roomlog} --initial 50,50,0 -o out.csv", 2, E + ".*(--initial|outside)"),
    ("an-localize", "option", "--particles-every -1",
     "{room} {roomlog} --initial 0.6,0.6,0 --particles-every -1 --particles-out p.csv -o out.csv",
     2, E + "--particles-every"),
    ("an-localize", "option", "--min-particles -1",
     "{room} {roomlog} --initial 0.6,0.6,0 --min-particles -1 -o out.csv", 2,
     E + "--min-particles"),
    ("an-localize", "option", "--max-particles 0",
     "{room} {roomlog} --initial 0.6,0.6,0 --max-particles 0 -o out.csv", 2,
     E + "--max-particles"),
    ("an-localize", "option", "unknown --laser-model",
     "{room} {roomlog} --initial 0.6,0.6,0 --laser-model bogus -o out.csv", 2,
     E + "--laser-model"),
    ("an-localize", "option", "--beams 0", "{room} {roomlog} --initial 0.6,0.6,0 --beams 0 -o out.csv",
     2, E + "--beams"),
    ("an-localize", "option", "--skip -1", "{room} {roomlog} --initial 0.6,0.6,0 --skip -1 -o out.csv",
     2, E + "--skip"),
    ("an-localize", "option", "--alpha -1,0,0,0",
     "{room} {roomlog} --initial 0.6,0.6,0 --alpha -1,0,0,0 -o out.csv", 2, E + "--alpha"),
    ("an-localize", "option", "--z-hit -1",
     "{room} {roomlog} --initial 0.6,0.6,0 --z-hit -1 -o out.csv", 2, E + "--z-hit"),
    ("an-plan", "option", "unknown --algo", "{map} --start 0.5,0.5 --goal 1.5,1.5 --algo bogus "
     "-o out.csv", 2, E + ".*bogus"),
    ("an-plan", "option", "--inflate -1", "{map} --start 0.5,0.5 --goal 1.5,1.5 --inflate -1 "
     "-o out.csv", 2, E + "--inflate"),
    ("an-plan", "option", "--cell 0", "{map} --start 0.5,0.5 --goal 1.5,1.5 --cell 0 -o out.csv", 2,
     E + "--cell"),
    ("an-plan", "option", "--connect 6", "{map} --start 0.5,0.5 --goal 1.5,1.5 --connect 6 "
     "-o out.csv", 2, E + "--connect"),
    ("an-plan", "option", "unknown --param", "{map} --start 0.5,0.5 --goal 1.5,1.5 --param bogus=1 "
     "-o out.csv", 2, E + ".*bogus"),
    ("an-plan", "nonnumber", "--start abc", "{map} --start abc --goal 1.5,1.5 -o out.csv", 2,
     E + "--start.*abc"),
    ("an-plan", "nan", "--goal inf,1", "{map} --start 0.5,0.5 --goal inf,1 -o out.csv", 2,
     E + "--goal.*inf"),
    ("an-plan", "range", "start inside an obstacle", "{map} --start 1.05,0.5 --goal 1.5,1.5 "
     "-o out.csv", 2, E + ".*start"),
    ("an-plan", "range", "start outside the map", "{map} --start 5,5 --goal 1.5,1.5 -o out.csv", 2,
     E + ".*start"),
    ("an-plan", "range", "goal inside an obstacle", "{map} --start 0.5,0.5 --goal 1.05,1.9 "
     "-o out.csv", 2, E + ".*goal"),
    ("an-plan", "range", "goal outside the map", "{map} --start 0.5,0.5 --goal -1,1 -o out.csv", 2,
     E + ".*goal"),
    ("an-plan", "range", "visgraph start inside an obstacle", "--algo visgraph --obstacles "
     "{obstacles} --start 1.05,0.5 --goal 1.5,1.5 -o out.csv", 2, E + ".*start"),
    ("an-plan", "option", "smt --steps -1", "{map} --algo smt --start 0.5,0.5 --goal 1.5,1.5 "
     "--max-step 1 --steps -1 -o out.csv", 2, E + "--steps"),
    ("an-plan", "option", "smt --max-step -1", "{map} --algo smt --start 0.5,0.5 --goal 1.5,1.5 "
     "--max-step -1 -o out.csv", 2, E + ".*--max-step"),
    ("an-plan", "option", "smt --timeout -1", "{map} --algo smt --start 0.5,0.5 --goal 1.5,1.5 "
     "--max-step 1 --timeout -1 -o out.csv", 2, E + "--timeout"),
    ("an-plan", "range", "smt start inside an obstacle", "{map} --algo smt --start 1.05,0.5 "
     "--goal 1.5,1.5 --max-step 1 -o out.csv", 2, E + ".*start"),
    ("an-plan", "option", "--scen --tolerance -1", "--scen {scen} --tolerance -1", 2,
     E + "--tolerance"),
    ("an-render", "option", "--scale -1", "{map} --scale -1 -o out.png", 2, E + "--scale"),
    ("an-render", "option", "--scale 100", "{map} --scale 100 -o out.png", 2, E + "--scale"),
    ("an-render", "option", "--inflate -1", "{map} --inflate -1 -o out.png", 2, E + "--inflate"),
    ("an-render", "option", "unknown colour", "{map} --plan {plan}:purple -o out.png", 2,
     E + ".*purple"),
    ("an-render", "option", "--trajectory :red", "{map} --trajectory :red -o out.png", 2,
     E + "--trajectory"),
    ("an-sim", "option", "unknown subcommand", "bogus {map} -o out.clf", 2,
     E + "A subcommand is required"),
    ("an-sim", "nonnumber", "explore --start abc", "explore {map} --start abc -o out.clf", 2,
     E + "--start"),
    ("an-sim", "nan", "explore --start nan,0.5,0", "explore {map} --start nan,0.5,0 -o out.clf", 2,
     E + "--start"),
    ("an-sim", "range", "explore start inside an obstacle",
     "explore {map} --start 1.05,0.5,0 --duration 2 -o out.clf", 2, E + ".*start"),
    ("an-sim", "range", "explore start outside the map",
     "explore {map} --start 5,5,0 --duration 2 -o out.clf", 2, E + ".*start"),
    ("an-sim", "option", "explore --radius -1",
     "explore {map} --start 0.5,0.5,0 --radius -1 -o out.clf", 2, E + "--radius"),
    ("an-sim", "option", "explore --beams 0", "explore {map} --start 0.5,0.5,0 --beams 0 -o out.clf",
     2, E + "--beams"),
    ("an-sim", "option", "explore --duration -1",
     "explore {map} --start 0.5,0.5,0 --duration -1 -o out.clf", 2, E + "--duration"),
    ("an-sim", "option", "explore --coverage 2",
     "explore {map} --start 0.5,0.5,0 --coverage 2 -o out.clf", 2, E + "--coverage"),
    ("an-sim", "option", "explore --belief-resolution 0",
     "explore {map} --start 0.5,0.5,0 --belief-resolution 0 -o out.clf", 2,
     E + "--belief-resolution"),
    ("an-sim", "option", "unknown --policy",
     "explore {map} --start 0.5,0.5,0 --policy bogus -o out.clf", 2, E + ".*bogus"),
    ("an-sim", "option", "explore --dropout 2",
     "explore {map} --start 0.5,0.5,0 --dropout 2 -o out.clf", 2, E + "--dropout"),
    ("an-sim", "option", "follow --lookahead -1",
     "follow {map} {plan} --radius 0.05 --lookahead -1 -o out.clf", 2, E + "--lookahead"),
    ("an-sim", "option", "follow --tolerance -1",
     "follow {map} {plan} --radius 0.05 --tolerance -1 -o out.clf", 2, E + "--tolerance"),
    ("an-sim", "option", "follow --stall-time -1",
     "follow {map} {plan} --radius 0.05 --stall-time -1 -o out.clf", 2, E + "--stall-time"),
    ("an-sim", "option", "follow --duration -1",
     "follow {map} {plan} --radius 0.05 --duration -1 -o out.clf", 2, E + "--duration"),
    ("an-sim", "range", "follow plan point outside the map",
     "follow {map} {IN:plan-far.csv:i,x,y|0,0.5,0.5|1,5,5} --radius 0.05 -o out.clf", 1,
     re.escape("in/plan-far.csv") + ": collision at "),
    ("an-sim", "range", "follow plan start inside an obstacle",
     "follow {map} {IN:plan-wall.csv:i,x,y|0,1.05,0.5|1,1.5,1.5} --radius 0.05 -o out.clf", 2,
     E + ".*start"),
    ("an-sim", "option", "corrupt --odom-origin bogus", "corrupt {log} --odom-origin bogus -o out.clf",
     2, E + "--odom-origin"),
    ("an-sim", "nonnumber", "corrupt --seed abc", "corrupt {log} --seed abc -o out.clf", 2,
     E + ".*--seed"),
    ("an-sim", "option", "corrupt --range-noise without --world",
     "corrupt {log} --range-noise 0.02 -o out.clf", 2, E + "--range-noise needs --world"),
    ("an-sim", "option", "corrupt --world --range-noise -1",
     "corrupt {log} --world {map} --range-noise -1 -o out.clf", 2, E + "--range-noise"),
    ("an-sim", "range", "corrupt reference pose inside a wall of the world",
     "corrupt {IN:wall.log:FLASER 3 1 1 1 1.05 0.5 0 1.05 0.5 0 10 host 10} --world {map} "
     "-o out.clf --truth t.csv", 2,
     E + re.escape("in/wall.log") + ":1: the reference laser pose .* lies in a solid cell of the world"),
    ("an-slam", "option", "--resolution 0", "{log} --resolution 0 -o out.yaml", 2,
     E + "--resolution"),
    ("an-slam", "option", "--resolution -1", "{log} --resolution -1 -o out.yaml", 2,
     E + "--resolution"),
    ("an-slam", "option", "unknown --param", "{log} --param bogus=1 -o out.yaml", 2, E + ".*bogus"),
    ("an-slam", "nonnumber", "--param value abc", "{log} --param max_range=abc -o out.yaml", 2,
     E + "--param max_range: expected a number"),
    ("an-slam", "option", "--max-dt -1", "{log} --poses {poses} --max-dt -1 -o out.yaml", 2,
     E + "--max-dt"),
    ("an-solve", "option", "--timeout -1", "{formula} --timeout -1 -o out.txt", 2, E + "--timeout"),
    ("an-solve", "option", "unknown --solver", "{formula} --solver no-such-solver-xyz -o out.txt", 2,
     E + ".*no-such-solver-xyz"),
    ("an-solve", "option", "--portfolio with an empty name", "{formula} --portfolio z3,, -o out.txt",
     2, E + "--portfolio"),
]

# An empty stdin ("-") where a tool reads one: the message names <stdin>.
STDIN = re.escape("<stdin>")
OPTIONS += [
    ("an-check", "empty", "plan on empty stdin", "{map} - --stats out.json", 2,
     E + STDIN + ":1: empty file: expected a header row"),
    ("an-encode", "empty", "obstacles on empty stdin", "- --start 0.5,0.5 --goal 1.5,1.5 "
     "--steps 4 --max-step 1 --inflate 0.05 -o out.smt2", 2,
     E + STDIN + ":1: empty file: expected a header row"),
    ("an-extract", "empty", "response on empty stdin", "{formula} - -o out.csv", 2,
     E + STDIN + ": no answer"),
    ("an-localize", "empty", "log on empty stdin", "{room} - --initial 0.6,0.6,0 -o out.csv", 2,
     E + STDIN + ": no laser scan"),
    ("an-sim", "empty", "follow plan on empty stdin", "follow {map} - -o out.clf", 2,
     E + STDIN + ":1: empty file: expected a header row"),
    ("an-sim", "empty", "corrupt log on empty stdin", "corrupt - -o out.clf", 2,
     E + STDIN + ": no FLASER"),
    ("an-solve", "empty", "formula on empty stdin", "- -o out.txt", 2,
     E + STDIN + r": no \(check-sat\)"),
]

# Outputs that cannot be written (a folder that does not exist): the error names the file, and
# no other output of the run is left behind (nothing appears unless everything does).
NODIR = re.escape("nodir/") + r"[^:]*: cannot (create|write)"
OPTIONS += [
    ("an-analyze", "output", "-o in a missing folder", "{map} -o nodir/out.csv", 2, E + NODIR),
    ("an-analyze", "output", "--stats in a missing folder", "{map} -o out.csv --stats nodir/s.json",
     2, E + NODIR),
    ("an-encode", "output", "-o in a missing folder", "{obstacles} --start 0.5,0.5 --goal 1.5,1.5 "
     "--steps 4 --max-step 1 --inflate 0.05 -o nodir/out.smt2", 2, E + NODIR),
    ("an-eval", "output", "--transform-out in a missing folder",
     "traj {est} {truth} -o out.csv --transform-out nodir/t.txt", 2, E + NODIR),
    ("an-eval", "output", "--stats in a missing folder",
     "traj {est} {truth} -o out.csv --stats nodir/s.json", 2, E + NODIR),
    ("an-extract", "output", "-o in a missing folder",
     "{formula} {response} -o nodir/out.csv --stats s.json", 2, E + NODIR),
    ("an-localize", "output", "--particles-out in a missing folder",
     "{room} {roomlog} --initial 0.6,0.6,0 -o out.csv --particles-out nodir/p.csv", 2, E + NODIR),
    ("an-localize", "output", "-o in a missing folder",
     "{room} {roomlog} --initial 0.6,0.6,0 -o nodir/out.csv --particles-out p.csv", 2, E + NODIR),
    ("an-plan", "output", "-o in a missing folder",
     "{map} --start 0.5,0.5 --goal 1.5,1.5 -o nodir/out.csv --stats s.json", 2, E + NODIR),
    ("an-plan", "output", "--stats in a missing folder",
     "{map} --start 0.5,0.5 --goal 1.5,1.5 -o out.csv --stats nodir/s.json", 2, E + NODIR),
    ("an-render", "output", "-o in a missing folder", "{map} -o nodir/out.png", 2, E + NODIR),
    ("an-sim", "output", "--truth in a missing folder",
     "explore {map} --start 0.5,0.5,0 --duration 2 -o out.clf --truth nodir/t.csv", 2, E + NODIR),
    ("an-sim", "output", "-o in a missing folder",
     "corrupt {log} -o nodir/out.clf --truth t.csv", 2, E + NODIR),
    ("an-slam", "output", "--trajectory in a missing folder",
     "{log} -o out.yaml --trajectory nodir/t.csv", 2, E + NODIR),
    ("an-slam", "output", "-o in a missing folder", "{log} -o nodir/out.yaml --trajectory t.csv", 2,
     E + NODIR),
    ("an-solve", "output", "-o in a missing folder", "{formula} -o nodir/out.txt --stats s.json", 2,
     E + NODIR),
    ("an-render", "output", "--stats in a missing folder", "{map} -o out.png --stats nodir/s.json", 2,
     E + NODIR),
    ("an-sim", "output", "--stats in a missing folder",
     "follow {map} {plan} --radius 0.05 -o out.clf --stats nodir/s.json", 2, E + NODIR),
    ("an-slam", "output", "--stats in a missing folder", "{log} -o out.yaml --stats nodir/s.json", 2,
     E + NODIR),
    ("an-localize", "output", "--stats in a missing folder",
     "{room} {roomlog} --initial 0.6,0.6,0 -o out.csv --stats nodir/s.json", 2, E + NODIR),
]

# --max-cells (issue 8): a map of more cells than the limit is refused from its header.
for _tool, _args in [("an-analyze", "{map} -o out.csv"), ("an-check", "{map} {plan}"),
                     ("an-eval", "map {map} {truthmap} --stats out.json"),
                     ("an-localize", "{map} {roomlog} --initial 0.5,0.5,0 -o out.csv"),
                     ("an-plan", "{map} --start 0.5,0.5 --goal 1.5,1.5 -o out.csv"),
                     ("an-render", "{map} -o out.png"),
                     ("an-sim", "explore {map} --start 0.5,0.5,0 -o out.clf"),
                     ("an-sim", "follow {map} {plan} -o out.clf")]:
    OPTIONS.append((_tool, "huge", "--max-cells 100 on a 400-cell map (%s)" % _args.split()[0],
                    _args + " --max-cells 100", 2,
                    E + re.escape("in/door.pgm") + r"(:\d+)?: .*exceeds the limit of 100 cells"))

SANITIZER = re.compile(r"AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|runtime error:"
                       r"|terminate called|Segmentation fault|core dumped|Aborted|stack trace",
                       re.I)

# A message quotes bad input; raw bytes from a binary file would garble the one line (app::OneLine
# escapes them).
CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f]")
NOT_UTF8 = "\ufffd"
PENDING = "pending: "  # a problem expected until a fix lands: the row reports XFAIL
MAX_MESSAGE = 300  # characters: one line that a person reads, not a dump
ECHO = "stderr: "  # not a problem: what the tool said, shown with the problems


@dataclass
class Row:
    tool: str
    slot: str
    cls: str
    name: str
    argv: list
    exit: int
    message: str  # regex for the whole stderr line (ok rows: None)
    outcome: str = "error"  # error | warn | ok | negative
    pending: str = ""
    na: str = ""  # not applicable: the reason


def inline_file(fx, spec):
    """{IN:name:line1|line2|...}: a small file written for one row."""
    _, name, body = spec.split(":", 2)
    return fx.write(name, body.replace("|", "\n") + "\n")


def expand(template, good, fx, inp=None):
    def sub(m):
        key = m.group(1)
        if key == "IN":
            return inp
        if key.startswith("IN:"):
            return inline_file(fx, key)
        return good[key]
    return re.sub(r"\{([^{}]+)\}", sub, template).split()


def build_rows(fx):
    good = fx.good()
    formats = {
        "map": fx.map_variants(),
        "plan": fx.plan_variants(),
        "obstacles": fx.obstacles_variants(),
        "est": fx.trajectory_variants("est.csv", "est"),
        "truth": fx.trajectory_variants("truth.csv", "truth"),
        "poses": fx.trajectory_variants("poses.csv", "poses"),
        "particles": fx.particles_variants(),
        "log": fx.carmen_variants("intel.log", "log"),
        "roomlog": fx.carmen_variants("room.clf", "roomlog"),
        "formula": fx.formula_variants(),
        "response": fx.response_variants(),
        "scen": fx.scen_variants(),
        "params": fx.params_variants(),
        "pairs": fx.pairs_variants(),
        "rows": fx.rows_variants(),
    }
    rows = []
    for s in SLOTS:
        rows.append(Row(s.tool, s.slot, "ok", "good inputs",
                        expand(s.args, good, fx, good[s.good or s.fmt]),
                        0, None, outcome="ok"))
        for v in formats[s.fmt]:
            na = (s.na or {}).get(v.name, "")
            exit_, where, what = v.exit, v.where, v.what
            if s.expect and v.name in s.expect:
                exit_, where, what = s.expect[v.name]
            kind = "warning" if v.outcome == "warn" else "error"
            message = None if v.outcome == "ok" else "%s: %s: %s: %s" % (re.escape(s.tool), kind,
                                                                         where, what)
            rows.append(Row(s.tool, s.slot, v.cls, v.name, expand(s.args, good, fx, v.path), exit_,
                            message, outcome=v.outcome, na=na,
                            pending=(s.pending or {}).get(v.name, "")))
    for tool, cls, name, args, exit_, message, *pending in OPTIONS:
        outcome = "negative" if exit_ == 1 else "error"
        rows.append(Row(tool, "options", cls, name, expand(args, good, fx), exit_,
                        re.escape(tool) + ": " + message, outcome=outcome,
                        pending=pending[0] if pending else ""))
    return rows


def leftovers(folder):
    """Files in a run's folder besides the `in` link, relative paths."""
    found = []
    for base, dirs, files in os.walk(folder):
        if base == folder and "in" in dirs:
            dirs.remove("in")
        for f in files + [d for d in dirs if not os.listdir(os.path.join(base, d))]:
            rel = os.path.relpath(os.path.join(base, f), folder)
            if rel != "in":
                found.append(rel)
    return sorted(found)


def run_row(row, bin_dir, fixture_dir, scratch):
    """Runs one row; returns a list of problems (empty: it passed)."""
    folder = tempfile.mkdtemp(dir=scratch)
    os.symlink(fixture_dir, os.path.join(folder, "in"))
    try:
        p = subprocess.run([os.path.join(bin_dir, row.tool)] + row.argv, cwd=folder,
                           stdin=subprocess.DEVNULL, capture_output=True, timeout=120)
        status = p.returncode
        stderr = p.stderr.decode("utf-8", "replace")
        stdout = p.stdout.decode("utf-8", "replace")
    except subprocess.TimeoutExpired:
        shutil.rmtree(folder, ignore_errors=True)
        return ["timed out after 120 s"]
    except FileNotFoundError:
        shutil.rmtree(folder, ignore_errors=True)
        return ["no binary %s in %s (not built?)" % (row.tool, bin_dir)]
    problems = []
    lines = [l for l in stderr.split("\n") if l]
    files = leftovers(folder)
    shutil.rmtree(folder, ignore_errors=True)
    if status < 0 or status >= 128:
        problems.append("crashed (status %d)" % status)
    if SANITIZER.search(stderr):
        problems.append("crash report on stderr")
    if CONTROL.search(stderr):
        problems.append("control characters on stderr (echoed input bytes)")
    if NOT_UTF8 in stderr:
        problems.append("bytes that are no UTF-8 on stderr (echoed input bytes)")
    if status != row.exit:
        problems.append("exit %d, expected %d" % (status, row.exit))
    temps = [f for f in files if ".tmp." in f]
    if temps:
        problems.append("temporary files left: " + " ".join(temps))
    if row.outcome in ("ok", "warn", "negative"):
        if row.outcome != "negative" and not [f for f in files if ".tmp." not in f]:
            problems.append("no output file written")
        if row.outcome == "warn" and not any(re.match(row.message, l) for l in lines):
            problems.append("no warning matching /%s/" % row.message)
        if row.outcome == "negative":
            if len(lines) != 1 or not re.match(row.message, lines[0]):
                problems.append("stderr is not one line matching /%s/" % row.message)
        if problems and lines:
            problems.append(ECHO + " | ".join(lines[:3]))
        return problems
    if files:
        problems.append("output left behind: " + " ".join(files))
    if stdout:
        problems.append("stdout not empty: %r" % stdout[:80])
    if len(lines) != 1:
        problems.append("%d stderr lines, expected 1" % len(lines))
    if lines and len(lines[0]) > MAX_MESSAGE:
        problems.append("a message of %d characters" % len(lines[0]))
    if not lines or not re.match(r"^%s: error: " % re.escape(row.tool), lines[0]):
        problems.append("stderr does not start with '%s: error: '" % row.tool)
    elif not re.match(row.message, lines[0]):
        problems.append("message does not match /%s/" % row.message)
    if problems and lines:
        problems.append(ECHO + " | ".join(lines[:3]))
    return problems


def verdict(row, problems):
    """'pass', 'xfail' (only expected problems, or a pending row) or 'fail'."""
    if not problems:
        return "pass"
    if row.pending or all(p.startswith((PENDING, ECHO)) for p in problems):
        return "xfail"
    return "fail"


def summary(results, tools):
    """tool x class: pass, FAIL (failed/rows), xfail, n.a."""
    head = "%-12s" % "" + " ".join("%*s" % (max(len(c), 6), c) for c in CLASSES)
    out = [head]
    for tool in tools:
        cells = []
        for c in CLASSES:
            rs = [r for r in results if r[0].tool == tool and r[0].cls == c and not r[0].na]
            failed = [r for r in rs if verdict(*r) == "fail"]
            xfail = [r for r in rs if verdict(*r) == "xfail"]
            text = ("n.a." if not rs else "FAIL%d/%d" % (len(failed), len(rs)) if failed
                    else "xfail" if xfail else "pass")
            cells.append("%*s" % (max(len(c), 6), text))
        out.append("%-12s" % tool + " ".join(cells))
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", required=True, help="folder of the an-* binaries")
    ap.add_argument("--tool", action="append", help="only this tool (repeatable)")
    ap.add_argument("--class", dest="cls", action="append", help="only this class (repeatable)")
    ap.add_argument("--list", action="store_true", help="print the rows, run nothing")
    ap.add_argument("--check-tools", action="store_true",
                    help="only check that every cmd/an-*.cpp has rows, run nothing")
    ap.add_argument("-v", "--verbose", action="store_true", help="print every row")
    a = ap.parse_args()
    bin_dir = os.path.abspath(a.bin)
    scratch = tempfile.mkdtemp(prefix="badinput-")
    try:
        fixture_dir = os.path.join(scratch, "fixtures")
        rows = build_rows(fixtures.Fixtures(fixture_dir))
        if a.check_tools:
            cmd = os.path.join(fixtures.ROOT, "cmd")
            tools = sorted(f[:-4] for f in os.listdir(cmd) if re.match(r"an-.*\.cpp$", f))
            missing = [t for t in tools if t not in {r.tool for r in rows}]
            for t in missing:
                print("%s (cmd/%s.cpp) has no rows in the bad-input matrix" % (t, t))
            print("%d tools, %d without rows" % (len(tools), len(missing)))
            return 1 if missing else 0
        unknown = [t for t in a.tool or [] if t not in {r.tool for r in rows}]
        if unknown:
            print("no rows for " + " ".join(unknown))
            return 1
        rows = [r for r in rows if (not a.tool or r.tool in a.tool) and (not a.cls or r.cls in a.cls)]
        if a.list:
            for r in rows:
                print("%s\t%s\t%s\t%s\t%s\t%d\t%s" % (r.tool, r.slot, r.cls, r.name,
                      " ".join(r.argv), r.exit, r.na and "n.a.: " + r.na or r.message or ""))
            return 0
        results = []
        for r in rows:
            if r.na:
                results.append((r, []))
                continue
            problems = run_row(r, bin_dir, fixture_dir, scratch)
            results.append((r, problems))
            label = {"pass": "ok", "xfail": "XFAIL", "fail": "FAIL"}[verdict(r, problems)]
            if problems or a.verbose:
                print("%-5s %s [%s] %s: %s" % (label, r.tool, r.slot, r.cls, r.name))
                print("      %s %s" % (r.tool, " ".join(r.argv)))
                for p in problems:
                    print("      - " + p)
                if problems and r.pending:
                    print("      (pending: %s)" % r.pending)
            elif r.pending:
                print("XPASS %s %s: %s: remove its pending mark" % (r.tool, r.cls, r.name))
        tools = sorted({r.tool for r in rows})
        print()
        print(summary(results, tools))
        ran = [r for r in results if not r[0].na]
        failed = [r for r in ran if verdict(*r) == "fail"]
        xfail = [r for r in ran if verdict(*r) == "xfail"]
        print("\n%d rows (%d n.a.), %d tools x %d classes: %d passed, %d failed, %d xfail"
              % (len(results), len(results) - len(ran), len(tools), len(CLASSES),
                 len(ran) - len(failed) - len(xfail), len(failed), len(xfail)))
        return 1 if failed else 0
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
