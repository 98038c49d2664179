#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A full disk while writing: exit 3 with the OS's reason, no .partial left behind, no abort. Two ways without root:
# the file of the output is /dev/full (every write fails with ENOSPC), or the process may not write files larger
# than a few kB (RLIMIT_FSIZE with SIGXFSZ ignored: writes fail with EFBIG).
. "$(dirname "$0")/errors_lib.sh"
full() {  # full NAME DIR CMD...: DIR/.NAME.partial is /dev/full
  local name=$1 dir=$2
  shift 2
  mkdir -p "$dir"
  ln -sf /dev/full "$dir/.$name.partial"
  check 3 "$name,No space left on device" "$@"
  [ ! -e "$dir/$name" ] || fail "$dir/$name exists after a failed write"
  [ -z "$(ls -A "$dir")" ] || fail "$dir holds $(ls -A "$dir") after a failed write (none of the set may appear)"
}
full trajectory.csv s1 "$GOUGE" slider "$FIG4" --out s1
full summary.json s2 "$GOUGE" slider "$FIG4" --out s2
full velocity_step.csv v1 "$GOUGE" slider velocity-step --out v1
full work_precision.csv b1 "$GOUGE" bench slider --case const-C1 --repeat 1 --no-plot --out b1
full params.json f1 "$GOUGE" fit fitdir --tau mu --out f1/params.json
small() {  # small KB CMD...: files may not grow beyond KB kB
  local kb=$1
  shift
  check 3 "File too large" bash -c 'trap "" XFSZ; ulimit -f '"$kb"'; exec "$@"' _ "$@"
}
small 4 "$GOUGE" slider "$FIG4" --out s3
small 4 "$GOUGE" slider velocity-step --out v3
small 4 "$GOUGE" dem run "$TINY" --set run.steps=3000 --set run.sample_every=10 --threads 1 --out d3
small 1 "$GOUGE" fit fitdir --tau mu --out f3/params.json
finish
