#!/usr/bin/env bash
# gouge dem step end to end: outputs and keys, bad input (exit 2, nothing written), resume after kill -9.
set -u
gouge=$1 work=$2 src=$3
scene=$src/tests/cli/experiments_tiny.toml
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }

# 1. A complete run with a velocity profile and the momentum balance.
"$gouge" dem step "$scene" --set step.profile_bins=3 --set step.momentum_balance=true --out a --threads 1 > a.log 2>&1 || { cat a.log; fail "step run"; }
for f in step.csv fit.json profile.csv; do [ -s a/$f ] || fail "a/$f missing"; done
[ ! -e a/step.checkpoint ] || fail "checkpoint left after a complete run"
[ "$(head -1 a/step.csv)" = "x,mu,mu_err,H,H_err,mu_bottom,mu_bottom_err,v_mean,v_mean_err" ] || fail "step.csv header: $(head -1 a/step.csv)"
[ "$(wc -l < a/step.csv)" -eq 13 ] || fail "step.csv rows: $(wc -l < a/step.csv)"
[ "$(head -1 a/profile.csv)" = "x,z,vx_over_V2" ] || fail "profile.csv header"
/usr/bin/python3 - a/fit.json <<'PY' || fail "fit.json keys"
import json, math, sys
j = json.load(open(sys.argv[1]))
need = "V1 V2 P H Dc_mu Dc_mu_err Dc_H Dc_H_err tau tau_err mu1 mu2 H1 H2 realizations".split()
missing = [k for k in need if k not in j]
assert not missing, missing
assert j["realizations"] == 2 and j["V2"] == 1e-2 and j["V1"] == 1e-4
assert all(math.isfinite(j[k]) for k in need if k != "realizations")
assert abs(j["tau"] - j["Dc_mu"] / j["V2"]) < 1e-9 * j["tau"]
assert j["git_revision"] and j["parameters"]["step"]["samples"] == 12
assert math.isfinite(j["Dc_mu_bottom"]) and math.isfinite(j["Dc_v"]) and "v2" in j["fit_v_mean"]
assert j["jackknife"]["realizations"] == 2 and j["jackknife"]["Dc_mu_err"] is None  # needs >= 3
PY
# --refit of the records: the same step.csv and wait.csv, byte for byte (the columns come with the records).
cp a/step.csv a_step.csv && cp a/wait.csv a_wait.csv && cp a/records.json a_records.json
"$gouge" dem step --refit a > refit0.log 2>&1 || { cat refit0.log; fail "refit"; }
cmp a/step.csv a_step.csv && cmp a/wait.csv a_wait.csv || fail "refit changed step.csv or wait.csv"
cmp a/records.json a_records.json || fail "refit rewrote records.json"
/usr/bin/python3 -c "import json,sys; a=json.load(open(sys.argv[1])); b=json.load(open(sys.argv[2])); assert a['wall_seconds'] == b['wall_seconds']" a/fit.json a_records.json || fail "refit: fit.json wall_seconds must stay the run's"
# --refit of records without the momentum balance (older runs, imports): the old step.csv, no momentum keys.
/usr/bin/python3 - a/records.json <<'PY' || fail "strip records.json"
import json, sys
j = json.load(open(sys.argv[1]))
for r in j["records"]:
    for k in ("mu_bottom", "v_mean", "mu_bottom_before", "v_mean_before"):
        r.pop(k)
json.dump(j, open(sys.argv[1], "w"))
PY
"$gouge" dem step --refit a > refit.log 2>&1 || { cat refit.log; fail "refit of records without mu_bottom"; }
[ "$(head -1 a/step.csv)" = "x,mu,mu_err,H,H_err" ] || fail "refit step.csv header: $(head -1 a/step.csv)"
/usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert not {'Dc_mu_bottom','fit_v_mean','Dc_v','mu_bottom_before'} & set(j)" a/fit.json || fail "refit: momentum keys should be absent"

# 1b. --quick with --set: the user's value of a preset key replaces the preset's (step.realizations=4 ->
# 2, the layer made tiny), the preset's other keys stay (step.profile_bins=6); a key the user sets twice is refused.
"$gouge" dem step --quick --set step.realizations=2 --set geometry.L=4 --set geometry.H=3 --set preparation.max_time=600 \
  --set preparation.settle_time=10 --set step.V1=1e-4 --set step.prepare_strain=0.2 --set step.wait_tau=1 \
  --set step.record_tau=3 --set step.samples=12 --out q --threads 1 > q.log 2>&1 || { cat q.log; fail "--quick with --set"; }
/usr/bin/python3 - q/fit.json q/request.json <<'PY' || fail "--quick with --set: the user's keys must win"
import json, sys
j, r = (json.load(open(p)) for p in sys.argv[1:3])
assert j["realizations"] == 2, j["realizations"]
p = j["parameters"]
assert p["step"]["samples"] == 12 and p["step"]["profile_bins"] == 6 and p["geometry"]["L"] == 4, p
assert "step.realizations=4" not in r["overrides"] and r["overrides"].count("step.realizations=2") == 1, r
PY
"$gouge" dem step --quick --set step.realizations=2 --set step.realizations=3 --out q2 > q2.log 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "both set key 'step.realizations'" q2.log && [ ! -e q2 ] || { cat q2.log; fail "--quick: a key set twice by --set: exit $rc"; }

