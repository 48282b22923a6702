#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""A seeded office world with repeated rooms and a symmetric layout (map_server PGM + YAML).

usage: maps/make_office.py --seed S -o OUT.yaml [--resolution 0.05] [--rooms N]
                           [--corridors 1|2] [--symmetry point|broken] [--query OUT.json]
                           [--radius 0.2] [--margin 0.1]

The world is made for global localization's hard case: one straight corridor (or two, joined at
both ends) 1.6-2.2 m wide with identical square rooms (3.5-5 m) along both sides, every door at
the same place relative to the corridor, 1-3 furniture templates copied into the rooms (so many
rooms are exact copies, cell for cell), neighbouring rooms optionally mirrored, inside an outer
wall with unknown space beyond it. The building is point-symmetric (it maps onto itself under a
half turn about its centre); a seed of symmetry 'broken' then adds one or two small
distinguishing features: a pillar in a corridor, a longer end of a corridor, or (an odd room
count, one corridor) an open alcove in place of the missing room. In a 'point' world no scan can
tell a pose from its half-turn twin: the only honest answer of a global localizer is ambiguous.

The seed chooses everything the options leave open: corridors, room count (6-12), room size,
corridor width, door width and offset, templates, mirroring, symmetry and features. Furniture
(desks, tables, cabinets, round tables) keeps 0.75 m from the walls, from each other and out of
the doorway, so a 0.2 m robot can go round every piece; the script checks on the grid that every
free cell with clearance --radius + --margin lies in one connected region.

Prints the world's description, a seeded free start pose and a goal reachable from it (a
breadth-first search over the cells with clearance --radius + --margin); --query also writes
them, the description and the symmetry measured on the grid, as JSON.

Deterministic: the same arguments give the same bytes. Cells: 254 free, 0 occupied, 205 unknown;
PGM row 0 is the top of the map; origin (0, 0); all geometry is whole cells, so copies are exact.
"""
import argparse
import json
import math
import os
import random
import sys
from collections import deque

FREE, OCC, UNKNOWN = 254, 0, 205


class Grid:
    """Pixel values, cell (i, j) at index j * w + i with j counted from the bottom."""

    def __init__(self, w, h):
        self.w, self.h = w, h
        self.cells = bytearray([UNKNOWN]) * (w * h)

    def fill(self, rect, value):
        x0, y0, x1, y1 = rect
        x0, x1 = max(0, x0), min(self.w, x1)
        row = bytes([value]) * max(0, x1 - x0)
        for j in range(max(0, y0), min(self.h, y1)):
            self.cells[j * self.w + x0:j * self.w + x1] = row

    def write(self, yaml_path, res):
        base = os.path.splitext(yaml_path)[0]
        with open(base + ".pgm", "wb") as f:
            f.write(b"P5\n%d %d\n255\n" % (self.w, self.h))
            for j in range(self.h - 1, -1, -1):
                f.write(self.cells[j * self.w:(j + 1) * self.w])
        with open(yaml_path, "w") as f:
            f.write(f"image: {os.path.basename(base)}.pgm\nmode: trinary\nresolution: {res:g}\n"
                    "origin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")


def disc_rows(r):
    """A disc of radius r cells as rectangles (x0, y0, x1, y1) in its 2r x 2r bounding box."""
    n = 2 * r
    rows = []
    for v in range(n):
        dy = v + 0.5 - r
        half = math.sqrt(max(0.0, r * r - dy * dy))
        a, b = int(math.ceil(r - half - 0.5)), int(math.floor(r + half - 0.5)) + 1
        if b > a:
            rows.append((a, v, b, v + 1))
    return rows


def apart(a, b, gap):
    """True when boxes a and b are at least `gap` apart along x or along y."""
    return a[2] + gap <= b[0] or b[2] + gap <= a[0] or a[3] + gap <= b[1] or b[3] + gap <= a[1]


# ---------------------------------------------------------------------------------- furniture
def template(rng, w, d, door, cells):
    """2-4 pieces of furniture as rectangles in a room's frame (u along the corridor wall, v away
    from it, whole cells), clear of the walls, each other and the doorway by 0.75 m."""
    ring = gap = cells(0.75)
    keep_out = (door[0] - cells(0.3), 0, door[1] + cells(0.3), cells(1.5))
    want = rng.randint(2, 4)
    pieces = []
    for _ in range(300):
        if len(pieces) == want:
            break
        kind = rng.choice(["desk", "table", "cabinet", "round"])
        if kind == "desk":
            a, b = rng.uniform(1.2, 1.6), rng.uniform(0.6, 0.8)
        elif kind == "table":
            a, b = rng.uniform(1.0, 1.8), rng.uniform(0.8, 1.2)
        elif kind == "cabinet":
            a = b = rng.uniform(0.4, 0.6)
        else:
            a = b = 2 * rng.uniform(0.3, 0.5)
        if rng.random() < 0.5:
            a, b = b, a
        cw, ch = cells(a), cells(b)
        if kind == "round":
            cw = ch = 2 * (cw // 2)
        if w - 2 * ring < cw or d - 2 * ring < ch:
            continue
        u0, v0 = rng.randint(ring, w - ring - cw), rng.randint(ring, d - ring - ch)
        box = (u0, v0, u0 + cw, v0 + ch)
        if not apart(box, keep_out, 0) or not all(apart(box, p[0], gap) for p in pieces):
            continue
        rects = ([(u0 + x0, v0 + y0, u0 + x1, v0 + y1) for x0, y0, x1, y1 in disc_rows(cw // 2)]
                 if kind == "round" else [box])
        pieces.append((box, kind, rects))
    return [(kind, rects) for _, kind, rects in pieces]


class Room:
    """A room's interior box in cells and its frame: u runs along x (u_dir +1) or against it,
    v runs away from the corridor, up (v_dir +1) or down."""

    def __init__(self, box, u_dir, v_dir, tmpl, mirrored):
        self.box, self.u_dir, self.v_dir, self.tmpl, self.mirrored = box, u_dir, v_dir, tmpl, mirrored

    def place(self, rect):
        """A rectangle of the room's frame in building cells."""
        x0, y0, x1, y1 = self.box
        u0, v0, u1, v1 = rect
        xs = (x0 + u0, x0 + u1) if self.u_dir > 0 else (x1 - u1, x1 - u0)
        ys = (y0 + v0, y0 + v1) if self.v_dir > 0 else (y1 - v1, y1 - v0)
        return xs[0], ys[0], xs[1], ys[1]


