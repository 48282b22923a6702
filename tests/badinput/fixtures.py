# SPDX-License-Identifier: MIT
"""The inputs of the bad-input matrix: good files copied from tests/, and for every input format
its malformed variants, generated from the good files (nothing large is committed).

Build(dir) writes them all into `dir`; the tools see it as `in/` (a symlink in each run's folder),
so a file is named `in/NAME` on their command lines and in their messages.

Each variant is a Variant(cls, name, path, where, what, ...): the class (a column of the summary),
a short name, the path given to the tool, and two regular expressions for the message: `where`,
the file (and line) it must name, and `what`, the complaint. A variant the format tolerates by
design (a CARMEN log cut off mid-line) has outcome 'warn': exit 0, a warning naming the line.
"""

import gzip
import os
import random
import re
import shutil
from dataclasses import dataclass

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(ROOT, "tests", "data")
GOLDEN_INPUTS = os.path.join(ROOT, "tests", "golden", "inputs")

# A header that promises 100000 x 100000 cells (10^10, beyond the default 2*10^9 limit).
HUGE = 100000


@dataclass
class Variant:
    cls: str  # the malformed-input class (a column of the summary table)
    name: str  # what exactly is wrong, short
    path: str  # the path given to the tool (in/...)
    where: str  # regex: the file (and line) the message names
    what: str  # regex: the complaint after "<where>: "
    outcome: str = "error"  # 'error', or 'warn' for a tolerated flaw (exit 0, a warning)
    exit: int = 2


def _in(name):
    return "in/" + name


def _at(name, line=None):
    """Regex for `in/NAME` or `in/NAME:LINE`."""
    return re.escape(_in(name)) + ("" if line is None else ":%d" % line)


def _garbage(seed, size=700):
    """Deterministic binary garbage that starts like a PNG (a classic wrong file)."""
    return b"\x89PNG\r\n\x1a\n" + random.Random(seed).randbytes(size)


