#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# cli.fit.errors: `gouge fit` on bad arguments and files is exit 2 with one message naming the path; a failure
# while writing is exit 3 with the path and the OS's reason; never an abort, never a .partial left behind.
. "$(dirname "$0")/dem_lib.sh"
Q=$SRC/docs/results/sweep_quick
no_partial() { [ -z "$(find . "$@" -name '.*.partial' 2>/dev/null)" ] || fail "a .partial file is left: $(find . "$@" -name '.*.partial')"; }
one_message() { [ "$(grep -c '^gouge: ' "$WORK/stderr")" -eq 1 ] || { cat "$WORK/stderr" >&2; fail "not one message"; }; }

# --out an existing directory: bad argument, nothing written into or beside it
mkdir somedir
expect_rc 2 "$GOUGE" fit "$Q" --tau mu --out somedir
stderr_has "--out 'somedir' is a directory"
one_message
[ -z "$(ls -A somedir)" ] || fail "written into --out somedir"
no_partial
# --out where no file can be made: a failure while writing, with the path and the reason
expect_rc 3 "$GOUGE" fit "$Q" --tau mu --out /proc/gouge-fit-test/params.json
stderr_has "/proc/gouge-fit-test/params.json"
stderr_has "No such file or directory\|Operation not permitted\|Permission denied"
expect_rc 3 "$GOUGE" fit "$Q" --tau mu --out /proc/x
stderr_has "cannot write '/proc/x'"
stderr_has "No such file or directory\|Operation not permitted\|Permission denied"
no_partial /proc -maxdepth 1

# unknown choices, missing and malformed inputs: exit 2 naming what is wrong
expect_rc 2 "$GOUGE" fit "$Q" --tau nonsense --out x.json
stderr_has "--tau 'nonsense'"
expect_rc 2 "$GOUGE" fit "$Q" --errors sometimes --out x.json
stderr_has "--errors 'sometimes'"
expect_rc 2 "$GOUGE" fit no-such-dir
stderr_has "no-such-dir/sweep.csv"
mkdir -p bad/cases && head -1 "$Q/sweep.csv" > bad/sweep.csv
expect_rc 2 "$GOUGE" fit bad --tau mu
stderr_has "no finished cases"
cp "$Q/sweep.csv" bad/sweep.csv && sed -i '2s/,0\.[0-9]*,/,zero,/' bad/sweep.csv
expect_rc 2 "$GOUGE" fit bad --tau mu
stderr_has "bad/sweep.csv' line 2: 'zero' is not a number"
printf 'case,V2,P\nc0,1,1\n' > bad/sweep.csv
expect_rc 2 "$GOUGE" fit bad --tau mu
stderr_has "has no column 'H_target'"
rm bad/sweep.csv && mkdir bad/sweep.csv
expect_rc 2 "$GOUGE" fit bad --tau mu
stderr_has "bad/sweep.csv"
# a case's fit.json that is not JSON, a --steady run whose summary is not JSON
rm -r bad && cp -r "$Q" bad && rm -f bad/params.json
c=$(ls bad/cases | head -1)
echo '{' > "bad/cases/$c/fit.json"
expect_rc 2 "$GOUGE" fit bad --tau mu
stderr_has "bad/cases/$c/fit.json' is not valid JSON"
one_message
[ ! -e bad/params.json ] || fail "params.json written for bad input"
mkdir st && echo 'not json' > st/summary.json
expect_rc 2 "$GOUGE" fit "$Q" --tau mu --steady st --out x.json
stderr_has "st/summary.json' is not valid JSON"
echo '{"complete": true, "inertial_number": null, "mu_mean": 0.3}' > st/summary.json
expect_rc 2 "$GOUGE" fit "$Q" --tau mu --steady st --out x.json
stderr_has "--steady 'st'"
[ ! -e x.json ] || fail "x.json written for bad input"
no_partial
! grep -q "terminate called" "$WORK/stderr" || fail "an abort"
echo OK
