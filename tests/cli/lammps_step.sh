#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# cli.lammps.step: a velocity step through LAMMPS. Export a tiny step scene, run it in LAMMPS (seconds),
# import it and refit it with `gouge dem step --refit`: fit.json has gouge dem step's keys with finite,
# plausible values; the imported cases go through `gouge dem sweep --collect` and `gouge fit`.
# $4 = the lmp executable (empty: skip, exit 77).
. "$(dirname "$0")/dem_lib.sh"
LMP=${4:-}
if [ -z "$LMP" ] || ! [ -x "$LMP" ]; then
  echo "SKIP: LAMMPS (lmp) not found; install Debian's lammps to run this test"
  exit 77
fi
SCENE=$SRC/tests/cli/experiments_tiny.toml   # L = 4, H = 3, P = 1e-2, V1 = 1e-4 -> V2 = 1e-2, 2 realizations

expect_rc 0 "$GOUGE" dem export-lammps "$SCENE" --out exp --threads 1
for f in in.gouge data.gouge run.sh README export.json scene.toml; do [ -s "exp/$f" ] || fail "export lacks $f"; done
grep -q 'file wait_${r}.lammps' exp/in.gouge && grep -q 'file record_${r}.lammps' exp/in.gouge || fail "deck lacks the per-step records"
grep -q '^velocity        top set ${V2} 0.0 NULL units box$' exp/in.gouge || fail "deck lacks the switch to V2"
grep -q 'gouge dem step --refit' exp/README || fail "README lacks the refit line"
/usr/bin/python3 - <<'PY' || fail "export.json step block"
import json
e = json.load(open("exp/export.json"))
s = e["step"]
assert e["kind"] == "velocity-step" and s["V1"] == 1e-4 and s["V2"] == 1e-2 and s["realizations"] == 2
assert s["branch"] is False and s["wait_steps"] > 0 and s["record_steps"] > 0
assert abs(s["tau_guess"] - e["H0"] * (1 / 1e-2) ** 0.5) < 1e-9 * s["tau_guess"]   # tau_guess = H0 sqrt(m/P)
PY

# import before the run: bad input naming the missing file, nothing written
expect_rc 2 "$GOUGE" dem import-lammps exp
stderr_has "wait_1.lammps"
[ ! -e exp/records.json ] && [ ! -e exp/request.json ] || fail "import wrote output before the LAMMPS run"

LMP=$LMP exp/run.sh || fail "LAMMPS failed: $(tail -5 exp/log.lammps)"
grep -q "gouge: velocity step complete" exp/log.lammps || fail "the deck did not reach its end"
expect_rc 0 "$GOUGE" dem import-lammps exp
expect_rc 0 "$GOUGE" dem step --refit exp
for f in records.json request.json step.csv wait.csv fit.json; do [ -s "exp/$f" ] || fail "exp/$f missing"; done
[ "$(head -1 exp/step.csv)" = "x,mu,mu_err,H,H_err" ] || fail "step.csv header: $(head -1 exp/step.csv)"
[ "$(wc -l < exp/step.csv)" -eq 13 ] || fail "step.csv rows: $(wc -l < exp/step.csv) (want 12 samples + header)"
/usr/bin/python3 - <<'PY' || fail "fit.json keys or values"
import json, math
j = json.load(open("exp/fit.json"))
e = json.load(open("exp/export.json"))
r = json.load(open("exp/records.json"))
need = "V1 V2 P H Dc_mu Dc_mu_err Dc_H Dc_H_err tau tau_err tau_H tau_H_err mu1 mu2 H1 H2 mu_before H_before I1 I2".split()
missing = [k for k in need if k not in j]
assert not missing, missing
assert all(isinstance(j[k], (int, float)) and math.isfinite(j[k]) for k in need), {k: j[k] for k in need}
assert j["realizations"] == 2 and j["V1"] == 1e-4 and j["V2"] == 1e-2 and j["P"] == 1e-2
assert abs(j["tau"] - j["Dc_mu"] / j["V2"]) < 1e-9 * j["tau"]
assert j["tau_guess"] == e["step"]["tau_guess"]
for k in ("mu1", "mu2", "mu_before"):
    assert 0.05 < j[k] < 0.8, (k, j[k])                       # dense granular shear, mu_e = 0.6
for k in ("H1", "H2", "H_before"):
    assert abs(j[k] - e["H0"]) < 0.2 * e["H0"], (k, j[k], e["H0"])
assert j["Dc_mu"] > 0 and j["Dc_H"] > 0 and j["Dc_mu"] < 10 * 3 * j["tau_guess"] * j["V2"]
assert r["engine"] == "lammps" and j["engine"] == "lammps" and r["lammps_version"] and len(r["records"]) == 2
for rec in r["records"]:
    assert len(rec["x"]) == 12 and len(rec["wait_x"]) == 20 and rec["profile"] == []
    assert rec["x"] == sorted(rec["x"]) and 0 < rec["x"][0] < rec["x"][-1]
    # the record spans record_steps of slip at V2
    assert abs(rec["x"][-1] - 1e-2 * 0.05 * (e["step"]["record_steps"] - 0.5 * e["step"]["record_steps"] / 12)) < 1e-6
print("Dc_mu", j["Dc_mu"], "+-", j["Dc_mu_err"], "Dc_H", j["Dc_H"], "mu1", j["mu1"], "mu2", j["mu2"])
PY

# imported cases elsewhere: import --out, refit there, sweep --collect and gouge fit read them unchanged
expect_rc 0 "$GOUGE" dem import-lammps exp --out sw/cases/a
expect_rc 0 "$GOUGE" dem step --refit sw/cases/a
cmp -s exp/step.csv sw/cases/a/step.csv || fail "a refit of the same import elsewhere differs"
expect_rc 0 "$GOUGE" dem sweep --collect sw
[ "$(wc -l < sw/sweep.csv)" -eq 2 ] || fail "sweep.csv rows: $(cat sw/sweep.csv)"
expect_rc 0 "$GOUGE" fit sw --out sw/params.json
[ -s sw/params.json ] || fail "gouge fit wrote no params.json"

# a record cut short (the run did not finish): exit 2 naming the file, nothing written
head -n 100 exp/record_2.lammps > exp/record_2.short && mv exp/record_2.short exp/record_2.lammps
expect_rc 2 "$GOUGE" dem import-lammps exp --out imp2
stderr_has "record_2.lammps"
stderr_has "did not finish"
[ ! -e imp2 ] || fail "output written for an unfinished run"
echo OK
