#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Where an-slam and a reference trajectory disagree, which one do the scans side with?
(docs/slam.md, "the reference is an estimate"; the table goes to bench/results/slam-arbiter.md.)

For each case: an-slam maps a log, `an-eval traj` aligns its trajectory onto the reference, and
`an-eval scans --revisits 30` refines every revisited scan of each trajectory against the map of
that trajectory's own other passes. The disagreement e = an-slam - reference at a scan, and each
trajectory's refinement projected onto it, say how far the scans pull the reference towards
an-slam and an-slam towards the reference. A trajectory that is right where they disagree is not
pulled (the scans' floor). The poses are ranked by |e|; the table gives the worst quarter and the
rest.

Cases: the shipped noisy Radish logs and the same logs with exact odometry (the reference poses
as odometry), against the Radish references; and, to calibrate the test, replays of the ACES
trajectory (`an-sim corrupt --world`, odometry variances x2, where an-slam is 6-9 cm off)
against their exact truth, where the right answer is known to be the reference.

usage: bench/slam_arbiter.py [OUT_DIR] [--data DIR]
The binaries (an-slam, an-eval, an-sim) come from PATH.
"""
import argparse, csv, math, os, statistics, sys

from datadir import data_dir
from slam import root, run, summary

REVISITS = "30"


def read_poses(path):
    with open(path) as f:
        return {round(float(r["t"]), 4): (float(r["x"]), float(r["y"])) for r in csv.DictReader(f)}


def revisit_refinement(log, traj, out):
    run(["an-eval", "scans", log, traj, "--revisits", REVISITS, "-o", out])
    return read_poses(out)


def arbitrate(log, estimate, reference, stem):
    """Rows (|e|, pull of the reference towards the estimate, pull of the estimate towards the
    reference, |refinement| of each) for every scan that both trajectories' revisits refine."""
    align = stem + "-align.txt"
    ate = summary(run(["an-eval", "traj", estimate, reference, "--transform-out", align]).stdout)
    ax, ay, at = (float(v) for v in open(align).read().split(","))
    c, s = math.cos(at), math.sin(at)

    def aligned(p):
        return (ax + c * p[0] - s * p[1], ay + s * p[0] + c * p[1])

    est, ref = read_poses(estimate), read_poses(reference)
    est_fix = revisit_refinement(log, estimate, stem + "-revisit-estimate.csv")
    ref_fix = revisit_refinement(log, reference, stem + "-revisit-reference.csv")
    rows = []
    for t in est:
        if t not in ref or t not in est_fix or t not in ref_fix:
            continue
        e0, r0, e1 = aligned(est[t]), ref[t], aligned(est_fix[t])
        ex, ey = e0[0] - r0[0], e0[1] - r0[1]
        n = math.hypot(ex, ey)
        if n == 0:
            continue
        ce = (e1[0] - e0[0], e1[1] - e0[1])
        cr = (ref_fix[t][0] - r0[0], ref_fix[t][1] - r0[1])
        rows.append((n, (cr[0] * ex + cr[1] * ey) / n, -(ce[0] * ex + ce[1] * ey) / n,
                     math.hypot(*ce), math.hypot(*cr)))
    rows.sort(key=lambda r: -r[0])
    return float(ate["ate_rmse"]), rows


def part(name, rows):
    med = lambda i: statistics.median(r[i] for r in rows)
    frac = lambda i: sum(r[i] > 0.01 for r in rows) / len(rows)
    return (f"{name} ({len(rows)}) | {med(0):.3f} | {med(1):+.3f} ({frac(1):.0%}) | "
            f"{med(2):+.3f} ({frac(2):.0%}) | {med(4):.3f} / {med(3):.3f}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", nargs="?", default="out/bench/slam-arbiter")
    ap.add_argument("--data", help="folder of the Radish logs (default: $AUTONAV_DATA/carmen)")
    a = ap.parse_args()
    a.data = a.data or data_dir("carmen")
    os.makedirs(a.out, exist_ok=True)
    cases = []  # (label, log, estimate, reference)
    for name in ("intel", "aces"):
        corrected = os.path.join(a.data, f"{name}-corrected.log.gz")
        truth = os.path.join(a.data, f"{name}-truth.csv")
        noisy = os.path.join(a.data, f"{name}-noisy-s1.clf.gz")
        if not os.path.exists(corrected):
            sys.exit(f"bench/slam_arbiter.py: {corrected}: not found (--data)")
        stem = os.path.join(a.out, name)
        run(["an-slam", noisy, "-o", stem + ".yaml", "--trajectory", stem + ".csv", "-q"])
        cases.append((f"{name}-noisy-s1 vs the Radish reference", noisy, stem + ".csv", truth))
        exact = stem + "-exact-odometry"
        run(["an-sim", "corrupt", corrected, "--no-noise", "--odom-origin", "zero", "-o",
             exact + ".clf", "--truth", exact + "-truth.csv", "-q"])
        run(["an-slam", exact + ".clf", "-o", exact + ".yaml", "--trajectory", exact + ".csv", "-q"])
        cases.append((f"{name}, exact odometry, vs the Radish reference", exact + ".clf",
                      exact + ".csv", exact + "-truth.csv"))
    corrected = os.path.join(a.data, "aces-corrected.log.gz")
    world = os.path.join(a.out, "aces-world.yaml")
    run(["an-slam", corrected, "--poses", os.path.join(a.data, "aces-truth.csv"), "-o", world, "-q"])
    for seed in (2, 3, 4):
        stem = os.path.join(a.out, f"aces-replay-x2-s{seed}")
        run(["an-sim", "corrupt", corrected, "--world", world, "--seed", str(seed),
             "--odom-alpha", "0.1,0.02,0.1,0.02", "--odom-origin", "zero", "-o", stem + ".clf",
             "--truth", stem + "-truth.csv", "-q"])
        run(["an-slam", stem + ".clf", "-o", stem + ".yaml", "--trajectory", stem + ".csv", "-q"])
        cases.append((f"calibration: ACES replay, odometry x2, seed {seed}, vs its exact truth",
                      stem + ".clf", stem + ".csv", stem + "-truth.csv"))

    lines = ["| case | ATE (m) | poses ranked by disagreement (scans both revisit) | disagreement "
             "median (m) | reference pulled towards an-slam: median (share > 1 cm) | an-slam "
             "pulled towards the reference | refinement median, reference / an-slam (m) |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for i, (label, log, est, ref) in enumerate(cases):
        ate, rows = arbitrate(log, est, ref, os.path.join(a.out, f"case{i}"))
        q = len(rows) // 4
        for j, (name, sel) in enumerate((("worst quarter", rows[:q]), ("the rest", rows[q:]))):
            head = f"| {label} | {ate:.3f} | " if j == 0 else "| | | "
            lines.append(head + part(name, sel) + " |")
    table = "\n".join(lines) + "\n"
    with open(os.path.join(a.out, "slam-arbiter.md"), "w") as f:
        f.write(table)
    print(table, end="")


if __name__ == "__main__":
    main()