# ---------------------------------------------------------------------------------- layout
def choose(rng, a, cells):
    """Everything the seed and options decide, as a dict of whole-cell sizes and choices."""
    corridors = a.corridors or (2 if (a.rooms or 8) % 4 == 0 and rng.random() < 0.4 else 1)
    if a.rooms is None:
        rooms = 4 * rng.choice([2, 3]) if corridors == 2 else rng.randint(6, 12)
    else:
        rooms = a.rooms
    if corridors == 2 and (rooms % 4 or rooms < 4):
        sys.exit("make_office: two corridors need a room count that is a multiple of 4")
    if corridors == 1 and rooms < 2:
        sys.exit("make_office: one corridor needs at least 2 rooms")
    symmetry = a.symmetry or ("point" if rooms % 2 == 0 and rng.random() < 0.4 else "broken")
    if symmetry == "point" and rooms % 2:
        sys.exit("make_office: a point-symmetric world needs an even room count")
    per_row = rooms // 4 if corridors == 2 else (rooms + 1) // 2
    # One corridor: at least ~15 m along it (3 rooms a side means 5 m rooms).
    low = 3.5 if corridors == 2 else min(5.0, max(3.5, 15.0 / per_row))
    side = cells(rng.uniform(low, 5.0))
    door_w = cells(rng.uniform(0.9, 1.2))
    door_u0 = rng.randint(cells(0.3), side - cells(0.3) - door_w)
    c = dict(corridors=corridors, rooms=rooms, symmetry=symmetry, per_row=per_row, side=side,
             corridor=cells(rng.uniform(1.6, 2.2)), door=(door_u0, door_u0 + door_w),
             wall=cells(0.15), outer=cells(0.2), band=cells(0.4),
             mirror=rng.choice(["none", "pairs"]),
             stub=cells(rng.uniform(0.8, 2.0)) if rng.random() < 0.5 else 0,
             templates=rng.randint(1, 3))
    features = []
    if symmetry == "broken":
        if corridors == 1 and rooms % 2:
            features.append("alcove")
        if not features or rng.random() < 0.5:
            features += rng.sample(["pillar", "end"], rng.randint(1, 2) if not features else 1)
    c["features"] = features
    return c


def rows_of(c):
    """Row boxes: (y0, y1, v_dir) from the bottom, and the corridors (y0, y1)."""
    d, t, cw = c["side"], c["wall"], c["corridor"]
    if c["corridors"] == 1:
        return [(0, d, -1), (d + 2 * t + cw, 2 * d + 2 * t + cw, 1)], [(d + t, d + t + cw)]
    y = [0, d, d + t, d + t + cw, d + 2 * t + cw, 2 * d + 2 * t + cw, 2 * d + 3 * t + cw,
         3 * d + 3 * t + cw, 3 * d + 4 * t + cw, 3 * d + 4 * t + 2 * cw, 3 * d + 5 * t + 2 * cw]
    rows = [(y[0], y[1], -1), (y[4], y[5], 1), (y[6], y[7], -1), (y[10], y[10] + d, 1)]
    return rows, [(y[2], y[3]), (y[8], y[9])]


