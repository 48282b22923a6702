#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""an-slam's figures (the closing note of the SLAM issue, bench/results/slam.md): accuracy, loop
closures, CPU time and peak memory on every noisy Radish log of ../shared/data/carmen (each
NAME-noisy-*.clf.gz beside its NAME-truth.csv), the raw odometry's accuracy for comparison, and
the maps of simulated explorations of maps/environment-1.yaml and environment-2.yaml against the
true worlds, and of two worlds no setting was chosen on (crops of MovingAI's 8room_000 and
maze512-4-0, when --movingai holds them).

usage: bench/slam.py [OUT_DIR] [--data DIR] [--movingai DIR] [--reps 3] [--sim-seeds 3]
                     [--corrupt-seeds 3]

Beyond the shipped noisy logs, each NAME-corrected log is given fresh odometry noise with
`an-sim corrupt` (seeds 2..N, the noise model of the shipped ones) and mapped once: accuracy on
data the defaults were not chosen on. And each is replayed with `an-sim corrupt --world` in the
map its reference poses draw (seeds 1..N): its own trajectory with an exact truth.
The binaries (an-slam, an-eval, an-render, an-sim) come from PATH. Wall times are medians over
--reps runs; times are CPU seconds, user + system (SLAM is deterministic, so the other figures are the same every run).
"""
import argparse, glob, gzip, json, os, shlex, statistics, subprocess, sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode:
        sys.exit("bench/slam.py: failed: " + " ".join(map(shlex.quote, cmd)) + "\n" + r.stderr)
    return r


def summary(line):
    return {k: v for k, v in (kv.split("=", 1) for kv in line.split())}


def timed(cmd):
    """CPU seconds (user + system: the one-core cost, unlike wall time on a shared machine) and
    peak resident MiB of one run (GNU time)."""
    r = run(["/usr/bin/time", "-f", "%U %S %M", *cmd])
    user, system, kib = r.stderr.strip().splitlines()[-1].split()
    return float(user) + float(system), int(kib) / 1024


def odometry_csv(log, out):
    """The odometry pose of every scan of a CARMEN log, as a trajectory CSV."""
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
    return rows


def bench_log(log, truth, out, reps):
    name = os.path.basename(log).split(".")[0]
    yaml, traj, stats = (os.path.join(out, name + ext) for ext in (".yaml", ".csv", ".json"))
    cmd = ["an-slam", log, "-o", yaml, "--trajectory", traj, "--stats", stats, "-q"]
    runs = [timed(cmd) for _ in range(reps)]
    st = json.load(open(stats))
    ev = summary(run(["an-eval", "traj", traj, truth]).stdout)
    odom = os.path.join(out, name + "-odometry.csv")
    rows = odometry_csv(log, odom)
    od = summary(run(["an-eval", "traj", odom, truth]).stdout)
    # How well each trajectory agrees with the scans themselves: the reference's own noise.
    ref_scans = summary(run(["an-eval", "scans", log, truth]).stdout)
    slam_scans = summary(run(["an-eval", "scans", log, traj]).stdout)
    times = sorted(float(r[0]) for r in rows)
    run(["an-render", yaml, "--trajectory", traj, "-o", os.path.join(out, name + ".png"), "-q"])
    ref = os.path.join(out, name + "-reference.yaml")
    run(["an-slam", log, "--poses", truth, "-o", ref, "-q"])
    run(["an-render", ref, "-o", os.path.join(out, name + "-reference.png"), "-q"])
    return {"log": name, "cmd": " ".join(map(shlex.quote, cmd)), "scans": st["scans"],
            "duration": times[-1] - times[0], "wall": statistics.median(w for w, _ in runs),
            "mem": max(m for _, m in runs), "slam": ev, "odometry": od, "stats": st,
            "ref_scans": ref_scans, "slam_scans": slam_scans}


def bench_corrupt(corrected, out, seed):
    """an-slam on a corrected Radish log given new noisy odometry (an-sim corrupt, seed)."""
    name = os.path.basename(corrected).split("-corrected")[0] + f"-corrupt-s{seed}"
    log, truth = os.path.join(out, name + ".clf"), os.path.join(out, name + "-truth.csv")
    run(["an-sim", "corrupt", corrected, "-o", log, "--truth", truth, "--seed", str(seed),
         "--odom-origin", "zero", "-q"])
    yaml, traj = os.path.join(out, name + ".yaml"), os.path.join(out, name + ".csv")
    cpu, mem = timed(["an-slam", log, "-o", yaml, "--trajectory", traj, "-q"])
    ev = summary(run(["an-eval", "traj", traj, truth]).stdout)
    return {"log": name, "cpu": cpu, "mem": mem, "slam": ev}


def bench_replay(corrected, out, seed):
    """A corrected Radish log's own trajectory replayed in the map its reference poses draw
    (`an-sim corrupt --world`: every scan re-simulated from its reference pose, fresh noisy
    odometry): the same building, path, timing and odometry noise as the real log, with an exact
    truth. What an-slam reaches there bounds what the real scans leave to the reference."""
    name = os.path.basename(corrected).split("-corrected")[0]
    truth_in = os.path.join(os.path.dirname(corrected), name + "-truth.csv")
    world = os.path.join(out, name + "-world.yaml")
    if not os.path.exists(world):
        run(["an-slam", corrected, "--poses", truth_in, "-o", world, "-q"])
    stem = os.path.join(out, f"{name}-replay-s{seed}")
    log, truth, yaml, traj = (stem + ext for ext in (".clf", "-truth.csv", ".yaml", ".csv"))
    run(["an-sim", "corrupt", corrected, "--world", world, "--seed", str(seed), "--odom-origin",
         "zero", "-o", log, "--truth", truth, "-q"])
    cpu, mem = timed(["an-slam", log, "-o", yaml, "--trajectory", traj, "-q"])
    ev = summary(run(["an-eval", "traj", traj, truth]).stdout)
    odom = stem + "-odometry.csv"
    odometry_csv(log, odom)
    od = summary(run(["an-eval", "traj", odom, truth]).stdout)
    mp = summary(run(["an-eval", "map", yaml, world, "--align", traj, truth]).stdout)
    if seed == 1:
        run(["an-render", yaml, "--trajectory", traj, "-o", stem + ".png", "-q"])
    return {"log": f"{name}-replay-s{seed}", "cpu": cpu, "mem": mem, "slam": ev, "odometry": od,
            "map": mp}


# The simulated worlds: name, start pose, file prefix (environment-1 keeps the old names).
SIM_WORLDS = [("environment-1", "1,1,0", "sim-"), ("environment-2", "2,10,0", "sim-env2-")]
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


def bench_sim(out, world_name, start, prefix, seed, reps, world=None):
    world = world or os.path.join(root, "maps", world_name + ".yaml")
    stem = os.path.join(out, f"{prefix}{seed}")
    log, truth, yaml, traj = (stem + ext for ext in (".clf", "-truth.csv", ".yaml", ".csv"))
    run(["an-sim", "explore", world, "--start", start, "-o", log, "--truth", truth,
         "--seed", str(seed), "-q"])
    runs = [timed(["an-slam", log, "-o", yaml, "--trajectory", traj, "-q"]) for _ in range(reps)]
    wall, mem = statistics.median(c for c, _ in runs), max(m for _, m in runs)
    with open(truth) as f:
        times = [float(line.split(",")[0]) for line in f.readlines()[1:]]
    ev = summary(run(["an-eval", "traj", traj, truth]).stdout)
    mp = summary(run(["an-eval", "map", yaml, world, "--align", traj, truth]).stdout)
    if seed == 1:
        run(["an-render", yaml, "--trajectory", traj, "-o", stem + ".png", "-q"])
    return {"world": world_name, "seed": seed, "wall": wall, "mem": mem, "slam": ev, "map": mp,
            "duration": times[-1] - times[0]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out", nargs="?", default="out/bench/slam")
    ap.add_argument("--data", default=os.path.join(root, "..", "shared", "data", "carmen"))
    ap.add_argument("--movingai", default=os.path.join(root, "..", "shared", "data", "movingai"))
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--sim-seeds", type=int, default=3)
    ap.add_argument("--corrupt-seeds", type=int, default=3)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    logs = []
    for log in sorted(glob.glob(os.path.join(a.data, "*-noisy-*.clf*"))):
        truth = os.path.join(a.data, os.path.basename(log).split("-noisy-")[0] + "-truth.csv")
        if os.path.exists(truth):
            logs.append(bench_log(log, truth, a.out, a.reps))
    corrupt = [bench_corrupt(c, a.out, s)
               for c in sorted(glob.glob(os.path.join(a.data, "*-corrected.log*")))
               for s in range(2, a.corrupt_seeds + 1)]
    replays = [bench_replay(c, a.out, s)
               for c in sorted(glob.glob(os.path.join(a.data, "*-corrected.log*")))
               if os.path.exists(os.path.join(a.data, os.path.basename(c).split("-corrected")[0]
                                              + "-truth.csv"))
               for s in range(1, a.sim_seeds + 1)]
    sims = [bench_sim(a.out, w, start, prefix, s, a.reps) for w, start, prefix in SIM_WORLDS
            for s in range(1, a.sim_seeds + 1)]
    for w in HELD_OUT:
        if os.path.exists(os.path.join(a.movingai, w[1])):
            path = held_out_world(a.movingai, w, a.out)
            sims += [bench_sim(a.out, w[0], w[5], w[6], s, a.reps, path)
                     for s in range(1, a.sim_seeds + 1)]
    md = ["| log | scans | ATE RMSE (m) | ATE max (m) | RPE median / RMSE (m) | odometry ATE RMSE (m) "
          "| odometry RPE median (m) | loop closures accepted / rejected / removed | CPU (s) "
          "| log duration (s) | × real time | peak memory (MiB) |", "|" + " --- |" * 12]
    for r in logs:
        s, o, st = r["slam"], r["odometry"], r["stats"]
        md.append(f"| {r['log']} | {r['scans']} | {float(s['ate_rmse']):.4f} | "
                  f"{float(s['ate_max']):.4f} | {float(s['rpe_trans_median']):.4f} / "
                  f"{float(s['rpe_trans_rmse']):.4f} | {float(o['ate_rmse']):.3f} | "
                  f"{float(o['rpe_trans_median']):.4f} | {st['loop_closures_accepted']} / "
                  f"{st['loop_closures_rejected']} / {st['loop_closures_removed']} | "
                  f"{r['wall']:.1f} | {r['duration']:.0f} | {r['duration'] / r['wall']:.0f} | "
                  f"{r['mem']:.0f} |")
    md += ["", "Self-consistency with the scans (`an-eval scans LOG TRAJECTORY`: each scan refined "
           "against its 10+10 neighbours' map; no truth involved). The reference's `pair` figure "
           "is its own noise per consecutive pair, the bound for the RPE against it:", "",
           "| log | reference pose median / pair median (m) | an-slam pose median / pair median (m) "
           "| an-slam RPE median against the reference (m) |", "|" + " --- |" * 4]
    for r in logs:
        ref, est = r["ref_scans"], r["slam_scans"]
        md.append(f"| {r['log']} | {float(ref['pose_median']):.4f} / "
                  f"{float(ref['pair_median']):.4f} | {float(est['pose_median']):.4f} / "
                  f"{float(est['pair_median']):.4f} | "
                  f"{float(r['slam']['rpe_trans_median']):.4f} |")
    md += ["", "The corrected logs with fresh noisy odometry (`an-sim corrupt LOG --seed S "
           "--odom-origin zero`, the shipped logs' noise model; one run each):", "",
           "| log | ATE RMSE (m) | ATE max (m) | RPE median (m) | CPU (s) | peak memory (MiB) |",
           "|" + " --- |" * 6]
    for r in corrupt:
        s = r["slam"]
        md.append(f"| {r['log']} | {float(s['ate_rmse']):.4f} | {float(s['ate_max']):.4f} | "
                  f"{float(s['rpe_trans_median']):.4f} | {r['cpu']:.1f} | {r['mem']:.0f} |")
    md += ["", "The corrected logs' own trajectories replayed in the maps their reference poses draw "
           "(`an-slam LOG --poses TRUTH -o world.yaml; an-sim corrupt LOG --world world.yaml --seed S "
           "--odom-origin zero`: each scan re-simulated from its reference pose with 1 cm range "
           "noise, fresh noisy odometry; the truth is exact). Same building, path, scan times and "
           "odometry noise as the real log; one run each:", "",
           "| log | ATE RMSE (m) | ATE max (m) | RPE median (m) | odometry ATE RMSE (m) "
           "| map F1 (1 cell) | CPU (s) | peak memory (MiB) |", "|" + " --- |" * 8]
    for r in replays:
        s, o, m = r["slam"], r["odometry"], r["map"]
        md.append(f"| {r['log']} | {float(s['ate_rmse']):.4f} | {float(s['ate_max']):.4f} | "
                  f"{float(s['rpe_trans_median']):.4f} | {float(o['ate_rmse']):.3f} | "
                  f"{float(m['f1']):.3f} | {r['cpu']:.1f} | {r['mem']:.0f} |")
    md += ["", "Simulated explorations (an-sim explore, 5 Hz, 181 beams, 8 m; environment-1 from "
           "1,1,0, environment-2 from 2,10,0). Two worlds no setting was chosen on: 8room_000-33x33 is "
           "MovingAI's 8room_000 cropped to its top-left 33 x 33 cells at 1 m "
           "(`maps/from_movingai.py --resolution 1 --crop 33,33 --subcells 10`), from 4.5,4.5,0; "
           "maze512-4-0-40x40 is maze512-4-0's top-left 40 x 40 cells at 0.5 m "
           "(`--resolution 0.5 --crop 40,40 --subcells 5`), from 1.25,18.75,0:",
           "",
           "| world | seed | ATE RMSE (m) | RPE median (m) | map precision | recall | F1 (1 cell) | CPU (s) "
           "| log duration (s) | × real time | peak memory (MiB) |", "|" + " --- |" * 11]
    for r in sims:
        s, m = r["slam"], r["map"]
        md.append(f"| {r['world']} | {r['seed']} | {float(s['ate_rmse']):.4f} | {float(s['rpe_trans_median']):.4f}"
                  f" | {float(m['precision']):.3f} | {float(m['recall']):.3f} | "
                  f"{float(m['f1']):.3f} | {r['wall']:.1f} | {r['duration']:.0f} | "
                  f"{r['duration'] / r['wall']:.1f} | {r['mem']:.0f} |")
    md += ["", "Commands: " + "; ".join(f"`{r['cmd']}`" for r in logs)]
    open(os.path.join(a.out, "slam.md"), "w").write("\n".join(md) + "\n")
    json.dump({"logs": logs, "corrupt": corrupt, "replay": replays, "sim": sims}, open(os.path.join(a.out, "slam.json"), "w"), indent=1)
    print("\n".join(md))


if __name__ == "__main__":
    main()
