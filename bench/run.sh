#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# make bench: the paper's Table 1 on the example worlds (never part of make test):
# the SMT encodings on three solvers, then SMT beside the classical planners.
set -euo pipefail
out=${1:-out/bench}
here=$(dirname "$0")
# The Radish logs and MovingAI maps are not bundled: AUTONAV_DATA names their folder (carmen/,
# movingai/); by default the project's data folder beside the checkout.
export AUTONAV_DATA=${AUTONAV_DATA:-$(cd "$here/../.." && pwd)/shared/data}
mkdir -p "$out/environment-1" "$out/compare" "$out/slam"
python3 "$here/slam.py" "$out/slam"
cat "$out/slam/slam.md"
# Where an-slam and the Radish references disagree, which one the scans side with (docs/slam.md).
python3 "$here/slam_arbiter.py" "$out/slam-arbiter"
python3 "$here/smt_table.py" "$here/pairs-environment-1.txt" "$out/environment-1" --reps 3 --timeout 60 --auto
cat "$out/environment-1/auto.md"
# Quality (issue 7): --objective length's length over visgraph's, beside theta, astar and jps
# (the pairs and 20 seeded random queries per map; bench/results/smt-quality.md).
python3 "$here/smt_quality.py" "$here/pairs-environment-1.txt" "$here/pairs-environment-2.txt" --out "$out/smt-quality" --random 20 --seed 1
cat "$out/smt-quality/quality.md"
# Scale (issue 7): small settings here; the full table in bench/results/smt-scale.md is
#   bench/smt_scale.py OUT --table bench/results/smt-scale.md (sizes 50..1000, 3 seeds).
python3 "$here/smt_scale.py" "$out/smt-scale" --sizes 50,100 --seeds 2 --timeout 30
cat "$out/smt-scale/smt-scale.md"
for world in environment-1 environment-2; do
  python3 "$here/compare.py" "$here/pairs-$world.txt" "$out/compare/$world" --reps 3
  cat "$out/compare/$world/compare.md"
done
python3 "$here/localize.py" "$out/localize" -- --beams 180 --sigma-hit 0.05 --alpha 0.01,0.002,0.005,0.002
# Global localization in repeated, symmetric offices and kidnappings there (issue 25; ~7 min):
# bench/results/global-offices.md.
python3 "$here/global_offices.py" "$out/global-offices" --seeds 101-110
