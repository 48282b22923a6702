#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The an-bench sweep of bench/results/sweep.md (docs/bench.md): den011d's MovingAI scenario with
# astar, jps and theta, and environment-1 (the pairs and 10 seeded random queries, radius 0.2 m)
# with astar, jps, theta, visgraph and smt. Runs the job lines with GNU parallel twice, --jobs 1
# and --jobs 2, checks that both give the same rows apart from the times and memory, and writes
# OUT/summary.md. The an-* tools must be on PATH; run from the repository root.
#
#   bash bench/sweep.sh [OUT] [SCEN]     (defaults out/sweep, tests/data/movingai/den011d.map.scen)
set -euo pipefail
out=${1:-out/sweep}
scen=${2:-tests/data/movingai/den011d.map.scen}
mkdir -p "$out"
an-bench jobs --scen "$scen" --algo astar,jps,theta -o "$out/den.txt"
an-bench jobs --pairs bench/pairs-environment-1.txt --algo astar,jps,theta,visgraph,smt \
  --param smt:timeout=60 -o "$out/env1-pairs.txt"
an-bench jobs --map maps/environment-1.yaml --random 10 --seed 1 --inflate 0.2 --max-step 2 \
  --algo astar,jps,theta,visgraph,smt --param smt:timeout=60 -o "$out/env1-random.txt"
cat "$out/den.txt" "$out/env1-pairs.txt" "$out/env1-random.txt" >"$out/jobs.txt"
for n in 1 2; do
  start=$(date +%s.%N)
  parallel --jobs $n --joblog "$out/joblog-$n.txt" <"$out/jobs.txt" >"$out/rows-$n.csv" \
    2>"$out/stderr-$n.txt"
  echo "$n $(echo "$(date +%s.%N) - $start" | bc)" >>"$out/wall.txt"
  an-bench merge "$out/rows-$n.csv" -o "$out/merged-$n.csv"
done
# Same rows, whatever the number of jobs: every column but seconds, setup_seconds, peak_rss_kb.
for n in 1 2; do cut -d, -f1-12,15 "$out/merged-$n.csv" | sort >"$out/sorted-$n.csv"; done
if cmp -s "$out/sorted-1.csv" "$out/sorted-2.csv"; then same=yes; else same=no; fi
{
  echo "jobs: $(wc -l <"$out/jobs.txt"); rows: --jobs 1 $(($(wc -l <"$out/merged-1.csv") - 1)), --jobs 2 $(($(wc -l <"$out/merged-2.csv") - 1)); same rows but times: $same"
  echo "wall seconds (jobs, seconds): $(tr '\n' ' ' <"$out/wall.txt")"
  echo
  echo "den011d, length / the scenario's published optimum (--jobs 2 rows):"
  echo
  an-bench summary "$out/merged-2.csv" | grep -v environment-1
  echo
  echo "environment-1, length / visgraph's (--jobs 2 rows):"
  echo
  an-bench summary --reference visgraph "$out/merged-2.csv" | grep -v den011d
  echo
  echo "the same from the --jobs 1 rows:"
  echo
  an-bench summary "$out/merged-1.csv" | grep -v environment-1
  echo
  an-bench summary --reference visgraph "$out/merged-1.csv" | grep -v den011d
} >"$out/summary.md"
cat "$out/summary.md"
[ "$same" = yes ]
