#!/usr/bin/env bash
# gouge dem campaign + gouge fit end to end on a tiny campaign: layer files, resume, refused mismatches and
# bad keys (exit 2, nothing written), the fit's outputs.
set -u
gouge=$1 work=$2 src=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
cp "$src/examples/campaigns/layer.toml" "$src/examples/campaigns/tiny.toml" .
"$gouge" dem campaign tiny.toml --jobs 2 --out c > c.log 2>&1 || { cat c.log; fail "campaign"; }
[ -s c/campaign.json ] || fail "campaign.json missing"
[ -s c/tiny/layer_7.json ] && [ -s c/tiny/layer_8.json ] || fail "layer files missing: $(ls c/tiny)"
grep -q '"format":"gouge-layer-steps-1"' c/tiny/layer_7.json || fail "layer file format"
grep -q "2 layers run, 0 already done, 0 still to run" c.log || { cat c.log; fail "summary line"; }
# Rerun: nothing recomputed.
before=$(stat -c %Y c/tiny/layer_*.json | tr '\n' ' ')
"$gouge" dem campaign tiny.toml --jobs 2 --out c > c2.log 2>&1 || fail "rerun"
after=$(stat -c %Y c/tiny/layer_*.json | tr '\n' ' ')
[ "$before" = "$after" ] || fail "finished layers were recomputed"
grep -q "0 layers run, 2 already done" c2.log || { cat c2.log; fail "rerun summary"; }
# A chunk: --layers 1 runs one layer per group, and the next run does the rest.
"$gouge" dem campaign tiny.toml --layers 1 --out d > d.log 2>&1 || fail "chunk"
[ -s d/tiny/layer_7.json ] && [ ! -e d/tiny/layer_8.json ] || fail "--layers 1 ran $(ls d/tiny)"
grep -q "1 still to run" d.log || { cat d.log; fail "chunk summary"; }
# Another protocol on the same --out: refused, exit 2, the layer file untouched.
sed 's/record_slip = 0.5/record_slip = 0.6/' tiny.toml > other.toml
"$gouge" dem campaign other.toml --out c > o.log 2>&1
[ $? -eq 2 ] || fail "a changed protocol must be refused with exit 2"
grep -q "another scene or protocol" o.log || { cat o.log; fail "mismatch message"; }
# Bad keys: exit 2 naming the key, and no output directory.
printf 'scene = "layer.toml"\n[protocol]\nsettle_slipp = 1\n[[group]]\nname = "g"\nV2 = [1e-2]\n' > bad1.toml
"$gouge" dem campaign bad1.toml --out b1 > b1.log 2>&1
[ $? -eq 2 ] && grep -q "settle_slipp" b1.log && [ ! -e b1 ] || { cat b1.log; fail "unknown key"; }
printf 'scene = "layer.toml"\n[[group]]\nname = "g"\nV1 = 1e-3\nV2 = [1e-3]\n' > bad2.toml
"$gouge" dem campaign bad2.toml --out b2 > b2.log 2>&1
[ $? -eq 2 ] && grep -q "'V2'" b2.log && [ ! -e b2 ] || { cat b2.log; fail "V2 = V1"; }
printf 'scene = "layer.toml"\n[[group]]\nname = "a b"\nV2 = [1e-2]\n' > bad3.toml
"$gouge" dem campaign bad3.toml --out b3 > b3.log 2>&1
[ $? -eq 2 ] && grep -q "group.name" b3.log || { cat b3.log; fail "bad group name"; }
"$gouge" dem campaign missing.toml --out b4 > b4.log 2>&1
[ $? -eq 2 ] || fail "a missing campaign file must be exit 2"
# The fit: every table written; two layers give no jackknife, so no hypothesis is decided and it says so.
"$gouge" fit c > f.log 2>&1 || { cat f.log; fail "fit"; }
for f in analysis.json cases.csv scaling.csv params.json; do [ -s "c/$f" ] || fail "fit: $f missing"; done
head -1 c/cases.csv | grep -q '^group,V1,V2,P,L,H,H_err,layers,origins,measure,D,D_err_fit,D_err_jackknife,usable,reasons' ||
  fail "cases.csv header: $(head -1 c/cases.csv)"
grep -q '"relaxation"' c/params.json || fail "params.json has no relaxation"
grep -q "campaign fit: 2 cases" f.log || { cat f.log; fail "fit summary"; }
echo "campaign: all checks passed"
