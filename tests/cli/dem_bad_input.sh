# SPDX-License-Identifier: MIT
# Bad input to `gouge dem run`: one message naming the key, exit code 2, and no output directory at all.
. "$(dirname "$0")/dem_lib.sh"

check_bad() {  # check_bad TEXT ARGS...: exit 2, stderr names TEXT, nothing written
  text=$1; shift
  rm -rf out
  expect_rc 2 "$GOUGE" dem run "$@" --out out --threads 1
  stderr_has "$text"
  head -1 "$WORK/stderr" | grep -q '^gouge: error: ' || { cat "$WORK/stderr" >&2; fail "message not 'gouge: error: ...'"; }
  [ "$(grep -c '^gouge: ' "$WORK/stderr")" -eq 1 ] || { cat "$WORK/stderr" >&2; fail "more than one message"; }
  [ ! -e out ] || fail "output written for bad input: $*"
}

check_bad "numerics.dt"                "$TINY" --set numerics.dt=0
check_bad "numerics.dt"                "$TINY" --set numerics.dt=-0.01
check_bad "numerics.dt"                "$TINY" --set numerics.dt=0.5
check_bad "geometry.L"                 "$TINY" --set geometry.L=2.5
check_bad "contact.mu_e"               "$TINY" --set contact.mu_e=-0.1
check_bad "loading.P"                  "$TINY" --set loading.P=0
check_bad "contact.k"                  "$TINY" --set contact.k=0
check_bad "geometry.packing_fraction"  "$TINY" --set geometry.packing_fraction=0.9
check_bad "numerics.skin"              "$TINY" --set numerics.skin=1.5
check_bad "wrong type"                 "$TINY" --set 'loading.P="high"'
check_bad "wrong type"                 "$TINY" --set run.steps=1.5
check_bad "geometry.HH"                "$TINY" --set geometry.HH=3
check_bad "not a known key"            "$TINY" --set bogus.key=1
printf '[run]\nsteps = 100\nslip = 1.0\n' > two_lengths.toml
check_bad "exactly one of"             two_lengths.toml
printf '[geometry]\nL = 4.0\nH = 3.0\n' > no_length.toml
check_bad "exactly one of"             no_length.toml
check_bad "not both"                   "$TINY" --set run.sample_interval=5.0 --set run.sample_every=10
check_bad "loading.V"                  "$TINY" --set loading.V=0 --set run.slip=1.0
check_bad "run.strain"                 "$TINY" --set run.strain=1e30
check_bad "does not exist"             no-such-scene.toml
printf '[geometry\nL = 4\n' > broken.toml
check_bad "not valid TOML"             broken.toml
check_bad "is not of the form"         "$TINY" --set loading.P
check_bad "no run.json"                --resume nowhere
echo OK
