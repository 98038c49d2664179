#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# cli.lammps.bad_input: export-lammps / import-lammps on bad input: exit 2, one message naming the key or
# file, nothing written.
. "$(dirname "$0")/dem_lib.sh"

check_bad() {  # check_bad TEXT ARGS...
  text=$1; shift
  rm -rf out
  expect_rc 2 "$GOUGE" dem "$@"
  stderr_has "$text"
  [ "$(grep -c '^gouge: \|^--out is required\|^dir is required' "$WORK/stderr")" -le 1 ] || { cat "$WORK/stderr" >&2; fail "more than one message"; }
  [ ! -e out ] || fail "output written for bad input: $*"
}
check_bad "numerics.dt"     export-lammps "$TINY" --set numerics.dt=0 --out out
check_bad "geometry.L"      export-lammps "$TINY" --set geometry.L=2 --out out
check_bad "not a known key" export-lammps "$TINY" --set bogus.key=1 --out out
check_bad "exactly one of"  export-lammps "$TINY" --set run.slip=1.0 --set run.steps=10 --out out
check_bad "does not exist"  export-lammps no-such.toml --out out
check_bad "--out"           export-lammps "$TINY"
check_bad "--np"            export-lammps "$TINY" --np 0 --out out
check_bad "export.json"     import-lammps "$WORK" --out out
mkdir -p fake && echo '{"format": "something-else"}' > fake/export.json
check_bad "format"          import-lammps fake --out out
echo '{' > fake/export.json
check_bad "not valid JSON"  import-lammps fake --out out
check_bad "not a directory" import-lammps no-such-dir --out out
echo OK
