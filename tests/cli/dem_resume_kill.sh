# SPDX-License-Identifier: MIT
# kill -9 mid-run, then --resume: series.csv and profile.csv equal an uninterrupted run's byte for byte
# (same thread count), and summary.json appears only after the resumed run completes.
. "$(dirname "$0")/dem_lib.sh"

steps=${DEM_KILL_STEPS:-60000}
args="--threads 1 --set run.steps=$steps --set output.snapshots=false"
expect_rc 0 "$GOUGE" dem run "$TINY" --out A $args

# Kill -9 once the shear has passed a few checkpoints (series rows beyond step 8000).
kill_after 90 B "$GOUGE" dem run "$TINY" --out B $args --checkpoint-every 2000
lines=$(wc -l < B/series.csv)
echo "killed after $lines series lines"

# A scene edited after the checkpoint is refused (exit 2), the directory left as it was.
cp -r B edited
sed -i 's/^P = 1e-3/P = 2e-3/' edited/scene.toml
expect_rc 2 "$GOUGE" dem run --resume edited
stderr_has "differs from the checkpoint"
[ ! -e edited/summary.json ] || fail "summary.json written for a refused resume"

expect_rc 0 "$GOUGE" dem run --resume B
[ -f B/summary.json ] || fail "no summary.json after resume"
grep -q '"resumes": 1' B/summary.json || fail "summary does not record the resume"
cmp A/series.csv B/series.csv || fail "series.csv after kill -9 + resume differs from the uninterrupted run"
cmp A/profile.csv B/profile.csv || fail "profile.csv after kill -9 + resume differs"
echo OK
