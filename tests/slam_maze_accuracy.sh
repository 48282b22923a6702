#!/usr/bin/env bash
# SLAM in a maze of 2 m corridors (MovingAI maze512-4-0, its top-left 40 x 40 cells at 0.5 m),
# a world no setting was chosen on: where the walls pin nothing along a corridor, local SLAM must
# follow the odometry, not a submap's small biases. With the local search's old, weaker pull
# towards the odometry (csm_translation_cost=10) the seed-1 exploration mapped at 0.151 m; at 25,
# 0.011 m.
# Usage: slam_maze_accuracy.sh SOURCE_DIR BIN_DIR WORK_DIR MAX_ATE
set -euo pipefail
src=$1 bin=$2 work=$3 max_ate=$4
mkdir -p "$work"
python3 "$src/maps/from_movingai.py" "$src/tests/data/movingai/maze512-4-0-40x40.map" \
  --resolution 0.5 --crop 40,40 --subcells 5 -o "$work/maze.yaml" >/dev/null
SIM_START=1.25,18.75,0 bash "$src/tests/slam_accuracy.sh" "$bin" "$work/maze.yaml" "$work" \
  "$max_ate" --seed 1
