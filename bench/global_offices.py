#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Global localization in office worlds of repeated rooms and symmetric layouts: the case where
a particle filter converges confidently to the wrong room. For each world seed,
maps/make_office.py draws the office, `an-sim explore` drives through it (seeded), and
an-localize starts --global at five offsets into the log (10%, 30%, 50%, 67% and 85% of the
scans) and, from the true first pose, tracks two spliced logs in which the robot is teleported
(bench/localize.py's splice). Writes global-offices.md (the tables, with the exact commands) and
the raw rows as global-offices.json to OUT_DIR.

usage: bench/global_offices.py [OUT_DIR] [--seeds 101,...,110 | 101-110] [--quick]
                               [-- EXTRA an-localize FLAGS]

Each pose row's status is read from an-localize's `status` column (converged, ambiguous or lost;
also `hypotheses` and `best_weight` when present); without the column every row counts as
converged. A global run is `right` when its last row is converged within 0.2 m of the truth,
`WRONG-CONFIDENT` when it is converged farther away, else its last status. Scans to converge:
the first row from which the status stays converged to the end. A kidnapping is noticed at the
first row after the splice whose status is not converged, and recovered from the first row after
it from which every row is converged and within 0.2 m. Errors are against an-sim's --truth, by
time (interpolated). The worlds are seeds no setting was chosen on (101-110 by default).
--quick: the first three seeds, three offsets, one splice. The binaries come from PATH.
"""
import argparse, bisect, csv, json, math, os, shutil, subprocess, sys, time

from localize import first_pose, med, run, scan_count, show, splice

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)
OFFSETS = (0.10, 0.30, 0.50, 0.67, 0.85)
SPLICES = ((1 / 4, 1 / 2), (1 / 2, 3 / 4))  # (cut, resume) as shares of the log's scans
RIGHT_M = 0.2


def attempt(cmd, check=True, tries=3, wait=60):
    """run(), retried after `wait` seconds while the binary is missing or fails (the build
    directory may be mid-rebuild); then a failure ends the bench as run() does, or with
    check=False is returned."""
    for k in range(tries):
        try:
            r = run(cmd, check=False)
        except OSError as e:
            r = subprocess.CompletedProcess(cmd, 127, "", str(e))
        if r.returncode == 0 or k == tries - 1:
            break
        print(f"global_offices: {cmd[0]} failed ({r.stderr.strip()}); again in {wait} s",
              file=sys.stderr)
        time.sleep(wait)
    if check and r.returncode:
        sys.exit("bench/global_offices.py: failed: " + show(cmd) + "\n" + r.stderr)
    return r


def binaries():
    """Path and modification time of the binaries used, to tell a rebuild during the run."""
    out = {}
    for name in ("an-sim", "an-localize"):
        path = shutil.which(name)
        out[name] = [path, time.strftime("%Y-%m-%d %H:%M:%S", time.gmtime(os.path.getmtime(path)))
                     if path else None]
    return out


def parse_seeds(text):
    seeds = []
    for part in text.split(","):
        a, _, b = part.partition("-")
        seeds += list(range(int(a), int(b) + 1)) if b else [int(a)]
    return seeds


# ---------------------------------------------------------------- reading the outputs
def read_truth(path):
    with open(path) as f:
        rows = [(float(r["t"]), float(r["x"]), float(r["y"])) for r in csv.DictReader(f)]
    return [r[0] for r in rows], rows


def truth_at(truth, t):
    """The true position at time t, linear between the bracketing rows."""
    times, rows = truth
    k = bisect.bisect_left(times, t)
    if k == 0 or (k < len(times) and times[k] == t):
        return rows[min(k, len(rows) - 1)][1:]
    if k == len(times):
        return rows[-1][1:]
    (t0, x0, y0), (t1, x1, y1) = rows[k - 1], rows[k]
    s = (t - t0) / (t1 - t0) if t1 > t0 else 0.0
    return x0 + s * (x1 - x0), y0 + s * (y1 - y0)


def read_estimate(path, truth):
    """an-localize's rows as dicts: t, x, y, status (converged when the column is absent),
    hypotheses, best_weight (None when absent) and err, the distance to the truth."""
    rows = []
    with open(path) as f:
        for r in csv.DictReader(f):
            t, x, y = float(r["t"]), float(r["x"]), float(r["y"])
            tx, ty = truth_at(truth, t)
            rows.append(dict(t=t, x=x, y=y, status=(r.get("status") or "converged").strip(),
                             hypotheses=r.get("hypotheses"), best_weight=r.get("best_weight"),
                             err=math.hypot(x - tx, y - ty), tx=tx, ty=ty))
    return rows


def has_status(path):
    with open(path) as f:
        return "status" in next(csv.reader(f))


def stays_from(ok, start=0):
    """The first index >= start from which ok[] holds to the end, or None."""
    k = len(ok)
    while k > start and ok[k - 1]:
        k -= 1
    return k if k < len(ok) else None


def classify(last):
    if last["status"] == "converged":
        return "right" if last["err"] <= RIGHT_M else "WRONG-CONFIDENT"
    return last["status"]


# ---------------------------------------------------------------- one world
def make_world(seed, work, log):
    world = os.path.join(work, f"office-{seed}.yaml")
    query = os.path.join(work, f"office-{seed}.json")
    args = ["--seed", str(seed), "-o", world, "--query", query]
    run([sys.executable, os.path.join(root, "maps", "make_office.py"), *args])
    log["make"] = show(["python3", "maps/make_office.py", *args])
    with open(query) as f:
        return world, json.load(f)


def explore(seed, world, desc, work, log):
    clf = os.path.join(work, f"office-{seed}.clf")
    truth = os.path.join(work, f"office-{seed}-truth.csv")
    stats = os.path.join(work, f"office-{seed}-sim.json")
    start = ",".join("%.6g" % v for v in desc["start"])
    cmd = ["an-sim", "-q", "--stats", stats, "explore", world, "--start", start, "--seed",
           str(seed), "-o", clf, "--truth", truth]
    t0 = time.monotonic()
    r = attempt(cmd, check=False)
    log["explore"], log["explore_wall_s"] = show(cmd), time.monotonic() - t0
    if r.returncode:
        log["explore_error"] = r.stderr.strip()
        return None
    with open(stats) as f:
        log["sim"] = {k: v for k, v in json.load(f).items() if k != "wall_s"}
    return clf, truth


def twin_of(desc, x, y):
    """The position's image under the half turn that maps the rooms onto each other."""
    cx, cy = desc["centre"]
    return 2 * cx - x, 2 * cy - y


def global_runs(seed, world, desc, clf, truth, offsets, work, extra):
    n = scan_count(clf)
    tr = read_truth(truth)
    rows = []
    for share in offsets:
        skip = round(share * n)
        est = os.path.join(work, f"office-{seed}-global-{skip}.csv")
        cmd = ["an-localize", "-q", world, clf, "--global", "--skip", str(skip), "-o", est,
               "--seed", "1", *extra]
        attempt(cmd)
        poses = read_estimate(est, tr)
        last = poses[-1]
        cls = classify(last)
        tx, ty = twin_of(desc, last["tx"], last["ty"])
        twin = cls == "WRONG-CONFIDENT" and math.hypot(last["x"] - tx, last["y"] - ty) <= 0.5
        rows.append(dict(seed=seed, share=share, skip=skip, scans=len(poses), verdict=last["status"],
                         status_column=has_status(est), hypotheses=last["hypotheses"],
                         best_weight=last["best_weight"], error=last["err"], cls=cls, at_twin=twin,
                         converge=stays_from([p["status"] == "converged" for p in poses]),
                         within=stays_from([p["err"] <= RIGHT_M for p in poses]),
                         command=show(cmd)))
    return rows


def kidnap_runs(seed, world, clf, truth, splices, work, extra):
    n = scan_count(clf)
    x, y, th = first_pose(truth)[1:]
    rows = []
    for a, b in splices:
        cut, resume = round(a * n), round(b * n)
        kl = os.path.join(work, f"office-{seed}-kidnap-{cut}.clf")
        kt = os.path.join(work, f"office-{seed}-kidnap-{cut}-truth.csv")
        t_splice = splice(clf, truth, kl, kt, cut, resume)
        tr = read_truth(truth)
        jump = math.dist(truth_at(tr, tr[0][cut - 1]), truth_at(tr, tr[0][resume]))
        est = os.path.join(work, f"office-{seed}-kidnap-{cut}.csv")
        cmd = ["an-localize", "-q", world, kl, "--initial", f"{x},{y},{th}", "-o", est,
               "--seed", "1", *extra]
        attempt(cmd)
        poses = read_estimate(est, read_truth(kt))
        k = next(i for i, p in enumerate(poses) if p["t"] >= t_splice)
        after = poses[k:]
        notice = next((i for i, p in enumerate(after) if p["status"] != "converged"), None)
        ok = [p["status"] == "converged" and p["err"] <= RIGHT_M for p in after]
        rows.append(dict(seed=seed, cut=cut, resume=resume, jump=jump,
                         before=poses[k - 1]["err"] if k else None, notice=notice,
                         recover=stays_from(ok, notice or 0),
                         final_error=poses[-1]["err"], final_status=poses[-1]["status"],
                         final_cls=classify(poses[-1]),
                         command=show(cmd)))
    return rows


# ---------------------------------------------------------------- report
def fmt(v, f="%d"):
    return "-" if v is None or v != v else f % v


def summary(rows, kid):
    n = len(rows)
    count = {c: sum(r["cls"] == c for r in rows) for c in ("right", "WRONG-CONFIDENT", "ambiguous", "lost")}
    s = dict(runs=n, **count, twin=sum(r["at_twin"] for r in rows),
             status_column=sum(r["status_column"] for r in rows),
             wrong_ignoring_status=sum(r["error"] > RIGHT_M for r in rows),
             right_pct=100 * count["right"] / n if n else float("nan"),
             ambiguous_pct=100 * count["ambiguous"] / n if n else float("nan"),
             lost_pct=100 * count["lost"] / n if n else float("nan"),
             kidnaps=len(kid), noticed=sum(k["notice"] is not None for k in kid),
             recovered=sum(k["recover"] is not None for k in kid))
    s["converge_scans_right"] = med([r["converge"] for r in rows if r["cls"] == "right"])
    s["converge_scans_wrong"] = med([r["converge"] for r in rows if r["cls"] == "WRONG-CONFIDENT"])
    s["notice_scans"] = med([k["notice"] for k in kid if k["notice"] is not None])
    s["recover_scans"] = med([k["recover"] for k in kid if k["recover"] is not None])
    return s


def report(out, worlds, args, wall):
    rows = [r for w in worlds for r in w.get("global", [])]
    kid = [k for w in worlds for k in w.get("kidnap", [])]
    s = summary(rows, kid)
    sym = [r for w in worlds if w["desc"]["symmetry"] == "point" for r in w.get("global", [])]
    md = ["# Global localization in repeated, symmetric offices", "",
          "Produced by `bench/global_offices.py`; binaries from PATH, one process at a time.", "",
          "- run: `" + show(["bench/global_offices.py", *sys.argv[1:]]) + "`",
          "- flags added to every an-localize run: `" + (show(args.extra) or "(none)") + "`",
          f"- `an-localize --version`: {args.version}; runs whose pose CSV has a `status` column: "
          f"{s['status_column']} of {s['runs']}",
          "- binaries: " + "; ".join(f"`{p}` (built {t} UTC)" for p, t in args.bins.values()),
          *(["- **the binaries were rebuilt during the run** (now: " +
              "; ".join(f"`{p}` built {t}" for p, t in binaries().values()) + "): rerun"]
            if binaries() != args.bins else []),
          f"- wall time: {wall:.0f} s (explorations {sum(w.get('explore_wall_s', 0) for w in worlds):.0f} s, "
          f"an-localize {sum(w.get('localize_wall_s', 0) for w in worlds):.0f} s)",
          "- worlds: maps/make_office.py seeds that no setting of the generator or the localizer "
          "was chosen on (101-110 by default)",
          "", "## Summary", "",
          f"- wrong and confident: **{s['WRONG-CONFIDENT']} of {s['runs']}** global runs "
          f"({s['twin']} of them at the half-turn twin of the true pose)",
          f"- with the status ignored (every final row counted as converged): "
          f"{s['wrong_ignoring_status']} of {s['runs']} wrong (final error > {RIGHT_M} m)",
          f"- converged within {RIGHT_M} m: {s['right']} of {s['runs']} ({s['right_pct']:.0f}%); "
          f"median scans to converge: {fmt(s['converge_scans_right'], '%g')} when right, "
          f"{fmt(s['converge_scans_wrong'], '%g')} when wrong",
          f"- ambiguous: {s['ambiguous']} ({s['ambiguous_pct']:.0f}%); "
          f"lost: {s['lost']} ({s['lost_pct']:.0f}%)",
          f"- in the point-symmetric worlds (no scan can tell a pose from its twin): "
          f"{sum(r['cls'] == 'WRONG-CONFIDENT' for r in sym)} wrong-confident, "
          f"{sum(r['cls'] == 'right' for r in sym)} right of {len(sym)}",
          f"- kidnappings noticed: {s['noticed']} of {s['kidnaps']} "
          f"(median {fmt(s['notice_scans'], '%g')} scans); "
          f"recovered: {s['recovered']} of {s['kidnaps']} (median {fmt(s['recover_scans'], '%g')} scans)",
          "", "## Worlds", "",
          "| seed | size m | corridors | rooms | room m | templates | symmetry | features | scans | "
          "sim s | explore |",
          "| ---: | --- | ---: | ---: | ---: | ---: | --- | --- | ---: | ---: | --- |"]
    for w in worlds:
        d, sim = w["desc"], w.get("sim", {})
        md.append(f"| {d['seed']} | {d['size_m'][0]:g} x {d['size_m'][1]:g} | {d['corridors']} | "
                  f"{d['rooms']} | {d['room_m']:g} | {d['templates']} | {d['symmetry']} | "
                  f"{', '.join(d['features']) or '-'} | {sim.get('scans', '-')} | "
                  f"{sim.get('sim_time', '-')} | {w.get('explore_error') or sim.get('end', '-')} "
                  f"({w.get('explore_wall_s', 0):.1f} s) |")
    md += ["", "## Global runs (`--global --skip K`)", "",
           "Verdict: the last row's status. Converge: scans from the start of the run until the "
           f"status stays converged. Within: scans until the error stays <= {RIGHT_M} m (truth). "
           "Twin: a wrong answer at the half-turn image of the true position (within 0.5 m).", "",
           "| seed | K | share | scans | verdict | hypotheses | best weight | final error m | "
           "converge | within | class |",
           "| ---: | ---: | ---: | ---: | --- | ---: | ---: | ---: | ---: | ---: | --- |"]
    for r in rows:
        md.append(f"| {r['seed']} | {r['skip']} | {100 * r['share']:.0f}% | {r['scans']} | "
                  f"{r['verdict']} | {r['hypotheses'] or '-'} | {r['best_weight'] or '-'} | "
                  f"{r['error']:.3f} | {fmt(r['converge'])} | {fmt(r['within'])} | "
                  f"{r['cls']}{' (twin)' if r['at_twin'] else ''} |")
    md += ["", "## Kidnapping (spliced logs, `--initial` at the true first pose)", "",
           "The log is cut at scan A and resumes at scan B (bench/localize.py's splice: odometry "
           "re-based so it reports no motion); jump: how far the robot was teleported. Notice: "
           "scans after the splice until a row is not converged. Recover: scans after the splice "
           f"(after the notice, when there is one) until every row is converged and within {RIGHT_M} m.", "",
           "| seed | A -> B | jump m | error before m | notice | recover | final status | "
           "final error m | final class |",
           "| ---: | --- | ---: | ---: | ---: | ---: | --- | ---: | --- |"]
    for k in kid:
        md.append(f"| {k['seed']} | {k['cut']} -> {k['resume']} | {k['jump']:.2f} | "
                  f"{fmt(k['before'], '%.3f')} | {fmt(k['notice'])} | {fmt(k['recover'])} | "
                  f"{k['final_status']} | {k['final_error']:.3f} | {k['final_cls']} |")
    md += ["", "## Commands (the first world's; the others differ by seed and K)", ""]
    if worlds:
        w = worlds[0]
        md += [f"- `{w['make']}`", f"- `{w['explore']}`"]
        md += [f"- `{w['global'][0]['command']}`"] if w.get("global") else []
        md += [f"- `{w['kidnap'][0]['command']}`"] if w.get("kidnap") else []
    with open(os.path.join(out, "global-offices.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    with open(os.path.join(out, "global-offices.json"), "w") as f:
        json.dump(dict(summary=s, worlds=worlds, wall_s=wall, extra=args.extra,
                       localizer=args.version, binaries=args.bins), f, indent=1)
    print("\n".join(md[:md.index("## Worlds")]))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("out", nargs="?", default="out/global-offices")
    p.add_argument("--seeds", default="101-110", help="world seeds: 101,102 or 101-110")
    p.add_argument("--quick", action="store_true", help="three seeds, three offsets, one splice")
    argv = sys.argv[1:]
    extra = argv[argv.index("--") + 1:] if "--" in argv else []
    args = p.parse_args(argv[:argv.index("--")] if "--" in argv else argv)
    args.extra = extra
    args.version = attempt(["an-localize", "--version"]).stdout.strip()
    args.bins = binaries()
    seeds, offsets, splices = parse_seeds(args.seeds), OFFSETS, SPLICES
    if args.quick:
        seeds, offsets, splices = seeds[:3], (0.10, 0.50, 0.85), SPLICES[:1]
    work = os.path.abspath(args.out)
    os.makedirs(work, exist_ok=True)
    t0 = time.monotonic()
    worlds = []
    for seed in seeds:
        log = {}
        world, desc = make_world(seed, work, log)
        log["desc"] = desc
        worlds.append(log)
        sim = explore(seed, world, desc, work, log)
        if sim is None:
            print(f"global_offices: seed {seed}: explore failed: {log['explore_error']}", file=sys.stderr)
            continue
        t1 = time.monotonic()
        log["global"] = global_runs(seed, world, desc, *sim, offsets, work, extra)
        log["kidnap"] = kidnap_runs(seed, world, *sim, splices, work, extra)
        log["localize_wall_s"] = time.monotonic() - t1
        print(f"global_offices: seed {seed}: " + " ".join(r["cls"] for r in log["global"]),
              file=sys.stderr)
    report(work, worlds, args, time.monotonic() - t0)


if __name__ == "__main__":
    main()
