#!/usr/bin/env bash
# gouge slider --params: fitted c, mu0, s, phi drive a physical slider scene; bad params are exit 2.
set -u
gouge=$1 work=$2 src=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
# The physical example scene without the keys --params supplies.
grep -v -E '^(c|law|mu0|s|phi) *=' "$src/examples/scenes/physical.toml" > scene.toml
cat > good.json <<'JSON'
{"c": 1.2, "c_err": 0.1, "mu0": 0.31, "mu0_err": 0.01, "s": 0.25, "s_err": 0.02, "phi": 0.35, "phi_err": 0.03,
 "power_fit": {"well_determined": true}}
JSON
"$gouge" slider scene.toml --params good.json --out a > a.log 2>&1 || { cat a.log; fail "slider --params"; }
/usr/bin/python3 - a/summary.json <<'PY' || fail "summary does not use the fitted parameters"
import json, math, sys
j = json.load(open(sys.argv[1]))
p = j["parameters"]
assert p["friction"]["law"] == "power" and p["friction"]["mu0"] == 0.31 and p["friction"]["s"] == 0.25 and p["friction"]["phi"] == 0.35, p["friction"]
assert p["layer"]["c"] == 1.2
# tau = c (H/d) sqrt(m/(P d)) with the scene's layer; C = Omega tau, Omega = sqrt(2e4/2) = 100 rad/s
tau = 1.2 * (5e-3 / 1e-3) * math.sqrt(1.4e-6 / (1e4 * 1e-3))
assert abs(j["C"] - 100 * tau) < 1e-9 * j["C"], (j["C"], 100 * tau)
assert j["params_file"] == "good.json"
PY
check_bad() {  # expected-substring, params-file, [scene]
  rm -rf bad
  "$gouge" slider "${3:-scene.toml}" --params "$2" --out bad > bad.log 2>&1
  local rc=$?
  [ $rc -eq 2 ] || { cat bad.log; fail "exit $rc (want 2) for $2"; }
  grep -q -- "$1" bad.log || { cat bad.log; fail "message lacks '$1' for $2"; }
  [ ! -e bad/summary.json ] || fail "output left behind for $2"
}
printf '{"c": 1.0, "mu0": -1e5, "s": 1e5, "phi": 1e-7, "power_fit": {"well_determined": false}}\n' > ill.json
check_bad "not well determined" ill.json
printf '{"c": null, "mu0": 0.3, "s": 0.2, "phi": 0.3}\n' > null.json
check_bad "'c'" null.json
printf 'not json\n' > broken.json
check_bad "not JSON" broken.json
check_bad "given both" good.json "$src/examples/scenes/physical.toml"
printf '[slider]\nC = 1.0\nmu_s = 0.6\n' > dimensionless.toml
check_bad "physical scene" good.json dimensionless.toml
# End to end: the committed docs/results/params.json (a well-determined fit) drives from_params.toml.
if [ -e "$src/docs/results/params.json" ]; then
  "$gouge" slider "$src/examples/scenes/from_params.toml" --params "$src/docs/results/params.json" --out main > main.log 2>&1 \
    || { cat main.log; fail "slider from the committed params.json"; }
  /usr/bin/python3 - main/summary.json "$src/docs/results/params.json" <<'PY' || fail "summary does not use the committed params"
import json, sys
j, p = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
f = j["parameters"]["friction"]
assert (f["mu0"], f["s"], f["phi"]) == (p["mu0"], p["s"], p["phi"]), (f, p)
assert j["parameters"]["layer"]["c"] == p["c"]
PY
fi
echo "experiments_params: all checks passed"
