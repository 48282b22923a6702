#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""How the SMT encodings scale with the number of rectangles (issue 7, item 2).

For each world kind (random boxes, indoor-like rooms), each size N and seed, bench/make_worlds_boxes.py
writes a world and a free, connected start/goal pair. Each encoding is encoded once (an-encode) and
solved by each solver (an-solve: the built-in z3, or a solver process such as cvc5) under a time
limit. Every sat plan is extracted (an-extract) and checked here exactly against the rectangles:
every segment swept by the robot's disc stays clear of every rectangle (exact segment-box
distance >= R), every way-point keeps the disc inside the map, the plan starts at the start and
ends at the goal.

M (the number of moves) is fixed per world, from the world's grid path: its line-of-sight
way-points, each leg split into moves of at most 0.9 V, times --slack (1.5), plus 2 (room for the
face-wise encodings, which need a way-point at each corner they pass).

`lazy:ENC` is the counterexample-guided loop (solve_lazy): encode with ENC only the rectangles
within V of the world's grid path, solve, check the plan against every rectangle, add those it
hits, repeat; its time is the whole loop's (every round's an-encode and an-solve).

`plan:ENC` and `plan-lazy:ENC` run the SMT planner on the rasterized world instead:
`an-plan OUT/map.yaml --algo smt --steps auto [--lazy] --encoding ENC` (make_worlds_boxes.py
--map-resolution, 0.05 m cells; the planner runs an-analyze's cover itself), one whole run under
--run-timeout seconds and --timeout per solver query; every plan is then checked by `an-check MAP`
(and by the exact test above against the snapped rectangles). The table gives the whole run's
time, the median solver query's time, the M found (minimal unless a query timed out), the lazy
rounds and the rectangle count of an-analyze's cover (the `obstacles` column).

An (encoding, solver, kind) that solves no seed at one size is not run at the larger sizes (the
table says "skipped").

Writes OUT/scale.csv and OUT/smt-scale.md (also copied to --table when given).

usage: bench/smt_scale.py OUT_DIR [--sizes 50,100,200,500,1000] [--seeds 3] [--kinds boxes,rooms]
       [--encodings nra-paper,lra-faces,...] [--solvers z3,cvc5] [--timeout 30] [--max-step 2]
The an-* tools must be on PATH.
"""
import argparse, csv, json, math, os, resource, shutil, statistics, subprocess, sys, time

HERE = os.path.dirname(os.path.abspath(__file__))
ANSWER = {0: "sat", 1: "unsat", 2: "error", 3: "unknown/timeout"}


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def read_rects(path):
    bounds, rects = None, []
    with open(path) as f:
        for line in f:
            if line.startswith("# bounds="):
                bounds = tuple(float(v) for v in line.split("=", 1)[1].split(","))
            elif line[0].isdigit():
                rects.append(tuple(float(v) for v in line.strip().split(",")[1:5]))
    return bounds, rects


def read_plan(path):
    pts = []
    with open(path) as f:
        for row in csv.reader(l for l in f if not l.startswith("#")):
            if row and row[0] != "i":
                pts.append((float(row[1]), float(row[2])))
    return pts


def point_rect_dist(p, r):
    dx = max(r[0] - p[0], 0.0, p[0] - r[2])
    dy = max(r[1] - p[1], 0.0, p[1] - r[3])
    return math.hypot(dx, dy)


def point_segment_dist(c, p, q):
    vx, vy = q[0] - p[0], q[1] - p[1]
    L = vx * vx + vy * vy
    u = 0.0 if L == 0 else max(0.0, min(1.0, ((c[0] - p[0]) * vx + (c[1] - p[1]) * vy) / L))
    return math.hypot(p[0] + u * vx - c[0], p[1] + u * vy - c[1])


def segment_hits_rect(p, q, r):
    """Liang-Barsky: whether segment pq meets the closed rectangle r."""
    u0, u1 = 0.0, 1.0
    d = (q[0] - p[0], q[1] - p[1])
    for pk, qk in ((-d[0], p[0] - r[0]), (d[0], r[2] - p[0]), (-d[1], p[1] - r[1]), (d[1], r[3] - p[1])):
        if pk == 0:
            if qk < 0:
                return False
        else:
            u = qk / pk
            if pk < 0:
                u0 = max(u0, u)
            else:
                u1 = min(u1, u)
            if u0 > u1:
                return False
    return True


def segment_rect_dist(p, q, r):
    if segment_hits_rect(p, q, r):
        return 0.0
    corners = [(r[0], r[1]), (r[0], r[3]), (r[2], r[1]), (r[2], r[3])]
    return min([point_rect_dist(p, r), point_rect_dist(q, r)] + [point_segment_dist(c, p, q) for c in corners])


def check_plan(pts, bounds, rects, radius, start, goal, tol=1e-6):
    """None if the plan is safe, else what is wrong."""
    if len(pts) < 1:
        return "empty plan"
    if math.dist(pts[0], start) > 1e-3 or math.dist(pts[-1], goal) > 1e-3:
        return "does not join the start and goal"
    for i, p in enumerate(pts):
        if not (bounds[0] + radius - tol <= p[0] <= bounds[2] - radius + tol and
                bounds[1] + radius - tol <= p[1] <= bounds[3] - radius + tol):
            return f"way-point {i} leaves the map"
    for i, (p, q) in enumerate(zip(pts, pts[1:])):
        lo = (min(p[0], q[0]) - radius, min(p[1], q[1]) - radius)
        hi = (max(p[0], q[0]) + radius, max(p[1], q[1]) + radius)
        for k, r in enumerate(rects):
            if r[0] > hi[0] or r[2] < lo[0] or r[1] > hi[1] or r[3] < lo[1]:
                continue
            d = segment_rect_dist(p, q, r)
            if d < radius - tol:
                return f"segment {i} comes {d:.4f} m from rectangle {k} (radius {radius})"
    return None


def choose_steps(query, max_step, slack):
    pts = query["los_waypoints"]
    moves = sum(math.ceil(math.dist(p, q) / (0.9 * max_step)) for p, q in zip(pts, pts[1:]))
    return int(math.ceil(slack * moves)) + 2


def violated(pts, rects, radius, tol=1e-6):
    """Indices of the rectangles that some segment of the plan comes closer to than radius."""
    hit = set()
    for p, q in zip(pts, pts[1:]):
        lo = (min(p[0], q[0]) - radius, min(p[1], q[1]) - radius)
        hi = (max(p[0], q[0]) + radius, max(p[1], q[1]) + radius)
        for k, r in enumerate(rects):
            if r[0] > hi[0] or r[2] < lo[0] or r[1] > hi[1] or r[3] < lo[1]:
                continue
            if segment_rect_dist(p, q, r) < radius - tol:
                hit.add(k)
    return hit


def solve_lazy(d, label, tag, encoding, flags, solver, query, bounds, rects, steps, a):
    """Lazy obstacles (counterexample-guided): encode only the rectangles within V of the world's
    grid path, solve, check the plan against all rectangles, add the ones it hits, repeat. A
    subset that is unsat proves the whole unsat (fewer constraints). Returns answer, total
    seconds (every round's an-encode and an-solve), rounds, pairs of the last formula, plan."""
    los = query["los_waypoints"]
    keep = {k for k, r in enumerate(rects)
            if any(segment_rect_dist(p, q, r) < a.max_step for p, q in zip(los, los[1:]))}
    start = ",".join(str(v) for v in query["start"])
    goal = ",".join(str(v) for v in query["goal"])
    t0 = time.monotonic()
    for rounds in range(1, 51):
        csv_path = os.path.join(d, f"{label}-{tag}.r{rounds}.obstacles.csv")
        with open(csv_path, "w") as f:
            f.write("# bounds=" + ",".join(f"{v:.3f}" for v in bounds) + "\nid,xmin,ymin,xmax,ymax\n")
            for i, k in enumerate(sorted(keep)):
                f.write(f"{i}," + ",".join(f"{v:.3f}" for v in rects[k]) + "\n")
        formula = os.path.join(d, f"{label}-{tag}.r{rounds}.smt2")
        es_path = formula + ".encode.json"
        r = run(["an-encode", "-q", csv_path, "--start", start, "--goal", goal, "--steps", str(steps),
                 "--max-step", str(a.max_step), "--inflate", str(a.inflate), "--encoding", encoding,
                 "--stats", es_path, "-o", formula] + flags)
        if r.returncode:
            sys.exit(f"an-encode failed on {csv_path}: {r.stderr}")
        pairs = json.load(open(es_path))["pairs_constrained"]
        left = a.timeout - (time.monotonic() - t0)
        if left < 0.1:
            return "unknown/timeout", time.monotonic() - t0, rounds, pairs, None
        resp = formula + ".response.txt"
        r = run(["an-solve", "-q", formula, "-o", resp, "--timeout", f"{left:.3f}"] + solver_flag(solver))
        if r.returncode != 0:
            return ANSWER.get(r.returncode, str(r.returncode)), time.monotonic() - t0, rounds, pairs, None
        plan = os.path.join(d, f"{label}-{tag}.plan.csv")
        x = run(["an-extract", "-q", formula, resp, "-o", plan])
        if x.returncode:
            sys.exit(f"an-extract failed: {x.stderr}")
        hit = violated(read_plan(plan), rects, a.inflate)
        if not hit:
            return "sat", time.monotonic() - t0, rounds, pairs, plan
        keep |= hit
    return "unknown/timeout", time.monotonic() - t0, rounds, pairs, None


def solve_plan(d, label, tag, encoding, lazy, solver, query, a):
    """an-plan --algo smt --steps auto on d/map.yaml, then an-check. Returns a row's fields."""
    mp = os.path.join(d, "map.yaml")
    plan = os.path.join(d, f"{label}-{tag}.plan.csv")
    st = os.path.join(d, f"{label}-{tag}.plan.json")
    start = ",".join(str(v) for v in query["start"])
    goal = ",".join(str(v) for v in query["goal"])
    for f in (plan, st):
        if os.path.exists(f):
            os.remove(f)
    cmd = ["an-plan", "-q", mp, "--algo", "smt", "--start", start, "--goal", goal, "--inflate", str(a.inflate),
           "--max-step", str(a.max_step), "--steps", "auto", "--encoding", encoding, "--timeout", str(a.timeout),
           "--param", f"max_steps={a.max_steps}", "--stats", st, "-o", plan] + (["--lazy"] if lazy else [])
    if solver != "z3":
        cmd += ["--solver", solver]
    t0 = time.monotonic()
    ru0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=a.run_timeout)
        code = r.returncode
    except subprocess.TimeoutExpired:
        code = 3
    seconds = time.monotonic() - t0
    ru1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (ru1.ru_utime + ru1.ru_stime) - (ru0.ru_utime + ru0.ru_stime)
    s = json.load(open(st)) if code == 0 and os.path.exists(st) else {}
    answer = {0: "sat", 1: "unsat", 2: "error"}.get(code, "unknown/timeout")
    verdict = "-"
    if code == 0:
        c = run(["an-check", "-q", mp, plan, "--inflate", str(a.inflate), "--start", start, "--goal", goal])
        verdict = "valid" if c.returncode == 0 else "INVALID (an-check): " + c.stderr.strip()
    return dict(answer=answer, seconds=round(seconds, 3), cpu=round(cpu, 3), check=verdict, steps_found=s.get("smt_steps", ""),
                minimal=s.get("smt_minimal", ""), queries=s.get("smt_queries", ""),
                query_s=s.get("smt_median_query_seconds", ""), solver_s=s.get("smt_solver_seconds", ""),
                rounds=s.get("smt_rounds", ""), obstacles=s.get("smt_obstacles", ""),
                pairs=s.get("smt_pairs", s.get("smt_encoded", "")), atoms=s.get("smt_atoms", ""),
                trace=s.get("smt_trace", ""))


def solver_tag(solver):
    """z3 (built-in), cvc5, or e.g. 'z3 -in smt.arith.solver=2' -> z3-in-smt.arith.solver=2."""
    return "-".join(w.lstrip("-") for w in solver.split())


def solver_flag(solver):
    return [] if solver == "z3" else ["--solver", solver]


def bench_world(d, kind, n, seed, configs, skipped, a, rows):
    os.makedirs(d, exist_ok=True)
    r = run([sys.executable, os.path.join(HERE, "make_worlds_boxes.py"), d, "--kind", kind, "--n", str(n),
             "--seed", str(seed), "--inflate", str(a.inflate)]
            + (["--map-resolution", str(a.map_resolution)] if a.map_resolution > 0 else []))
    if r.returncode:
        sys.exit(r.stderr)
    query = json.load(open(os.path.join(d, "query.json")))
    obstacles = os.path.join(d, "obstacles.csv")
    bounds, rects = read_rects(obstacles)
    steps = choose_steps(query, a.max_step, a.slack)
    start = ",".join(str(v) for v in query["start"])
    goal = ",".join(str(v) for v in query["goal"])
    for encoding, flags, label in configs:
        if encoding.startswith("plan:") or encoding.startswith("plan-lazy:"):
            for solver in [s for s in a.solvers if (kind, label, s) not in skipped]:
                tag = solver_tag(solver)
                f = solve_plan(d, label, tag, encoding.split(":", 1)[1], encoding.startswith("plan-lazy:"),
                               solver, query, a)
                rows.append(dict(kind=kind, n=n, seed=seed, steps=steps, encoding=label, solver=tag, variables="",
                                 encode_s="", **f))
                print(f"{kind} N={n} seed={seed} {label:20} {tag:5} {f['answer']:8} {f['seconds']:7.3f}s "
                      f"M={f['steps_found']} ({f['trace']}) query {f['query_s']}s rounds {f['rounds']} "
                      f"cover {f['obstacles']} {f['check']}", file=sys.stderr, flush=True)
            continue
        if encoding.startswith("lazy:"):
            for solver in [s for s in a.solvers if (kind, label, s) not in skipped]:
                tag = solver_tag(solver)
                answer, seconds, rounds, pairs, plan = solve_lazy(
                    d, label, tag, encoding[5:], flags, solver, query, bounds, rects, steps, a)
                verdict = "-"
                if answer == "sat":
                    why = check_plan(read_plan(plan), bounds, rects, a.inflate, query["start"], query["goal"])
                    verdict = "valid" if why is None else "INVALID: " + why
                rows.append(dict(kind=kind, n=n, seed=seed, steps=steps, encoding=label, solver=tag, pairs=pairs,
                                 variables="", atoms="", encode_s="", answer=answer, seconds=round(seconds, 3),
                                 check=verdict, rounds=rounds))
                print(f"{kind} N={n} seed={seed} M={steps} {label:14} {tag:5} {answer:8} {seconds:7.3f}s "
                      f"({rounds} rounds, last {pairs} pairs) {verdict}", file=sys.stderr, flush=True)
            continue
        formula = os.path.join(d, f"{label}.smt2")
        es_path = os.path.join(d, f"{label}.encode.json")
        todo = [s for s in a.solvers if (kind, label, s) not in skipped]
        if not todo:
            continue
        t0 = time.monotonic()
        r = run(["an-encode", "-q", obstacles, "--start", start, "--goal", goal, "--steps", str(steps),
                 "--max-step", str(a.max_step), "--inflate", str(a.inflate), "--encoding", encoding,
                 "--stats", es_path, "-o", formula] + flags)
        encode_s = time.monotonic() - t0
        if r.returncode:
            sys.exit(f"an-encode failed on {d}: {r.stderr}")
        es = json.load(open(es_path))
        for solver in todo:
            tag = solver_tag(solver)
            resp = os.path.join(d, f"{label}-{tag}.response.txt")
            st = os.path.join(d, f"{label}-{tag}.solve.json")
            if os.path.exists(st):
                os.remove(st)
            r = run(["an-solve", "-q", formula, "-o", resp, "--timeout", str(a.timeout), "--stats", st]
                    + solver_flag(solver))
            seconds = json.load(open(st))["seconds"] if os.path.exists(st) else float("nan")
            answer = ANSWER.get(r.returncode, str(r.returncode))
            verdict = "-"
            if r.returncode == 0:
                plan = os.path.join(d, f"{label}-{tag}.plan.csv")
                x = run(["an-extract", "-q", formula, resp, "-o", plan])
                if x.returncode:
                    verdict = "extract failed: " + x.stderr.strip()
                else:
                    why = check_plan(read_plan(plan), bounds, rects, a.inflate, query["start"], query["goal"])
                    verdict = "valid" if why is None else "INVALID: " + why
            row = dict(kind=kind, n=n, seed=seed, steps=steps, encoding=label, solver=tag,
                       pairs=es["pairs_constrained"], variables=es["variables"], atoms=es["atoms"],
                       encode_s=round(encode_s, 3), answer=answer, seconds=round(seconds, 3), check=verdict,
                       rounds="")
            rows.append(row)
            print(f"{kind} N={n} seed={seed} M={steps} {label:14} {tag:5} {answer:8} {seconds:7.3f}s "
                  f"(encode {encode_s:.2f}s, {es['pairs_constrained']} pairs) {verdict}", file=sys.stderr, flush=True)


def fmt_median(times, timeout):
    if not times:
        return "-"
    m = statistics.median(times)
    return f"> {timeout:g}" if math.isinf(m) else f"{m:.2f}"


def write_plan_table(rows, a, f):
    groups = {}
    for r in rows:
        groups.setdefault((r["kind"], r["encoding"], r["solver"], r["n"]), []).append(r)
    f.write("\n## The SMT planner on the rasterized worlds: `an-plan --algo smt --steps auto`\n\n")
    f.write(f"Maps with {a.map_resolution:g} m cells (make_worlds_boxes.py --map-resolution); the planner's own "
            f"an-analyze cover (`cover` = its rectangle count), minimal-M search, --timeout {a.timeout:g} s per query, "
            f"whole run killed after {a.run_timeout:g} s. `run s`: the whole an-plan run (median over seeds, a run "
            "without a plan counting as above the limit); `cpu s`: its CPU time (user + system, the same median; "
            "robust to a loaded machine, where wall time is not); `query s`: the median solver query of the solved runs "
            "(median over seeds); `M`: the M found; `rounds at M`: lazy rounds at that M; checked: plans that an-check accepted.\n\n")
    f.write("| world | N | cover | planner | solver | solved | run s | cpu s | query s | queries | M | rounds at M | checked |\n")
    f.write("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n")
    med = lambda v: f"{statistics.median(v):g}" if v else "-"
    for (kind, enc, solver, n), rs in sorted(groups.items(), key=lambda kv: (kv[0][0], kv[0][3], kv[0][1], kv[0][2])):
        times = [r["seconds"] if r["answer"] == "sat" else math.inf for r in rs]
        sat = [r for r in rs if r["answer"] == "sat"]
        ok = sum(1 for r in sat if r["check"] == "valid")
        num = lambda key: [float(r[key]) for r in sat if r[key] != ""]
        cover = [float(r["obstacles"]) for r in rs if r["obstacles"] != ""]
        q = num("query_s")
        cpus = [float(r.get("cpu", math.inf)) if r["answer"] == "sat" else math.inf for r in rs]
        f.write(f"| {kind} | {n} | {med(cover)} | {enc} | {solver} | {len(sat)}/{len(rs)} | "
                f"{fmt_median(times, a.run_timeout)} | {fmt_median(cpus, a.run_timeout)} | "
                f"{(f'{statistics.median(q):.3f}' if q else '-')} | "
                f"{med(num('queries'))} | {med(num('steps_found'))} | {med(num('rounds'))} | {ok}/{len(sat)} |\n")


def write_table(rows, a, path):
    plan_rows = [r for r in rows if r["encoding"].startswith("plan")]
    rows = [r for r in rows if not r["encoding"].startswith("plan")]
    groups = {}
    for r in rows:
        groups.setdefault((r["kind"], r["encoding"], r["solver"], r["n"]), []).append(r)
    with open(path, "w") as f:
        f.write("# SMT scale: solve rate and median time per encoding (bench/smt_scale.py)\n\n")
        f.write(f"Worlds from bench/make_worlds_boxes.py, seeds 1..{a.seeds}; R = {a.inflate} m, V = {a.max_step} m, "
                f"M = {a.slack:g} x the grid path's moves + 2 (see smt_scale.py); time limit {a.timeout:g} s per solve. "
                "Median over seeds of an-solve's wall time (lazy: the whole loop, encoding included), a run without an answer counting as above the limit. "
                "Checked: sat plans that the exact segment-box test accepted.\n\n")
        if rows:
            f.write("| world | N | median M | encoding | solver | median pairs | solved | median s | checked |\n")
            f.write("|---|---|---|---|---|---|---|---|---|\n")
        for (kind, enc, solver, n), rs in sorted(groups.items(), key=lambda kv: (kv[0][0], kv[0][3], kv[0][1], kv[0][2])):
            times = [r["seconds"] if r["answer"] == "sat" else math.inf for r in rs]
            sat = [r for r in rs if r["answer"] == "sat"]
            ok = sum(1 for r in sat if r["check"] == "valid")
            unsat = sum(1 for r in rs if r["answer"] == "unsat")
            solved = f"{len(sat)}/{len(rs)}" + (f" ({unsat} unsat)" if unsat else "")
            f.write(f"| {kind} | {n} | {statistics.median(r['steps'] for r in rs):g} | {enc} | {solver} | "
                    f"{statistics.median(r['pairs'] for r in rs):g} | {solved} | {fmt_median(times, a.timeout)} | "
                    f"{ok}/{len(sat)} |\n")
        for kind, enc, solver, n in a.skipped_at:
            if not enc.startswith("plan"):
                f.write(f"| {kind} | > {n} | | {enc} | {solver} | | skipped | | |\n")
        if plan_rows:
            write_plan_table(plan_rows, a, f)
            for kind, enc, solver, n in a.skipped_at:
                if enc.startswith("plan"):
                    f.write(f"| {kind} | > {n} | | {enc} | {solver} | skipped | | | | | | |\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("--sizes", default="50,100,200,500,1000")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--kinds", default="boxes,rooms")
    ap.add_argument("--encodings", default="nra-paper,lra-faces,lra-goal,lra-sym,lra-bool",
                    help="comma-separated; ENC+FLAG adds an an-encode flag, e.g. nra-paper+prune")
    ap.add_argument("--solvers", default="z3,cvc5", help="z3 = built-in; anything else a solver command")
    ap.add_argument("--timeout", type=float, default=30)
    ap.add_argument("--max-step", type=float, default=2.0)
    ap.add_argument("--inflate", type=float, default=0.2)
    ap.add_argument("--slack", type=float, default=1.5, help="M = slack * grid-path moves + 2")
    ap.add_argument("--table", help="also copy the markdown table here")
    ap.add_argument("--map-resolution", type=float, default=None,
                    help="rasterize the worlds (default 0.05 when a plan: config is given, else none)")
    ap.add_argument("--run-timeout", type=float, default=120, help="plan: the whole an-plan run's limit, s")
    ap.add_argument("--max-steps", type=int, default=256, help="plan: the largest M --steps auto tries")
    a = ap.parse_args()
    a.solvers = a.solvers.split(",")
    configs = []
    for e in a.encodings.split(","):
        enc, *extra = e.split("+")
        configs.append((enc, ["--" + x for x in extra], e))
    if a.map_resolution is None:
        a.map_resolution = 0.05 if any(e.startswith("plan") for e, _, _ in configs) else 0.0
    rows, skipped, a.skipped_at = [], set(), []
    sizes = [int(v) for v in a.sizes.split(",")]
    for n in sizes:
        for kind in a.kinds.split(","):
            first = len(rows)
            for seed in range(1, a.seeds + 1):
                bench_world(os.path.join(a.out, f"{kind}-{n}-{seed}"), kind, n, seed, configs, skipped, a, rows)
            for enc, _, label in configs:
                for s in a.solvers:
                    tag = solver_tag(s)
                    mine = [r for r in rows[first:] if r["encoding"] == label and r["solver"] == tag]
                    if (mine and not any(r["answer"] == "sat" for r in mine) and (kind, label, s) not in skipped
                            and n != sizes[-1]):
                        skipped.add((kind, label, s))
                        a.skipped_at.append((kind, label, tag, n))
    with open(os.path.join(a.out, "scale.csv"), "w", newline="") as f:
        keys = list(dict.fromkeys(k for r in rows for k in r))
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    md = os.path.join(a.out, "smt-scale.md")
    write_table(rows, a, md)
    if a.table:
        os.makedirs(os.path.dirname(a.table) or ".", exist_ok=True)
        shutil.copy(md, a.table)
    print(f"wrote {md}", file=sys.stderr)
    bad = [r for r in rows if r["answer"] == "sat" and r["check"] != "valid"]
    if bad:
        print(f"{len(bad)} sat plans failed the check", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
