#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""an-slam's figures (bench/results/slam.md, docs/slam.md): every Radish log of --data
(NAME-corrected.log*) given fresh noisy odometry, its own trajectory replayed with an exact
truth, and simulated explorations of four worlds.

usage: bench/slam.py [OUT_DIR] [--data DIR] [--movingai DIR] [--seeds 3] [--first-seed S]
                     [--sim-seeds 2] [--threads 0]

Real logs: each NAME-corrected log gets new odometry noise (`an-sim corrupt --seed S
--odom-origin zero`, the noise model of the shipped noisy logs) for --seeds seeds starting at
--first-seed (by default taken from the clock, so that every run of the bench maps odometry no
setting was chosen on; the seeds are printed with the table, and --first-seed repeats a run). Each
run gives the ATE against the Radish reference (itself an estimate), the revisit consistency of
an-slam's and of the reference's poses (`an-eval scans --revisits 30`: each scan seen again on a
later pass refined against that pass's map; the median and RMS of the refinement say which
trajectory fits the scans), CPU seconds (user + system) per real second of log where the log's
timestamps are usable and per scan always, peak resident memory, and an-slam's verdict line.

Replays: each log's reference trajectory re-simulated in the map its reference poses draw
(`an-sim corrupt --world`), fresh noisy odometry; the truth is exact. Simulations: an-sim explore
at 5 Hz in environment-1 and -2, and in two worlds no setting was chosen on (crops of MovingAI's
8room_000 and maze512-4-0, when --movingai holds them).

The binaries (an-slam, an-eval, an-render, an-sim) come from PATH.
"""
import argparse, glob, gzip, json, os, shlex, statistics, subprocess, sys, time

from datadir import data_dir

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)
REVISITS = "30"


def run(cmd, ok=(0,)):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode not in ok:
        sys.exit("bench/slam.py: failed: " + " ".join(map(shlex.quote, cmd)) + "\n" + r.stderr)
    return r


def summary(line):
    return {k: v for k, v in (kv.split("=", 1) for kv in line.split())}


def timed(cmd):
    """CPU seconds (user + system), wall seconds, peak resident MiB and stderr of one run."""
    start = time.monotonic()
    r = run(["/usr/bin/time", "-f", "%U %S %M", *cmd], ok=(0, 1))
    wall = time.monotonic() - start
    lines = r.stderr.strip().splitlines()
    user, system, kib = lines[-1].split()
    return float(user) + float(system), wall, int(kib) / 1024, lines[:-1]


def scan_times(log):
    """The timestamps of a CARMEN log's laser scans (FLASER / ROBOTLASER1 / RAWLASER1)."""
    opener = gzip.open if log.endswith(".gz") else open
    times = []
    with opener(log, "rt", errors="replace") as f:
        for line in f:
            p = line.split()
            if p and p[0] in ("FLASER", "ROBOTLASER1", "RAWLASER1") and len(p) > 3:
                times.append(float(p[-3]))
    return times


def log_duration(times):
    """Real seconds a log spans, or None when its timestamps cannot say (all equal, wrapping, or
    printed so coarsely that most scans share one). A few scans a little out of order (Intel's
    log has four) do not matter."""
    if len(times) < 2 or len(set(times)) < 0.9 * len(times) or times[-1] <= times[0]:
        return None
    backwards = [a - b for a, b in zip(times, times[1:]) if b < a]
    if len(backwards) > 0.01 * len(times) or sum(backwards) > 0.01 * (times[-1] - times[0]):
        return None
    return times[-1] - times[0]


def verdict(lines):
    for line in lines:
        if ": check: " in line:
            return line.split(": check: ", 1)[1].split(":")[0].lower()
    return "none"


def odometry_csv(log, out):
    """The odometry pose of every scan of a FLASER log, as a trajectory CSV."""
    rows = []
    opener = gzip.open if log.endswith(".gz") else open
    with opener(log, "rt") as f:
        for line in f:
            p = line.split()
            if p and p[0] == "FLASER":
                n = int(p[1])
                rows.append((p[-3], p[2 + n + 3], p[2 + n + 4], p[2 + n + 5]))
    with open(out, "w") as f:
        f.write("t,x,y,theta\n")
        for r in rows:
            f.write(",".join(r) + "\n")


