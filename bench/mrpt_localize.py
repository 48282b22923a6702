#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""an-localize beside MRPT's particle-filter localization (`pf-localization`, Debian package
mrpt-apps) on the noisy Radish logs of $AUTONAV_DATA/carmen (each NAME-noisy-*.clf.gz beside its
NAME-truth.csv): tracking from the first reference pose on the same map, ATE RMSE
(`an-eval traj --align none`) and milliseconds per filter update, medians over --seeds runs.
Writes localize-mrpt.md (the table, the settings, the exact commands) and localize-mrpt.json
(every run) to OUT_DIR.

usage: bench/mrpt_localize.py [OUT_DIR] [--data DIR] [--seeds 3] [--logs intel,aces] [--maps DIR]
                              [--md REPORT.md]

Needs an-slam, an-localize and an-eval on PATH (e.g. PATH=$PWD/build/bin:$PATH) and mrpt-apps
(`apt-get install -y mrpt-apps`: pf-localization, carmen2rawlog, ros-map-yaml2mrpt, rawlog-edit).
Per log:
- map: `an-slam LOG --poses NAME-truth.csv -o NAME.yaml --resolution 0.05` (or --maps DIR/NAME.yaml),
  read by MRPT through `ros-map-yaml2mrpt` (NAME.gridmap.gz). MRPT snaps the grid's lower-left
  corner to a multiple of the resolution; the shift is read back from the map limits that
  pf-localization writes (a probe run on the first scan) and taken out: the start pose goes in
  shifted, the poses come out unshifted.
- log: the FLASER lines go to carmen2rawlog with two PARAM lines, robot_front_laser_max (the
  log's largest reading, an-localize's no-echo range) and laser_front_laser_resolution, and a
  laser heading offset in each line, so that MRPT's centred scan has an-localize's beam angles
  (-90 deg + i * 1 deg for 180 beams; MRPT spreads N beams over N * resolution centred on the
  sensor heading).
- MRPT's time stamps: carmen2rawlog stamps every observation with the conversion time (its
  CARMEN parser scales the log time by 1e-6 instead of 1e6), so the k-th pose that
  pf-localization prints (one per scan) gets the k-th FLASER time; the script checks that there
  are as many poses as scans and that the FLASER times are the truth's times.
- MRPT takes no seed (pf-localization seeds its generator from the clock): its runs are
  --seeds independent repetitions.
- checks, --seeds MRPT runs each: the plain 1 deg / 180 deg beam spread, the grid shift left in
  (each should show as a mean offset), and MRPT's library floors of the motion noise.
