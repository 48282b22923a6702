#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs every fuzz target for a set time, one after another, and prints a table (make fuzz):
#
#   fuzz/run.sh FUZZER_DIR SECONDS OUT_DIR [TARGET...]
#
# FUZZER_DIR holds the <target>_fuzz executables of an AUTONAV_FUZZ build. Each target fuzzes
# OUT_DIR/corpus/<target>/ (seeded by fuzz/seeds.py, kept between runs) with its dictionary
# fuzz/<target>.dict and its regressions fuzz/regressions/<target>/ as extra inputs, under
# libFuzzer's limits; a finding (crash-*, leak-*, timeout-*, oom-*) is written to
# OUT_DIR/artifacts/<target>/ and the log to OUT_DIR/logs/<target>.log. The table also goes
# to OUT_DIR/summary.md. Exit status 1 when any target had a finding.
set -u
here=$(cd "$(dirname "$0")" && pwd)
bin=$1
seconds=$2
out=$3
shift 3
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=($(sed -n '/^set(AUTONAV_FUZZ_TARGETS/,/)/p' "$here/CMakeLists.txt" |
    sed 's/set(AUTONAV_FUZZ_TARGETS//; s/)//'))
fi
mkdir -p "$out/logs"
python3 "$here/seeds.py" "$out/corpus"

# stat NAME LOG: a value of libFuzzer's -print_final_stats.
stat() { sed -n "s/^stat::$1: *//p" "$2" | tail -n1; }

summary="$out/summary.md"
{
  echo "| target | executions | exec/s | corpus | peak RSS MB | findings |"
  echo "| --- | ---: | ---: | ---: | ---: | --- |"
} >"$summary"
status=0
for t in "${targets[@]}"; do
  corpus="$out/corpus/$t"
  artifacts="$out/artifacts/$t"
  log="$out/logs/$t.log"
  mkdir -p "$corpus" "$artifacts"
  args=(-max_total_time="$seconds" -rss_limit_mb=2560 -malloc_limit_mb=2048 -timeout=10
    -print_final_stats=1 -artifact_prefix="$artifacts/")
  [ -f "$here/$t.dict" ] && args+=(-dict="$here/$t.dict")
  extra=()
  [ -d "$here/regressions/$t" ] && extra+=("$here/regressions/$t")
  marker=$(mktemp)
  echo "fuzz/run.sh: $t for $seconds s" >&2
  "$bin/${t}_fuzz" "${args[@]}" "$corpus" "${extra[@]}" >"$log" 2>&1
  rc=$?
  found=$(find "$artifacts" -newer "$marker" -type f \
    \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | sort)
  rm -f "$marker"
  findings=$(echo "$found" | grep -c . || true)
  if [ "$rc" -ne 0 ] && [ "$findings" -eq 0 ]; then findings="exit $rc (see $log)"; fi
  [ "$findings" != 0 ] && status=1
  runs=$(stat number_of_executed_units "$log")
  rate=$(stat average_exec_per_sec "$log")
  rss=$(stat peak_rss_mb "$log")
  size=$(find "$corpus" -type f | wc -l)
  echo "| $t | ${runs:-?} | ${rate:-?} | $size | ${rss:-?} | $findings |" >>"$summary"
  for f in $found; do echo "  finding: $f" >&2; done
done
cat "$summary"
exit $status
