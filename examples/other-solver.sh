#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# One formula, three solvers: the built-in z3, a z3 process and a cvc5 process read the same
# SMT-LIB file; each answer is extracted and checked against the map.
# usage: examples/other-solver.sh [OUT_DIR] [MAP START GOAL STEPS MAX_STEP INFLATE]
set -euo pipefail
source "$(dirname "$0")/query.sh"

an-solve "$out/plan.smt2" -o "$out/response-builtin.txt"
z3 "$out/plan.smt2" >"$out/response-z3.txt"      # the plain solver binaries, no autonav wrapper
cvc5 "$out/plan.smt2" >"$out/response-cvc5.txt"

plans=()
for s in builtin z3 cvc5; do
  an-extract "$out/plan.smt2" "$out/response-$s.txt" -o "$out/plan-$s.csv"
  an-check "$map" "$out/plan-$s.csv" --inflate "$inflate" --start "$start" --goal "$goal"
done
an-render "$map" --obstacles "$out/obstacles.csv" --plan "$out/plan-builtin.csv:blue:built-in z3" \
  --plan "$out/plan-z3.csv:red:z3 process" --plan "$out/plan-cvc5.csv:green:cvc5" -o "$out/solvers.png"
echo "other-solver: all three plans accepted by an-check; picture: $out/solvers.png"
