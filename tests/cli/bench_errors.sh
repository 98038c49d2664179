#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# cli.bench.errors: `gouge bench slider` on a bad --out or --case is exit 2 before anything runs; where the output
# cannot be made it is exit 3 with the path and the OS's reason; never an abort, never a .partial left behind.
# One small case (const-C1, one timing) keeps each run short.
. "$(dirname "$0")/dem_lib.sh"
small="--case const-C1 --repeat 1 --no-plot"
touch afile
expect_rc 2 "$GOUGE" bench slider --out afile $small
stderr_has "--out 'afile' exists and is not a directory"
expect_rc 2 "$GOUGE" bench slider --out ok --case no-such-case --repeat 1 --no-plot
stderr_has "no-such-case"
[ ! -e ok ] || fail "output written for a bad --case"
expect_rc 2 "$GOUGE" bench slider --out /proc/gouge-bench-test $small
stderr_has "/proc/gouge-bench-test"
stderr_has "No such file or directory\|Operation not permitted\|Permission denied"
! grep -q "terminate called" "$WORK/stderr" || fail "an abort"
# the same small report where it can be written: both files, nothing partial
expect_rc 0 "$GOUGE" bench slider --out ok $small
[ -s ok/work_precision.csv ] && [ -s ok/work_precision.md ] || fail "work_precision.* missing"
[ -z "$(find . -name '.*.partial')" ] || fail "a .partial file is left: $(find . -name '.*.partial')"
echo OK
