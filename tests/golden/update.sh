#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Regenerates every golden case's expected/ folder: `tests/golden/update.sh BIN_DIR [CASE...]`.
# Review the diff (git diff tests/golden) before committing.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
bin_dir=$1
shift
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=($(ls "$here/cases"))
for c in "${cases[@]}"; do bash "$here/run.sh" "$here/cases/$c" "$bin_dir" --update; done
