#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs an-bench job lines as a Slurm array (docs/bench.md): task ID runs line ID of JOBS (with
# LINES_PER_TASK=L, lines (ID-1)*L+1 .. ID*L, for sweeps longer than the cluster's MaxArraySize)
# and leaves its rows in OUT/<ID>.csv, so that `cat OUT/*.csv` is the merged result.
#
#   sbatch --array=1-$(wc -l < jobs.txt) bench/slurm-array.sh jobs.txt [OUT]
#   sbatch --array=1-$(( ($(wc -l < jobs.txt) + 9) / 10 )) --export=ALL,LINES_PER_TASK=10 \
#     bench/slurm-array.sh jobs.txt [OUT]
#
# Run sbatch from the folder the job lines' paths are relative to (the array task starts there),
# with an-bench on PATH or the lines written by `an-bench jobs --exe /path/to/an-bench`.
#SBATCH --job-name=an-bench
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
jobs=${1:?usage: sbatch --array=1-N bench/slurm-array.sh JOBS [OUT]}
out=${2:-bench-rows}
id=${SLURM_ARRAY_TASK_ID:?slurm-array.sh: error: not a Slurm array task (no SLURM_ARRAY_TASK_ID)}
per=${LINES_PER_TASK:-1}
first=$(( (id - 1) * per + 1 ))
last=$(( id * per ))
lines=$(sed -n "${first},${last}p" "$jobs")
[ -n "$lines" ] || { echo "slurm-array.sh: error: $jobs has no line $first" >&2; exit 2; }
mkdir -p "$out"
rows="$out/$(printf %06d "$id").csv"
# The rows appear whole or not at all: a task that is killed leaves no partial file. A job line
# that fails (bad input: exit 2, no row) does not stop the task's other lines.
: >"$rows.tmp"
status=0
while IFS= read -r line; do
  bash -c "$line" >>"$rows.tmp" || status=$?
done <<<"$lines"
mv "$rows.tmp" "$rows"
exit $status
