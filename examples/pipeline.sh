#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The SMT planning pipeline on one map, every stage a file:
#   map -> an-analyze -> obstacles.csv -> an-encode -> plan.smt2 -> an-solve -> response.txt
#       -> an-extract -> plan.csv -> an-check (against the map itself) -> an-render -> plan.png
# usage: examples/pipeline.sh [OUT_DIR] [MAP START GOAL STEPS MAX_STEP INFLATE]
set -euo pipefail
source "$(dirname "$0")/query.sh"
an-solve "$out/plan.smt2" -o "$out/response.txt"
an-extract "$out/plan.smt2" "$out/response.txt" -o "$out/plan.csv"
an-check "$map" "$out/plan.csv" --inflate "$inflate" --start "$start" --goal "$goal"
an-render "$map" --obstacles "$out/obstacles.csv" --inflate "$inflate" \
  --plan "$out/plan.csv:blue:SMT" -o "$out/plan.png"
echo "pipeline: an-check accepted the plan $out/plan.csv; picture: $out/plan.png"
