#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# cli.fit.refit: every `gouge fit` command of docs/results/README.md that refits a committed result reproduces
# the committed parameter file (compare_params.py: numbers to a relative 1e-9, revision stamps aside) with the
# exit status the README states; the plain `gouge fit` of a table that predates tau_slow is refused, naming the
# column and the sources that work.
. "$(dirname "$0")/dem_lib.sh"
# The README's commands run from the source root with relative paths (they are recorded in params.json);
# every output goes to the scratch directory W.
W=$WORK
cd "$SRC" || exit 1
R=docs/results
cmp_params() { /usr/bin/python3 tests/cli/compare_params.py "$1" "$2" || fail "$2 does not reproduce $1"; }

# sweep_quick and sweep_medium: their tables have tau (mu) and tau_H, not tau_slow; their mu_ss(I) power law is
# degenerate (mu0 = -188644, s = 188644 in sweep_quick): written, flagged, exit 4.
for s in quick medium; do
  expect_rc 2 "$GOUGE" fit "$R/sweep_$s" --out "$W/$s.json"
  stderr_has "needs the column 'Dc_mu_slow'"
  stderr_has "--tau H or --tau mu works with this table"
  [ ! -e "$W/$s.json" ] || fail "a refused fit wrote $s.json"
  expect_rc 4 "$GOUGE" fit "$R/sweep_$s" --tau mu --out "$W/$s.json"
  stderr_has "flagged: mu_ss degenerate"
  cmp_params "$R/sweep_$s/params.json" "$W/$s.json"
  /usr/bin/python3 - "$W/$s.json" <<'PY' || fail "$s.json flags"
import json, sys
p = json.load(open(sys.argv[1]))
assert [(f["fit"], f["problem"]) for f in p["flags"]] == [("mu_ss", "degenerate")], p["flags"]
assert p["power_fit"]["well_determined"] is False
PY
done

# sweep_full with the 14 steady runs: sweep_full/params.json, nothing flagged.
expect_rc 0 "$GOUGE" fit "$R/sweep_full" --steady "$R"/steady/H* --out "$W/full.json"
cmp_params "$R/sweep_full/params.json" "$W/full.json"
grep -q '"flags": \[\]' "$W/full.json" || fail "full.json has flags"
# the README's --errors fit gives the fits' own errors: the same values of the table's brackets, here a and c
expect_rc 0 "$GOUGE" fit "$R/sweep_full" --steady "$R"/steady/H* --errors fit --out "$W/full_fit.json"
/usr/bin/python3 - "$W/full.json" "$W/full_fit.json" <<'PY' || fail "--errors fit"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["errors"] == "jackknife" and b["errors"] == "fit"
assert round(b["a"], 2) == 0.69 and round(b["a_err"], 2) == 0.02, (b["a"], b["a_err"])
assert round(b["c"], 3) == 0.119 and round(b["c_err"], 3) == 0.002, (b["c"], b["c_err"])
PY

# The campaign: its params.json, with the tables written to the scratch directory (--tables), never into the
# committed folder; the tables reproduce the committed ones. The branched full sweep through the same analysis
# (--origins-as-layers): sweep_full/origins/params.json.
before=$(git -C "$SRC" status --porcelain -- "$R/campaign" 2>/dev/null)
expect_rc 0 "$GOUGE" fit "$R/campaign" --tables "$W/campaign_tables" --out "$W/campaign.json"
cmp_params "$R/params.json" "$W/campaign.json"
/usr/bin/python3 tests/cli/compare_params.py "$R/campaign/analysis.json" "$W/campaign_tables/analysis.json" \
  || fail "the campaign's analysis.json is not reproduced"
cmp -s "$R/campaign/scaling.csv" "$W/campaign_tables/scaling.csv" || fail "the campaign's scaling.csv is not reproduced"
[ "$(git -C "$SRC" status --porcelain -- "$R/campaign" 2>/dev/null)" = "$before" ] || fail "the refit wrote into $R/campaign"
expect_rc 0 "$GOUGE" fit "$R/sweep_full" --origins-as-layers --out "$W/origins"
cmp_params "$R/sweep_full/origins/params.json" "$W/origins/params.json"
expect_rc 2 "$GOUGE" fit "$R/sweep_full" --origins-as-layers
stderr_has "--origins-as-layers needs --out DIR"
expect_rc 2 "$GOUGE" fit "$R/sweep_full" --tables "$W/t"
stderr_has "only a campaign directory"

# The comparison itself fails on a changed number, a missing key and a changed string.
/usr/bin/python3 - "$W/full.json" "$W" <<'PY' || fail "making the altered files"
import json, sys
p = json.load(open(sys.argv[1]))
for name, change in (("num", lambda q: q.__setitem__("c", q["c"] * (1 + 1e-8))),
                     ("key", lambda q: q.pop("mu0")),
                     ("str", lambda q: q.__setitem__("tau_source", "H"))):
    q = json.load(open(sys.argv[1])); change(q); json.dump(q, open(f"{sys.argv[2]}/altered_{name}.json", "w"))
PY
for k in num key str; do
  /usr/bin/python3 tests/cli/compare_params.py "$R/sweep_full/params.json" "$W/altered_$k.json" > "$W/cmp.log" && fail "an altered file ($k) compared equal"
done
echo OK
