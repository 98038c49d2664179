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
# the contact model: a deck runs LAMMPS's tangential linear_history, so only contact.sliding_rule = linear_history
# is exported; the paper's rule (the default) is refused by key, value and what is allowed
check_bad "key 'contact.sliding_rule' = paper is not exported to LAMMPS: allowed linear_history" export-lammps "$TINY" --out out
check_bad "contact.sliding_rule" export-lammps "$TINY" --set contact.sliding_rule=paper --out out

# velocity-step scenes: the parts of gouge dem step's protocol the deck does not do are refused by key
STEP=$SRC/tests/cli/experiments_tiny.toml
check_bad "step.branch"       export-lammps "$STEP" --set step.branch=true --out out
check_bad "step.ramp_tau"     export-lammps "$STEP" --set step.ramp_tau=2 --out out
check_bad "step.independent_seeds" export-lammps "$STEP" --set step.independent_seeds=true --out out
check_bad "step.V2"           export-lammps "$STEP" --set step.V2=1e-4 --out out
check_bad "step.samples"      export-lammps "$STEP" --set step.samples=3 --out out
check_bad "run.steps"         export-lammps "$STEP" --set run.steps=10 --out out
check_bad "step.bogus"        export-lammps "$STEP" --set step.bogus=1 --out out
check_bad "contact.sliding_rule" export-lammps "$STEP" --out out
# importing a step export: missing, malformed or cut-short per-step records; a scene edited since the export
expect_rc 0 "$GOUGE" dem export-lammps "$STEP" --set contact.sliding_rule=linear_history --out stepexp --threads 1
check_bad "wait_1.lammps"     import-lammps stepexp --out out
printf '# header\n0 0.0 0.3\n' > stepexp/wait_1.lammps
check_bad "values after the step" import-lammps stepexp --out out
printf '0 0.0 0.3 3.0\n1 0.0 0.3 3.0\n' > stepexp/wait_1.lammps
check_bad "did not finish"    import-lammps stepexp --out out
cp "$STEP" stepexp/scene.toml && sed -i 's/^realizations = 2$/realizations = 3/' stepexp/scene.toml
check_bad "edited"            import-lammps stepexp --out out
[ ! -e stepexp/records.json ] && [ ! -e stepexp/request.json ] || fail "import wrote into the export for bad input"
# outputs: --out an existing file is a bad argument (exit 2); where no directory can be made, a failure while
# writing (exit 3) with the path and the OS's reason; never an abort, never a .partial left behind
touch afile
check_bad "--out 'afile' exists and is not a directory" export-lammps "$STEP" --set contact.sliding_rule=linear_history --out afile
check_bad "--out 'afile' exists and is not a directory" import-lammps stepexp --out afile
expect_rc 2 "$GOUGE" dem export-lammps "$TINY" --set contact.sliding_rule=linear_history --out /proc/gouge-export-test --threads 1
stderr_has "/proc/gouge-export-test"
stderr_has "No such file or directory\|Operation not permitted\|Permission denied"
! grep -q "terminate called" "$WORK/stderr" || fail "an abort"
[ -z "$(find . -name '.*.partial')" ] || fail "a .partial file is left: $(find . -name '.*.partial')"
echo OK
