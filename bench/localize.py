#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""an-localize's figures (docs/localize.md): tracking, global localization, kidnapping and speed
on the noisy Radish logs of $AUTONAV_DATA/carmen (each NAME-noisy-*.clf.gz beside its
NAME-truth.csv) and on a simulated exploration of maps/environment-1.yaml. Every figure is the
median over --seeds seeds. Writes localize.md (the tables, with the exact commands) and the raw
rows as localize.json to OUT_DIR.

usage: bench/localize.py [OUT_DIR] [--data DIR] [--seeds 5] [--offsets 20] [--maps DIR]
                         [--quick] [-- EXTRA an-localize FLAGS]
The map of each log is built from its reference poses with
`an-slam LOG --poses NAME-truth.csv -o NAME.yaml --resolution 0.05` unless --maps holds NAME.yaml.
The binaries come from PATH.
"""
import argparse, glob, gzip, json, math, os, shlex, statistics, subprocess, sys

from datadir import data_dir

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)


def run(cmd, check=True):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if check and r.returncode:
        sys.exit("bench/localize.py: failed: " + " ".join(map(shlex.quote, cmd)) + "\n" + r.stderr)
    return r


def show(cmd):
    return " ".join(shlex.quote(c) for c in cmd)


def eval_traj(est, truth, extra=()):
    """an-eval's key=value summary as a dict of floats."""
    line = run(["an-eval", "traj", est, truth, "--align", "none", *extra]).stdout.split()
    return {k: float(v) for k, v in (kv.split("=", 1) for kv in line) if _number(v)}


def _number(v):
    try:
        float(v)
        return True
    except ValueError:
        return False


def first_pose(truth):
    with open(truth) as f:
        next(f)
        return next(f).strip().split(",")[:4]


def scan_count(log):
    opener = gzip.open if log.endswith(".gz") else open
    with opener(log, "rt") as f:
        return sum(1 for line in f if line.startswith(("FLASER", "ROBOTLASER1")))


def localize(map_path, log, out, seed, start, extra, stats=None):
    cmd = ["an-localize", "-q", map_path, log, "-o", out, "--seed", str(seed), *start, *extra]
    if stats:
        cmd += ["--stats", stats]
    run(cmd)
    return cmd


def med(values):
    return statistics.median(values) if values else float("nan")


# ---------------------------------------------------------------- tracking from the true start
def tracking(name, map_path, log, truth, seeds, work, extra):
    x, y, th = first_pose(truth)[1:]
    rows = []
    for s in seeds:
        est = os.path.join(work, f"{name}-track-{s}.csv")
        st = os.path.join(work, f"{name}-track-{s}.json")
        cmd = localize(map_path, log, est, s, ["--initial", f"{x},{y},{th}"], extra, st)
        e = eval_traj(est, truth)
        j = json.load(open(st))
        rows.append(dict(seed=s, ate_rmse=e["ate_rmse"], ate_max=e["ate_max"],
                         rot_rmse=e["ate_rot_rmse_deg"], lost=e["lost"],
                         particles=j["mean_particles"], scans_per_s=j["scans_per_s"]))
    return dict(name=name, command=show(cmd), runs=rows,
                ate_rmse=med([r["ate_rmse"] for r in rows]),
                ate_max=med([r["ate_max"] for r in rows]),
                rot_rmse=med([r["rot_rmse"] for r in rows]),
                lost=max(r["lost"] for r in rows),
                particles=med([r["particles"] for r in rows]),
                scans_per_s=med([r["scans_per_s"] for r in rows]))


# ---------------------------------------------------------------- global localization
def within(errors_csv, d=0.3, a=10.0):
    """Per pose of an-eval's error CSV: within d metres and a degrees of the truth."""
    with open(errors_csv) as f:
        next(f)
        return [float(r[1]) <= d and float(r[2]) <= a for r in (l.split(",") for l in f if l.strip())]


def converged_after(ok):
    """Scans until the estimate is within the bounds and stays so for the rest of the run, or
    None (an-eval's converged_index)."""
    for i in range(len(ok) - 1, -1, -1):
        if not ok[i]:
            return i + 1 if i + 1 < len(ok) else None
    return 0


def first_settled(ok, run=10):
    """Scans until the first `run` consecutive poses within the bounds, or None."""
    for i in range(len(ok) - run + 1):
        if all(ok[i:i + run]):
            return i
    return None


