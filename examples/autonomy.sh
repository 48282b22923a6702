#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The whole loop on a world the tools have not seen, every stage a file:
#   an-sim explore (log) -> an-slam (map) -> an-localize --global (where am I, on that map)
#   -> an-analyze -> an-encode -> an-solve -> an-extract -> an-check (on the SLAM map)
#   -> an-sim follow (drive the plan in the TRUE world) -> reached the goal?
# Every file stays in the output folder, with one picture per stage and index.html showing them.
# Exit 0 when the robot reached the goal; 1 when it did not (or drove off its guarantee); 2 on
# bad usage; 3 when it stopped before driving, with the reason on stderr: not localized, an-slam
# and an-localize disagreeing, or a goal that is not known free space.
#
# The robot (radius 0.2 m) follows the plan in tracking mode: it stops at every way-point and
# turns on the spot until it faces the next one within 0.05 rad (an-sim follow --corner 0.05
# --turn-in-place 0.05), so it stays within a few centimetres of the plan's segments (the bound d,
# 0.05 m, is checked: the drive's largest deviation is measured and reported). The plan is made
# at R + d + 0.05 m of map error (--inflate, 0.3 m) and the driven true trajectory is checked
# with an-check's swept disc at R in the true world.
#
# usage: examples/autonomy.sh WORLD.yaml --start X,Y,THETA --goal X,Y
#          [--seed S] [--out DIR] [--inflate R] [--max-step V] [--coverage C] [--goal-tolerance D]
# The plan is made in the SLAM map's frame and driven in the true world, so "reached" allows the
# driver's own tolerance (0.1 m) plus the map's error (SLAM ATE 3-8 cm, up to 0.3 m at the far side of
# a large world): --goal-tolerance, 0.3 m by default.
set -euo pipefail

usage() {
  echo "usage: $0 WORLD.yaml --start X,Y,THETA --goal X,Y [--seed S] [--out DIR]" \
    "[--inflate R] [--max-step V] [--coverage C] [--goal-tolerance D]" >&2
  exit 2
}
[ $# -ge 1 ] || usage
world=$1
shift
start="" goal="" seed=1 out="" inflate=0.3 max_step=2 coverage=0.95 goal_tolerance=0.3
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || usage
  case $1 in
    --start) start=$2 ;;
    --goal) goal=$2 ;;
    --seed) seed=$2 ;;
    --out) out=$2 ;;
    --inflate) inflate=$2 ;;
    --max-step) max_step=$2 ;;
    --coverage) coverage=$2 ;;
    --goal-tolerance) goal_tolerance=$2 ;;
    *) usage ;;
  esac
  shift 2
done
[ -n "$start" ] && [ -n "$goal" ] || usage
[ -f "$world" ] || { echo "autonomy: error: $world: no such world map" >&2; exit 2; }
out=${out:-out/autonomy/$(basename "$world" .yaml)-s$seed}
mkdir -p "$out"
times="$out/times.txt"
: >"$times"

# Runs one stage, timing it: stage NAME COMMAND...
stage() {
  local name=$1
  shift
  local t0=$EPOCHREALTIME
  "$@"
  python3 -c "print('$name %.2f s' % ($EPOCHREALTIME - $t0))" | tee -a "$times"
}

# Row `which` (1 first, -1 last) of a CSV's data, comments and header skipped, as x,y[,theta].
row() { grep -v '^#' "$1" | tail -n +2 | { if [ "$2" = -1 ]; then tail -1; else head -1; fi; }; }
pose_xy() { cut -d, -f2,3; }
# The status column of an an-localize row (converged, ambiguous, lost).
status_of() { cut -d, -f9; }
pose_xyt() { cut -d, -f2,3,4; }

# 1. Explore the true world, recording lidar and (noisy) odometry.
stage explore an-sim explore "$world" --start "$start" --seed "$seed" --coverage "$coverage" \
  -o "$out/explore.clf" --truth "$out/explore-truth.csv" -q
an-render "$world" --trajectory "$out/explore-truth.csv:green:explored (truth)" \
  -o "$out/1-explore.png" -q

# 2. Map it from the log alone.
stage slam an-slam "$out/explore.clf" -o "$out/map.yaml" --trajectory "$out/slam.csv" \
  --stats "$out/slam.json" -q
an-render "$out/map.yaml" --trajectory "$out/explore-truth.csv:green:truth" \
  --trajectory "$out/slam.csv:red:an-slam" -o "$out/2-map.png" -q

