#!/usr/bin/env bash
# gouge dem sweep + gouge fit end to end: grid, skip of finished cases, shards, collect, params.json keys.
set -u
gouge=$1 work=$2 src=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
cp "$src/tests/cli/experiments_tiny.toml" scene.toml
cat > sweep.toml <<'TOML'
scene = "scene.toml"
[set]
"step.realizations" = 2
[grid]
"step.V2" = [5e-3, 1e-2]
"loading.P" = [1e-2, 2e-2]
TOML
"$gouge" dem sweep sweep.toml --jobs 2 --out s > s.log 2>&1 || { cat s.log; cat s/cases/*/log.txt; fail "sweep"; }
[ "$(ls s/cases | wc -l)" -eq 4 ] || fail "expected 4 cases, got $(ls s/cases)"
[ -s s/sweep.csv ] || fail "sweep.csv missing"
[ "$(wc -l < s/sweep.csv)" -eq 5 ] || fail "sweep.csv rows"
head -1 s/sweep.csv | grep -q '^case,V1,V2,P,H,Dc_mu,Dc_mu_err' || fail "sweep.csv header: $(head -1 s/sweep.csv)"
# Rerun: every case is skipped (fit.json exists), nothing recomputed.
before=$(stat -c %Y s/cases/*/fit.json | sort | tr '\n' ' ')
"$gouge" dem sweep sweep.toml --jobs 2 --out s > s2.log 2>&1 || fail "rerun"
after=$(stat -c %Y s/cases/*/fit.json | sort | tr '\n' ' ')
[ "$before" = "$after" ] || fail "finished cases were recomputed"
grep -q "done 4/4" s2.log || { cat s2.log; fail "rerun did not report 4/4 done"; }
# Shards: 0/2 and 1/2 together cover the grid; --collect gathers them.
"$gouge" dem sweep sweep.toml --shard 0/2 --out t > t0.log 2>&1 || fail "shard 0/2"
[ "$(ls t/cases | wc -l)" -eq 2 ] || fail "shard 0/2 ran $(ls t/cases | wc -l) cases"
[ ! -e t/sweep.csv ] || fail "a shard must not write sweep.csv"
"$gouge" dem sweep sweep.toml --shard 1/2 --out t > t1.log 2>&1 || fail "shard 1/2"
"$gouge" dem sweep --collect t > tc.log 2>&1 || fail "collect"
[ "$(wc -l < t/sweep.csv)" -eq 5 ] || fail "collected sweep.csv rows"
# Bad input.
"$gouge" dem sweep sweep.toml --shard 2/2 --out u > u.log 2>&1; [ $? -eq 2 ] || fail "--shard 2/2 must be exit 2"
printf 'scene = "scene.toml"\n[grid]\n"step.V2" = [-1.0]\n' > bad.toml
"$gouge" dem sweep bad.toml --out b > b.log 2>&1; [ $? -eq 2 ] || { cat b.log; fail "a bad case value must be exit 2"; }
grep -q "step.V2" b.log || fail "bad case message must name the key"
# order: the first listed axis varies slowest (case index order); an unknown key is exit 2.
printf 'scene = "scene.toml"\norder = ["loading.P", "step.V2"]\n[grid]\n"step.V2" = [5e-3, 1e-2]\n"loading.P" = [1e-2, 2e-2]\n' > ord.toml
"$gouge" dem sweep ord.toml --shard 1/4 --out o > o.log 2>&1 || { cat o.log; fail "ordered sweep shard"; }
ls o/cases | grep -q '^c0001_P=0.01_V2=0.01$' || fail "order: case 1 should be P=0.01, V2=0.01, got $(ls o/cases)"
printf 'scene = "scene.toml"\norder = ["loading.Q"]\n[grid]\n"step.V2" = [5e-3]\n' > ordbad.toml
"$gouge" dem sweep ordbad.toml --out ob > ob.log 2>&1; [ $? -eq 2 ] || fail "order naming a non-grid key must be exit 2"
grep -q "loading.Q" ob.log || fail "order message must name the key"
# The fit.
"$gouge" fit s > fit.log 2>&1 || { cat fit.log; fail "gouge fit"; }
/usr/bin/python3 - s/params.json <<'PY' || fail "params.json"
import json, sys
p = json.load(open(sys.argv[1]))
for k in "c c_err a a_err b b_err h h_err mu0 mu0_err s s_err phi phi_err provenance".split():
    assert k in p, k
assert p["a"] is not None and p["b"] is not None  # two V2 and two P values
assert p["h"] is None                              # one thickness only: no exponent, said so
assert p["c"] > 0
assert len(p["provenance"]["runs"]) == 4 and p["provenance"]["git_revision"]
assert p["errors"] == "fit"                        # 2 realizations per case: no jackknife errors
assert len(p["a_groups"]) == 2 and p["a_err_scaled"] >= p["a_err"] * (1 - 1e-12)  # two P groups: scaled only upwards
assert len(p["b_groups"]) == 1 and p["b_err_scaled"] is None  # one H group: no scatter between groups to measure
f = p["c_fit"]                                     # c: scaled by sqrt(chi2/dof), only upwards
assert abs(p["c_err_scaled"] - p["c_err"] * max(1.0, f["chi2"] / f["dof"]) ** 0.5) <= 1e-12 * p["c_err_scaled"]
PY
# --errors: jackknife errors over realizations (sweep.csv jk_* columns) weight the fits when every case has them.
head -1 s/sweep.csv | grep -q ',jk_Dc_mu_err,jk_Dc_H_err,' || fail "sweep.csv: no jk_ columns: $(head -1 s/sweep.csv)"
"$gouge" fit s --errors jackknife --out s/p_jk.json > fj.log 2>&1; [ $? -eq 2 ] || fail "--errors jackknife without jackknife errors must be exit 2"
grep -q "jk_Dc_H_err" fj.log || fail "--errors jackknife message must name the missing column: $(cat fj.log)"
"$gouge" fit s --errors sometimes > fb.log 2>&1; [ $? -eq 2 ] || fail "--errors sometimes must be exit 2"
# The same table with every jackknife error twice the fit's: the values are the same, the errors follow the weights.
mkdir -p j && /usr/bin/python3 - s/sweep.csv j/sweep.csv <<'PY' || fail "make jk table"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
for r in rows:
    for k in ("Dc_mu", "Dc_H", "Dc_mu_peak", "Dc_mu_slow", "H2"):
        r["jk_" + k + "_err"] = repr(2 * float(r[k + "_err"])) if r[k + "_err"] else ""
w = csv.DictWriter(open(sys.argv[2], "w", newline=""), fieldnames=list(rows[0].keys()), lineterminator="\n")
w.writeheader(); w.writerows(rows)
PY
cp -r s/cases j/cases
"$gouge" fit j --out j/params.json > fjj.log 2>&1 || { cat fjj.log; fail "gouge fit with jackknife columns"; }
/usr/bin/python3 - s/params.json j/params.json <<'PY' || fail "params.json with jackknife errors"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert b["errors"] == "jackknife", b["errors"]
for k in ("a", "b", "c"):
    assert abs(a[k] - b[k]) <= 1e-12 * abs(a[k]), (k, a[k], b[k])  # uniform rescaling of the weights
for k in ("a_err", "b_err", "c_err"):
    assert abs(b[k] - 2 * a[k]) <= 1e-9 * a[k], (k, a[k], b[k])
PY
# --steady: a `gouge dem run` directory adds a mu_ss(I) point with a batch-means error.
grep -v -E '^(\[step\]|V1|V2|V_prepare|prepare_strain|wait_tau|record_tau|samples|realizations) *' scene.toml > run.toml
"$gouge" dem run run.toml --set loading.V=1e-2 --set run.slip=1 --set run.sample_every=20 --out st > st.log 2>&1 || { cat st.log; fail "dem run for --steady"; }
"$gouge" fit s --steady st --out s/params_steady.json > fs.log 2>&1 || { cat fs.log; fail "gouge fit --steady"; }
/usr/bin/python3 - s/params_steady.json <<'PY' || fail "params.json with --steady"
import json, sys
p = json.load(open(sys.argv[1]))
pts = [q for q in p["mu_ss_points"] if q["source"].startswith("steady run")]
assert len(pts) == 1 and pts[0]["mu_err"] > 0, pts
assert len(p["provenance"]["steady_runs"]) == 1
PY
"$gouge" fit s --steady nowhere > fn.log 2>&1; [ $? -eq 2 ] || fail "--steady on a missing run must be exit 2"
"$gouge" fit nowhere > nf.log 2>&1; [ $? -eq 2 ] || fail "gouge fit on a missing directory must be exit 2"
echo "experiments_sweep: all checks passed"
