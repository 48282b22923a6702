#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The paper's Table 1 for the SMT pipeline: for each start/goal pair of a pairs file, each
encoding and each solver, the formula's variables, assertions and atoms, the solve time (median
of --reps runs), the answer and an-check's verdict. Writes table.csv and table.md to OUT.

usage: bench/smt_table.py PAIRS_FILE OUT_DIR [--reps 3] [--timeout 60]
PAIRS_FILE lines: name map start goal steps max_step inflate   ('#' comments)
The an-* tools must be on PATH.
"""
import argparse, json, os, statistics, subprocess, sys

CONFIGS = [  # (encoding, an-encode flags, solver label, an-solve --solver value; None = built-in)
    ("lra-faces", [], "built-in z3", None),
    ("lra-faces", [], "z3 process", "z3"),
    ("lra-faces", [], "cvc5 process", "cvc5"),
    ("nra-paper", [], "built-in z3", None),
    ("nra-paper", [], "z3 process", "z3"),
    ("nra-paper", [], "cvc5 process", "cvc5"),
    ("nra-paper", ["--prune"], "built-in z3", None),
    ("nra-paper", ["--prune"], "z3 process", "z3"),
]
ANSWER = {0: "sat", 1: "unsat", 2: "error", 3: "unknown/timeout"}


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def load(path):
    with open(path) as f:
        return json.load(f)


def bench_pair(pair, out, reps, timeout):
    name, map_path, start, goal, steps, max_step, inflate = pair
    d = os.path.join(out, name)
    os.makedirs(d, exist_ok=True)
    obstacles = os.path.join(d, "obstacles.csv")
    r = run(["an-analyze", "-q", map_path, "-o", obstacles])
    if r.returncode:
        sys.exit(r.stderr)
    rows = []
    for encoding, flags, label, solver in CONFIGS:
        variant = encoding + "".join(flags).replace("--", "+")
        formula = os.path.join(d, f"{variant}.smt2")
        enc_stats = os.path.join(d, f"{variant}.encode.json")
        r = run(["an-encode", "-q", obstacles, "--start", start, "--goal", goal, "--steps", steps,
                 "--max-step", max_step, "--inflate", inflate, "--encoding", encoding,
                 "--stats", enc_stats, "-o", formula] + flags)
        if r.returncode:
            sys.exit(r.stderr)
        es = load(enc_stats)
        tag = label.split()[0]
        times, codes = [], []
        for k in range(reps):
            resp = os.path.join(d, f"{variant}-{tag}.response.txt")
            st = os.path.join(d, f"{variant}-{tag}.solve.json")
            cmd = ["an-solve", "-q", formula, "-o", resp, "--timeout", str(timeout), "--stats", st]
            if solver:
                cmd += ["--solver", solver]
            r = run(cmd)
            codes.append(r.returncode)
            times.append(load(st)["seconds"] if os.path.exists(st) else float("nan"))
            if r.returncode == 3 and k == 0 and "timed out" in r.stderr:
                break  # a timeout repeats; one is enough
        code = max(set(codes), key=codes.count)
        verdict = "-"
        if code == 0:
            plan = os.path.join(d, f"{variant}-{tag}.plan.csv")
            run(["an-extract", "-q", formula, resp, "-o", plan])
            c = run(["an-check", "-q", map_path, plan, "--inflate", inflate, "--start", start,
                     "--goal", goal])
            verdict = "valid" if c.returncode == 0 else "COLLIDES"
        rows.append(dict(pair=name, start=start, goal=goal, steps=steps, obstacles=es["obstacles"],
                         encoding=variant, solver=label, variables=es["variables"],
                         assertions=es["assertions"], atoms=es["atoms"],
                         answer=ANSWER.get(code, str(code)),
                         seconds=statistics.median(times), runs=len(times), check=verdict))
        print(f"{name} {variant:16} {label:12} {rows[-1]['answer']:8} "
              f"{rows[-1]['seconds']:.3f}s {verdict}", file=sys.stderr)
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("pairs")
    ap.add_argument("out")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--timeout", type=float, default=60)
    a = ap.parse_args()
    pairs = [l.split() for l in open(a.pairs) if l.strip() and not l.startswith("#")]
    rows = []
    for p in pairs:
        rows += bench_pair(p, a.out, a.reps, a.timeout)
    keys = list(rows[0].keys())
    with open(os.path.join(a.out, "table.csv"), "w") as f:
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join(f"{r[k]:.4f}" if isinstance(r[k], float) else str(r[k]) for k in keys) + "\n")
    with open(os.path.join(a.out, "table.md"), "w") as f:
        f.write("| pair | M | obstacles | encoding | solver | variables | assertions | atoms | answer | "
                "median s | runs | an-check |\n|" + "---|" * 12 + "\n")
        for r in rows:
            f.write(f"| {r['pair']} | {r['steps']} | {r['obstacles']} | {r['encoding']} | {r['solver']} | "
                    f"{r['variables']} | {r['assertions']} | {r['atoms']} | {r['answer']} | "
                    f"{r['seconds']:.3f} | {r['runs']} | {r['check']} |\n")
    print(f"wrote {a.out}/table.md and table.csv", file=sys.stderr)


if __name__ == "__main__":
    main()
