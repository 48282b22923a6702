#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Issue 8's big map: a generated 10 000 x 10 000 indoor map (bench/make_worlds_boxes.py rooms,
100 x 100 rooms of 5 m at 0.05 m per cell, 500 m x 500 m) through an-analyze, an-plan A* and JPS,
and the SMT pipeline (an-plan --algo smt --lazy --steps auto) on queries of growing length.

Each run's wall time, user CPU time and peak RSS come from GNU time (/usr/bin/time -v); the SMT
planner checks its plan on the map with an-check's test (exit 1 if it fails). Writes OUT/big-map.md (and OUT/rooms10k/: the map, plans,
stats, kept formulas, logs).

usage: bench/big_map.py OUT [--n 57000] [--seed 1] [--timeout 300] [--goals X,Y;X,Y;...]
The an-* tools must be on PATH.
"""
import argparse, json, os, re, shutil, subprocess, sys

HERE = os.path.dirname(os.path.abspath(__file__))
START = "0.375,0.375"
RADIUS = "0.2"


def timed(cmd, log):
    """Runs cmd under GNU time; returns (exit code, wall s, user s, peak RSS MB, stderr tail)."""
    r = subprocess.run(["/usr/bin/time", "-v"] + cmd, capture_output=True, text=True)
    with open(log, "w") as f:
        f.write(" ".join(cmd) + "\n" + r.stdout + r.stderr)
    def field(name):
        m = re.search(re.escape(name) + r": (.*)", r.stderr)
        return m.group(1).strip() if m else ""
    wall = field("Elapsed (wall clock) time (h:mm:ss or m:ss)")
    parts = [float(p) for p in wall.split(":")] if wall else [0]
    seconds = sum(p * 60 ** i for i, p in enumerate(reversed(parts)))
    user = float(field("User time (seconds)") or 0)
    rss = int(field("Maximum resident set size (kbytes)") or 0) / 1024
    lines = [l for l in r.stderr.splitlines() if l.startswith("an-")]
    return r.returncode, seconds, user, rss, (lines[-1] if lines else "")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--n", type=int, default=57000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", default="300")
    ap.add_argument("--goals", default="50.75,50.75;100.75,100.75;499.625,499.625")
    a = ap.parse_args()
    w = os.path.join(a.out, "rooms10k")
    os.makedirs(a.out, exist_ok=True)
    if not os.path.exists(os.path.join(w, "map.yaml")):
        subprocess.run([sys.executable, os.path.join(HERE, "make_worlds_boxes.py"), "--kind", "rooms",
                        "--n", str(a.n), "--seed", str(a.seed), w, "--map-resolution", "0.05"],
                       check=True, stdout=subprocess.DEVNULL)
    m = os.path.join(w, "map.yaml")
    rows = []
    code, s, u, rss, last = timed(["an-analyze", m, "-o", os.path.join(w, "cover.csv")],
                                  os.path.join(w, "analyze.log"))
    rows.append(["an-analyze --method cover", "", code, s, u, rss, last])
    far = a.goals.split(";")[-1]
    for algo in ["astar", "jps"]:
        plan = os.path.join(w, f"plan-{algo}.csv")
        code, s, u, rss, last = timed(["an-plan", m, "--algo", algo, "--start", START, "--goal", far,
                                       "--inflate", RADIUS, "-o", plan], os.path.join(w, f"{algo}.log"))
        rows.append([f"an-plan --algo {algo}", far, code, s, u, rss, last])
    for goal in a.goals.split(";"):
        name = "smt-" + goal.split(",")[0]
        keep = os.path.join(w, name)
        shutil.rmtree(keep, ignore_errors=True)
        plan = os.path.join(w, name + ".csv")
        stats = os.path.join(w, name + "-stats.json")
        code, s, u, rss, last = timed(
            ["an-plan", m, "--algo", "smt", "--lazy", "--start", START, "--goal", goal, "--inflate",
             RADIUS, "--max-step", "2", "--param", "max_steps=4096", "--timeout", a.timeout,
             "--keep-formulas", keep, "-o", plan, "--stats", stats], os.path.join(w, name + ".log"))
        extra = ""
        if os.path.exists(stats):
            st = json.load(open(stats))
            extra = (f"; M {st.get('smt_steps')} (bound {st.get('smt_lower_bound')}), "
                     f"trace {st.get('smt_trace')}")
        rows.append(["an-plan --algo smt --lazy", goal, code, s, u, rss, last + extra])
    lines = ["| run | goal (start " + START + ") | exit | wall s | user s | peak RSS MB | result |",
             "|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]:.1f} | {r[4]:.1f} | {r[5]:.0f} | {r[6]} |")
    text = ("# The 10 000 x 10 000 map (bench/big_map.py)\n\n" + "\n".join(lines) + "\n")
    with open(os.path.join(a.out, "big-map.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
