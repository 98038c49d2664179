#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# cli.lammps.run: export a tiny scene, run it in LAMMPS, import it; the series has gouge's columns, one
# row per sample, and mu, H in the plausible range. $4 = the lmp executable (empty: skip, exit 77).
. "$(dirname "$0")/dem_lib.sh"
LMP=${4:-}
if [ -z "$LMP" ] || ! [ -x "$LMP" ]; then
  echo "SKIP: LAMMPS (lmp) not found; install Debian's lammps to run this test"
  exit 77
fi

expect_rc 0 "$GOUGE" dem export-lammps "$TINY" --set contact.sliding_rule=linear_history --set run.steps=3000 --out exp --threads 1
for f in in.gouge data.gouge run.sh README export.json; do [ -s "exp/$f" ] || fail "export lacks $f"; done
[ -x exp/run.sh ] || fail "run.sh is not executable"
grep -q 'pair_coeff      \* \* hooke ${k} ${zeta} tangential linear_history ${kt} 0.0 ${mue} damping velocity limit_damping' exp/in.gouge \
  || fail "deck lacks the matched pair_coeff"
for kv in "k 1" "kt 0.2" "mue 0.6" "zeta 1" "dt 0.05" "P 0.001" "L 4"; do
  grep -q "^variable  *${kv% *} index ${kv#* }\b" exp/in.gouge || fail "deck lacks variable $kv"
done
grep -q '"sliding_rule": "linear_history"' exp/export.json || fail "export.json lacks the scene's sliding rule"
grep -q 'mpirun -np 1 lmp -in in.gouge' exp/README || fail "README lacks the mpirun line"
# data file: atoms = grains + wall grains as in export.json
atoms=$(awk '/ atoms$/ {print $1; exit}' exp/data.gouge)
want=$(python3 -c "import json; e=json.load(open('exp/export.json')); print(e['grains']+e['wall_grains'])")
[ "$atoms" = "$want" ] || fail "data file has $atoms atoms, export.json says $want"

# import before the run: bad input, nothing written
expect_rc 2 "$GOUGE" dem import-lammps exp
stderr_has "series.lammps"
[ ! -e exp/series.csv ] && [ ! -e exp/summary.json ] || fail "import wrote output before the LAMMPS run"

LMP=$LMP exp/run.sh || fail "LAMMPS failed: $(tail -5 exp/log.lammps)"
expect_rc 2 "$GOUGE" dem import-lammps exp --out /proc/gouge-import-test   # no directory can be made there
stderr_has "/proc/gouge-import-test"
[ -z "$(find exp -name '.*.partial')" ] || fail "a .partial file is left in exp"
expect_rc 0 "$GOUGE" dem import-lammps exp --out imp
[ "$(head -1 imp/series.csv)" = "t,slip,V,mu,H,strain,step,contacts_per_particle,kinetic_energy" ] \
  || fail "series.csv header: $(head -1 imp/series.csv)"
python3 - <<'PY' || fail "imported series or summary out of range"
import csv, json, math
rows = list(csv.DictReader(open("imp/series.csv")))
s = json.load(open("imp/summary.json"))
e = json.load(open("exp/export.json"))
assert len(rows) == 3000 // 100 + 1, len(rows)                      # a row at step 0 and every 100 steps
assert [int(r["step"]) for r in rows] == list(range(0, 3001, 100))
for r in rows:
    assert all(math.isfinite(float(v)) for v in r.values()), r
    assert abs(float(r["V"]) - 1e-3) < 1e-12                           # the top wall moves at V
    assert abs(float(r["slip"]) - 1e-3 * float(r["t"])) < 1e-9         # slip = V t
    assert abs(float(r["strain"]) - float(r["slip"]) / e["H0"]) < 1e-12
# H at step 0 is gouge's prepared H0: LAMMPS's xcm(top,z) + hoff, summed in its own order, to a few ulp
assert abs(float(rows[0]["H"]) - e["H0"]) <= 1e-15 * e["H0"], (rows[0]["H"], e["H0"])
assert 0.05 < s["mu_mean"] < 0.8, s["mu_mean"]                         # dense granular shear, mu_e = 0.6
assert abs(s["H_mean"] - e["H0"]) < 0.1 * e["H0"], s["H_mean"]
assert 1.5 < s["contacts_per_particle"] < 6, s["contacts_per_particle"]
assert s["complete"] and s["engine"] == "lammps" and s["steady_samples"] > 0
assert s["mu_err"] is not None and s["mu_err"] > 0
print("mu_mean", s["mu_mean"], "+-", s["mu_err"], "H_mean", s["H_mean"])
PY
# truncated output (a run that did not finish): exit 2, nothing written
head -n 20 exp/series.lammps > exp/series.short && mv exp/series.short exp/series.lammps
expect_rc 2 "$GOUGE" dem import-lammps exp --out imp2
stderr_has "did not finish"
[ ! -e imp2/series.csv ] || fail "series.csv written for an unfinished run"
echo OK
