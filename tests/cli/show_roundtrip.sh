#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `gouge show`: the printed TOML holds every key with its value, default and unit, and rerunning it resolves
# to the same scene (show of the shown scene is the same text; the command run on it records the same
# parameters as on the original).
set -u
GOUGE=$1 WORK=$2 SRC=$3
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
PY=/usr/bin/python3
fail() { echo "FAIL: $*" >&2; exit 1; }
roundtrip() {  # roundtrip NAME SCENE [--set ...]
  local name=$1
  shift
  "$GOUGE" show "$@" > "$name.toml" 2> "$name.err" || { cat "$name.err"; fail "show $*"; }
  "$GOUGE" show "$name.toml" > "$name.again.toml" 2>&1 || { cat "$name.again.toml"; fail "show of the shown $name"; }
  diff "$name.toml" "$name.again.toml" || fail "$name: show(show) differs"
  [ "$(grep -c ' = ' "$name.toml")" -ge 5 ] || fail "$name: too few keys shown"
  grep -q "# default" "$name.toml" || fail "$name: no defaults shown"
  echo "ok: $name"
}
for s in fig4 analytic physical aging slip_controlled mixed paper cycles; do roundtrip "$s" "$SRC/examples/scenes/$s.toml"; done
for s in dem_tiny dem_default dem_step_quick; do roundtrip "$s" "$SRC/examples/scenes/$s.toml"; done
roundtrip set "$SRC/examples/scenes/fig4.toml" --set slider.C=0.25
grep -q '^C = 0.25  # default 1.0' set.toml || fail "the --set value is not shown: $(grep '^C =' set.toml)"
grep -q '^# trajectory = true  # default true' fig4.toml || fail "a default key: $(grep 'trajectory' fig4.toml)"
grep -q '^L = .*\[d\]' dem_tiny.toml || fail "a DEM key without its unit: $(grep '^L =' dem_tiny.toml)"
# The commands record the same parameters on the shown scene as on the original.
"$GOUGE" slider "$SRC/examples/scenes/physical.toml" --out a > /dev/null || fail "slider physical"
"$GOUGE" slider physical.toml --out b > /dev/null || fail "slider on the shown physical scene"
$PY - a/summary.json b/summary.json <<'PY' || fail "slider: parameters differ"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
assert a["parameters"] == b["parameters"], (a["parameters"], b["parameters"])
assert a["slip"] == b["slip"]
PY
"$GOUGE" show "$SRC/examples/scenes/dem_tiny.toml" --set run.steps=300 > tiny300.toml || fail "show --set run.steps"
"$GOUGE" dem run "$SRC/examples/scenes/dem_tiny.toml" --set run.steps=300 --threads 1 --out c > /dev/null 2>&1 || fail "dem run"
"$GOUGE" dem run tiny300.toml --threads 1 --out d > /dev/null 2>&1 || fail "dem run on the shown scene"
$PY - c/summary.json d/summary.json <<'PY' || fail "dem run: resolved scene or results differ"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
assert a["resolved"] == b["resolved"], (a["resolved"], b["resolved"])
assert a["mu_mean"] == b["mu_mean"]
PY
# Bad input is refused as the command would.
"$GOUGE" show "$SRC/examples/scenes/fig4.toml" --set slider.typo=1 > /dev/null 2> bad.err && fail "show accepted a typo"
grep -q "slider.typo" bad.err || fail "show's message: $(cat bad.err)"
echo "all passed"
