#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Generates the example worlds and the small test maps as PGM + YAML (map_server format).

    python3 maps/make_worlds.py            # writes maps/environment-{1,2} and tests/data/maps/*
    python3 maps/make_worlds.py --check    # also checks that a 0.2 m robot can reach every room

Deterministic: no randomness from the Python library, only a fixed linear congruential
generator, so the same script always writes the same bytes. Cells hold 0 free, 1 occupied,
2 unknown; the PGM uses 254 free, 0 occupied, 205 unknown and row 0 at the top (max y).
"""
import argparse
import math
import os
import sys

FREE, OCC, UNKNOWN = 0, 1, 2
PIXEL = {FREE: 254, OCC: 0, UNKNOWN: 205}
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


class Grid:
    """An occupancy grid; cell (i, j) counts columns from the left and rows from the bottom."""

    def __init__(self, width, height, res, fill=FREE, origin=(0.0, 0.0)):
        self.width, self.height, self.res, self.origin = width, height, res, origin
        self.cells = bytearray([fill]) * (width * height)

    def index_range(self, lo, hi, n, o):
        a = max(0, int(round((lo - o) / self.res)))
        b = min(n, int(round((hi - o) / self.res)))
        return a, b

    def rect(self, x0, y0, x1, y1, value=OCC):
        """Sets the cells of the box [x0, x1] x [y0, y1] (metres, snapped to cell edges)."""
        i0, i1 = self.index_range(x0, x1, self.width, self.origin[0])
        j0, j1 = self.index_range(y0, y1, self.height, self.origin[1])
        row = bytes([value]) * max(0, i1 - i0)
        for j in range(j0, j1):
            k = j * self.width
            self.cells[k + i0:k + i1] = row

    def disc(self, cx, cy, r, value=OCC):
        """Sets the cells whose centre lies within r of (cx, cy)."""
        ox, oy, res = self.origin[0], self.origin[1], self.res
        j0, j1 = self.index_range(cy - r - res, cy + r + res, self.height, oy)
        i0, i1 = self.index_range(cx - r - res, cx + r + res, self.width, ox)
        for j in range(j0, j1):
            y = oy + (j + 0.5) * res
            for i in range(i0, i1):
                x = ox + (i + 0.5) * res
                if (x - cx) ** 2 + (y - cy) ** 2 <= r * r:
                    self.cells[j * self.width + i] = value

    def clearance(self, x, y, reach=1.0):
        """Distance from (x, y) to the nearest blocked (occupied or unknown) cell square."""
        best = reach
        i0, i1 = self.index_range(x - reach, x + reach, self.width, self.origin[0])
        j0, j1 = self.index_range(y - reach, y + reach, self.height, self.origin[1])
        for j in range(j0, j1):
            cy0 = self.origin[1] + j * self.res
            dy = max(cy0 - y, 0.0, y - cy0 - self.res)
            if dy >= best:
                continue
            k = j * self.width
            for i in range(i0, i1):
                if self.cells[k + i] != FREE:
                    cx0 = self.origin[0] + i * self.res
                    dx = max(cx0 - x, 0.0, x - cx0 - self.res)
                    best = min(best, math.hypot(dx, dy))
        return best

    def write(self, yaml_path):
        base = os.path.splitext(yaml_path)[0]
        pgm_path = base + ".pgm"
        os.makedirs(os.path.dirname(yaml_path), exist_ok=True)
        lut = bytes(PIXEL.get(v, 205) for v in range(256))
        with open(pgm_path, "wb") as f:
            f.write(b"P5\n%d %d\n255\n" % (self.width, self.height))
            for j in range(self.height - 1, -1, -1):
                f.write(self.cells[j * self.width:(j + 1) * self.width].translate(lut))
        with open(yaml_path, "w") as f:
            f.write("image: %s\nmode: trinary\nresolution: %s\norigin: [%s, %s, 0]\nnegate: 0\n"
                    "occupied_thresh: 0.65\nfree_thresh: 0.196\n"
                    % (os.path.basename(pgm_path), fmt(self.res), fmt(self.origin[0]),
                       fmt(self.origin[1])))


def fmt(v):
    s = "%.9f" % v
    s = s.rstrip("0").rstrip(".")
    return "0" if s == "-0" else s


class Lcg:
    """A fixed 64-bit linear congruential generator (Knuth's MMIX constants)."""

    def __init__(self, seed):
        self.state = seed & 0xFFFFFFFFFFFFFFFF

    def uniform(self, lo, hi):
        self.state = (self.state * 6364136223846793005 + 1442695040888963407) & 0xFFFFFFFFFFFFFFFF
        return lo + (hi - lo) * ((self.state >> 11) / float(1 << 53))

    def choice(self, items):
        return items[min(int(self.uniform(0, len(items))), len(items) - 1)]


def shell(grid, x0, y0, x1, y1, wall):
    """Unknown outside, free floor [x0, x1] x [y0, y1] inside outer walls of thickness `wall`."""
    grid.rect(x0 - wall, y0 - wall, x1 + wall, y1 + wall, OCC)
    grid.rect(x0, y0, x1, y1, FREE)


def hwall(grid, y, x0, x1, doors, t=0.1):
    """A horizontal wall centred on y from x0 to x1, with doorways (a, b) left open."""
    edges = [x0] + [e for d in sorted(doors) for e in d] + [x1]
    for a, b in zip(edges[0::2], edges[1::2]):
        grid.rect(a, y - t / 2, b, y + t / 2)


def vwall(grid, x, y0, y1, doors, t=0.1):
    """A vertical wall centred on x from y0 to y1, with doorways (a, b) left open."""
    edges = [y0] + [e for d in sorted(doors) for e in d] + [y1]
    for a, b in zip(edges[0::2], edges[1::2]):
        grid.rect(x - t / 2, a, x + t / 2, b)


# ---------------------------------------------------------------------------------------------
# environment-1: a 10 m x 10 m floor with five rooms, 0.01 m cells.

ENV1_PAIRS = [  # (start, goal, what)
    ((1.0, 1.0), (9.0, 9.0), "room A (bottom left) to room E (top right)"),
    ((2.0, 4.6), (9.5, 0.9), "room A to room B (bottom right), through the A-B door"),
    ((2.0, 9.5), (6.0, 9.0), "room C (top left) to room D (top middle)"),
    ((3.5, 1.2), (6.5, 6.5), "room A to room D, through A-C-D or A-B-E-D"),
    ((1.0, 6.2), (10.0, 5.0), "room C to room B"),
    ((5.5, 4.5), (2.0, 6.5), "room B to room C"),
    ((9.5, 9.8), (1.0, 1.5), "room E to room A, corner to corner"),
]


def environment_1():
    g = Grid(1100, 1100, 0.01, UNKNOWN)
    shell(g, 0.5, 0.5, 10.5, 10.5, 0.1)
    hwall(g, 5.5, 0.5, 10.5, [(1.5, 2.5), (8.5, 9.5)])  # doors A-C and B-E
    vwall(g, 4.5, 0.5, 5.5, [(2.0, 3.0)])  # door A-B
    vwall(g, 4.0, 5.5, 10.5, [(8.0, 9.0)])  # door C-D
    vwall(g, 7.5, 5.5, 10.5, [(6.5, 7.6)])  # door D-E, 1.1 m
    # Room A: a table and a shelf on the left wall.
    g.rect(1.5, 3.0, 2.7, 3.8)
    g.rect(0.5, 3.8, 0.9, 5.0)
    # Room B: a round pillar, a shelf on the right wall, a table.
    g.disc(7.5, 3.0, 0.3)
    g.rect(10.1, 1.0, 10.5, 3.0)
    g.rect(5.5, 1.0, 6.5, 1.6)
    # Room C: a table and a cabinet in the top-left corner.
    g.rect(1.5, 7.5, 2.7, 8.5)
    g.rect(0.5, 10.1, 1.3, 10.5)
    # Room D: a long shelf on the top wall and a box.
    g.rect(4.5, 10.1, 7.0, 10.5)
    g.rect(5.5, 7.0, 6.1, 7.6)
    # Room E: a table and a pillar.
    g.rect(8.7, 6.3, 9.9, 7.0)
    g.disc(8.3, 8.3, 0.25)
    probes = [p for s, t, _ in ENV1_PAIRS for p in (s, t)]
    return g, probes


# ---------------------------------------------------------------------------------------------
# environment-2: 25 m x 20 m at 0.02 m, two crossing corridors and four wings of rooms.

class Room:
    def __init__(self, x0, y0, x1, y1):
        self.box = (x0, y0, x1, y1)
        self.keep_out = []  # boxes that furniture must not touch (door approaches)


def furnish(g, room, rng, count, shelves=True):
    """Places up to `count` tables, pillars and shelves in a room, keeping passages >= 0.6 m."""
    x0, y0, x1, y1 = room.box
    placed = []

    def fits(b, gap):
        for k in room.keep_out + placed:
            if b[0] < k[2] + gap and k[0] < b[2] + gap and b[1] < k[3] + gap and k[1] < b[3] + gap:
                return False
        return True

    for _ in range(count * 20):
        if len(placed) >= count:
            break
        kind = rng.choice(["table", "table", "pillar", "shelf"] if shelves else ["table", "pillar"])
        if kind == "shelf":
            length, depth = rng.uniform(1.0, 2.2), rng.uniform(0.3, 0.45)
            side = rng.choice("NSEW")
            if side in "NS":
                if x1 - x0 < length + 0.4:
                    continue
                a = rng.uniform(x0 + 0.2, x1 - 0.2 - length)
                b = (a, y1 - depth, a + length, y1) if side == "N" else (a, y0, a + length, y0 + depth)
            else:
                if y1 - y0 < length + 0.4:
                    continue
                a = rng.uniform(y0 + 0.2, y1 - 0.2 - length)
                b = (x1 - depth, a, x1, a + length) if side == "E" else (x0, a, x0 + depth, a + length)
            if fits(b, 0.7):
                g.rect(*b)
                placed.append(b)
            continue
        if kind == "pillar":
            r = rng.uniform(0.15, 0.3)
            w = h = 2 * r
        else:
            w, h = rng.uniform(0.6, 1.6), rng.uniform(0.5, 1.0)
            if rng.uniform(0, 1) < 0.5:
                w, h = h, w
        if x1 - x0 < w + 1.6 or y1 - y0 < h + 1.6:
            continue
        cx, cy = rng.uniform(x0 + 0.8 + w / 2, x1 - 0.8 - w / 2), rng.uniform(y0 + 0.8 + h / 2,
                                                                             y1 - 0.8 - h / 2)
        b = (cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2)
        if not fits(b, 0.7):
            continue
        if kind == "pillar":
            g.disc(cx, cy, w / 2)
        else:
            g.rect(*b)
        placed.append(b)


def door_keep_out(room, door, horizontal, depth=1.0):
    """Keeps the approach of a doorway (a, b) on a wall at coordinate c clear inside `room`."""
    (a, b), c = door
    if horizontal:
        room.keep_out.append((a - 0.3, c - depth, b + 0.3, c + depth))
    else:
        room.keep_out.append((c - depth, a - 0.3, c + depth, b + 0.3))


def wing(g, rng, x0, y0, x1, y1, cols, rows, corridor_y, corridor_x):
    """Rooms in a grid of cols x rows; doors to the corridors and between neighbours."""
    rooms = []
    xs = [x0 + (x1 - x0) * k / cols for k in range(cols + 1)]
    ys = [y0 + (y1 - y0) * k / rows for k in range(rows + 1)]
    grid = [[Room(xs[c] + 0.05, ys[r] + 0.05, xs[c + 1] - 0.05, ys[r + 1] - 0.05)
             for c in range(cols)] for r in range(rows)]
    for r in range(rows):
        for c in range(cols):
            rooms.append(grid[r][c])

    def door_at(lo, hi, width=1.0):
        a = rng.uniform(lo + 0.4, hi - 0.4 - width)
        return (a, a + width)

    # Walls between columns, each with a door per row in some of them.
    for c in range(1, cols):
        doors = []
        for r in range(rows):
            if rng.uniform(0, 1) < 0.5:
                d = door_at(ys[r], ys[r + 1])
                doors.append(d)
                door_keep_out(grid[r][c - 1], (d, xs[c]), False)
                door_keep_out(grid[r][c], (d, xs[c]), False)
        vwall(g, xs[c], y0, y1, doors)
    # Walls between rows, one door per column.
    for r in range(1, rows):
        doors = []
        for c in range(cols):
            d = door_at(xs[c], xs[c + 1])
            doors.append(d)
            door_keep_out(grid[r - 1][c], (d, ys[r]), True)
            door_keep_out(grid[r][c], (d, ys[r]), True)
        hwall(g, ys[r], x0, x1, doors)
    # The corridor walls: a door from each room that touches them.
    row = 0 if corridor_y <= y0 else rows - 1
    doors = []
    for c in range(cols):
        d = door_at(xs[c], xs[c + 1], 1.2)
        doors.append(d)
        door_keep_out(grid[row][c], (d, corridor_y), True)
    hwall(g, corridor_y, x0 - 0.05, x1 + 0.05, doors)
    col = 0 if corridor_x <= x0 else cols - 1
    doors = []
    for r in range(rows):
        if rng.uniform(0, 1) < 0.6:
            d = door_at(ys[r], ys[r + 1], 1.2)
            doors.append(d)
            door_keep_out(grid[r][col], (d, corridor_x), False)
    vwall(g, corridor_x, y0 - 0.05, y1 + 0.05, doors)
    return rooms


def hall(g, rng, x0, y0, x1, y1, corridor_y, corridor_x):
    """An open-plan hall: rows of desks with 1.2 m aisles, pillars, doors to both corridors."""
    doors_h = [(x0 + 1.0, x0 + 2.4), (x1 - 3.4, x1 - 2.0)]
    hwall(g, corridor_y, x0 - 0.05, x1 + 0.05, doors_h)
    doors_v = [(y0 + 1.5, y0 + 2.7), (y1 - 2.5, y1 - 1.3)]
    vwall(g, corridor_x, y0 - 0.05, y1 + 0.05, doors_v)
    room = Room(x0 + 0.05, y0 + 0.05, x1 - 0.05, y1 - 0.05)
    for d in doors_h:
        door_keep_out(room, (d, corridor_y), True, 1.2)
    for d in doors_v:
        door_keep_out(room, (d, corridor_x), False, 1.2)
    # Desk blocks: pairs of desks back to back, 1.6 m x 1.4 m, on a 2.8 m x 2.6 m pitch.
    y = y0 + 2.2
    while y + 1.4 < y1 - 0.8:
        x = x0 + 1.9
        while x + 1.6 < x1 - 1.0:
            b = (x, y, x + 1.6, y + 1.4)
            if all(not (b[0] < k[2] + 0.6 and k[0] < b[2] + 0.6 and b[1] < k[3] + 0.6
                        and k[1] < b[3] + 0.6) for k in room.keep_out):
                g.rect(b[0], b[1], b[2], b[1] + 0.65)
                g.rect(b[0], b[3] - 0.65, b[2], b[3])
                room.keep_out.append(b)
            x += 2.8
        y += 2.6
    # Round pillars where the aisles between the first desk blocks cross.
    for px in (x0 + 1.9 + 1.6 + 0.6, x0 + 1.9 + 2.8 + 1.6 + 0.6):
        g.disc(px, y0 + 2.2 + 1.4 + 0.6, 0.2)
    furnish(g, room, rng, 5)
    return [room]


def all_blocked(g, x0, y0, x1, y1):
    i0, i1 = g.index_range(x0, x1, g.width, g.origin[0])
    j0, j1 = g.index_range(y0, y1, g.height, g.origin[1])
    return all(g.cells[j * g.width + i] != FREE for j in range(j0, j1) for i in range(i0, i1))


def environment_2():
    g = Grid(1250, 1000, 0.02, UNKNOWN)
    rng = Lcg(20240601)
    shell(g, 0.5, 0.5, 24.5, 19.5, 0.1)
    # Corridors: y in [9, 11] across, x in [11.5, 13.5] up and down; their walls come with the
    # wings. Bottom-left: 3 x 2 rooms; bottom-right: 2 x 2; top-left: 4 tall rooms; top-right: a
    # hall of desks.
    rooms = []
    rooms += wing(g, rng, 0.5, 0.5, 11.5, 9.0, 3, 2, 9.0, 11.5)
    rooms += wing(g, rng, 13.5, 0.5, 24.5, 9.0, 2, 2, 9.0, 13.5)
    rooms += wing(g, rng, 0.5, 11.0, 11.5, 19.5, 4, 1, 11.0, 11.5)
    rooms += hall(g, rng, 13.5, 11.0, 24.5, 19.5, 11.0, 13.5)
    for room in rooms[:-1]:
        furnish(g, room, rng, 7)
    # Planters and benches in the corridors, clear of the crossing and of every doorway.
    for x in (3.0, 7.6, 17.2, 21.8):
        if all_blocked(g, x - 1.0, 10.96, x + 1.0, 11.04):  # no doorway next to it
            g.rect(x - 0.4, 10.6, x + 0.4, 10.95)
    g.disc(12.5, 3.0, 0.2)
    g.disc(12.5, 16.0, 0.2)
    probes = [((r.box[0] + r.box[2]) / 2, (r.box[1] + r.box[3]) / 2) for r in rooms]
    return g, probes, rooms


# ---------------------------------------------------------------------------------------------
# Small test maps (tests/data/maps): tiny, hand-checked.

def test_maps():
    out = {}
    # door: 20 x 20 cells at 0.1 m; a wall at x in [1.0, 1.2] with a doorway y in [0.8, 1.4].
    g = Grid(20, 20, 0.1)
    g.rect(1.0, 0.0, 1.2, 0.8)
    g.rect(1.0, 1.4, 1.2, 2.0)
    out["door"] = g
    # sealed: the same map, but the doorway closed: the right half cannot be reached.
    g = Grid(20, 20, 0.1)
    g.rect(1.0, 0.0, 1.2, 2.0)
    out["sealed"] = g
    # unknown: 16 x 12 cells at 0.25 m, origin (-1, -1): walls, a block, and an unknown patch.
    g = Grid(16, 12, 0.25, FREE, (-1.0, -1.0))
    g.rect(-1.0, -1.0, 3.0, -0.75)
    g.rect(-1.0, -1.0, -0.75, 2.0)
    g.rect(0.5, 0.5, 1.0, 1.25)
    g.rect(2.0, 1.0, 3.0, 2.0, UNKNOWN)
    g.rect(1.75, -0.25, 2.25, 0.25)
    out["unknown"] = g
    # shapes: 24 x 16 cells at 0.05 m: an L, a plus, a ring, a disc and a diagonal, for covers.
    g = Grid(24, 16, 0.05)
    g.rect(0.05, 0.05, 0.15, 0.5)
    g.rect(0.05, 0.05, 0.4, 0.15)
    g.rect(0.55, 0.1, 0.65, 0.5)
    g.rect(0.45, 0.25, 0.75, 0.35)
    g.rect(0.85, 0.05, 1.15, 0.35)
    g.rect(0.9, 0.1, 1.1, 0.3, FREE)
    g.disc(0.3, 0.6, 0.13)
    for k in range(6):
        g.rect(0.75 + 0.05 * k, 0.45 + 0.05 * k, 0.8 + 0.05 * k, 0.5 + 0.05 * k)
    out["shapes"] = g
    return out


# ---------------------------------------------------------------------------------------------
# Reachability check for a disc robot, on a coarse conservative grid.

def reachable(g, probes, radius=0.22, coarse=0.05):
    """True for each probe that a disc of `radius` can reach from the first probe.

    Coarse cells are blocked when any fine cell in them is blocked; blocked cells are then
    dilated by a square of half-size >= radius (a square contains the disc), so a path found
    here exists for the real robot too.
    """
    f = max(1, int(round(coarse / g.res)))
    cw, ch = (g.width + f - 1) // f, (g.height + f - 1) // f
    res = g.res * f
    blocked = bytearray(cw * ch)
    for j in range(g.height):
        row = g.cells[j * g.width:(j + 1) * g.width]
        cj = (j // f) * cw
        for i in (k for k, v in enumerate(row) if v != FREE):
            blocked[cj + i // f] = 1
    r = int(math.ceil(radius / res))

    def dilate_rows(src, w, h):
        dst = bytearray(w * h)
        for j in range(h):
            row = src[j * w:(j + 1) * w]
            for i in (k for k, v in enumerate(row) if v):
                a, b = max(0, i - r), min(w, i + r + 1)
                dst[j * w + a:j * w + b] = b"\x01" * (b - a)
        return dst

    grown = dilate_rows(blocked, cw, ch)
    # Columns: transpose, dilate, transpose back.
    t = bytearray(cw * ch)
    for j in range(ch):
        for i in range(cw):
            t[i * ch + j] = grown[j * cw + i]
    t = dilate_rows(t, ch, cw)
    for j in range(ch):
        for i in range(cw):
            grown[j * cw + i] = t[i * ch + j]

    def cell(p):
        return (int((p[1] - g.origin[1]) / res)) * cw + int((p[0] - g.origin[0]) / res)

    seen = bytearray(cw * ch)
    start = cell(probes[0])
    if grown[start]:
        return [False] * len(probes)
    stack = [start]
    seen[start] = 1
    while stack:
        k = stack.pop()
        i, j = k % cw, k // cw
        for n, ok in ((k - 1, i > 0), (k + 1, i < cw - 1), (k - cw, j > 0), (k + cw, j < ch - 1)):
            if ok and not seen[n] and not grown[n]:
                seen[n] = 1
                stack.append(n)
    return [bool(seen[cell(p)]) for p in probes]


def free_probe(g, room, step=0.25):
    """The point of `room` farthest from obstacles on a coarse lattice (for the check)."""
    x0, y0, x1, y1 = room.box
    best, where = -1, None
    y = y0 + step
    while y < y1:
        x = x0 + step
        while x < x1:
            c = g.clearance(x, y, 0.6)
            if c > best:
                best, where = c, (x, y)
            x += step * 2
        y += step * 2
    return where


def write_bad_maps(folder):
    """Broken inputs for the error cases of the golden tests."""
    os.makedirs(folder, exist_ok=True)
    files = {
        "missing-image.yaml": "image: nothere.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n",
        "no-resolution.yaml": "image: ../door.pgm\norigin: [0, 0, 0]\nnegate: 0\n",
        "truncated.yaml": "image: truncated.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n",
    }
    for name, text in files.items():
        with open(os.path.join(folder, name), "w") as f:
            f.write(text)
    with open(os.path.join(folder, "truncated.pgm"), "wb") as f:
        f.write(b"P5\n20 20\n255\n" + bytes([254]) * 100)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="check robot reachability of every room")
    args = ap.parse_args()

    g1, probes1 = environment_1()
    g1.write(os.path.join(ROOT, "maps", "environment-1.yaml"))
    for s, t, what in ENV1_PAIRS:
        for p in (s, t):
            c = g1.clearance(p[0], p[1])
            if c < 0.3:
                sys.exit("environment-1: %s is %.3f m from an obstacle (< 0.3)" % (p, c))
    g2, _, rooms2 = environment_2()
    g2.write(os.path.join(ROOT, "maps", "environment-2.yaml"))
    for name, g in test_maps().items():
        g.write(os.path.join(ROOT, "tests", "data", "maps", name + ".yaml"))
    write_bad_maps(os.path.join(ROOT, "tests", "data", "maps", "bad"))

    if args.check:
        ok1 = reachable(g1, probes1)
        print("environment-1: %d/%d start/goal points reachable" % (sum(ok1), len(ok1)))
        probes2 = [(11.0, 10.0)] + [free_probe(g2, r) for r in rooms2]
        ok2 = reachable(g2, probes2)
        print("environment-2: %d/%d rooms reachable from the corridor" % (sum(ok2) - 1, len(ok2) - 1))
        for r, ok in zip(rooms2, ok2[1:]):
            if not ok:
                print("  unreachable room %s" % (r.box,))
        if not all(ok1) or not all(ok2):
            sys.exit(1)


if __name__ == "__main__":
    main()