an-localize runs twice per seed: with its defaults (as bench/localize.py) and with an update at
every scan (--update-min-d 0 --update-min-a 0, MRPT's schedule). Processes run one at a time.
"""
import argparse, gzip, json, math, os, re, shutil, statistics, subprocess, sys, time

from datadir import data_dir
from localize import run, eval_traj, first_pose, med, show

NAMES = ("intel", "aces")
PARTICLES_MIN, PARTICLES_MAX = 100, 50000          # an-localize's KLD bounds and initial cloud
INIT_STD = (0.5, 0.5, 0.2618)                        # an-localize's --initial spread (m, m, rad)
SIGMA_HIT = math.sqrt(0.01 ** 2 + 0.05 ** 2)         # an-localize's default on a 0.05 m map
MIN_STD = (0.04, 2.0)          # pf-localization's own motion floors (m, deg) when the INI has none
EVERY_SCAN = ["--update-min-d", "0", "--update-min-a", "0"]


def timed(cmd):
    """Run cmd (failing loudly as localize.run does) and return (result, wall seconds)."""
    t0 = time.perf_counter()
    r = run(cmd)
    return r, time.perf_counter() - t0


# ---------------------------------------------------------------- the log for MRPT
def flaser_lines(log):
    opener = gzip.open if log.endswith(".gz") else open
    with opener(log, "rt") as f:
        return [l.split() for l in f if l.startswith("FLASER")]


def mrpt_carmen(log, out, match_angles=True):
    """The FLASER lines of `log` as a CARMEN log that carmen2rawlog reads with an-localize's
    beam angles (unless not match_angles: then MRPT's default reading of the log, the beams
    spread over n * 1 deg about the robot's heading) and no-echo range.
    Returns (scan times, max range, beams)."""
    scans = flaser_lines(log)
    n = int(scans[0][1])
    if any(int(s[1]) != n for s in scans):
        sys.exit(f"mrpt_localize.py: {log}: scans of different beam counts")
    # an-localize (io/carmen_log.cpp): start -90 deg, step pi/n (pi/(n-1) for odd n).
    step = math.pi / (n - 1 if n % 2 else n)
    # MRPT: aperture = n * resolution, beam i at -aperture/2 + i * aperture/(n-1) from the
    # sensor heading. Same step: resolution = step*(n-1)/n; same first beam: heading offset.
    res_deg = math.degrees(step * (n - 1) / n) if match_angles else math.degrees(step)
    yaw = step * (n - 1) / 2 - math.pi / 2 if match_angles else 0.0
    rmax = max(float(v) for s in scans for v in s[2:2 + n])
    times = []
    with open(out, "w") as f:
        f.write(f"PARAM robot_front_laser_max {rmax!r} nohost 0\n")
        f.write(f"PARAM laser_front_laser_resolution {res_deg!r} nohost 0\n")
        for s in scans:
            k = 2 + n                      # laser x y theta, odometry x y theta, time
            s = list(s)
            s[k], s[k + 1] = s[k + 3], s[k + 4]
            s[k + 2] = repr(float(s[k + 5]) + yaw)
            times.append(s[k + 6])
            f.write(" ".join(s) + "\n")
    return times, rmax, n


def check_times(times, truth):
    with open(truth) as f:
        next(f)
        ref = [l.split(",")[0] for l in f if l.strip()]
    if len(ref) != len(times) or any(abs(float(a) - float(b)) > 1e-6 for a, b in zip(times, ref)):
        sys.exit(f"mrpt_localize.py: {truth}: its times are not the log's FLASER times; "
                 "the pose rows could not be matched")


# ---------------------------------------------------------------- pf-localization's config
def ini(gridmap, rawlog, out_prefix, start, rmax, particles, min_std=MIN_STD):
    """pf-localization's INI: KLD bounds, the start box, the likelihood field, as matched to
    an-localize's defaults (see SETTINGS)."""
    x, y, th = start
    hx, hy, ht = (math.sqrt(3) * s for s in INIT_STD)   # a uniform box of the same std
    return f"""# written by bench/mrpt_localize.py
[KLD_options]
KLD_binSize_XY=0.5
KLD_binSize_PHI_deg=10
KLD_delta=0.01
KLD_epsilon=0.01
KLD_minSampleSize={PARTICLES_MIN}
KLD_maxSampleSize={PARTICLES_MAX}
KLD_minSamplesPerBin=0

[PF_options]
PF_algorithm=0
resamplingMethod=0
adaptiveSampleSize=1
BETA=0.5
sampleSize=1
powFactor=1

[DummyOdometryParams]
minStdXY={min_std[0]!r}
minStdPHI={min_std[1]!r}

[LocalizationExperiment]
use_3D_poses=false
map_file={gridmap}
rawlog_file={rawlog}
logOutput_dir={out_prefix}
3DSceneFrequency=-1
SHOW_PROGRESS_3D_REAL_TIME=false
experimentRepetitions=1
particles_count={particles}
init_PDF_mode=1
init_PDF_min_x={x - hx!r}
init_PDF_max_x={x + hx!r}
init_PDF_min_y={y - hy!r}
init_PDF_max_y={y + hy!r}
init_PDF_min_yaw_deg={math.degrees(th - ht)!r}
init_PDF_max_yaw_deg={math.degrees(th + ht)!r}

[MetricMap]
occupancyGrid_count=1
gasGrid_count=0
landmarksMap_count=0
pointsMap_count=0
beaconMap_count=0
likelihoodMapSelection=-1

[MetricMap_occupancyGrid_00_creationOpts]
resolution=0.05

[MetricMap_occupancyGrid_00_likelihoodOpts]
likelihoodMethod=4
LF_decimation=1
LF_stdHit={SIGMA_HIT!r}
LF_zHit=0.95
LF_zRandom=0.05
LF_maxCorrsDistance=2.0
LF_maxRange={rmax!r}
LF_alternateAverageMethod=0
enableLikelihoodCache=1
"""


def out_dir_of(prefix, particles):
    return f"{prefix}_000_{particles:07d}"


def yaml_origin(yaml_path):
    with open(yaml_path) as f:
        for line in f:
            if line.startswith("origin:"):
                return [float(v) for v in line.split("[", 1)[1].split("]")[0].split(",")[:2]]
    sys.exit(f"mrpt_localize.py: {yaml_path}: no origin")


def grid_limits(out_dir):
    with open(os.path.join(out_dir, "map_mrpt__maps__COccupancyGridMap2D_00_limits.txt")) as f:
        rows = [l.split() for l in f if l.strip() and not l.startswith("%")]
    return [float(v) for v in rows[0]]          # x_min x_max y_min y_max


def pf_localization(ini_path):
    cmd = ["pf-localization", ini_path]
    t0 = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True, stdin=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    if r.returncode:
        sys.exit("mrpt_localize.py: failed: " + show(cmd) + "\n" + r.stderr[-3000:] + r.stdout[-3000:])
    return r.stdout + r.stderr, wall, cmd


POSE = re.compile(r"PDF estimation: \(([-\d.eE+]+),([-\d.eE+]+),([-\d.eE+]+)deg\)")
STEP = re.compile(r"Executing ParticleFilter on (\d+) particles")


# ---------------------------------------------------------------- one log
def bench_log(name, log, truth, map_yaml, work, seeds):
    start = [float(v) for v in first_pose(truth)[1:]]
    x, y, th = first_pose(truth)[1:]
    res = dict(name=name, scans=None, autonav=[], autonav_every=[], mrpt=[], commands={})

    # an-localize, defaults (as bench/localize.py) and with an update at every scan (MRPT's schedule)
    for key, extra in (("autonav", []), ("autonav_every", EVERY_SCAN)):
        for s in seeds:
            est = os.path.join(work, f"{name}-an-{key}-{s}.csv")
            st = os.path.join(work, f"{name}-an-{key}-{s}.json")
            cmd = ["an-localize", "-q", map_yaml, log, "--initial", f"{x},{y},{th}", "--seed", str(s),
                   "-o", est, "--stats", st, *extra]
            _, wall = timed(cmd)
            j = json.load(open(st))
            e = eval_traj(est, truth)
            res[key].append(dict(seed=s, ate_rmse=e["ate_rmse"], ate_max=e["ate_max"],
                                 rot_rmse=e["ate_rot_rmse_deg"], matched=e["matched"],
                                 updates=j["updates"], particles=j["mean_particles"],
                                 loop_ms=1000 * j["loop_s"] / j["updates"],
                                 wall_ms=1000 * wall / j["updates"],
                                 bias=mean_offset(est, truth)))
            res["commands"][key] = show(cmd)

    # MRPT: map, rawlog, the grid shift, then the runs
    clf = os.path.join(work, f"{name}-mrpt.clf")
    times, rmax, beams = mrpt_carmen(log, clf)
    check_times(times, truth)
    res["scans"], res["range_max"], res["beams"] = len(times), rmax, beams
    rawlog = os.path.join(work, f"{name}.rawlog")
    conv = ["carmen2rawlog", "-q", "-w", "-i", clf, "-o", rawlog]
    run(conv)
    gconv = ["ros-map-yaml2mrpt", "-q", "-w", "-i", map_yaml, "-d", work]
    run(gconv)
    gridmap = os.path.join(work, os.path.splitext(os.path.basename(map_yaml))[0] + ".gridmap.gz")
    res["commands"]["rawlog"] = show(conv)
    res["commands"]["gridmap"] = show(gconv)

    probe = os.path.join(work, f"{name}-probe.rawlog")
    run(["rawlog-edit", "-w", "--cut", "--to-index", "1", "-i", rawlog, "-o", probe])
    probe_prefix = os.path.join(work, f"{name}-probe")
    with open(probe_prefix + ".ini", "w") as f:
        f.write(ini(gridmap, probe, probe_prefix, start, rmax, PARTICLES_MIN))
    pf_localization(probe_prefix + ".ini")
    ox, oy = yaml_origin(map_yaml)
    lim = grid_limits(out_dir_of(probe_prefix, PARTICLES_MIN))
    shift = (lim[0] - ox, lim[2] - oy)        # MRPT's map frame = the map's frame + shift
    res["grid_shift"], res["grid_limits"] = list(shift), lim

    for r in range(1, len(seeds) + 1):
        v, cmd, ini_path = mrpt_run(os.path.join(work, f"{name}-mrpt-{r}"), gridmap, rawlog,
                                    times, truth, start, rmax, shift)
        v["run"] = r
        res["mrpt"].append(v)
        res["commands"]["mrpt"] = show(cmd)
    res["ini_text"] = open(ini_path).read()

    # Checks, as many runs each: MRPT's beams at CARMEN's plain 180 deg spread, the grid shift
    # left in (both should show as a bias), and MRPT's library floors of the motion noise.
    raw0 = os.path.join(work, f"{name}-mrpt-angles0.rawlog")
    mrpt_carmen(log, raw0[:-len(".rawlog")] + ".clf", match_angles=False)
    run(["carmen2rawlog", "-q", "-w", "-i", raw0[:-len(".rawlog")] + ".clf", "-o", raw0])
    checks = (("angles0", raw0, shift, MIN_STD), ("shift0", rawlog, (0.0, 0.0), MIN_STD),
              ("minstd", rawlog, shift, (0.01, 0.2)))
    res["checks"] = {}
    for key, raw, sh, ms in checks:
        res["checks"][key] = [mrpt_run(os.path.join(work, f"{name}-mrpt-{key}-{r}"), gridmap, raw,
                                       times, truth, start, rmax, sh, ms)[0]
                              for r in range(1, len(seeds) + 1)]
    return res


def mrpt_run(prefix, gridmap, rawlog, times, truth, start, rmax, shift, min_std=MIN_STD):
    """One pf-localization run from `start` (map frame) on MRPT's grid, which sits at the map's
    frame + shift; its poses, shifted back, as prefix.csv. Returns (row, command, ini)."""
    dx, dy = shift
    ini_path = prefix + ".ini"
    with open(ini_path, "w") as f:
        f.write(ini(gridmap, rawlog, prefix, (start[0] + dx, start[1] + dy, start[2]), rmax,
                    PARTICLES_MAX, min_std))
    text, wall, cmd = pf_localization(ini_path)
    poses = [tuple(map(float, m.groups())) for m in POSE.finditer(text)]
    steps = [int(m.group(1)) for m in STEP.finditer(text)]
    if len(poses) != len(times):
        sys.exit(f"mrpt_localize.py: {show(cmd)} printed {len(poses)} poses for {len(times)} scans")
    est = prefix + ".csv"
    with open(est, "w") as f:
        f.write("t,x,y,theta\n")
        for t, (px, py, pa) in zip(times, poses):
            th = math.remainder(math.radians(pa), 2 * math.pi)
            f.write(f"{t},{px - dx:.6f},{py - dy:.6f},{th:.6f}\n")
    d = out_dir_of(prefix, PARTICLES_MAX)
    with open(os.path.join(d, "exec_times.txt")) as f:
        exec_s = [float(v) for l in f for v in l.split()]
    with open(os.path.join(d, "PF_stats.txt")) as f:
        after = [int(l.split()[0]) for l in f if l.strip()]
    e = eval_traj(est, truth)
    row = dict(ate_rmse=e["ate_rmse"], ate_max=e["ate_max"], rot_rmse=e["ate_rot_rmse_deg"],
               matched=e["matched"], updates=len(steps), particles=statistics.mean(after),
               loop_ms=1000 * sum(exec_s) / len(steps), wall_ms=1000 * wall / len(steps),
               bias=mean_offset(est, truth))
    return row, cmd, ini_path


def mean_offset(est, truth):
    """Mean of estimate - truth in x, y (m) and heading (deg) over the rows matched by time: a
    map placed wrong (origin, flip) or beams at other angles show as a bias here."""
    def rows(p):
        with open(p) as f:
            next(f)
            return {round(float(r[0]), 3): tuple(float(v) for v in r[1:4])
                    for r in (l.split(",") for l in f if l.strip())}
    a, b = rows(est), rows(truth)
    keys = [k for k in a if k in b]
    return [statistics.mean(a[k][0] - b[k][0] for k in keys),
            statistics.mean(a[k][1] - b[k][1] for k in keys),
            statistics.mean(math.degrees(math.remainder(a[k][2] - b[k][2], 2 * math.pi)) for k in keys)]


# ---------------------------------------------------------------- report
def summary(runs):
    return {k: med([r[k] for r in runs]) for k in
            ("ate_rmse", "ate_max", "rot_rmse", "updates", "particles", "loop_ms", "wall_ms")}


def autonav_version():
    path = shutil.which("an-localize")
    v = subprocess.run(["an-localize", "--version"], capture_output=True, text=True).stdout.strip()
    stamp = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime(os.path.getmtime(path)))
    return f"{v} (binary of {stamp})"


def mrpt_version():
    v = subprocess.run(["dpkg-query", "-W", "-f", "${Version}", "mrpt-apps"], capture_output=True,
                       text=True).stdout.strip()
    return v or "unknown"


def report(out_dir, results, args, load):
    n = len(args.seed_list)
    md = ["# an-localize beside MRPT pf-localization", "",
          f"Tracking from the first reference pose on the Radish logs; medians over {n} runs "
          f"(an-localize seeds {', '.join(map(str, args.seed_list))}; MRPT takes no seed, so {n} "
          "independent repetitions). Produced by `bench/mrpt_localize.py`.", "",
          f"- run: `{show(['bench/mrpt_localize.py', *sys.argv[1:]])}` with AUTONAV_DATA="
          f"`{os.environ.get('AUTONAV_DATA', '')}`; binaries from PATH: "
          + ", ".join(f"`{shutil.which(b)}`" for b in ("an-slam", "an-localize", "an-eval",
                                                       "pf-localization")),
          f"- an-localize: `{autonav_version()}`",
          f"- MRPT: Debian mrpt-apps {mrpt_version()} (`pf-localization`, `carmen2rawlog`, "
          "`ros-map-yaml2mrpt`, `rawlog-edit`)",
          f"- machine load (1-minute load average on 2 cores) at start / end: {load[0]} / {load[1]}; "
          "runs one at a time", "",
          "| log | tool | updates | mean particles | ATE RMSE m | ATE max m | rot RMSE deg | "
          "ms/update (filter loop) | µs per particle per update (loop) | ms/update (process wall) | "
          "mean offset x, y m; heading deg |",
          "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |"]
    labels = (("autonav", "an-localize (defaults)"),
              ("autonav_every", "an-localize, update every scan"),
              ("mrpt", "MRPT pf-localization"))
    for r in results["logs"]:
        for key, label in labels:
            s = summary(r[key])
            bx, by, bt = (med([v["bias"][i] for v in r[key]]) for i in range(3))
            md.append(f"| {r['name']} ({r['scans']} scans) | {label} | {s['updates']:.0f} | "
                      f"{s['particles']:.0f} | {s['ate_rmse']:.4f} | {s['ate_max']:.3f} | "
                      f"{s['rot_rmse']:.2f} | {s['loop_ms']:.2f} | "
                      f"{med([1000 * v['loop_ms'] / v['particles'] for v in r[key]]):.2f} | {s['wall_ms']:.2f} | "
                      f"{bx:+.4f}, {by:+.4f}; {bt:+.3f} |")
    md += ["", "ATE from `an-eval traj EST NAME-truth.csv --align none` (rows matched by time: per run below). "
           "ms/update: filter loop = an-localize's `loop_s` / `updates` (its scan loop, reading the "
           "log included) and MRPT's summed `exec_times.txt` (its `PF.executeOn` per scan) / "
           "updates; process wall = the whole process as timed by the script (map load and, for "
           "MRPT, its per-step console log included) / updates. Mean offset: mean of estimate "
           "minus truth over all rows.", "",
           f"Checks (MRPT, {n} runs each, medians, otherwise as above): a beam convention or a map "
           "placement that differs from an-localize's shows in the mean offset; the last row "
           "lowers the motion-noise floors to MRPT's library defaults.", "",
           "| log | MRPT variant | ATE RMSE m | rot RMSE deg | mean particles | mean offset x, y m; heading deg |",
           "| --- | --- | ---: | ---: | ---: | --- |"]
    for r in results["logs"]:
        rows = [("as in the table above", r["mrpt"]),
                ("beams over 180 deg about the robot's heading (resolution 1 deg, no heading offset)",
                 r["checks"]["angles0"]),
                (f"grid shift ({r['grid_shift'][0]:+.4f}, {r['grid_shift'][1]:+.4f}) m left in",
                 r["checks"]["shift0"]),
                ("motion floors minStdXY 0.01 m, minStdPHI 0.2 deg", r["checks"]["minstd"])]
        for label, runs in rows:
            s = summary(runs)
            b = [med([v["bias"][i] for v in runs]) for i in range(3)]
            md.append(f"| {r['name']} | {label} | {s['ate_rmse']:.4f} | {s['rot_rmse']:.2f} | "
                      f"{s['particles']:.0f} | {b[0]:+.4f}, {b[1]:+.4f}; {b[2]:+.3f} |")
    md += ["", "Every run:", "",
           "| log | tool | seed/run | rows matched / scans | ATE RMSE m | updates | mean particles | ms/update loop | ms/update wall |",
           "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for r in results["logs"]:
        for key, label in labels:
            for v in r[key]:
                md.append(f"| {r['name']} | {label} | {v.get('seed', v.get('run'))} | "
                          f"{v['matched']:.0f} / {r['scans']} | {v['ate_rmse']:.4f} | {v['updates']} | {v['particles']:.0f} | "
                          f"{v['loop_ms']:.2f} | {v['wall_ms']:.2f} |")
    md += ["", "## Commands (last seed / run)", ""]
    for r in results["logs"]:
        c = r["commands"]
        md += [f"- {r['name']} map: `{r['map_command']}`",
               f"- {r['name']} an-localize: `{c['autonav']}`",
               f"- {r['name']} an-localize every scan: `{c['autonav_every']}`",
               f"- {r['name']} rawlog: `{c['rawlog']}` (the FLASER lines rewritten as described below)",
               f"- {r['name']} MRPT map: `{c['gridmap']}`; MRPT's grid corner "
               f"({r['grid_limits'][0]:.4f}, {r['grid_limits'][2]:.4f}) vs the YAML origin: shift "
               f"({r['grid_shift'][0]:+.6f}, {r['grid_shift'][1]:+.6f}) m taken out",
               f"- {r['name']} MRPT: `{c['mrpt']}` (INI below)"]
    md.append("- every estimate: `an-eval traj EST NAME-truth.csv --align none`")
    last = results["logs"][-1]
    md += ["", f"pf-localization's INI ({last['name']}, last run):", "", "```ini",
           last["ini_text"].rstrip(), "```", ""]
    md += SETTINGS.splitlines()
    with open(args.md or os.path.join(out_dir, "localize-mrpt.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    with open(os.path.join(out_dir, "localize-mrpt.json"), "w") as f:
        json.dump(results, f, indent=1)
    print("\n".join(md))


SETTINGS = """## Settings

Matched:
- **map**: the same `an-slam` YAML/PGM (0.05 m); MRPT reads it through `ros-map-yaml2mrpt`
  (the YAML's trinary thresholds). MRPT snaps the grid's lower-left corner to a multiple of the
  resolution (up to half a cell); the script reads the snapped corner back from
  pf-localization's own `*_limits.txt` (a probe run on the first scan) and removes the shift:
  the start pose goes in shifted, the poses come out unshifted. The mean offset columns
  (estimate minus truth) show where each tool's poses sit on the reference; the checks table
  shows what leaving the shift in does.
- **start**: the first truth pose; an-localize's Gaussian cloud (σ 0.5 m, 0.5 m, 15°) and
  MRPT's uniform box (`init_PDF_mode=1`) of the same standard deviations (half-widths σ·√3):
  same mean and spread, different shape.
- **particles**: KLD-sampling in both, 100..50000 particles, bins 0.5 m × 10°, ε = 0.01,
  z = 0.99 (MRPT: `KLD_delta=0.01`), 50000 in the initial cloud (an-localize's
  `max_particles`). The same bounds give different means (column "mean particles").
- **sensor model**: likelihood field (MRPT `likelihoodMethod=4`, lmLikelihoodField_Thrun), all
  180 beams (`LF_decimation=1`), z_hit 0.95, z_rand 0.05, σ = √(0.01² + 0.05²) = 0.051 m,
  distance cap 2 m (`LF_maxCorrsDistance`); readings at the log's largest value are no-echo
  (`robot_front_laser_max`, `LF_maxRange`).
- **beam angles**: an-localize reads a 180-beam FLASER as −90° + i·1°. MRPT's CARMEN reader
  spreads N beams over N × `laser_front_laser_resolution` (default 0.5°: 180 beams would span
  90°) centred on the laser heading, so the script gives resolution 179/180° and a −0.5°
  laser heading (through the FLASER laser pose). The checks table shows the plain 1°/180° setting.
- **resampling trigger**: effective sample size below 0.5 N (`BETA=0.5`).
- **time stamps**: carmen2rawlog stamps every observation with the conversion time (its
  parser scales the log's seconds by 1e-6 where 1e6 is meant), so MRPT's own stamps are useless;
  pose k that pf-localization prints (one per scan, "PDF estimation") gets FLASER k's time,
  which the script checks is truth row k's time; the per-run table gives the rows an-eval
  matched.

Not matched (pf-localization offers no equivalent, or only another kind):
- **motion model**: an-localize: amcl's odometry model (α 0.01, 0.002, 0.005, 0.002).
  pf-localization on an observations-only rawlog (what carmen2rawlog writes) builds MRPT's
  Gaussian increment model, whose proportional terms it does not read from the INI (library
  defaults); only the floors are settable: `minStdXY=0.04`, `minStdPHI=2.0`, pf-localization's
  own defaults, not tuned on these logs (the checks table has a row at MRPT's library
  floors, 0.01 m and 0.2°).
- **update schedule**: MRPT runs the filter on every scan; an-localize by default waits for
  0.2 m or 30° (the second an-localize row updates at every scan, as MRPT does).
- **likelihood tempering**: an-localize raises each scan's likelihood to the power that keeps
  10% of the effective sample size (`--min-ess 0.1`); MRPT uses the plain product
  (`powFactor=1`).
- **resampling scheme**: an-localize systematic; MRPT multinomial (the only scheme it accepts
  with a dynamic particle count: "resamplingMethod must be 'prMultinomial' for a dynamic number
  of particles").
- **estimate**: an-localize reports the heaviest cluster's mean; MRPT the mean of all particles,
  printed with 1 mm / 0.01° precision.
- **recovery**: an-localize injects random particles when the fit drops (alpha-slow/fast);
  pf-localization has none.
- **seed**: pf-localization seeds its generator from the clock; its runs are not repeatable.
- **timing**: an-localize's loop time includes reading the log; MRPT's `exec_times.txt` covers
  only `PF.executeOn` (the rawlog is read outside it); pf-localization also writes a console
  log line per step (captured by the script, counted in its process wall time).
"""


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("out", nargs="?", default="out/bench/localize-mrpt")
    p.add_argument("--data", help="folder of the Radish logs (default: $AUTONAV_DATA/carmen)")
    p.add_argument("--maps", default="", help="folder of NAME.yaml maps (default: built with an-slam)")
    p.add_argument("--seeds", type=int, default=3)
    p.add_argument("--logs", default=",".join(NAMES))
    p.add_argument("--md", default="", help="where to write the report (default: OUT_DIR/localize-mrpt.md)")
    args = p.parse_args()
    args.data = args.data or data_dir("carmen")
    args.seed_list = list(range(1, args.seeds + 1))
    work = os.path.abspath(args.out)
    os.makedirs(work, exist_ok=True)
    load = [os.getloadavg()[0]]
    results = dict(logs=[])
    for name in args.logs.split(","):
        logs = sorted(f for f in os.listdir(args.data) if f.startswith(f"{name}-noisy-") and ".clf" in f)
        truth = os.path.join(args.data, f"{name}-truth.csv")
        if not logs or not os.path.exists(truth):
            sys.exit(f"mrpt_localize.py: no {name}-noisy-*.clf* with {name}-truth.csv in {args.data}")
        log = os.path.join(args.data, logs[0])
        map_yaml = os.path.join(args.maps, f"{name}.yaml") if args.maps else ""
        map_cmd = f"{map_yaml} (given)"
        if not map_yaml or not os.path.exists(map_yaml):
            map_yaml = os.path.join(work, f"{name}.yaml")
            cmd = ["an-slam", "-q", log, "--poses", truth, "-o", map_yaml, "--resolution", "0.05"]
            run(cmd)
            map_cmd = show(cmd)
        r = bench_log(name, log, truth, map_yaml, work, args.seed_list)
        r["map_command"] = map_cmd
        results["logs"].append(r)
    load.append(os.getloadavg()[0])
    report(work, results, args, [f"{v:.2f}" for v in load])


if __name__ == "__main__":
    main()
