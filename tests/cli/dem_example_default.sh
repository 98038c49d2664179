# SPDX-License-Identifier: MIT
# The paper scene examples/scenes/dem_default.toml in a quick mode (short compression, 400 shear steps).
. "$(dirname "$0")/dem_lib.sh"

expect_rc 0 "$GOUGE" dem run "$SRC/examples/scenes/dem_default.toml" --out out --threads 1 \
  --set preparation.max_time=20.0 --set run.steps=400 --set run.sample_interval=5.0
json_key out/summary.json particles
grep -q '"particles": 2048' out/summary.json || fail "default scene is not 2048 grains: $(grep particles out/summary.json)"
[ -f out/profile.csv ] || fail "default scene asks for a profile"
echo OK