def revisits(log, traj):
    return summary(run(["an-eval", "scans", log, traj, "--revisits", REVISITS]).stdout)


def bench_real(corrected, out, seed, threads, reference_fit, render):
    name = os.path.basename(corrected).split("-corrected")[0]
    stem = os.path.join(out, f"{name}-s{seed}")
    log, truth, yaml, traj, stats = (stem + e for e in (".clf", "-truth.csv", ".yaml", ".csv",
                                                        ".json"))
    run(["an-sim", "corrupt", corrected, "-o", log, "--truth", truth, "--seed", str(seed),
         "--odom-origin", "zero", "-q"])
    cmd = ["an-slam", log, "-o", yaml, "--trajectory", traj, "--stats", stats,
           "--threads", str(threads)]
    cpu, wall, mem, err = timed(cmd)
    st = json.load(open(stats))
    ev = summary(run(["an-eval", "traj", traj, truth]).stdout)
    odom = stem + "-odometry.csv"
    odometry_csv(log, odom)
    od = summary(run(["an-eval", "traj", odom, truth]).stdout)
    if name not in reference_fit:
        reference_fit[name] = revisits(log, truth)
    times = scan_times(log)
    if render:
        run(["an-render", yaml, "--trajectory", traj, "-o", stem + ".png", "-q"])
    return {"log": name, "seed": seed, "scans": st["scans"], "duration": log_duration(times),
            "cpu": cpu, "wall": wall, "mem": mem, "verdict": verdict(err), "slam": ev,
            "odometry": od, "fit": revisits(log, traj), "stats": st}


def bench_replay(corrected, out, seed, threads):
    """A Radish log's reference trajectory replayed in the map its reference poses draw: the same
    building, path, timing and odometry noise as the real log, with an exact truth."""
    name = os.path.basename(corrected).split("-corrected")[0]
    ref_truth = os.path.join(out, f"{name}-reference.csv")
    ref_log = os.path.join(out, f"{name}-reference.clf")
    run(["an-sim", "corrupt", corrected, "--no-noise", "-o", ref_log, "--truth", ref_truth, "-q"])
    world = os.path.join(out, f"{name}-world.yaml")
    run(["an-slam", corrected, "--poses", ref_truth, "-o", world, "--param", "max_range=80", "-q"])
    stem = os.path.join(out, f"{name}-replay-s{seed}")
    log, truth, yaml, traj = (stem + e for e in (".clf", "-truth.csv", ".yaml", ".csv"))
    run(["an-sim", "corrupt", corrected, "--world", world, "--seed", str(seed), "--odom-origin",
         "zero", "-o", log, "--truth", truth, "-q"])
    cpu, wall, mem, err = timed(["an-slam", log, "-o", yaml, "--trajectory", traj, "-q",
                                 "--threads", str(threads)])
    ev = summary(run(["an-eval", "traj", traj, truth]).stdout)
    run(["an-render", yaml, "--trajectory", traj, "-o", stem + ".png", "-q"])
    return {"log": name, "seed": seed, "cpu": cpu, "mem": mem, "slam": ev}


# The simulated worlds: name, start pose, file prefix.
SIM_WORLDS = [("environment-1", "1,1,0", "sim-env1-"), ("environment-2", "2,10,0", "sim-env2-")]
# Worlds no setting was chosen on, when the MovingAI data is there: name, map, cell size (m), crop
# (cells), pixels per cell, start pose, file prefix. The top-left 33 x 33 cells of 8room_000 at 1 m
# (16 look-alike rooms of 7 x 7 m behind 1 m doorways), and the top-left 40 x 40 cells of
# maze512-4-0 at 0.5 m (a 20 x 20 m maze of 2 m corridors between 0.5 m walls).
HELD_OUT = [("8room_000-33x33", "8room_000.map", "1", "33,33", "10", "4.5,4.5,0", "sim-rooms-"),
            ("maze512-4-0-40x40", "maze512-4-0.map", "0.5", "40,40", "5", "1.25,18.75,0",
             "sim-maze-")]


