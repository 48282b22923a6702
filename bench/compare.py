#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The paper's comparison on the example worlds: for each start/goal pair, the SMT pipeline
(lra-faces, built-in z3) beside bfs, astar, jps, theta and visgraph from an-plan: time (median
of --reps runs), length, length / visgraph optimum, and the grid's node and edge counts. Writes
compare.csv, compare.md and one overlay PNG per pair (SMT blue, A* red) to OUT.

usage: bench/compare.py PAIRS_FILE OUT_DIR [--reps 3]
PAIRS_FILE lines: name map start goal steps max_step inflate   ('#' comments)
Every (pair, planner) job is independent files in, files out; see bench/README.md for spreading
them over cores or machines.
"""
import argparse, json, os, statistics, subprocess, sys

PLANNERS = ["bfs", "astar", "jps", "theta", "visgraph"]


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    return r


def stats_of(path):
    with open(path) as f:
        return json.load(f)


def plan_length(path):
    pts = [tuple(map(float, l.split(",")[1:])) for l in open(path).read().split("\n")[1:] if l]
    return sum(((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5 for a, b in zip(pts, pts[1:]))


def smt_job(d, map_path, start, goal, steps, max_step, inflate, reps):
    obstacles = os.path.join(d, "obstacles.csv")
    run(["an-analyze", "-q", map_path, "-o", obstacles])
    formula = os.path.join(d, "smt.smt2")
    r = run(["an-encode", "-q", obstacles, "--start", start, "--goal", goal, "--steps", steps,
             "--max-step", max_step, "--inflate", inflate, "-o", formula])
    if r.returncode:
        sys.exit(r.stderr)
    times = []
    for _ in range(reps):
        st = os.path.join(d, "smt.solve.json")
        r = run(["an-solve", "-q", formula, "-o", os.path.join(d, "smt.response.txt"),
                 "--timeout", "60", "--stats", st])
        times.append(stats_of(st)["seconds"])
    if r.returncode:
        return dict(planner="smt lra-faces", status="no plan", seconds=statistics.median(times))
    plan = os.path.join(d, "smt.plan.csv")
    run(["an-extract", "-q", formula, os.path.join(d, "smt.response.txt"), "-o", plan])
    ok = run(["an-check", "-q", map_path, plan, "--inflate", inflate]).returncode == 0
    return dict(planner="smt lra-faces", status="valid" if ok else "COLLIDES",
                seconds=statistics.median(times), length=plan_length(plan), plan=plan)


def plan_job(d, map_path, start, goal, inflate, algo, reps):
    plan = os.path.join(d, f"{algo}.plan.csv")
    st = os.path.join(d, f"{algo}.json")
    cmd = ["an-plan", "-q", map_path, "--start", start, "--goal", goal, "--inflate", inflate,
           "--algo", algo, "--stats", st, "-o", plan]
    if algo == "visgraph":
        cmd += ["--obstacles", os.path.join(d, "obstacles.csv")]
    times = []
    for _ in range(reps):
        r = run(cmd)
        if r.returncode:
            return dict(planner=algo, status="no plan: " + r.stderr.strip())
        s = stats_of(st)
        times.append((s.get("time_us", 0) + s.get("build_us", 0)) / 1e6)
    ok = run(["an-check", "-q", map_path, plan, "--inflate", inflate]).returncode == 0
    return dict(planner=algo, status="valid" if ok else "COLLIDES", seconds=statistics.median(times),
                search_s=s.get("time_us", 0) / 1e6, length=s.get("length", plan_length(plan)),
                nodes=s.get("nodes", ""), edges=s.get("edges", ""), expansions=s.get("expansions", ""),
                plan=plan)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("pairs")
    ap.add_argument("out")
    ap.add_argument("--reps", type=int, default=3)
    a = ap.parse_args()
    rows = []
    for line in open(a.pairs):
        if not line.strip() or line.startswith("#"):
            continue
        name, map_path, start, goal, steps, max_step, inflate = line.split()
        d = os.path.join(a.out, name)
        os.makedirs(d, exist_ok=True)
        pair_rows = [smt_job(d, map_path, start, goal, steps, max_step, inflate, a.reps)]
        pair_rows += [plan_job(d, map_path, start, goal, inflate, p, a.reps) for p in PLANNERS]
        best = next((r["length"] for r in pair_rows if r["planner"] == "visgraph" and "length" in r), None)
        for r in pair_rows:
            r.update(pair=name, map=os.path.basename(map_path), steps=steps)
            if best and "length" in r:
                r["ratio"] = r["length"] / best
            print(f"{name} {r['planner']:14} {r['status'][:40]:10} {r.get('seconds', float('nan')):.4f}s "
                  f"len={r.get('length', float('nan')):.3f}", file=sys.stderr)
        plans = {r["planner"]: r.get("plan") for r in pair_rows}
        if plans.get("smt lra-faces") and plans.get("astar"):
            run(["an-render", "-q", map_path, "--obstacles", os.path.join(d, "obstacles.csv"),
                 "--plan", plans["smt lra-faces"] + ":blue:SMT", "--plan", plans["astar"] + ":red:A*",
                 "-o", os.path.join(a.out, f"{name}.png")])
        rows += pair_rows
    keys = ["pair", "map", "planner", "status", "seconds", "search_s", "length", "ratio", "nodes",
            "edges", "expansions"]
    fmt = lambda v: f"{v:.4f}" if isinstance(v, float) else str(v)
    with open(os.path.join(a.out, "compare.csv"), "w") as f:
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join(fmt(r.get(k, "")) for k in keys) + "\n")
    with open(os.path.join(a.out, "compare.md"), "w") as f:
        f.write("| pair | map | planner | status | median s | length m | / visgraph | nodes | edges | expansions |\n")
        f.write("|" + "---|" * 10 + "\n")
        for r in rows:
            f.write("| " + " | ".join(fmt(r.get(k, "")) for k in
                    ["pair", "map", "planner", "status", "seconds", "length", "ratio", "nodes", "edges",
                     "expansions"]) + " |\n")
    print(f"wrote {a.out}/compare.md, compare.csv and one PNG per pair", file=sys.stderr)


if __name__ == "__main__":
    main()
