#!/usr/bin/env bash
# SLAM on a real building with an exact truth: the first 200 scans of the Intel Research Lab log
# (Radish, corrected) replayed by `an-sim corrupt --world` in the map their reference poses draw
# (every scan re-simulated from its reference pose, noisy odometry, seed 1), mapped by an-slam,
# must stay within MAX_ATE of that truth. 0.0066 m at commit 0eb32ca; local SLAM alone (no loop
# closure, no refinement) 0.059 m, raw odometry 3.0 m. Seeds 2-4 map at 0.034 / 0.009 / 0.007 m.
# Usage: slam_replay_accuracy.sh SOURCE_DIR BIN_DIR WORK_DIR MAX_ATE
set -euo pipefail
src=$1 bin=$2 work=$3 max_ate=$4
log=$src/tests/data/carmen/intel-200.log.gz
mkdir -p "$work"
"$bin/an-slam" "$log" --poses "$src/tests/data/carmen/intel-200-truth.csv" -o "$work/world.yaml" -q
"$bin/an-sim" corrupt "$log" --world "$work/world.yaml" --seed 1 --odom-origin zero \
  -o "$work/replay.clf" --truth "$work/replay-truth.csv" -q
"$bin/an-slam" "$work/replay.clf" -o "$work/map.yaml" --trajectory "$work/trajectory.csv" -q
eval_line=$("$bin/an-eval" traj "$work/trajectory.csv" "$work/replay-truth.csv")
ate=$(grep -o 'ate_rmse=[0-9.]*' <<<"$eval_line" | cut -d= -f2)
echo "ATE RMSE $ate m (at most $max_ate)"
awk -v a="$ate" -v m="$max_ate" 'BEGIN { exit !(a != "" && a <= m) }'
