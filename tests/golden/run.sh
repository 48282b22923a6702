#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs one golden case and diffs it byte for byte against its expected/ folder.
#
#   run.sh CASE_DIR BIN_DIR [--update]
#
# A case is a folder with `cmd`, a bash script run in an empty scratch folder with the an-*
# binaries on PATH and CASE (the case folder), DATA (tests/data), MAPS (maps/) and INPUTS set;
# INPUTS=inputs is a copy of tests/golden/inputs inside the scratch folder, not compared. Its
# expected/ folder holds `exit` (the exit status), `stderr`, `stdout` when it printed any, and
# every file the command left in the scratch folder. A file that is not expected — such as a
# partial output after an error — fails the case. --update rewrites expected/ from this run.
set -u
case_dir=$(cd "$1" && pwd)
bin_dir=$(cd "$2" && pwd)
update=${3:-}
root=$(cd "$(dirname "$0")/../.." && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# Shared inputs are copied in, so messages name them by the same relative path on every machine.
cp -r "$root/tests/golden/inputs" "$scratch/inputs"
export CASE="$case_dir" DATA="$root/tests/data" MAPS="$root/maps" INPUTS=inputs PATH="$bin_dir:$PATH"
(cd "$scratch" && bash "$case_dir/cmd" >"$scratch/.stdout" 2>"$scratch/.stderr")
echo $? >"$scratch/.exit"

if [ "$update" = "--update" ]; then
  rm -rf "$case_dir/expected"
  mkdir -p "$case_dir/expected"
  cp "$scratch/.exit" "$case_dir/expected/exit"
  cp "$scratch/.stderr" "$case_dir/expected/stderr"
  [ -s "$scratch/.stdout" ] && cp "$scratch/.stdout" "$case_dir/expected/stdout"
  (cd "$scratch" && find . -path ./inputs -prune -o -type f ! -name '.*' -exec cp --parents {} "$case_dir/expected/" \;)
  echo "updated $(basename "$case_dir")"
  exit 0
fi

status=0
fail() { echo "FAIL $(basename "$case_dir"): $*"; status=1; }
expected="$case_dir/expected"
[ -d "$expected" ] || { echo "FAIL: no expected/ in $case_dir (run make golden-update)"; exit 1; }
cmp -s "$expected/exit" "$scratch/.exit" ||
  fail "exit status $(cat "$scratch/.exit"), expected $(cat "$expected/exit")"
if [ -f "$expected/stderr" ]; then
  diff -u "$expected/stderr" "$scratch/.stderr" >"$scratch/.diff" || { fail "stderr differs"; cat "$scratch/.diff"; }
fi
if [ -f "$expected/stdout" ]; then
  diff -u "$expected/stdout" "$scratch/.stdout" >"$scratch/.diff" || { fail "stdout differs"; head -40 "$scratch/.diff"; }
elif [ -s "$scratch/.stdout" ]; then
  fail "unexpected output on stdout"
fi
# The produced files must be exactly the expected ones.
produced=$(cd "$scratch" && find . -path ./inputs -prune -o -type f ! -name '.*' -print | sort)
wanted=$(cd "$expected" && find . -type f ! -name exit ! -name stderr ! -name stdout | sort)
if [ "$produced" != "$wanted" ]; then
  fail "files differ: produced [$(echo $produced)] expected [$(echo $wanted)]"
fi
for f in $wanted; do
  [ -f "$scratch/$f" ] || continue
  if ! cmp -s "$expected/$f" "$scratch/$f"; then
    fail "$f differs"
    diff -u "$expected/$f" "$scratch/$f" 2>/dev/null | head -40
  fi
done
[ $status -eq 0 ] && echo "ok $(basename "$case_dir")"
exit $status