def building(rng, c, cells):
    """Free rectangles, rooms, corridors (y0, y1) and the rooms' x extent, in building cells
    (negative where a corridor's end reaches out to the left)."""
    k, d, t, cw = c["per_row"], c["side"], c["wall"], c["corridor"]
    rows, halls = rows_of(c)
    length = k * d + (k - 1) * t
    x_rows = (c["stub"], c["stub"] + length) if c["corridors"] == 1 else (cw + t, cw + t + length)
    x_hall = (0, x_rows[1] + x_rows[0])
    # Templates and mirroring for the upper rows; the lower rows are their half-turn images.
    top = list(range(len(rows) // 2, len(rows)))
    slots = [(r, i) for r in top for i in range(k)]
    # Every template is used at least once (as far as there are rooms for them).
    n = c["templates"]
    tmpl = list(range(n))[:len(slots)] + [rng.randrange(n) for _ in range(len(slots) - n)]
    rng.shuffle(tmpl)
    assign = {}
    for (r, i), tm in zip(slots, tmpl):
        m = c["mirror"] == "pairs" and i % 2 == 1
        assign[(r, i)] = (tm, m)
        assign[(len(rows) - 1 - r, k - 1 - i)] = (tm, m)
    missing = None
    if "alcove" in c["features"]:
        missing = (0, rng.choice([0, k - 1]))
    rooms, free = [], []
    for r, (y0, y1, v_dir) in enumerate(rows):
        for i in range(k):
            x0 = x_rows[0] + i * (d + t)
            box = (x0, y0, x0 + d, y1)
            if (r, i) == missing:
                y_open = (y0, y1 + t) if v_dir < 0 else (y0 - t, y1)
                free.append((x0, y_open[0], x0 + d, y_open[1]))
                continue
            tm, m = assign[(r, i)]
            room = Room(box, (1 if v_dir > 0 else -1) * (-1 if m else 1), v_dir, tm, m)
            rooms.append(room)
            free.append(box)
            free.append(room.place((c["door"][0], -t, c["door"][1], 0)))
    ends = [[x_hall[0], x_hall[1]] for _ in halls]
    if "end" in c["features"]:
        h = rng.randrange(len(halls))
        extra = cells(rng.uniform(1.5, 3.0))
        if rng.random() < 0.5:
            ends[h][0] -= extra
        else:
            ends[h][1] += extra
    for (y0, y1), (e0, e1) in zip(halls, ends):
        free.append((e0, y0, e1, y1))
    if c["corridors"] == 2:
        for x0 in (0, x_hall[1] - cw):
            free.append((x0, halls[0][0], x0 + cw, halls[1][1]))
    return free, rooms, halls, x_rows


def pillar(rng, c, cells, halls, x_rows, rooms, res):
    """One pillar in a corridor, clear of the doorways and the corridor's ends: round on the
    centre line of a corridor 1.9 m or wider, else a 0.3 m square column against a wall; None
    when 1000 draws found no place clear of the doorways."""
    h = rng.randrange(len(halls))
    y0, y1 = halls[h]
    doors = [room.place((c["door"][0], -c["wall"], c["door"][1], 0)) for room in rooms]
    doors = [dr for dr in doors if dr[1] == y1 or dr[3] == y0]
    for _ in range(1000):
        x = rng.randint(x_rows[0] + cells(1.0), x_rows[1] - cells(1.0))
        if (y1 - y0) * res >= 1.9:
            r = cells(rng.uniform(0.15, 0.2))
            yc = (y0 + y1) // 2
            rects = [(x - r + a, yc - r + b, x - r + e, yc - r + f) for a, b, e, f in disc_rows(r)]
            shape = "round pillar"
        else:
            s = cells(0.3)
            yb = y0 if rng.random() < 0.5 else y1 - s
            rects = [(x - s // 2, yb, x - s // 2 + s, yb + s)]
            shape = "wall column"
        box = (min(p[0] for p in rects), min(p[1] for p in rects),
               max(p[2] for p in rects), max(p[3] for p in rects))
        if all(dr[2] + cells(0.5) <= box[0] or box[2] + cells(0.5) <= dr[0] for dr in doors):
            return rects, dict(shape=shape, corridor=h, box=box)
    return None  # no place clear of the doorways: the building goes without one


# ---------------------------------------------------------------------------------- checks
def safe_mask(g, res, clearance):
    """Cells whose centre is more than `clearance` from every non-free cell's square, as a
    bytearray of 0/1 (row bitsets dilated by the disc, row by row)."""
    full = (1 << g.w) - 1
    to_bits = bytes.maketrans(bytes(range(256)), b"1" * 254 + b"0" + b"1")
    blocked = [int(g.cells[j * g.w:(j + 1) * g.w].translate(to_bits)[::-1], 2) for j in range(g.h)]
    reach = int(math.ceil(clearance / res + 0.5))
    half = {}
    for dj in range(-reach, reach + 1):
        dy = max(0.0, abs(dj) - 0.5) * res
        n = -1
        for di in range(reach + 1):
            if math.hypot(max(0.0, di - 0.5) * res, dy) < clearance:
                n = di
        half[dj] = n
    grown_by = {}
    for n in set(half.values()):
        if n < 0:
            continue
        out = []
        for b in blocked:
            x = b
            for s in range(1, n + 1):
                x |= (b << s) | (b >> s)
            out.append(x & full)
        grown_by[n] = out
    safe = bytearray(g.w * g.h)
    for j in range(g.h):
        x = 0
        for dj, n in half.items():
            if n >= 0:
                jj = j + dj
                x |= grown_by[n][jj] if 0 <= jj < g.h else full
        s = format(~x & full, "0%db" % g.w)[::-1]
        safe[j * g.w:(j + 1) * g.w] = s.encode().translate(bytes.maketrans(b"01", b"\0\1"))
    return safe


def components(safe, w, h):
    """Label of each safe cell's 4-connected region (0: not safe) and the regions' sizes."""
    label = [0] * (w * h)
    sizes = [0]
    for k0 in range(w * h):
        if not safe[k0] or label[k0]:
            continue
        n = len(sizes)
        label[k0] = n
        stack, size = [k0], 0
        while stack:
            k = stack.pop()
            size += 1
            i = k % w
            for m, ok in ((k - 1, i > 0), (k + 1, i < w - 1), (k - w, k >= w), (k + w, k + w < w * h)):
                if ok and safe[m] and not label[m]:
                    label[m] = n
                    stack.append(m)
        sizes.append(size)
    return label, sizes


def bfs(safe, w, h, start):
    dist = [-1] * (w * h)
    dist[start] = 0
    q = deque([start])
    while q:
        k = q.popleft()
        i = k % w
        for m, ok in ((k - 1, i > 0), (k + 1, i < w - 1), (k - w, k >= w), (k + w, k + w < w * h)):
            if ok and safe[m] and dist[m] < 0:
                dist[m] = dist[k] + 1
                q.append(m)
    return dist


def symmetry_of(g):
    rows = [bytes(g.cells[j * g.w:(j + 1) * g.w]) for j in range(g.h)]
    return dict(point=bytes(g.cells) == bytes(g.cells[::-1]),
                mirror_x=all(r == r[::-1] for r in rows), mirror_y=rows == rows[::-1])


# ---------------------------------------------------------------------------------- main
def make(a):
    res = a.resolution

    def cells(m):
        return max(1, int(round(m / res)))

    rng = random.Random(a.seed)
    c = choose(rng, a, cells)
    for attempt in range(20):
        templates = [template(rng, c["side"], c["side"], c["door"], cells)
                     for _ in range(c["templates"])]
        free, rooms, halls, x_rows = building(rng, c, cells)
        col = pillar(rng, c, cells, halls, x_rows, rooms, res) if "pillar" in c["features"] else None
        x_min = min(r[0] for r in free)
        y_min = min(r[1] for r in free)
        off_x, off_y = c["band"] + c["outer"] - x_min, c["band"] + c["outer"] - y_min
        w = max(r[2] for r in free) - x_min + 2 * (c["band"] + c["outer"])
        h = max(r[3] for r in free) - y_min + 2 * (c["band"] + c["outer"])

        def at(rect):
            return rect[0] + off_x, rect[1] + off_y, rect[2] + off_x, rect[3] + off_y

        g = Grid(w, h)
        o = c["outer"]
        for r in free:
            x0, y0, x1, y1 = at(r)
            g.fill((x0 - o, y0 - o, x1 + o, y1 + o), OCC)
        for r in free:
            g.fill(at(r), FREE)
        for room in rooms:
            for _, rects in templates[room.tmpl]:
                for rect in rects:
                    g.fill(at(room.place(rect)), OCC)
        if col:
            for rect in col[0]:
                g.fill(at(rect), OCC)
            x0, y0, x1, y1 = at(col[1].pop("box"))
            col[1]["at"] = [round((x0 + x1) / 2 * res, 3), round((y0 + y1) / 2 * res, 3)]
        rows = rows_of(c)[0]
        centre = [round(((x_rows[0] + x_rows[1]) / 2 + off_x) * res, 6),
                  round(((rows[0][0] + rows[-1][1]) / 2 + off_y) * res, 6)]
        safe = safe_mask(g, res, a.radius + a.margin)
        _, sizes = components(safe, w, h)
        if len(sizes) == 2:
            break
        print(f"make_office: attempt {attempt}: the free space splits into {len(sizes) - 1} "
              "regions; new furniture", file=sys.stderr)
    else:
        sys.exit("make_office: no connected layout in 20 attempts")
    return g, c, templates, rooms, col, safe, centre


def query(g, safe, res, seed):
    """A seeded start pose on a safe cell and a goal reachable from it (at least 5 m of grid
    path away when there is such a cell)."""
    rng = random.Random(seed * 7919 + 13)
    cand = [k for k in range(g.w * g.h) if safe[k]]
    start = rng.choice(cand)
    dist = bfs(safe, g.w, g.h, start)
    far = [k for k in cand if dist[k] * res >= 5.0] or [k for k in cand if dist[k] > 0]
    goal = rng.choice(far)
    theta = rng.uniform(-math.pi, math.pi)

    def xy(k):
        return round((k % g.w + 0.5) * res, 6), round((k // g.w + 0.5) * res, 6)

    return (*xy(start), round(theta, 4)), xy(goal), dist[goal] * res


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, required=True)
    ap.add_argument("-o", "--output", required=True, help="OUT.yaml (OUT.pgm beside it)")
    ap.add_argument("--resolution", type=float, default=0.05)
    ap.add_argument("--rooms", type=int, help="room count (default: the seed's, 6-12)")
    ap.add_argument("--corridors", type=int, choices=[1, 2])
    ap.add_argument("--symmetry", choices=["point", "broken"],
                    help="point: a half turn maps the world onto itself; "
                         "broken: 1-2 features break the symmetry")
    ap.add_argument("--query", help="write the start, goal and description as JSON")
    ap.add_argument("--radius", type=float, default=0.2, help="robot radius for the checks, m")
    ap.add_argument("--margin", type=float, default=0.1, help="clearance beyond the radius, m")
    a = ap.parse_args()
    if not 0.01 <= a.resolution <= 0.1:
        sys.exit("make_office: --resolution must be within 0.01..0.1 m")
    if a.rooms is not None and not 2 <= a.rooms <= 40:
        sys.exit("make_office: --rooms must be within 2..40")
    g, c, templates, rooms, col, safe, centre = make(a)
    res = a.resolution
    start, goal, path = query(g, safe, res, a.seed)
    sym = symmetry_of(g)
    desc = dict(seed=a.seed, resolution=res, size_m=[round(g.w * res, 3), round(g.h * res, 3)],
                corridors=c["corridors"], rooms=len(rooms), room_m=round(c["side"] * res, 3),
                corridor_m=round(c["corridor"] * res, 3),
                door_m=[round(v * res, 3) for v in c["door"]], templates=len(templates),
                furniture=[[k for k, _ in t] for t in templates], mirror=c["mirror"],
                symmetry=c["symmetry"], features=c["features"], pillar=col[1] if col else None,
                centre=centre, measured_symmetry=sym, start=list(start), goal=list(goal),
                goal_path_m=round(path, 3))
    if c["symmetry"] == "point" and not sym["point"]:
        sys.exit(f"make_office: internal error: symmetry {c['symmetry']} but measured {sym}")
    if sym["point"]:
        desc["symmetry"] = "point"  # no breaking feature found a place: it stays symmetric
    g.write(a.output, res)
    if a.query:
        with open(a.query, "w") as f:
            json.dump(desc, f, indent=1)
            f.write("\n")
    feats = ", ".join(c["features"]) or "none"
    print(f"make_office: seed {a.seed}: {c['corridors']} corridor(s), {len(rooms)} rooms of "
          f"{desc['room_m']:g} m, {len(templates)} furniture template(s), {c['symmetry']} "
          f"(features: {feats}), {desc['size_m'][0]:g} x {desc['size_m'][1]:g} m -> {a.output}")
    print("start %.6g,%.6g,%.6g" % start)
    print("goal %.6g,%.6g" % goal)


if __name__ == "__main__":
    main()