# 2. Bad input: one message naming the key, exit 2, nothing written.
check_bad() {  # expected-substring, args...
  local want=$1; shift
  rm -rf bad
  "$gouge" dem step "$scene" --out bad "$@" > bad.log 2>&1
  local rc=$?
  [ $rc -eq 2 ] || { cat bad.log; fail "exit $rc (want 2) for $*"; }
  grep -q -- "$want" bad.log || { cat bad.log; fail "message lacks '$want' for $*"; }
  [ ! -e bad/fit.json ] && [ ! -e bad/step.csv ] || fail "output left behind for $*"
}
check_bad "step.V2" --set step.V2=-1
check_bad "step.V2" --set step.V2=1e-4
check_bad "step.samples" --set step.samples=3
check_bad "step.realizations" --set step.realizations=0
check_bad "step.bogus" --set step.bogus=1
check_bad "run.steps" --set run.steps=10
check_bad "loading.P" --set loading.P=0
check_bad "step.V1" --set step.V1=fast

# A directory as scene: exit 2 naming it, nothing written.
mkdir -p adir && rm -rf bad
"$gouge" dem step adir --out bad > dir.log 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "scene file 'adir' is not a file" dir.log && [ ! -e bad ] || { cat dir.log; fail "directory as scene: exit $rc"; }

# 2b. A blow-up in the preparation: exit 3, where (realization, phase) and why, and what is kept: nothing, so no
# checkpoint is named.
rm -rf blow
"$gouge" dem step "$scene" --set loading.P=1 --out blow > blow.log 2>&1; rc=$?
[ $rc -eq 3 ] || { cat blow.log; fail "a blow-up must be exit 3, got $rc"; }
grep -q "velocity step, realization 1, preparation: step [0-9]*: overlap" blow.log || { cat blow.log; fail "blow-up: where and why"; }
grep -q "nothing is kept" blow.log && ! grep -q "step.checkpoint" blow.log || { cat blow.log; fail "blow-up: must name what is kept"; }
[ ! -e blow/step.checkpoint ] && [ ! -e blow/fit.json ] || fail "blow-up left a checkpoint or a fit"
# A blow-up after the preparation (V2 far too fast): the checkpoint holds the prepared layer, and the message says so.
rm -rf blow2
"$gouge" dem step "$scene" --set step.V2=5 --out blow2 > blow2.log 2>&1; rc=$?
[ $rc -eq 3 ] || { cat blow2.log; fail "a blow-up while recording must be exit 3, got $rc"; }
grep -q "velocity step, realization 1, recording: " blow2.log || { cat blow2.log; fail "blow-up while recording: where"; }
grep -q "blow2/step.checkpoint keeps the prepared layer, no realization was completed" blow2.log &&
  [ -e blow2/step.checkpoint ] || { cat blow2.log; fail "blow-up while recording: must name the checkpoint it keeps"; }

# 3. Resume after kill -9: identical averaged curves and fit to an uninterrupted run (same threads).
"$gouge" dem step "$scene" --set step.realizations=3 --out full --threads 1 > full.log 2>&1 || fail "full run"
"$gouge" dem step "$scene" --set step.realizations=3 --out cut --threads 1 > cut.log 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  [ -e cut/step.checkpoint ] && break
  kill -0 $pid 2>/dev/null || break
  sleep 0.05
done
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
[ -e cut/step.checkpoint ] || fail "no checkpoint before the kill"
[ ! -e cut/fit.json ] || echo "note: the run finished before the kill; resume is then a no-op check"
if [ ! -e cut/fit.json ]; then
  "$gouge" dem step --resume cut --threads 1 > resume.log 2>&1 || { cat resume.log; fail "resume"; }
fi
cmp full/step.csv cut/step.csv || fail "resumed step.csv differs from the uninterrupted one"
# Without step.momentum_balance (the default): neither the columns nor the keys.
[ "$(head -1 full/step.csv)" = "x,mu,mu_err,H,H_err" ] || fail "default step.csv header: $(head -1 full/step.csv)"
/usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert not {'Dc_mu_bottom','fit_v_mean','Dc_v','v_mean_before'} & set(j) and j['parameters']['step']['momentum_balance'] is False" full/fit.json || fail "default: momentum keys should be absent"
/usr/bin/python3 - full/fit.json cut/fit.json <<'PY' || fail "resumed fit differs"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for k in ("Dc_mu", "Dc_H", "tau", "mu1", "mu2", "H1", "H2"):
    assert a[k] == b[k], (k, a[k], b[k])
jk = a["jackknife"]
assert jk["realizations"] == 3 and jk["Dc_mu_err"] > 0 and jk["Dc_H_err"] > 0 and "Dc_v_err" not in jk, jk
assert jk == b["jackknife"], (jk, b["jackknife"])
PY
# A damaged checkpoint is refused (exit 2, naming the file), never trusted: a record length beyond the file, and
# records that are not JSON.
mkdir -p dmg && cp full/request.json full/scene.toml dmg/ 2>/dev/null || cp full/request.json dmg/
printf 'GOUGE-DEM-STEP-CKPT-1\n99999999\n{"records":' > dmg/step.checkpoint
"$gouge" dem step --resume dmg > dmg.log 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "step.checkpoint is truncated or damaged" dmg.log || { cat dmg.log; fail "truncated checkpoint: exit $rc"; }
printf 'GOUGE-DEM-STEP-CKPT-1\n6\n{abcd}' > dmg/step.checkpoint
"$gouge" dem step --resume dmg > dmg.log 2>&1; rc=$?
[ $rc -eq 2 ] && grep -q "step.checkpoint is damaged" dmg.log || { cat dmg.log; fail "damaged checkpoint: exit $rc"; }
[ ! -e dmg/fit.json ] || fail "a damaged checkpoint produced a fit"
# A finished directory refuses a second start.
"$gouge" dem step "$scene" --out full --threads 1 > again.log 2>&1
[ $? -eq 2 ] || fail "starting over a finished run should be refused with exit 2"
echo "experiments_step: all checks passed"
