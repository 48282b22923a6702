#!/usr/bin/env bash
# The SLAM accuracy floor on exact data: an environment-1 exploration with no noise at all, mapped
# by an-slam, must stay within MAX_ATE of the truth. Before the dense pass matched only the echoes
# on cells a submap had seen it was 0.021 m (maps 0.4 % small); since, 0.0048 m.
# With SIM_OPTIONS the log is simulated with them instead of --no-noise: with
# --max-range-prob 0.05 (5 % of echoes lost) it was 0.015 m while every lost echo cleared free
# space through its wall; with such short runs taken for dropouts (dropout_run=3, the default
# since the drift gate learns its rate), 0.0064 m.
# SIM_START is the exploration's start pose (1,1,0 by default).
# Usage: [SLAM_OPTIONS=...] [SIM_START=X,Y,THETA] slam_accuracy.sh BIN_DIR WORLD_YAML WORK_DIR
#        MAX_ATE [SIM_OPTIONS...]
set -euo pipefail
bin=$1 world=$2 work=$3 max_ate=$4
shift 4
sim_options=("$@")
[ ${#sim_options[@]} -gt 0 ] || sim_options=(--no-noise)
mkdir -p "$work"
"$bin/an-sim" explore "$world" --start "${SIM_START:-1,1,0}" "${sim_options[@]}" -o "$work/explore.clf" \
  --truth "$work/explore-truth.csv" -q
# shellcheck disable=SC2086  # SLAM_OPTIONS is a list of words
"$bin/an-slam" "$work/explore.clf" -o "$work/map.yaml" --trajectory "$work/trajectory.csv" -q \
  ${SLAM_OPTIONS:-}
eval_line=$("$bin/an-eval" traj "$work/trajectory.csv" "$work/explore-truth.csv")
ate=$(grep -o 'ate_rmse=[0-9.]*' <<<"$eval_line" | cut -d= -f2)
echo "ATE RMSE $ate m (at most $max_ate)"
awk -v a="$ate" -v m="$max_ate" 'BEGIN { exit !(a != "" && a <= m) }'