def global_runs(name, map_path, log, truth, seeds, offsets, work, extra):
    n = scan_count(log)
    # Offsets spread over the log, each leaving at least 100 scans to converge in.
    skips = [round(k * (n - 100) / offsets) for k in range(offsets)]
    rows = []
    for skip in skips:
        for s in seeds:
            est = os.path.join(work, f"{name}-global-{skip}-{s}.csv")
            err = os.path.join(work, f"{name}-global-{skip}-{s}.err.csv")
            cmd = localize(map_path, log, est, s, ["--global", "--skip", str(skip)], extra)
            e = eval_traj(est, truth, ["-o", err])
            ok = within(err)
            rows.append(dict(skip=skip, seed=s, converged=converged_after(ok),
                             settled=first_settled(ok), ate_rmse=e["ate_rmse"]))
            os.remove(err)
    ok = [r["converged"] for r in rows if r["converged"] is not None]
    per_seed = []
    for s in seeds:
        runs = [r for r in rows if r["seed"] == s]
        per_seed.append(sum(r["converged"] is not None for r in runs) / len(runs))
    return dict(name=name, command=show(cmd), runs=rows, offsets=skips,
                success=med(per_seed), success_min=min(per_seed), success_max=max(per_seed),
                scans=med(ok), settled=med([r["settled"] for r in rows if r["settled"] is not None]))


# ---------------------------------------------------------------- kidnapping
def splice(log, truth, out_log, out_truth, cut, resume):
    """The scans [0, cut) and [resume, end) of `log` as one log: the robot is teleported at the
    cut while its odometry (re-based) reports no motion. Returns the splice time."""
    opener = gzip.open if log.endswith(".gz") else open
    lines = [l for l in opener(log, "rt") if l.startswith(("FLASER", "PARAM"))]
    scans = [i for i, l in enumerate(lines) if l.startswith("FLASER")]
    keep_scans = scans[:cut] + scans[resume:]
    params = [l for l in lines if l.startswith("PARAM")]

    def poses(line):
        f = line.split()
        n = int(f[1])
        return f, n, [float(v) for v in f[2 + n:8 + n]]

    _, _, before = poses(lines[scans[cut - 1]])
    _, _, after = poses(lines[scans[resume]])
    # T maps the resumed odometry onto the odometry at the cut: T = odo_cut * inverse(odo_resume).
    ox, oy, ot = before[3:6]
    rx, ry, rt = after[3:6]
    dt = ot - rt
    c, s = math.cos(dt), math.sin(dt)
    tx, ty = ox - (c * rx - s * ry), oy - (s * rx + c * ry)

    def rebase(x, y, t):
        return c * x - s * y + tx, s * x + c * y + ty, math.remainder(t + dt, 2 * math.pi)

    times = set()
    with open(out_log, "w") as f:
        f.write("# spliced by bench/localize.py: scans [0,%d) and [%d,end) of %s\n" % (cut, resume, log))
        f.writelines(params)
        for k, i in enumerate(keep_scans):
            fields, n, p = poses(lines[i])
            if k >= cut:
                p[0:3] = rebase(*p[0:3])
                p[3:6] = rebase(*p[3:6])
            fields[2 + n:8 + n] = ["%.6f" % v for v in p]
            times.add(fields[8 + n])
            f.write(" ".join(fields) + "\n")
    with open(truth) as src, open(out_truth, "w") as dst:
        dst.write(next(src))
        rows = [l for l in src if l.strip()]
        dst.writelines(rows[:cut] + rows[resume:])
    return float(rows[resume].split(",")[0])


