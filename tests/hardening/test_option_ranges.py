#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Every numeric option of every tool, at the extremes: 1e300, -1e300, 1e-300, 1e19, inf, nan,
2.2e8, 1e-9 and 1000000000 (inside the common range, so that the options' own checks and the
counts are tried).

A value the tool cannot honour must be refused before any work (exit 2, one error line naming
the option), and a value it accepts must give a sound run: it ends within the time limit, does
not crash, and writes no `inf` or `nan` into its outputs. The options are read from each
tool's --help (FLOAT and INT options), so that an option added later is swept too.

  test_option_ranges.py BIN_DIR [-v] [TOOL...]   (only these tools)
"""

import os
import re
import sys
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                "badinput"))
import common  # noqa: E402
import fixtures  # noqa: E402

VALUES = ["1e300", "-1e300", "1e-300", "1e19", "inf", "nan", "2.2e8", "1e-9", "1000000000"]
TIME_LIMIT = 20  # s; a good run of these base commands takes well under 2 s

# A good command per tool and subcommand (inputs under in/, as the bad-input matrix has them).
BASE = [
    ("an-analyze", "in/door.yaml -o out.csv"),
    ("an-check", "in/door.yaml in/plan.csv --inflate 0.05"),
    ("an-encode", "in/obstacles.csv --start 0.5,0.5 --goal 1.5,1.5 --steps 4 --max-step 1 "
                  "--inflate 0.05 -o out.smt2"),
    ("an-eval traj", "in/est.csv in/truth.csv -o out.csv"),
    ("an-eval map", "in/slam.yaml in/truth.yaml"),
    ("an-eval scans", "in/intel.log in/poses.csv -o out.csv"),
    ("an-localize", "in/room.yaml in/room.clf --initial 0.6,0.6,0 -o out.csv"),
    ("an-plan", "in/door.yaml --start 0.5,0.5 --goal 1.5,1.5 -o out.csv"),
    ("an-plan", "in/door.yaml --start 0.5,0.5 --goal 1.5,1.5 --algo smt --steps 4 --timeout 10 "
                "-o out.csv"),
    ("an-render", "in/door.yaml --plan in/plan.csv -o out.png"),
    ("an-sim explore", "in/door.yaml --start 0.5,0.5,0 --duration 2 -o out.clf --truth t.csv"),
    ("an-sim follow", "in/door.yaml in/plan.csv --radius 0.05 -o out.clf --truth t.csv"),
    ("an-sim corrupt", "in/intel.log -o out.clf --truth t.csv"),
    ("an-slam", "in/intel.log -o out.yaml --trajectory t.csv"),
    ("an-bench jobs", "--map in/door.yaml --random 2 --algo astar -o out.txt"),
    ("an-bench run", "--map in/door.yaml --query 0 --start 0.5,0.5 --goal 1.5,1.5 --no-time "
                     "-o out.csv"),
    ("an-solve", "in/f.smt2 -o out.txt"),
]

# Options whose values are not numbers the tool turns into sizes (none so far).
SKIP = {"--version"}


def numeric_options(tool, sub):
    """(option, type) for every FLOAT/INT option in the help of `tool [sub]`."""
    argv = [common.tool(tool)] + ([sub] if sub else []) + ["--help"]
    import subprocess
    text = subprocess.run(argv, capture_output=True, text=True).stdout
    found = []
    for line in text.splitlines():
        m = re.match(r"\s+(?:-\w,)?(--[\w-]+) (FLOAT|INT|UINT)\b", line)
        if m and m.group(1) not in SKIP:
            found.append((m.group(1), m.group(2)))
    return found


def with_value(base, option, value):
    """The base command with `option value` (replacing the base's own value of it)."""
    words = base.split()
    if option in words:
        k = words.index(option)
        words[k + 1] = value
    else:
        words += [option, value]
    return words


def sound_outputs(cwd):
    """Output files that contain an inf or nan (as text)."""
    bad = []
    for name in os.listdir(cwd):
        path = os.path.join(cwd, name)
        if name == "in" or not os.path.isfile(path) or name.endswith((".png", ".pgm")):
            continue
        with open(path, "rb") as f:
            text = f.read(1 << 20).decode(errors="replace").lower()
        if re.search(r"(?<![a-z_\-])(-?inf|nan)(?![a-z_])", text):
            bad.append(name)
    return bad


def one(case):
    tool, sub, base, option, value = case
    box = common.Sandbox("ranges")
    f = fixtures.Fixtures(os.path.join(box.cwd, "in"))
    f.good()
    argv = [tool] + ([sub] if sub else []) + with_value(base, option, value)
    r = common.run(box, argv, timeout=TIME_LIMIT)
    problems = []
    lines = [l for l in r.err.splitlines() if l.strip()]
    if r.code == -9:
        problems.append("still running after %d s" % TIME_LIMIT)
    elif r.code < 0 or r.code >= 4:
        problems.append("exit %d (a crash)" % r.code)
    elif r.code == 2:
        errors = [l for l in lines if re.match(r"an-[a-z]+: error: ", l)]
        if len(errors) != 1:
            problems.append("exit 2 without one error line: %r" % r.err[-300:])
    else:
        bad = sound_outputs(box.cwd)
        if bad:
            problems.append("accepted, and wrote inf/nan into %s" % " ".join(bad))
    common.survivors(r.tag, wait=0)
    name = "%s %s" % (" ".join(argv[:2] if sub else argv[:1]), " ".join([option, value]))
    if not problems:
        box.remove()
    return name, problems, r


def main():
    cases = []
    only = [a for a in sys.argv[2:] if a.startswith("an-")]
    for spec, base in BASE:
        tool, _, sub = spec.partition(" ")
        if only and tool not in only:
            continue
        for option, _ in numeric_options(tool, sub):
            for value in VALUES:
                cases.append((tool, sub, base, option, value))
    verbose = "-v" in sys.argv
    with ThreadPoolExecutor(max_workers=2) as pool:
        for name, problems, r in pool.map(one, cases):
            if problems or verbose:
                common.check(name, not problems, "; ".join(problems) + " [exit %d, %.1f s]" %
                             (r.code, r.seconds))
            else:
                common.check(name, True)
    common.finish()


if __name__ == "__main__":
    main()