# 3. Find the robot on that map from the last third of the log, without being told where. The
# pose is used only when the filter says it converged (one hypothesis, its scans fitting the map,
# no other place of the map explaining them as well: docs/localize.md) and agrees with SLAM's
# own last pose, which is in the same map frame. Otherwise the robot "keeps driving": the filter
# is run again from earlier in the log, with more of the route as evidence; if even the whole
# log leaves it ambiguous, the loop stops rather than plan from a pose it cannot trust.
scans=$(grep -c '^FLASER\|^ROBOTLASER1' "$out/explore.clf")
localize_from() {
  # A filter update every 0.1 m or 15 degrees instead of amcl's 0.2 m / 30: in a building of
  # look-alike rooms the global start needs the evidence.
  an-localize "$out/map.yaml" "$out/explore.clf" --global --skip "$1" \
    --update-min-d 0.1 --update-min-a 0.26 --seed "$seed" -o "$out/localize.csv" \
    --particles-out "$out/particles.csv" -q
}
localize_stage() {
  local skip
  for skip in $((scans * 2 / 3)) $((scans / 3)) 0; do
    localize_from "$skip"
    status=$(row "$out/localize.csv" -1 | status_of)
    echo "localize: from scan $skip of $scans: $status" >>"$out/localize.log"
    [ "$status" = converged ] && break
  done
  echo "$skip" >"$out/localize-skip.txt"
}
stage localize localize_stage
skip=$(cat "$out/localize-skip.txt")
an-render "$out/map.yaml" --trajectory "$out/localize.csv:red:an-localize --global" \
  --particles "$out/particles.csv" -o "$out/3-localize.png" -q
here=$(row "$out/localize.csv" -1 | pose_xy)
status=$(row "$out/localize.csv" -1 | status_of)
if [ "$status" != converged ]; then
  echo "autonomy: stopped: the robot is not localized ($status even from the start of the log;" \
    "last line of $out/localize.log); no plan is made from an unverified pose" >&2
  exit 3
fi
slam_here=$(row "$out/slam.csv" -1 | pose_xy)
disagree=$(python3 -c "import math; a=[float(v) for v in '$here'.split(',')]; \
b=[float(v) for v in '$slam_here'.split(',')]; print('%.3f' % math.hypot(a[0]-b[0], a[1]-b[1]))")
if python3 -c "import sys; sys.exit(0 if $disagree > 0.3 else 1)"; then
  echo "autonomy: stopped: an-localize ($here) and an-slam ($slam_here) disagree by $disagree m" \
    "on where the robot is; trusting neither" >&2
  exit 3
fi

# 4. Plan from there to the goal with the SMT pipeline, on the SLAM map.
stage analyze an-analyze "$out/map.yaml" -o "$out/obstacles.csv" -q
an-render "$out/map.yaml" --obstacles "$out/obstacles.csv" --inflate "$inflate" \
  -o "$out/4-obstacles.png" -q