def kidnapping(name, map_path, log, truth, seeds, work, extra):
    n = scan_count(log)
    cases = [(n // 4, n // 2), (n // 2, 3 * n // 4), (3 * n // 4, n // 4 + n // 2)]
    cases = [(cut, resume) for cut, resume in cases if resume > cut]
    rows = []
    x, y, th = first_pose(truth)[1:]
    for cut, resume in cases:
        kl = os.path.join(work, f"{name}-kidnap-{cut}.clf")
        kt = os.path.join(work, f"{name}-kidnap-{cut}.truth.csv")
        t_splice = splice(log, truth, kl, kt, cut, resume)
        for s in seeds:
            est = os.path.join(work, f"{name}-kidnap-{cut}-{s}.csv")
            err = os.path.join(work, f"{name}-kidnap-{cut}-{s}.err.csv")
            cmd = localize(map_path, kl, est, s, ["--initial", f"{x},{y},{th}"], extra)
            eval_traj(est, kt, ["-o", err])
            with open(err) as f:
                head = next(f)
                tail = [l for l in f if l.strip() and float(l.split(",")[0]) >= t_splice]
            after = err + ".after"
            with open(after, "w") as f:
                f.write(head)
                f.writelines(tail)
            k = converged_after(within(after))
            rows.append(dict(cut=cut, resume=resume, seed=s, recovered_after=k,
                             recovered_s=(float(tail[k].split(",")[0]) - t_splice) if k is not None else None))
            os.remove(err)
            os.remove(after)
    ok = [r for r in rows if r["recovered_after"] is not None]
    return dict(name=name, command=show(cmd), runs=rows, cases=cases,
                recovered=len(ok), total=len(rows),
                scans=med([r["recovered_after"] for r in ok]),
                seconds=med([r["recovered_s"] for r in ok]))


# ---------------------------------------------------------------- speed
SPEED_RUNS = [("likelihood-field", 30, n) for n in (500, 2000, 5000)] + \
             [("likelihood-field", 180, n) for n in (500, 2000, 5000)] + [("beam", 30, 2000)]


def speed(name, map_path, log, truth, seeds, work, extra):
    """Scans per second at fixed particle counts, an update at every scan."""
    x, y, th = first_pose(truth)[1:]
    rows = []
    for model, beams, count in SPEED_RUNS:
        rates, upd = [], []
        for s in seeds:
            est = os.path.join(work, f"{name}-speed.csv")
            st = os.path.join(work, f"{name}-speed.json")
            fixed = ["--min-particles", str(count), "--max-particles", str(count),
                     "--update-min-d", "0", "--update-min-a", "0", "--laser-model", model,
                     "--beams", str(beams)]
            cmd = localize(map_path, log, est, s, ["--initial", f"{x},{y},{th}"], [*extra, *fixed], st)
            j = json.load(open(st))
            rates.append(j["scans_per_s"])
            upd.append(j["updates_per_s"])
        rows.append(dict(model=model, beams=beams, particles=count, scans_per_s=med(rates),
                         updates_per_s=med(upd), command=show(cmd)))
    return dict(name=name, rows=rows)


# ---------------------------------------------------------------- report
def report(out_dir, results, args):
    md = ["# an-localize benchmark", "",
          f"Medians over {len(args.seed_list)} seeds ({', '.join(map(str, args.seed_list))}); "
          "binaries from PATH, one core; produced by `bench/localize.py`.", "",
          "- run: `" + show(["bench/localize.py", *sys.argv[1:]]) + "`",
          "- flags of every an-localize run: `" + (show(args.extra) or "(defaults)") + "`",
          "- maps: " + "; ".join(f"`{m}`" for m in results["maps"]), ""]
    md += ["## Tracking from the true first pose", "",
           "| log | scans | ATE RMSE m | ATE max m | rot RMSE deg | lost | mean particles | scans/s |",
           "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for t in results["tracking"]:
        md.append(f"| {t['name']} | {t['scans']} | {t['ate_rmse']:.4f} | {t['ate_max']:.3f} | "
                  f"{t['rot_rmse']:.2f} | {int(t['lost'])} | {t['particles']:.0f} | {t['scans_per_s']:.0f} |")
    md += ["", "Commands (last seed): " if results["tracking"] else ""]
    md += [f"- `{t['command']}`" for t in results["tracking"]]
    md += ["", "## Global localization (`--global`)", "",
           f"{args.offsets} start offsets into each log (`--skip`), each with every seed. Converged: "
           "within 0.3 m and 10 degrees from some scan on to the end of the run.", "",
           "| log | runs | converged (median over seeds) | min..max over seeds | median scans to converge | median scans to 10 good in a row |",
           "| --- | ---: | ---: | ---: | ---: | ---: |"]
    for g in results["global"]:
        md.append(f"| {g['name']} | {len(g['runs'])} | {100 * g['success']:.0f}% | "
                  f"{100 * g['success_min']:.0f}..{100 * g['success_max']:.0f}% | {g['scans']} | {g['settled']} |")
    md += [""] + [f"- `{g['command']}` (offsets {g['offsets']})" for g in results["global"]]
    md += ["", "## Kidnapping (spliced logs)", "",
           "The log is cut at scan A and resumes at scan B (odometry re-based so it reports no "
           "motion): the robot is teleported. Recovery: scans (and seconds of log time) after the "
           "splice until the estimate is within 0.3 m and 10 degrees for the rest of the run.", "",
           "| log | splices (A -> B) | recovered | median scans | median s |",
           "| --- | --- | ---: | ---: | ---: |"]
    for k in results["kidnap"]:
        cases = ", ".join(f"{a}->{b}" for a, b in k["cases"])
        md.append(f"| {k['name']} | {cases} | {k['recovered']}/{k['total']} | {k['scans']} | "
                  f"{k['seconds']:.1f} |")
    md += [""] + [f"- `{k['command']}`" for k in results["kidnap"]]
    md += ["", "## Speed", "",
           "Fixed particle counts (`--min-particles N --max-particles N`), an update at every scan "
           "(`--update-min-d 0 --update-min-a 0`); scans/s over the scan loop (reading and filtering).",
           "", "| log | model | beams | particles | scans/s | updates/s |",
           "| --- | --- | ---: | ---: | ---: | ---: |"]
    for sp in results["speed"]:
        for r in sp["rows"]:
            md.append(f"| {sp['name']} | {r['model']} | {r['beams']} | {r['particles']} | "
                      f"{r['scans_per_s']:.0f} | {r['updates_per_s']:.0f} |")
    md += [""] + [f"- `{sp['rows'][1]['command']}`" for sp in results["speed"]]
    with open(os.path.join(out_dir, "localize.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    with open(os.path.join(out_dir, "localize.json"), "w") as f:
        json.dump(results, f, indent=1)
    print("\n".join(md))


def simulated(work, seeds):
    """An exploration of environment-1 by an-sim, with its truth: (map, log, truth)."""
    world = os.path.join(root, "maps", "environment-1.yaml")
    log = os.path.join(work, "environment-1.clf")
    truth = os.path.join(work, "environment-1-truth.csv")
    run(["an-sim", "-q", "explore", world, "--start", "1,1,0", "-o", log, "--truth", truth,
         "--seed", "3"])
    return world, log, truth


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("out", nargs="?", default="out/bench/localize")
    p.add_argument("--data", help="folder of the Radish logs (default: $AUTONAV_DATA/carmen)")
    p.add_argument("--maps", default="")
    p.add_argument("--seeds", type=int, default=5)
    p.add_argument("--offsets", type=int, default=20)
    p.add_argument("--quick", action="store_true", help="2 seeds, 5 offsets")
    argv = sys.argv[1:]
    extra = argv[argv.index("--") + 1:] if "--" in argv else []
    args = p.parse_args(argv[:argv.index("--")] if "--" in argv else argv)
    args.data = args.data or data_dir("carmen")
    args.extra = extra
    if args.quick:
        args.seeds, args.offsets = 2, 5
    args.seed_list = list(range(1, args.seeds + 1))
    work = os.path.abspath(args.out)
    os.makedirs(work, exist_ok=True)
    logs = []
    results = dict(maps=[], tracking=[], speed=[], kidnap=[], **{"global": []})
    for log in sorted(glob.glob(os.path.join(args.data, "*-noisy-*.clf*"))):
        name = os.path.basename(log).split("-noisy-")[0]
        truth = os.path.join(args.data, f"{name}-truth.csv")
        if not os.path.exists(truth):
            continue
        map_path = os.path.join(args.maps, f"{name}.yaml") if args.maps else ""
        results["maps"].append(f"{map_path} (given)")
        if not map_path or not os.path.exists(map_path):
            map_path = os.path.join(work, f"{name}.yaml")
            cmd = ["an-slam", "-q", log, "--poses", truth, "-o", map_path, "--resolution", "0.05"]
            run(cmd)
            results["maps"][-1] = show(cmd)
        logs.append((name, map_path, log, truth))
    sim = simulated(work, args.seed_list)
    results["maps"].append(f"{sim[0]} (the simulated world)")
    for name, map_path, log, truth in logs + [("environment-1 (an-sim)", *sim)]:
        tag = name.split()[0]
        t = tracking(tag, map_path, log, truth, args.seed_list, work, args.extra)
        t["name"], t["scans"] = name, scan_count(log)
        results["tracking"].append(t)
        results["speed"].append(speed(tag, map_path, log, truth, args.seed_list[:3], work, args.extra))
        if (name, map_path, log, truth) in logs:
            results["global"].append(global_runs(tag, map_path, log, truth, args.seed_list,
                                                 args.offsets, work, args.extra))
            results["kidnap"].append(kidnapping(tag, map_path, log, truth, args.seed_list, work,
                                                args.extra))
    report(work, results, args)


if __name__ == "__main__":
    main()
