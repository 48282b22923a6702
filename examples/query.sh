# SPDX-License-Identifier: MIT
# Sourced by the examples: the query from their arguments, with a README query as the default,
# analysed and encoded into $out/obstacles.csv and $out/plan.smt2.
# arguments: OUT_DIR MAP START GOAL STEPS MAX_STEP INFLATE (all optional)
out=${1:-out/$(basename "$0" .sh)}
map=${2:-maps/environment-1.yaml}
start=${3:-1,1}
goal=${4:-9,9}
steps=${5:-8}
max_step=${6:-2}
inflate=${7:-0.2}
mkdir -p "$out"

an-analyze "$map" -o "$out/obstacles.csv"
an-encode "$out/obstacles.csv" --start "$start" --goal "$goal" --steps "$steps" \
  --max-step "$max_step" --inflate "$inflate" -o "$out/plan.smt2"