# Few way-points: from the L-infinity lower bound, doubling until a plan exists (unsat answers
# go to solve.log).
lower_bound() {
  python3 -c "import math; a=[float(v) for v in '$1'.split(',')]; \
b=[float(v) for v in '$goal'.split(',')]; \
print(max(1, math.ceil(max(abs(a[0]-b[0]), abs(a[1]-b[1])) / $max_step + 1e-9)))"
}
steps=$(lower_bound "$here")
# Whether an-encode accepts START at inflation R (exit 0), and why not otherwise.
encodes() {
  an-encode "$out/obstacles.csv" --start "$1" --goal "$goal" --steps "$steps" \
    --max-step "$max_step" --inflate "$2" -o "$out/probe.smt2" -q 2>"$out/encode.err"
}
plan_stage() {
  # A robot that stopped near a wall may start inside the full inflation. Then it first squeezes
  # out along an A* path, up to the first vertex with the full clearance, and the SMT plan starts
  # there. The A* path hugs obstacles at exactly its inflation, so it takes the largest one the
  # start is free at, down to the robot's radius plus 2 cm: what is left over is margin for the
  # map's own error (a few cm), which 2 cm alone does not always cover. A robot that stopped
  # closer than that to a wall (it stands there, so the map shows it free at its own radius)
  # leaves at 1 cm, then at no margin.
  local smt_start=$here escape_inflate
  escape_inflate=$(python3 -c "print(min($inflate, 0.22))")
  : >"$out/escape.csv"
  if ! encodes "$here" "$inflate"; then
    grep -q 'start .* lies inside obstacle' "$out/encode.err" || { cat "$out/encode.err" >&2; return 1; }
    local e
    rm -f "$out/escape-astar.csv"
    for e in $(python3 -c "e = $escape_inflate; print(*[round($inflate - 0.02 * k, 3) for k in range(1, 50) if $inflate - 0.02 * k > e + 1e-9], e, *[v for v in (0.21, 0.2) if v < e])"); do
      if an-plan "$out/map.yaml" --start "$here" --goal "$goal" --inflate "$e" \
        --algo astar -o "$out/escape-astar.csv" -q 2>/dev/null; then
        escape_inflate=$e && break
      fi
    done
    [ -s "$out/escape-astar.csv" ] || { echo "autonomy: error: no escape path from $here" >&2; return 1; }
    echo "autonomy: the start $here lies within $inflate m of a wall; it first leaves along an A*" \
      "path at $escape_inflate m clearance, and the SMT plan starts where the full clearance begins" >&2
    smt_start=""
    echo "i,x,y" >"$out/escape.csv"
    while IFS=, read -r i x y; do
      echo "$i,$x,$y" >>"$out/escape.csv"
      if [ "$i" != 0 ] && encodes "$x,$y" "$inflate"; then smt_start="$x,$y" && break; fi
    done < <(tail -n +2 "$out/escape-astar.csv")
    if [ -z "$smt_start" ]; then
      # The whole A* route (to the goal) is narrower than the full clearance: drive it as it is.
      echo "autonomy: no point of the A* route from $here has $inflate m clearance; the robot" \
        "drives that route itself, at $escape_inflate m" >&2
      echo "i,x,y" >"$out/smt-plan.csv"
    else
      steps=$(lower_bound "$smt_start")
    fi
  fi
  [ -z "$smt_start" ] || while :; do
    an-encode "$out/obstacles.csv" --start "$smt_start" --goal "$goal" --steps "$steps" \
      --max-step "$max_step" --inflate "$inflate" -o "$out/plan-$steps.smt2" -q
    status=0
    an-solve "$out/plan-$steps.smt2" -o "$out/response-$steps.txt" -q 2>>"$out/solve.log" ||
      status=$?
    [ "$status" = 0 ] && break
    [ "$status" = 1 ] || { cat "$out/solve.log" >&2; return 1; }
    [ "$steps" -lt 256 ] || { echo "autonomy: error: no plan up to M=256" >&2; return 1; }
    steps=$((steps * 2))
  done
  if [ -n "$smt_start" ]; then
    an-extract "$out/plan-$steps.smt2" "$out/response-$steps.txt" -o "$out/smt-plan.csv" -q
    an-check "$out/map.yaml" "$out/smt-plan.csv" --inflate "$inflate" --start "$smt_start" \
      --goal "$goal" -q
  fi
  # The plan driven: the escape (if any) and then the SMT plan, checked whole at the escape's
  # clearance (the SMT part was checked at the full one).
  python3 - "$out/escape.csv" "$out/smt-plan.csv" "$out/plan.csv" <<'PY'
import sys
rows = []
for path in sys.argv[1:3]:
    lines = [l for l in open(path).read().splitlines() if l and not l.startswith("#")][1:]
    pts = [l.split(",")[1:3] for l in lines]
    if rows and pts and rows[-1] == pts[0]:
        pts = pts[1:]
    rows += pts
with open(sys.argv[3], "w") as f:
    f.write("i,x,y\n" + "".join(f"{i},{x},{y}\n" for i, (x, y) in enumerate(rows)))
PY
  an-check "$out/map.yaml" "$out/plan.csv" --inflate "$escape_inflate" --start "$here" \
    --goal "$goal" -q
}
# A goal the map does not show as free (unknown, or a wall): say so and stop.
printf 'i,x,y\n0,%s\n' "$goal" >"$out/goal.csv"
if ! an-check "$out/map.yaml" "$out/goal.csv" --inflate 0.2 -q 2>"$out/goal-check.txt"; then
  echo "autonomy: stopped: the goal $goal is not known free space on the SLAM map" \
    "($(cat "$out/goal-check.txt"))" >&2
  exit 3
fi
stage plan plan_stage
an-render "$out/map.yaml" --obstacles "$out/obstacles.csv" --inflate "$inflate" \
  --plan "$out/plan.csv:blue:SMT plan (M=$steps)" -o "$out/5-plan.png" -q

# 5. Drive the plan in the true world, from where the robot truly is. The plan is in the SLAM
# map's frame, which is off the world's by the map's error (a few cm, up to 0.3 m on a large
# world). A robot that follows a plan by localizing on its map sees the walls where the map has
# them, so wherever it is the plan sits where it was planned relative to the walls around. an-sim
# follow steers by the true pose, so each plan point is moved into the world by the map's local
# error there: the transform from the nearest SLAM pose (map frame) to the true pose of the same
# scan. The simulator knows the truth; the robot does not use it.
truly=$(row "$out/explore-truth.csv" -1 | pose_xyt)
python3 - "$out/slam.csv" "$out/explore-truth.csv" "$out/plan.csv" "$out/plan-world.csv" <<'PY'
import math, sys
def rows(path):
    lines = [l for l in open(path).read().splitlines() if l and not l.startswith("#")]
    return [[float(v) for v in l.split(",")[:4]] for l in lines[1:]]