def held_out_world(movingai, world, out):
    name, map_file, resolution, crop, subcells = world[:5]
    path = os.path.join(out, name + ".yaml")
    run([sys.executable, os.path.join(root, "maps", "from_movingai.py"),
         os.path.join(movingai, map_file), "--resolution", resolution, "--crop", crop,
         "--subcells", subcells, "-o", path])
    return path


def bench_sim(out, world_name, start, prefix, seed, threads, world=None):
    world = world or os.path.join(root, "maps", world_name + ".yaml")
    stem = os.path.join(out, f"{prefix}{seed}")
    log, truth, yaml, traj = (stem + e for e in (".clf", "-truth.csv", ".yaml", ".csv"))
    run(["an-sim", "explore", world, "--start", start, "-o", log, "--truth", truth,
         "--seed", str(seed), "-q"])
    cpu, wall, mem, err = timed(["an-slam", log, "-o", yaml, "--trajectory", traj, "-q",
                                 "--threads", str(threads)])
    ev = summary(run(["an-eval", "traj", traj, truth]).stdout)
    mp = summary(run(["an-eval", "map", yaml, world, "--align", traj, truth]).stdout)
    run(["an-render", yaml, "--trajectory", traj, "-o", stem + ".png", "-q"])
    return {"world": world_name, "seed": seed, "cpu": cpu, "mem": mem, "slam": ev, "map": mp,
            "duration": log_duration(scan_times(log)), "scans": len(scan_times(log))}


def fmt_rate(r):
    if r["duration"] is None:
        return "n/a"
    return f"{r['duration'] / r['cpu']:.0f}"


def verdicts(runs):
    """'3 consistent', '2 consistent, 1 doubtful', ..."""
    counts = {}
    for r in runs:
        counts[r["verdict"]] = counts.get(r["verdict"], 0) + 1
    order = ["consistent", "doubtful", "inconsistent"]
    return ", ".join(f"{counts[v]} {v}" for v in sorted(counts, key=lambda v: (
        order.index(v) if v in order else 9, v)))


def summary_table(real, replays, reference_fit):
    """One row per log: the median over the seeds (and their range), beside the reference."""
    md = ["| log | scans | ATE RMSE (m): median (range) | replay ATE (m) "
          "| revisit fit median: an-slam / reference (m) | verdicts | CPU (s) "
          "| × real time | peak MiB |", "|" + " --- |" * 9]
    replay = {r["log"]: r for r in replays}
    for name in sorted({r["log"] for r in real}):
        rs = [r for r in real if r["log"] == name]
        ate = [float(r["slam"]["ate_rmse"]) for r in rs]
        fit = statistics.median(float(r["fit"]["pose_median"]) for r in rs)
        rate = [r["duration"] / r["cpu"] for r in rs if r["duration"] is not None]
        rp = f"{float(replay[name]['slam']['ate_rmse']):.4f}" if name in replay else "–"
        md.append(f"| {name} | {rs[0]['scans']} | {statistics.median(ate):.3f} "
                  f"({min(ate):.3f}–{max(ate):.3f}) | {rp} | {fit:.4f} / "
                  f"{float(reference_fit[name]['pose_median']):.4f} | "
                  f"{verdicts(rs)} | "
                  f"{statistics.median(r['cpu'] for r in rs):.1f} | "
                  f"{f'{statistics.median(rate):.0f}' if rate else 'n/a'} | "
                  f"{max(r['mem'] for r in rs):.0f} |")
    return md


