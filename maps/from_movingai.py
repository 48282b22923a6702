#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""A MovingAI grid map (.map) as a ROS map_server world (PGM + YAML) at a chosen cell size.

usage: maps/from_movingai.py MAP.map --resolution R [--crop COLS,ROWS] [--subcells N] -o OUT.yaml

Cells '.', 'G', 'S' are free (254), '@', 'O', 'T', 'W' blocked (0), as DESIGN.md reads them;
row 0 of the .map is the top of the picture, so the PGM keeps its row order. The world is the
grid scaled to R metres per cell with its origin at (0, 0).

--crop keeps the top-left COLS x ROWS cells and walls in the cut edges (a closed building of a
size a simulated exploration finishes). --subcells draws each cell as N x N pixels of R / N
metres: a one-cell doorway at R = 1 m is then a 1 m gap that a planner working on the world's
own cells can pass (at one pixel per cell, inflating its walls by the robot closes it).
"""
import argparse
import os
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("map")
    ap.add_argument("--resolution", type=float, required=True)
    ap.add_argument("--crop", help="COLS,ROWS: keep the top-left cells, walled in")
    ap.add_argument("--subcells", type=int, default=1, help="pixels per cell side")
    ap.add_argument("-o", "--output", required=True)
    a = ap.parse_args()
    if not a.resolution > 0:
        sys.exit("from_movingai: --resolution must be positive")
    if a.subcells < 1:
        sys.exit("from_movingai: --subcells must be at least 1")
    with open(a.map) as f:
        lines = f.read().splitlines()
    header = {}
    k = 0
    while k < len(lines) and lines[k].strip() != "map":
        parts = lines[k].split()
        if len(parts) == 2:
            header[parts[0]] = parts[1]
        k += 1
    if k == len(lines) or "width" not in header or "height" not in header:
        sys.exit(f"from_movingai: {a.map}: not a MovingAI map (no 'map' line or size)")
    w, h = int(header["width"]), int(header["height"])
    rows = lines[k + 1:k + 1 + h]
    if len(rows) != h or any(len(r) < w for r in rows):
        sys.exit(f"from_movingai: {a.map}: expected {h} rows of {w} cells")
    rows = [r[:w] for r in rows]
    if a.crop:
        try:
            cw, ch = (int(v) for v in a.crop.split(","))
        except ValueError:
            sys.exit(f"from_movingai: --crop: expected COLS,ROWS, got '{a.crop}'")
        if not (3 <= cw <= w and 3 <= ch <= h):
            sys.exit(f"from_movingai: --crop: {cw},{ch} is not within 3,3 and the map's {w},{h}")
        w, h = cw, ch
        rows = ["@" * w] + ["@" + r[1:w - 1] + "@" for r in rows[1:h - 1]] + ["@" * w]
    n = a.subcells
    pixels = bytearray()
    for r in rows:
        line = b"".join((b"\xfe" if c in ".GS" else b"\x00") * n for c in r)
        pixels += line * n
    base = os.path.splitext(a.output)[0]
    with open(base + ".pgm", "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (w * n, h * n) + bytes(pixels))
    with open(a.output, "w") as f:
        f.write(f"image: {os.path.basename(base)}.pgm\nmode: trinary\nresolution: {a.resolution / n:g}\n"
                "origin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    print(f"from_movingai: {w} x {h} cells at {a.resolution} m -> {a.output}")


if __name__ == "__main__":
    main()