slam, truth = rows(sys.argv[1]), rows(sys.argv[2])
def to_world(x, y):
    k = min(range(len(slam)), key=lambda k: (slam[k][1] - x) ** 2 + (slam[k][2] - y) ** 2)
    (_, sx, sy, st), (_, tx, ty, tt) = slam[k], truth[k]
    c, s = math.cos(tt - st), math.sin(tt - st)
    return tx + c * (x - sx) - s * (y - sy), ty + s * (x - sx) + c * (y - sy)
with open(sys.argv[4], "w") as f:
    f.write("i,x,y\n")
    for i, x, y, _ in [r + [0] for r in rows(sys.argv[3])]:
        wx, wy = to_world(x, y)
        f.write(f"{int(i)},{wx:.6f},{wy:.6f}\n")
PY
drive_status=0
radius=0.2 track_bound=0.05
stage drive an-sim follow "$world" "$out/plan-world.csv" --start "$truly" --seed "$seed" \
  --radius "$radius" --tolerance 0.05 --corner 0.05 --turn-in-place 0.05 --stats "$out/drive.json" \
  -o "$out/drive.clf" --truth "$out/drive-truth.csv" -q || drive_status=$?
deviation=$(python3 -c "import json; print('%.3f' % json.load(open('$out/drive.json'))['max_deviation'])" \
  2>/dev/null || echo nan)
echo "deviation $deviation" | tee -a "$times"
# The guarantee, checked on what happened: the true path swept by the robot's disc.
python3 - "$out/drive-truth.csv" "$out/driven.csv" <<'PY'
import sys
lines = [l for l in open(sys.argv[1]).read().splitlines() if l and not l.startswith("#")][1:]
with open(sys.argv[2], "w") as f:
    f.write("i,x,y\n" + "".join(f"{i},{l.split(',')[1]},{l.split(',')[2]}\n" for i, l in enumerate(lines)))
PY
swept=ok
an-check "$world" "$out/driven.csv" --inflate "$radius" -q 2>"$out/driven-check.txt" || swept=failed
an-render "$world" --plan "$out/plan-world.csv:blue:plan (in the world)" \
  --trajectory "$out/drive-truth.csv:green:driven (truth)" -o "$out/6-drive.png" -q

# The verdict: the true final position against the goal.
# The goal is a place in the world: the distance is to it, not to the moved plan's end.
final=$(row "$out/drive-truth.csv" -1 | pose_xy)
miss=$(python3 -c "import math; a=[float(v) for v in '$final'.split(',')]; \
b=[float(v) for v in '$goal'.split(',')]; print('%.3f' % math.hypot(a[0]-b[0], a[1]-b[1]))")
echo "goal_distance $miss" | tee -a "$times"

{
  echo "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>autonomy: $(basename "$world")" \
    "seed $seed</title></head><body>"
  echo "<h1>$(basename "$world"), start $start, goal $goal, seed $seed</h1>"
  echo "<p>Robot found at $here (map frame) from scan $skip of $scans; plan with M = $steps;" \
    "final true position $final, $miss m from the goal.</p><pre>$(cat "$times")</pre>"
  for p in 1-explore "explored (true trajectory)" 2-map "an-slam map, trajectory vs truth" \
    3-localize "an-localize --global, particles" 4-obstacles "an-analyze rectangles" \
    5-plan "SMT plan on the SLAM map" 6-drive "the plan driven in the true world"; do
    if [ "${p%%-*}" != "$p" ] && [ -f "$out/$p.png" ]; then img=$p; continue; fi
    echo "<h2>$p</h2><img src=\"$img.png\" style=\"max-width:100%\">"
  done
  echo "</body></html>"
} >"$out/index.html"

if [ "$swept" != ok ]; then
  echo "autonomy: the driven path left the robot's clearance: $(cat "$out/driven-check.txt")" >&2
  exit 1
fi
if python3 -c "import sys; sys.exit(0 if '$deviation' == 'nan' or $deviation > $track_bound else 1)"; then
  echo "autonomy: the drive deviated $deviation m from the plan, more than its bound $track_bound m" >&2
fi
if [ "$drive_status" != 0 ] || ! python3 -c "import sys; sys.exit(0 if $miss <= $goal_tolerance else 1)"; then
  echo "autonomy: the robot did not reach the goal ($miss m off); see $out/index.html" >&2
  exit 1
fi
echo "autonomy: reached the goal ($miss m off); pictures: $out/index.html"
