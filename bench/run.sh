#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# make bench: the SMT pipeline's Table 1 on the example worlds (never part of make test).
set -euo pipefail
out=${1:-out/bench}
here=$(dirname "$0")
mkdir -p "$out/environment-1"
python3 "$here/smt_table.py" "$here/pairs-environment-1.txt" "$out/environment-1" --reps 3 --timeout 60
cat "$out/environment-1/table.md"