def tables(real, replays, sims, seeds, reference_fit):
    md = summary_table(real, replays, reference_fit) + [""]
    md += [f"Real logs with fresh odometry noise, seeds {', '.join(map(str, seeds))} "
          "(`an-sim corrupt LOG --seed S --odom-origin zero`); ATE against the Radish reference. "
          "Revisit fit: median / RMS of `an-eval scans --revisits 30` (m; smaller fits the scans "
          "better), an-slam's poses beside the reference's. × real time: seconds of log per CPU "
          "second (n/a where the log's timestamps are all equal, wrap or repeat).", "",
          "| log | seed | scans | ATE RMSE (m) | ATE max (m) | odometry ATE (m) "
          "| revisit fit an-slam (m) | revisit fit reference (m) | verdict | CPU (s) "
          "| ms per scan | × real time | peak MiB |", "|" + " --- |" * 13]
    for r in real:
        s, o, f, g = r["slam"], r["odometry"], r["fit"], reference_fit[r["log"]]
        md.append(f"| {r['log']} | {r['seed']} | {r['scans']} | {float(s['ate_rmse']):.3f} | "
                  f"{float(s['ate_max']):.3f} | {float(o['ate_rmse']):.2f} | "
                  f"{float(f['pose_median']):.4f} / {float(f['pose_rms']):.3f} | "
                  f"{float(g['pose_median']):.4f} / {float(g['pose_rms']):.3f} | {r['verdict']} | "
                  f"{r['cpu']:.1f} | {1000 * r['cpu'] / r['scans']:.1f} | {fmt_rate(r)} | "
                  f"{r['mem']:.0f} |")
    md += ["", "Replays (the reference trajectory re-simulated in the map the reference draws, "
           "`an-sim corrupt LOG --world WORLD --seed S --odom-origin zero`; exact truth):", "",
           "| log | seed | ATE RMSE (m) | ATE max (m) | CPU (s) | peak MiB |", "|" + " --- |" * 6]
    for r in replays:
        s = r["slam"]
        md.append(f"| {r['log']} | {r['seed']} | {float(s['ate_rmse']):.4f} | "
                  f"{float(s['ate_max']):.4f} | {r['cpu']:.1f} | {r['mem']:.0f} |")
    md += ["", "Simulated explorations (`an-sim explore`, 5 Hz, 181 beams, 8 m). 8room_000-33x33: "
           "MovingAI's 8room_000, top-left 33 x 33 cells at 1 m; maze512-4-0-40x40: top-left "
           "40 x 40 cells at 0.5 m (`maps/from_movingai.py`):", "",
           "| world | seed | scans | ATE RMSE (m) | map F1 (1 cell) | CPU (s) | × real time "
           "| peak MiB |", "|" + " --- |" * 8]
    for r in sims:
        s, m = r["slam"], r["map"]
        md.append(f"| {r['world']} | {r['seed']} | {r['scans']} | {float(s['ate_rmse']):.4f} | "
                  f"{float(m['f1']):.3f} | {r['cpu']:.1f} | {fmt_rate(r)} | {r['mem']:.0f} |")
    return md


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", nargs="?", default="out/bench/slam")
    ap.add_argument("--data", help="folder of the Radish logs (default: $AUTONAV_DATA/carmen)")
    ap.add_argument("--movingai", help="folder of the MovingAI maps (default: $AUTONAV_DATA/movingai)")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--first-seed", type=int, default=None)
    ap.add_argument("--sim-seeds", type=int, default=2)
    ap.add_argument("--threads", type=int, default=0)
    a = ap.parse_args()
    a.data = a.data or data_dir("carmen")
    a.movingai = a.movingai or data_dir("movingai")
    os.makedirs(a.out, exist_ok=True)
    first = a.first_seed if a.first_seed is not None else 100 + int(time.time()) % 90000
    seeds = list(range(first, first + a.seeds))
    logs = sorted(glob.glob(os.path.join(a.data, "*-corrected.log*")))
    if not logs:
        sys.exit(f"bench/slam.py: no *-corrected.log* in {a.data} (--data)")
    reference_fit = {}
    real = [bench_real(c, a.out, s, a.threads, reference_fit, s == first) for c in logs
            for s in seeds]
    replays = [bench_replay(c, a.out, first, a.threads) for c in logs]
    sims = [bench_sim(a.out, w, start, prefix, s, a.threads) for w, start, prefix in SIM_WORLDS
            for s in seeds[:a.sim_seeds]]
    for w in HELD_OUT:
        if os.path.exists(os.path.join(a.movingai, w[1])):
            path = held_out_world(a.movingai, w, a.out)
            sims += [bench_sim(a.out, w[0], w[5], w[6], s, a.threads, path)
                     for s in seeds[:a.sim_seeds]]
    md = tables(real, replays, sims, seeds, reference_fit)
    with open(os.path.join(a.out, "slam.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    with open(os.path.join(a.out, "slam.json"), "w") as f:
        json.dump({"seeds": seeds, "real": real, "replay": replays, "sim": sims,
                   "reference_fit": reference_fit},
                  f, indent=1)
    print("\n".join(md))


if __name__ == "__main__":
    main()
