#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""maps/from_movingai.py: a MovingAI map as a PGM/YAML world, whole, cropped (walled in) and
drawn at several pixels per cell; bad options exit non-zero with a message and write nothing.

usage: from_movingai_test.py SOURCE_DIR WORK_DIR
"""
import os
import subprocess
import sys

src, work = sys.argv[1], sys.argv[2]
script = os.path.join(src, "maps", "from_movingai.py")
tiny = os.path.join(src, "tests", "data", "movingai", "tiny.map")
os.makedirs(work, exist_ok=True)
failures = []


def check(what, ok):
    if not ok:
        failures.append(what)


def convert(name, *args):
    out = os.path.join(work, name + ".yaml")
    r = subprocess.run([sys.executable, script, tiny, *args, "-o", out], capture_output=True,
                       text=True)
    return r, out


def read_pgm(path):
    data = open(path, "rb").read()
    magic, w, h, maxval, pixels = data.split(maxsplit=4)
    assert magic == b"P5" and maxval == b"255"
    return int(w), int(h), pixels


def rows_of(map_path):
    lines = open(map_path).read().splitlines()
    return lines[lines.index("map") + 1:]


rows = rows_of(tiny)

# Whole: one pixel per cell, free '.' as 254, blocked '@' as 0, row 0 on top.
r, out = convert("whole", "--resolution", "0.5")
check("whole: exit 0", r.returncode == 0)
w, h, px = read_pgm(out[:-5] + ".pgm")
check("whole: 10 x 8 pixels", (w, h) == (10, 8))
check("whole: pixels follow the cells",
      all(px[j * w + i] == (254 if rows[j][i] == "." else 0) for j in range(h) for i in range(w)))
check("whole: resolution 0.5", "resolution: 0.5\n" in open(out).read())

# Cropped to 6 x 5 and walled in, 3 x 3 pixels per cell at 1 m: 0.333333 m pixels.
r, out = convert("crop", "--resolution", "1", "--crop", "6,5", "--subcells", "3")
check("crop: exit 0", r.returncode == 0)
w, h, px = read_pgm(out[:-5] + ".pgm")
check("crop: 18 x 15 pixels", (w, h) == (18, 15))
for j in range(5):
    for i in range(6):
        edge = i in (0, 5) or j in (0, 4)
        want = 0 if edge or rows[j][i] != "." else 254
        block = {px[(3 * j + b) * w + 3 * i + a] for a in range(3) for b in range(3)}
        check(f"crop: cell {i},{j} is {want} in all its 9 pixels", block == {want})
check("crop: resolution 1/3", "resolution: 0.333333\n" in open(out).read())

# Bad options: a clear message, a non-zero exit, no file written.
for name, args, needle in [
    ("bad-crop-size", ["--resolution", "1", "--crop", "11,5"], "--crop"),
    ("bad-crop-form", ["--resolution", "1", "--crop", "6"], "--crop"),
    ("bad-subcells", ["--resolution", "1", "--subcells", "0"], "--subcells"),
]:
    r, out = convert(name, *args)
    check(f"{name}: non-zero exit", r.returncode != 0)
    check(f"{name}: names the option", needle in r.stderr)
    check(f"{name}: no output", not os.path.exists(out) and not os.path.exists(out[:-5] + ".pgm"))

if failures:
    sys.exit("from_movingai_test: failed:\n  " + "\n  ".join(failures))
print("from_movingai_test: all checks passed")
