# SPDX-License-Identifier: MIT
# kill -9 mid-run, then --resume: series.csv and profile.csv equal an uninterrupted run's byte for byte
# (same thread count), and summary.json appears only after the resumed run completes.
. "$(dirname "$0")/dem_lib.sh"

steps=${DEM_KILL_STEPS:-60000}
args="--threads 1 --set run.steps=$steps --set output.snapshots=false"
expect_rc 0 "$GOUGE" dem run "$TINY" --out A $args

"$GOUGE" dem run "$TINY" --out B $args --checkpoint-every 2000 2>B.stderr &
pid=$!
# Wait until the shear has passed a few checkpoints (series rows beyond step 8000), then kill -9.
i=0
while :; do
  if [ -f B/series.csv ] && [ "$(wc -l < B/series.csv)" -gt 90 ]; then break; fi
  kill -0 "$pid" 2>/dev/null || break
  i=$((i + 1)); [ "$i" -lt 6000 ] || { kill -9 "$pid"; fail "run B never got going"; }
  sleep 0.02
done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
[ ! -e B/summary.json ] || fail "run B finished before the kill; raise DEM_KILL_STEPS"
[ -f B/checkpoint.bin ] || fail "no checkpoint.bin after the kill"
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
