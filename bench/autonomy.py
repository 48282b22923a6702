#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The whole loop (examples/autonomy.sh) on the issue-8 worlds: environment-1 and environment-2
with three seeds each, and den011d (MovingAI) converted to PGM/YAML at 0.25 m per cell.

Writes OUT/RUN/ (each run's folder, with index.html) and OUT/autonomy.md: per stage wall time
(explore, slam, localize, analyze, plan, drive) and the final true distance to the goal.
The an-* tools must be on PATH.

With --offices SEEDS (e.g. 101-110) it runs instead on generated offices of repeated rooms
(maps/make_office.py, each seed's own random reachable start and goal) and writes
OUT/autonomy-offices.md: per run whether the robot reached the goal, or why it stopped (the
loop's last stderr line), the localization verdict, the drive's largest deviation from the plan.

usage: bench/autonomy.py OUT [--seeds 1,2,3] [--movingai tests/data/movingai/den011d.map]
                         [--offices 101-110]
"""
import argparse, json, os, subprocess, sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
STAGES = ["explore", "slam", "localize", "analyze", "plan", "drive"]
# World, start X,Y,THETA, goal X,Y: the same queries as the demo and the closing notes.
WORLDS = [
    ("environment-1", os.path.join(ROOT, "maps/environment-1.yaml"), "1,1,0", "8.5,1.5"),
    ("environment-2", os.path.join(ROOT, "maps/environment-2.yaml"), "2,10,0", "12.5,18.5"),
]
DEN = ("den011d", None, "16.625,17.875,0", "24.625,20.875")


def run_one(name, world, start, goal, seed, out):
    folder = os.path.join(out, f"{name}-s{seed}")
    cmd = ["bash", os.path.join(ROOT, "examples/autonomy.sh"), world, "--start", start,
           "--goal", goal, "--seed", str(seed), "--out", folder]
    r = subprocess.run(cmd, capture_output=True, text=True)
    times = {}
    path = os.path.join(folder, "times.txt")
    if os.path.exists(path):
        for line in open(path):
            parts = line.split()
            if len(parts) >= 2:
                times[parts[0]] = parts[1]
    return r.returncode, times, r.stderr.strip().splitlines()[-1:] or [""]


def seed_list(text):
    if "-" in text:
        a, b = text.split("-")
        return list(range(int(a), int(b) + 1))
    return [int(v) for v in text.split(",")]


def offices(a):
    rows = []
    for seed in seed_list(a.offices):
        world = os.path.join(a.out, f"office-{seed}.yaml")
        query = os.path.join(a.out, f"office-{seed}.json")
        subprocess.run([sys.executable, os.path.join(ROOT, "maps/make_office.py"), "--seed",
                        str(seed), "-o", world, "--query", query], check=True,
                       stdout=subprocess.DEVNULL)
        q = json.load(open(query))
        start = ",".join(str(v) for v in q["start"])
        goal = ",".join(str(v) for v in q["goal"])
        name = f"office-{seed}"
        code, times, last = run_one(name, world, start, goal, 1, a.out)
        folder = os.path.join(a.out, f"{name}-s1")
        verdict = "-"
        log = os.path.join(folder, "localize.log")
        if os.path.exists(log):
            verdict = open(log).read().strip().splitlines()[-1].replace("localize: ", "")
        outcome = {0: "reached", 1: "not reached", 3: "stopped"}.get(code, f"exit {code}")
        total = sum(float(times[s]) for s in STAGES if s in times)
        rows.append([str(seed), start, goal, f"{q['goal_path_m']:.1f}", outcome, verdict,
                     times.get("deviation", "-"), times.get("goal_distance", "-"),
                     f"{total:.0f}", last[0].replace("|", "/")])
        print(" | ".join(rows[-1]), file=sys.stderr)
    head = ["seed", "start", "goal", "path m", "outcome", "localization", "max deviation m",
            "goal distance m", "total s", "last line"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    ok = sum(1 for r in rows if r[4] == "reached")
    stopped = sum(1 for r in rows if r[4] == "stopped")
    text = (f"# The whole loop on generated offices: {ok}/{len(rows)} reached, {stopped} stopped "
            f"before driving with a reason\n\nProduced by `bench/autonomy.py OUT --offices "
            f"{a.offices}` (examples/autonomy.sh per world, seed 1).\n\n" + "\n".join(lines) + "\n")
    with open(os.path.join(a.out, "autonomy-offices.md"), "w") as f:
        f.write(text)
    print(text)
    return 0 if ok == len(rows) else 1


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--movingai", default=os.path.join(ROOT, "tests/data/movingai/den011d.map"))
    ap.add_argument("--offices", help="seeds of maps/make_office.py worlds, e.g. 101-110")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    if a.offices:
        return offices(a)
    runs = [(n, w, s, g, int(seed)) for n, w, s, g in WORLDS for seed in a.seeds.split(",")]
    if os.path.exists(a.movingai):
        den = os.path.join(a.out, "den011d.yaml")
        subprocess.run([sys.executable, os.path.join(ROOT, "maps/from_movingai.py"), a.movingai,
                        "--resolution", "0.25", "-o", den], check=True)
        runs.append((DEN[0], den, DEN[2], DEN[3], 1))
    rows = []
    for name, world, start, goal, seed in runs:
        code, times, last = run_one(name, world, start, goal, seed, a.out)
        total = sum(float(times[s]) for s in STAGES if s in times)
        rows.append([name, str(seed), "yes" if code == 0 else f"no (exit {code})"] +
                    [times.get(s, "-") for s in STAGES] + [f"{total:.1f}", times.get("goal_distance", "-")])
        print(" ".join(rows[-1]), "|", last[0], file=sys.stderr)
    head = ["world", "seed", "reached"] + [f"{s} s" for s in STAGES] + ["total s", "goal distance m"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    ok = sum(1 for r in rows if r[2] == "yes")
    text = (f"# The whole loop: examples/autonomy.sh ({ok}/{len(rows)} reached the goal)\n\n"
            + "\n".join(lines) + "\n")
    with open(os.path.join(a.out, "autonomy.md"), "w") as f:
        f.write(text)
    print(text)
    return 0 if ok == len(rows) else 1


if __name__ == "__main__":
    sys.exit(main())
