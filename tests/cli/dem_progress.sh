# SPDX-License-Identifier: MIT
# The progress line appears on a terminal (faked with script(1)) and not when stderr is a file or CI is set.
. "$(dirname "$0")/dem_lib.sh"

args="--threads 1 --set run.steps=3000 --set output.snapshots=false"
expect_rc 0 "$GOUGE" dem run "$TINY" --out file $args
! grep -q 'ETA' "$WORK/stderr" || fail "progress line written to a non-terminal"
if ! command -v script > /dev/null; then echo "script(1) not available: terminal case skipped"; echo OK; exit 0; fi
env -u CI script -qec "\"$GOUGE\" dem run \"$TINY\" --out tty $args" /dev/null > tty.txt 2>&1 || fail "run on a pty failed"
grep -q 'step 3000/3000' tty.txt || { cat tty.txt >&2; fail "no final progress line on a terminal"; }
grep -q 'ETA' tty.txt || fail "progress line lacks ETA"
CI=1 script -qec "\"$GOUGE\" dem run \"$TINY\" --out ci $args" /dev/null > ci.txt 2>&1 || fail "run with CI failed"
! grep -q 'ETA' ci.txt || fail "progress line written although CI is set"
echo OK