class Fixtures:
    def __init__(self, directory):
        self.dir = directory
        os.makedirs(directory, exist_ok=True)

    def write(self, name, content):
        path = os.path.join(self.dir, name)
        mode = "wb" if isinstance(content, bytes) else "w"
        with open(path, mode) as f:
            f.write(content)
        return _in(name)

    def copy(self, source, name):
        shutil.copyfile(source, os.path.join(self.dir, name))
        return _in(name)

    def mkdir(self, name):
        os.makedirs(os.path.join(self.dir, name), exist_ok=True)
        return _in(name)

    def read(self, name):
        with open(os.path.join(self.dir, name)) as f:
            return f.read()

    # The good inputs. Every slot of the matrix is also run once with all of them (class 'ok').
    def good(self):
        g = {}
        for name in ("door.yaml", "door.pgm"):
            self.copy(os.path.join(GOLDEN_INPUTS, name), name)
        g["map"] = _in("door.yaml")
        g["plan"] = self.copy(os.path.join(GOLDEN_INPUTS, "door-plan.csv"), "plan.csv")
        # The door map's wall as an-analyze would cover it (x = 1.0..1.1, door y = 0.8..1.4).
        g["obstacles"] = self.write(
            "obstacles.csv",
            "# map=door.yaml method=cover\n# bounds=0,0,2,2\nid,xmin,ymin,xmax,ymax\n"
            "0,1,0,1.1,0.8\n1,1,1.4,1.1,2\n",
        )
        g["est"] = self.copy(os.path.join(DATA, "eval", "loc.csv"), "est.csv")
        g["truth"] = self.copy(os.path.join(DATA, "eval", "truth.csv"), "truth.csv")
        for name in ("truth.yaml", "truth.pgm", "slam.yaml", "slam.pgm"):
            self.copy(os.path.join(DATA, "eval", name), name)
        g["estmap"] = _in("slam.yaml")
        g["truthmap"] = _in("truth.yaml")
        g["log"] = self.copy(os.path.join(DATA, "carmen", "intel-head.log"), "intel.log")
        g["poses"] = self.copy(os.path.join(DATA, "eval", "intel-head-poses.csv"), "poses.csv")
        for name in ("room.yaml", "room.pgm"):
            self.copy(os.path.join(DATA, "localize", name), name)
        g["room"] = _in("room.yaml")
        with open(os.path.join(DATA, "localize", "room.clf")) as f:
            g["roomlog"] = self.write("room.clf", "".join(f.readlines()[:40]))
        g["formula"] = self.copy(os.path.join(DATA, "formulas", "lra-detour.smt2"), "f.smt2")
        g["response"] = self.copy(
            os.path.join(DATA, "responses", "cvc5-lra-detour.txt"), "response.txt"
        )
        self.copy(os.path.join(DATA, "movingai", "tiny.map"), "tiny.map")
        g["scen"] = self.copy(os.path.join(DATA, "movingai", "tiny.map.scen"), "tiny.map.scen")
        g["particles"] = self.write(
            "particles.csv", "t,x,y,theta,weight\n0,0.5,0.5,0,0.5\n0,0.6,0.5,0.1,0.5\n"
        )
        g["params"] = self.write("params.yaml", "radius: 0.1\nbeams: 31\n")
        # an-bench: a pairs file (its map relative to the working folder, as bench/pairs-*.txt)
        # and result rows as `an-bench run` prints them (the golden sweep's first rows).
        g["pairs"] = self.write("pairs.txt", "# name map start goal steps max_step inflate\n"
                                "through in/door.yaml 0.5,0.5 1.6,1.5 4 0.4 0.15\n")
        with open(os.path.join(ROOT, "tests", "golden", "cases", "bench-sweep-merge-summary",
                               "expected", "merged.csv")) as f:
            g["rows"] = self.write("rows.csv", "".join(f.readlines()[:4]))
        return g

    # Classes every file input has: missing, a directory, empty, binary garbage.
    def _common(self, stem, ext, empty_where, empty_what, binary_where, binary_what):
        return [
            Variant("missing", "no such file", _in(stem + "-nope" + ext), _at(stem + "-nope" + ext),
                    "cannot open: No such file or directory"),
            Variant("dir", "a directory", self.mkdir(stem + "-dir" + ext), _at(stem + "-dir" + ext),
                    "cannot (open|read): Is a directory"),
            Variant("empty", "empty file", self.write(stem + "-empty" + ext, ""),
                    empty_where and empty_where(stem + "-empty" + ext), empty_what),
            Variant("binary", "binary garbage", self.write(stem + "-binary" + ext, _garbage(len(stem))),
                    binary_where(stem + "-binary" + ext), binary_what),
        ]

    # ---- map: ROS map_server YAML + PGM, and MovingAI .map ----------------------------------

    def map_variants(self):
        yaml = self.read("door.yaml")
        pgm = self.read("door.pgm")  # P2, 20 x 20, one comment line
        v = self._common("map", ".yaml", lambda n: _at(n, 1), "not a map YAML file",
                         lambda n: _at(n) + r"(:\d+)?", "(malformed YAML|not a map YAML file)")

        def with_yaml(name, text):
            return self.write(name, text)

        def with_image(name, image_text, cls, what, line=None, variant=None):
            img = name + ".pgm"
            self.write(img, image_text)
            path = with_yaml(name + ".yaml", yaml.replace("door.pgm", img))
            return Variant(cls, variant or name, path, _at(img, line), what)

        def field(name, old, new, cls, what, line):
            assert old in yaml, old
            path = with_yaml(name + ".yaml", yaml.replace(old, new))
            return Variant(cls, name, path, _at(name + ".yaml", line), what)

        header, comment, size, maxval, *rows = pgm.split("\n")
        assert header == "P2" and size == "20 20" and maxval == "255", (header, size, maxval)
        values = " ".join(rows).split()
        p5 = b"P5\n20 20\n255\n" + bytes(int(x) for x in values)
        self.write("pgm-p5-short.pgm", p5[: len(p5) - 150])
        v += [
            with_image("pgm-p2-short", "\n".join([header, comment, size, maxval] + rows[:5]) + "\n",
                       "truncated", "truncated file: missing pixel value", line=10,
                       variant="P2 data short"),
            Variant("truncated", "P5 data short",
                    with_yaml("pgm-p5-short.yaml", yaml.replace("door.pgm", "pgm-p5-short.pgm")),
                    _at("pgm-p5-short.pgm", 3), "truncated pixel data: expected 400 bytes, got 250"),
            with_image("pgm-magic", "P7\n" + pgm[3:], "header",
                       r"not a PGM file \(expected magic P5 or P2\)", line=1, variant="magic P7"),
            with_image("pgm-p2-binary", "P2\n20 20\n255\n" + "\x01\x02\x03 garbage", "header",
                       r"expected pixel value \(a non-negative integer\)", line=4,
                       variant="P2 header, binary body"),
            with_image("pgm-width", "P5\nabc 20\n255\n", "nonnumber",
                       r"expected width \(a non-negative integer\)", line=2, variant="PGM width abc"),
            with_image("pgm-maxval", "P2\n2 1\n65535\n0 0\n", "range",
                       "maxval must be 1..255", line=3, variant="PGM maxval 65535"),
            with_image("pgm-zero", "P2\n0 20\n255\n", "range", "image size must be positive",
                       line=2, variant="PGM width 0"),
            with_image("pgm-pixel", "P2\n2 1\n100\n0 101\n", "range",
                       "pixel value 101 exceeds maxval", line=4, variant="PGM pixel > maxval"),
            with_image("pgm-huge", "P5\n%d %d\n255\n\x00\x00" % (HUGE, HUGE), "huge",
                       "image of 100000x100000 pixels exceeds the limit of \\d+ cells", line=2,
                       variant="PGM 100000x100000"),
            field("map-res-abc", "resolution: 0.1", "resolution: abc", "nonnumber",
                  "'resolution' must be a number", 2),
            field("map-origin-abc", "origin: [0, 0, 0]", "origin: [a, b, 0]", "nonnumber",
                  "'origin' must be a number", 3),
            field("map-res-nan", "resolution: 0.1", "resolution: .nan", "nan",
                  "'resolution' must be a number", 2),
            field("map-origin-inf", "origin: [0, 0, 0]", "origin: [.inf, 0, 0]", "nan",
                  "'origin' must be a number", 3),
            field("map-res-neg", "resolution: 0.1", "resolution: -0.1", "range",
                  r"'resolution' must be in \[0.000001, 1000\] m", 2),
            field("map-res-zero", "resolution: 0.1", "resolution: 0", "range",
                  r"'resolution' must be in \[0.000001, 1000\] m", 2),
            field("map-res-huge", "resolution: 0.1", "resolution: 1e307", "range",
                  r"'resolution' must be in \[0.000001, 1000\] m, got '1e307'", 2),
            field("map-origin-far", "origin: [0, 0, 0]", "origin: [1e300, 0, 0]", "range",
                  "'origin' must lie within 1e9 m of 0, 0", 3),
            field("map-occ-high", "occupied_thresh: 0.65", "occupied_thresh: 1.5", "range",
                  "thresholds must satisfy", 5),
            field("map-free-neg", "free_thresh: 0.196", "free_thresh: -0.1", "range",
                  "thresholds must satisfy", 6),
            field("map-negate", "negate: 0", "negate: 2", "range", "'negate' must be 0 or 1", 4),
            field("map-origin-short", "origin: [0, 0, 0]", "origin: [0, 0]", "range",
                  r"'origin' must be \[x, y, yaw\]", 3),
            field("map-mode", "negate: 0", "negate: 0\nmode: fancy", "range",
                  "'mode' must be trinary, scale or raw", 5),
            field("map-no-res", "resolution: 0.1\n", "", "field", "missing 'resolution'", None),
            field("map-no-origin", "origin: [0, 0, 0]\n", "", "field", "missing 'origin'", None),
            field("map-no-image", "image: door.pgm\n", "", "field", "missing 'image'", None),
            Variant("image", "image file missing",
                    with_yaml("map-image-nope.yaml", yaml.replace("door.pgm", "nope.pgm")),
                    _at("nope.pgm"), "cannot open: No such file or directory"),
            Variant("image", "image is a directory",
                    with_yaml("map-image-dir.yaml", yaml.replace("door.pgm", "map-dir.yaml")),
                    _at("map-dir.yaml"), "cannot open: Is a directory"),
            Variant("image", "image: empty",
                    with_yaml("map-image-empty.yaml", yaml.replace("door.pgm", '""')),
                    _at("map-image-empty.yaml", 1), "'image' must be a file name"),
            Variant("image", "image is not a PGM (the YAML itself)",
                    with_yaml("map-image-self.yaml", yaml.replace("door.pgm", "map-image-self.yaml")),
                    _at("map-image-self.yaml", 1), "not a PGM file"),
        ]
        # MovingAI .map (read for a path ending in .map)
        grid = self.read("tiny.map")
        v += [
            Variant("empty", "MovingAI .map empty", self.write("ma-empty.map", ""),
                    _at("ma-empty.map") + "(:\\d+)?", "missing header"),
            Variant("binary", "MovingAI .map garbage", self.write("ma-binary.map", _garbage(3)),
                    _at("ma-binary.map", 1), "(unknown header line|expected '.* <positive integer>')"),
            Variant("truncated", "MovingAI .map rows short",
                    self.write("ma-short.map", "\n".join(grid.split("\n")[:8]) + "\n"),
                    _at("ma-short.map") + r"(:\d+)?", "truncated map: expected 8 rows, got 4"),
            Variant("nonnumber", "MovingAI height abc",
                    self.write("ma-abc.map", grid.replace("height 8", "height abc")),
                    _at("ma-abc.map", 2), "expected 'height <positive integer>'"),
            Variant("range", "MovingAI terrain '?'",
                    self.write("ma-terrain.map", grid.replace("..@.......", "..@....?..", 1)),
                    _at("ma-terrain.map", 5), "unknown terrain character '\\?'"),
            Variant("huge", "MovingAI 100000x100000",
                    self.write("ma-huge.map", "type octile\nheight %d\nwidth %d\nmap\n...\n"
                               % (HUGE, HUGE)),
                    _at("ma-huge.map", 4),
                    "map (of 100000x100000 cells )?exceeds the limit of \\d+ cells"),
        ]
        return v

    # ---- CSV files with a header row: plan, obstacles, trajectory, particles -----------------

    def csv_variants(self, kind, good_name, columns, extra):
        """`columns`: the required header; `extra`: [(cls, name, text, line, what)] of the kind's
        own out-of-range values."""
        text = self.read(good_name)
        lines = text.rstrip("\n").split("\n")
        head = next(k for k, l in enumerate(lines) if not l.startswith("#"))
        first, last = head + 2, len(lines)  # 1-based lines of the first and the last record
        v = self._common(kind, ".csv", lambda n: _at(n, 1), "empty file: expected a header row",
                         lambda n: _at(n, 1), "missing column '%s' in header" % columns[0])

        def variant(cls, name, content, line, what):
            path = self.write("%s-%s.csv" % (kind, name), content)
            return Variant(cls, name, path, _at("%s-%s.csv" % (kind, name), line), what)

        def replace_field(row, column, value):
            fields = lines[row - 1].split(",")
            fields[columns.index(column)] = value
            out = list(lines)
            out[row - 1] = ",".join(fields)
            return "\n".join(out) + "\n"

        cut = lines[last - 1][: lines[last - 1].rindex(",")]
        v += [
            variant("truncated", "row-cut", "\n".join(lines[:-1] + [cut]), last,
                    "expected %d fields, got %d" % (len(columns), len(columns) - 1)),
            variant("header", "no-%s" % columns[-1],
                    "\n".join(lines[:head] + [",".join(columns[:-1])] +
                              [l[: l.rindex(",")] for l in lines[head + 1:]]) + "\n",
                    head + 1, "missing column '%s' in header" % columns[-1]),
            variant("nonnumber", "abc", replace_field(first, columns[1], "abc"), first,
                    "column '%s': 'abc' is not a number" % columns[1]),
            variant("nan", "nan", replace_field(first, columns[2], "nan"), first,
                    "column '%s': 'nan' is not a number" % columns[2]),
            variant("nan", "inf", replace_field(last, columns[1], "-inf"), last,
                    "column '%s': '-inf' is not a number" % columns[1]),
        ]
        for cls, name, make, line, what in extra:
            v.append(variant(cls, name, make(lines, replace_field), line(first, last), what))
        return v

    def plan_variants(self):
        return self.csv_variants("plan", "plan.csv", ["i", "x", "y"], [
            ("range", "index-order", lambda l, r: r(3, "i", "7"), lambda a, b: 3,
             "way-point index 7 out of order: expected 1"),
            ("empty", "header-only", lambda l, r: "i,x,y\n", lambda a, b: 1,
             "plan has no way-points"),
        ])

    def obstacles_variants(self):
        return self.csv_variants("obstacles", "obstacles.csv", ["id", "xmin", "ymin", "xmax", "ymax"], [
            ("range", "xmin-gt-xmax", lambda l, r: r(4, "xmin", "1.5"), lambda a, b: 4,
             "rectangle has xmin > xmax or ymin > ymax"),
            ("range", "id-order", lambda l, r: r(5, "id", "0"), lambda a, b: 5,
             "id 0 out of order: expected 1"),
            # The map's extent in a comment: a malformed one was silently ignored.
            ("field", "bounds-malformed",
             lambda l, r: "\n".join(x.replace("# bounds=0,0,2,2", "# bounds=0,0,2") for x in l)
             + "\n", lambda a, b: None, "'# bounds=0,0,2': expected '# bounds=XMIN,YMIN,XMAX,YMAX'"),
            ("nan", "bounds-nan",
             lambda l, r: "\n".join(x.replace("# bounds=0,0,2,2", "# bounds=0,0,nan,2") for x in l)
             + "\n", lambda a, b: None, "'# bounds=0,0,nan,2': expected"),
            ("range", "bounds-empty",
             lambda l, r: "\n".join(x.replace("# bounds=0,0,2,2", "# bounds=2,0,0,2") for x in l)
             + "\n", lambda a, b: None, "'# bounds=2,0,0,2': expected .* with XMIN < XMAX"),
        ])

    def trajectory_variants(self, good_name, kind):
        return self.csv_variants(kind, good_name, ["t", "x", "y", "theta"], [])

    def particles_variants(self):
        return self.csv_variants("particles", "particles.csv", ["t", "x", "y", "theta", "weight"], [
            ("range", "negative-weight", lambda l, r: r(2, "weight", "-0.5"), lambda a, b: 2,
             "weight -0.5 is negative"),
        ])

    # ---- CARMEN logs ------------------------------------------------------------------------

    def carmen_variants(self, good_name, kind):
        text = self.read(good_name)
        lines = text.rstrip("\n").split("\n")
        scans = [k + 1 for k, l in enumerate(lines) if l.startswith("FLASER")]
        n = scans[1]  # the second scan's line

        def variant(cls, name, content, line, what, **kw):
            file = "%s-%s.clf" % (kind, name)
            path = self.write(file, content)
            return Variant(cls, name, path, _at(file, line), what, **kw)

        def flaser(field, value):  # field 1 is the beam count, 2.. the ranges
            out = list(lines)
            f = out[n - 1].split(" ")
            f[field] = value
            out[n - 1] = " ".join(f)
            return "\n".join(out) + "\n"

        last = scans[-1]
        with open(os.path.join(self.dir, good_name), "rb") as f:
            packed = gzip.compress(f.read(), mtime=0)
        none = "no (laser scan|FLASER or ROBOTLASER1 line)"  # each tool says what it lacks
        v = self._common(kind, ".clf", lambda n: _at(n), none, lambda n: _at(n), none)
        v += [
            # A log cut off mid-line (a crashed logger) ends there, by design (carmen_log.h).
            variant("truncated", "last-line-cut", "\n".join(lines[:last - 1] + [lines[last - 1][:40]]),
                    last, "the last line is cut off; ignored", outcome="warn", exit=0),
            # A .gz cut short is read up to its last whole line, with a warning naming the next.
            Variant("truncated", "gz-cut", self.write("%s-gz-cut.clf" % kind,
                                                      packed[: len(packed) // 2]),
                    _at("%s-gz-cut.clf" % kind) + r":\d+",
                    r"the compressed data ends here \(a truncated \.gz\); the lines before it "
                    "are used", outcome="warn", exit=0),
            variant("corrupt", "gz-corrupt",
                    packed[:len(packed) // 2] + bytes(b ^ 0x5a for b in packed[len(packed) // 2:
                                                                             len(packed) // 2 + 40])
                    + packed[len(packed) // 2 + 40:], None, "cannot read: "),
            variant("truncated", "line-cut",
                    "\n".join(lines[: n - 1] + [lines[n - 1][:30]] + lines[n:]) + "\n", n,
                    "FLASER: \\d+ fields, expected at least"),
            variant("header", "csv", "t,x,y,theta\n0,1,2,3\n", None, none),
            variant("nonnumber", "range-abc", flaser(3, "abc"), n,
                    "FLASER: field 3 is not a number: 'abc'"),
            variant("nan", "range-nan", flaser(3, "nan"), n, "FLASER: field 3 is not a number: 'nan'"),
            variant("nan", "range-inf", flaser(3, "inf"), n, "FLASER: field 3 is not a number: 'inf'"),
            variant("range", "count-negative", flaser(1, "-3"), n,
                    "FLASER: field 1 is not a count: '-3'"),
            # Refused before anything is allocated for two billion beams.
            variant("huge", "count-2e9", flaser(1, "2000000000"), n,
                    "FLASER: field 1 is not a count: '2000000000'"),
        ]
        return v

    # ---- SMT-LIB formula and solver response --------------------------------------------------

    def formula_variants(self):
        text = self.read("f.smt2")
        lines = text.split("\n")
        h = next(k + 1 for k, l in enumerate(lines) if l.startswith("; autonav:"))

        def variant(cls, name, content, line, what):
            file = "formula-%s.smt2" % name
            return Variant(cls, name, self.write(file, content), _at(file, line), what)

        v = self._common("formula", ".smt2", lambda n: _at(n), "no '; autonav:' header line",
                         lambda n: _at(n), "no '; autonav:' header line")
        v += [
            variant("truncated", "cut", text[: len(text) // 2], None, "no '; autonav:' header"),
            variant("header", "no-header", text.replace("; autonav:", "; other:"), None,
                    "no '; autonav:' header line"),
            variant("nonnumber", "steps-abc", text.replace("steps=6", "steps=abc"), h,
                    "header field 'steps' is malformed"),
            variant("nan", "start-nan", text.replace("start=1,1", "start=nan,1"), h,
                    "header field 'start' is malformed"),
            variant("range", "steps-0", text.replace("steps=6", "steps=0"), h,
                    "header field 'steps' must be a positive integer"),
            variant("field", "no-goal", text.replace(" goal=9,1", ""), h, "header lacks 'goal='"),
            # The response has values for 6 steps only: an-extract names it, allocates nothing.
            Variant("huge", "steps-999999",
                    self.write("formula-steps-999999.smt2", text.replace("steps=6", "steps=999999")),
                    _at("response.txt"), "no value for 'x_7' \\(the formula has 999999 steps"),
        ]
        return v

    def response_variants(self):
        text = self.read("response.txt")

        def variant(cls, name, content, line, what):
            file = "response-%s.txt" % name
            return Variant(cls, name, self.write(file, content), _at(file, line), what)

        v = self._common("response", ".txt", lambda n: _at(n), "no answer",
                         lambda n: _at(n, 1), "not solver output")
        v += [
            variant("truncated", "cut", text[: len(text) // 2], 2, "'\\(' is never closed"),
            variant("header", "not-solver-output", "hello world\n", 1, "not solver output"),
            variant("nonnumber", "value-abc", text.replace("(x_1 (/ 3201 1000))", "(x_1 abc)"), 2,
                    "'x_1' is not a real number"),
            variant("range", "division-by-zero", text.replace("(/ 3201 1000)", "(/ 3201 0)", 1), 2,
                    "division by zero"),
            variant("field", "no-x_3", text.replace("(x_3 (/ 6469 2000)) ", ""), None,
                    "no value for 'x_3'"),
        ]
        return v

    # ---- MovingAI scenario --------------------------------------------------------------------

    def scen_variants(self):
        text = self.read("tiny.map.scen")
        lines = text.rstrip("\n").split("\n")

        def variant(cls, name, content, line, what, where=None):
            file = "scen-%s.map.scen" % name
            return Variant(cls, name, self.write(file, content), where or _at(file, line), what)

        def field(row, k, value):
            out = list(lines)
            f = out[row - 1].split("\t")
            f[k] = value
            out[row - 1] = "\t".join(f)
            return "\n".join(out) + "\n"

        v = self._common("scen", ".map.scen", lambda n: _at(n), "scenario has no queries",
                         lambda n: _at(n, 1), "expected 9 fields")
        v += [
            variant("truncated", "row-cut", "\n".join(lines[:-1] + [lines[-1][:12]]), len(lines),
                    "expected 9 fields"),
            variant("header", "version-2", "version 2\n" + "\n".join(lines[1:]) + "\n", 1,
                    "unsupported scenario version '2'"),
            variant("nonnumber", "start-abc", field(2, 4, "abc"), 2, "start x 'abc' is not an integer"),
            variant("nan", "optimum-nan", field(2, 8, "nan"), 2,
                    "optimal length 'nan' is not a non-negative number"),
            variant("range", "start-negative", field(2, 4, "-1"), 2, "start x -1 is negative"),
            variant("range", "start-outside", field(2, 4, "10"), 2,
                    re.escape("start (10, 0) lies outside in/tiny.map")),
            variant("image", "map-missing", text.replace("maps/test/tiny.map", "maps/nope.map"),
                    None, "cannot open: No such file or directory", where=_at("nope.map")),
        ]
        return v

    # ---- an-bench: pairs files and result rows -----------------------------------------------

    def pairs_variants(self):
        text = self.read("pairs.txt")
        lines = text.rstrip("\n").split("\n")

        def variant(cls, name, content, line, what):
            file = "pairs-%s.txt" % name
            return Variant(cls, name, self.write(file, content), _at(file, line), what)

        def field(k, value):
            f = lines[1].split(" ")
            f[k] = value
            return "\n".join([lines[0], " ".join(f)]) + "\n"

        v = self._common("pairs", ".txt", lambda n: _at(n), "no queries", lambda n: _at(n, 1),
                         "expected 7 fields")
        v += [
            variant("truncated", "row-cut", lines[0] + "\n" + lines[1][:24], 2,
                    "expected 7 fields"),
            variant("nonnumber", "start-abc", field(2, "abc"), 2, ".*start.*abc"),
            variant("nan", "inflate-nan", field(6, "nan"), 2, ".*nan"),
            variant("range", "steps-0", field(4, "0"), 2,
                    "steps: expected a whole number >= 1, got '0'"),
            variant("range", "inflate-negative", field(6, "-1"), 2, ".*inflate"),
            variant("image", "map-missing", field(1, "in/nope.yaml"), None,
                    "cannot open: No such file or directory"),
        ]
        v[-1].where = _at("nope.yaml")
        return v

    def rows_variants(self):
        text = self.read("rows.csv")
        lines = text.rstrip("\n").split("\n")
        n = len(lines[0].split(","))

        def variant(cls, name, content, line, what):
            file = "rows-%s.csv" % name
            return Variant(cls, name, self.write(file, content), _at(file, line), what)

        def field(row, k, value):
            out = list(lines)
            f = out[row - 1].split(",")
            f[k] = value
            out[row - 1] = ",".join(f)
            return "\n".join(out) + "\n"

        v = self._common("rows", ".csv", lambda n: _at(n) + r"(:\d+)?", ".+",
                         lambda n: _at(n, 1), "expected %d fields" % n)
        v += [
            variant("truncated", "row-cut", "\n".join(lines[:-1] + [lines[-1][:30]]), len(lines),
                    "expected %d fields" % n),
            variant("header", "other-header", "a,b,c\n" + "\n".join(lines[1:]) + "\n", 1,
                    "expected %d fields" % n),
            variant("nonnumber", "length-abc", field(2, 9, "abc"), 2, "length"),
            variant("nan", "length-nan", field(2, 9, "nan"), 2, "length"),
            variant("range", "status-finished", field(2, 8, "finished"), 2,
                    "status: expected ok, no-path, invalid, timeout or error, got 'finished'"),
            variant("range", "repeat-0", field(2, 3, "0"), 2, "repeat"),
        ]
        return v

    # ---- an-sim --params YAML -----------------------------------------------------------------

    def params_variants(self):
        def variant(cls, name, content, line, what):
            file = "params-%s.yaml" % name
            return Variant(cls, name, self.write(file, content), _at(file, line), what)

        v = self._common("params", ".yaml", None, None, lambda n: _at(n, 3), ".+")
        # An empty file sets no flag, which is valid.
        v[2] = Variant("empty", "empty file (no flags: valid)", v[2].path, "", "", outcome="ok",
                       exit=0)
        v += [
            variant("header", "not-flags", "- a\n- b\n", 1, "expected flag: value lines"),
            variant("nonnumber", "radius-abc", "radius: abc\n", 1,
                    "--radius: must be a number > 0, got 'abc'"),
            variant("nan", "radius-nan", "radius: nan\n", 1,
                    "--radius: must be a number > 0, got 'nan'"),
            variant("range", "radius-negative", "radius: -1\n", 1,
                    "--radius: must be a number > 0, got '-1'"),
            variant("range", "unknown-flag", "beams: 31\nwheels: 3\n", 2,
                    "unknown parameter 'wheels'"),
        ]
        return v
