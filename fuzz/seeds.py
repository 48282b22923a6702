#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Gathers every fuzz target's seed corpus from the repository's own test files.

    fuzz/seeds.py [OUT_DIR]        (default out/fuzz/corpus)

Files under tests/data, tests/golden/inputs, the golden cases' expected outputs and maps/ go
to the target whose reader takes them, by name and, for CSVs, by header. Long text files are
cut to their first lines and large binary files left out, since a fuzzer mutates small inputs
best. Each seed is stored as OUT_DIR/<target>/<sha1 of its bytes>, libFuzzer's own naming:
re-running adds nothing twice and keeps what fuzzing added to the corpus.
"""
import hashlib
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
MAX_BYTES = 65536
MAX_LINES = 60
SOLVER_OUTPUT = re.compile(rb"^(sat|unsat|unknown|timeout|\(error)", re.M)


def head(data):
    return b"".join(data.splitlines(keepends=True)[:MAX_LINES])


def header(data):
    """The first line that is not a '#' comment."""
    for line in data.splitlines():
        if not line.startswith(b"#"):
            return line.strip()
    return b""


def extract_pairs(path, formula):
    """an-extract's inputs (fuzz/extract_fuzz.cpp): the formula, a NUL, a response to it. For a
    formula of tests/data/formulas, what solvers answered (tests/data/responses/*-NAME.txt);
    for a golden case's plan.smt2, the case's response.txt."""
    if path.parent.name == "formulas":
        responses = sorted((path.parent.parent / "responses").glob("*-" + path.stem + ".txt"))
    else:
        responses = [r for r in [path.parent / "response.txt"] if r.is_file()]
    for response in responses:
        both = formula + b"\0" + response.read_bytes()
        if len(both) <= MAX_BYTES:
            yield "extract", both


def seeds(path):
    """(target, bytes) pairs for one file."""
    data = path.read_bytes()
    small = len(data) <= MAX_BYTES
    name = path.name
    if name.endswith(".pgm") and small:
        yield "pgm", data
    elif name.endswith(".map") and small:
        yield "movingai_map", data
    elif name.endswith(".scen"):
        yield "movingai_scen", head(data)
    elif name.endswith(".smt2"):
        yield "formula_header", head(data)
        yield from extract_pairs(path, data)
    elif name.endswith(".gz") and small:
        yield "carmen", data
    elif name.endswith((".clf", ".log")):
        yield "carmen", head(data)
    elif name.endswith(".yaml"):
        yield "param_file", data
        # The map as ReadMap sees it: the YAML, a NUL, its image (see map_yaml_fuzz.cpp).
        image = re.search(rb"^image: *(\S+)", data, re.M)
        pgm = path.parent / image.group(1).decode() if image else None
        if pgm and pgm.is_file() and pgm.stat().st_size <= MAX_BYTES:
            yield "map_yaml", data + b"\0" + pgm.read_bytes()
        else:
            yield "map_yaml", data
    elif name.endswith(".csv"):
        h = header(data)
        if h.startswith(b"id,xmin,ymin,xmax,ymax"):
            yield "obstacles", head(data)
        elif h.startswith(b"i,x,y"):
            yield "plan", head(data)
        elif h.startswith(b"t,x,y,theta,weight"):
            yield "particles", head(data)
        elif h.startswith(b"t,x,y,theta"):
            yield "trajectory", head(data)
    elif (name.endswith(".txt") or name == "stdout") and SOLVER_OUTPUT.match(data[:200]):
        yield "smt_response", head(data)


def main():
    out = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "out" / "fuzz" / "corpus"
    roots = [ROOT / "tests" / "data", ROOT / "tests" / "golden" / "inputs", ROOT / "maps"]
    roots += sorted((ROOT / "tests" / "golden" / "cases").glob("*/expected"))
    for root in roots:
        for path in sorted(p for p in root.rglob("*") if p.is_file()):
            for target, data in seeds(path):
                if not data:
                    continue
                folder = out / target
                folder.mkdir(parents=True, exist_ok=True)
                seed = folder / hashlib.sha1(data).hexdigest()
                if not seed.exists():
                    seed.write_bytes(data)
    total = sum(1 for p in out.rglob("*") if p.is_file())
    print(f"fuzz/seeds.py: {total} inputs in {out}")


if __name__ == "__main__":
    main()
