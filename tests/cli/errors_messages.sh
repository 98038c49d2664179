#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Messages that say what the user wrote: ranges of options as written, derived keys named from the key set,
# --threads beyond the processors lowered with a note (and the used count recorded), a key set twice or a
# value over several lines refused, and a scene asking for more output than output.max_bytes refused.
. "$(dirname "$0")/errors_lib.sh"
no_digits() {  # the last message must not print a range as 17976931...
  case "$err" in *17976931*|*0.000000*) fail "range printed as digits: $err" ;; esac
}
for cmd in "dem run $TINY" "dem step step.toml" "dem sweep sweep.toml" "dem export-lammps $TINY"; do
  # shellcheck disable=SC2086
  check 2 "--threads,0 is not allowed,>= 1" "$GOUGE" $cmd --threads 0 --out t0
  err=$("$GOUGE" $cmd --threads 0 --out t0 2>&1); no_digits
done
check 2 "--checkpoint-every,0 is not allowed,>= 1" "$GOUGE" dem run "$TINY" --checkpoint-every 0 --out c0
check 2 "--threads,x is not an integer" "$GOUGE" dem run "$TINY" --threads x --out c0
# --threads above the processors: a note, the run uses (and records) the processors' count.
procs=$(nproc)
err=$("$GOUGE" dem run "$TINY" --set run.steps=200 --threads 1000000 --out many 2>&1 >/dev/null) || fail "--threads 1000000: $err"
case "$err" in *"note: --threads 1000000"*"using $procs"*) ;; *) fail "no note on --threads 1000000: $err" ;; esac
grep -q "\"threads\": $procs," many/summary.json || fail "summary.json threads is not $procs: $(grep threads many/summary.json)"
# A key set twice (also a table and a key below it), a value over two lines.
check 2 "slider.C,give each key once" "$GOUGE" slider "$FIG4" --set slider.C=1 --set slider.C=2 --out d1
check 2 "loading.P,give each key once" "$GOUGE" dem run "$TINY" --set loading.P=0.1 --set loading.P=0.2 --out d2
check 2 "slider,give each key once" "$GOUGE" slider "$FIG4" --set 'slider={C = 1}' --set slider.C=2 --out d3
check 2 "several lines" "$GOUGE" slider "$FIG4" --set $'slider.C=1\nfoo=3' --out d4
check 2 "several lines" "$GOUGE" dem run "$TINY" --set $'loading.P=0.1\nfoo=3' --out d5
# A grain count derived from the box: named as derived from the key the user set.
check 2 "geometry.L = 1e+09,geometry.n_grains = 0 derives,at most 1e8 grains" "$GOUGE" dem run "$TINY" --set geometry.L=1e9 --out d6
err=$("$GOUGE" dem run "$TINY" --set geometry.L=1e9 --out d6 2>&1)
case "$err" in *"key 'geometry.n_grains'"*) fail "names geometry.n_grains as if set: $err" ;; esac
# Output size: refused with the estimate before anything is written; output.max_bytes raises the limit.
check 2 "output.max_bytes,GB,trajectory.csv" "$GOUGE" slider --set output.samples=100000000 --out big
[ ! -e big ] || fail "big was created"
check 2 "output.max_bytes,MB" "$GOUGE" slider "$FIG4" --set output.samples=20000 --set output.max_bytes=1e6 --out mid
check 0 "" "$GOUGE" slider "$FIG4" --set output.samples=20000 --set output.max_bytes=1e7 --out mid
size=$(stat -c %s mid/trajectory.csv)
[ "$size" -gt 500000 ] && [ "$size" -lt 2160000 ] || fail "trajectory.csv of 20000 rows is $size bytes, estimate 2.16 MB"
check 2 "output.max_bytes,GB,shear steps" "$GOUGE" dem run "$TINY" --set run.steps=1000000000 --set run.sample_every=1 --out bigdem
[ ! -e bigdem ] || fail "bigdem was created"
check 2 "output.max_bytes,> 0" "$GOUGE" dem run "$TINY" --set output.max_bytes=0 --out bigdem
# A blow-up in the preparation of the first layer: no checkpoint exists, and the message does not promise one.
check 3 "" "$GOUGE" dem step step.toml --set loading.P=1 --threads 1 --out blow
err=$("$GOUGE" dem step step.toml --set loading.P=1 --threads 1 --out blow2 2>&1)
case "$err" in *"kept in"*) fail "promises a checkpoint: $err" ;; esac
finish
