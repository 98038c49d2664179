# SPDX-License-Identifier: MIT
# `gouge dem run` end to end on the tiny scene: files, headers, summary keys, profile and VTK snapshots.
. "$(dirname "$0")/dem_lib.sh"

expect_rc 0 "$GOUGE" dem run "$TINY" --out out --threads 1 --set run.steps=3000
for f in series.csv summary.json profile.csv run.json scene.toml snapshots/snap_000000.vtk snapshots/snap_000001.vtk; do
  [ -f "out/$f" ] || fail "missing out/$f"
done
[ ! -e out/checkpoint.bin ] || fail "checkpoint.bin left behind without --checkpoint-every"
head -1 out/series.csv | grep -q '^t,slip,V,mu,H,' || fail "series.csv header: $(head -1 out/series.csv)"
rows=$(($(wc -l < out/series.csv) - 1))
[ "$rows" -eq 31 ] || fail "series.csv has $rows rows, wanted 31 (3000 steps / 100 + the row at 0)"
head -1 out/profile.csv | grep -qx 't,slip,z,vx,n' || fail "profile.csv header: $(head -1 out/profile.csv)"
prow=$(($(wc -l < out/profile.csv) - 1))
[ "$prow" -eq 28 ] || fail "profile.csv has $prow rows, wanted 7 profiles x 4 bins"
head -1 out/snapshots/snap_000000.vtk | grep -q '^# vtk DataFile' || fail "snapshot is not legacy VTK"
grep -q '^SCALARS radius' out/snapshots/snap_000000.vtk || fail "snapshot lacks radius"
grep -q '^VECTORS angular_velocity' out/snapshots/snap_000000.vtk || fail "snapshot lacks angular_velocity"
for k in particles wall_particles steps dt wall_seconds particle_steps_per_second contacts_per_particle \
         mu_mean mu_std H_mean inertial_number seed threads git_revision gouge_version parameters resolved; do
  json_key out/summary.json "$k"
done
grep -q '"threads": 1' out/summary.json || fail "summary threads != 1"
grep -q '"steps": 3000' out/summary.json || fail "summary lacks the overridden run.steps = 3000"

# Extended XYZ snapshots: count line, Lattice and Properties, one line per particle.
expect_rc 0 "$GOUGE" dem run "$TINY" --out xyz --threads 1 --set run.steps=2000 --set output.snapshot_format=xyz
f=xyz/snapshots/snap_000001.xyz
[ -f "$f" ] || fail "missing $f"
n=$(head -1 "$f")
sed -n 2p "$f" | grep -q 'Lattice=.*Properties=species:S:1:pos:R:3' || fail "xyz comment line: $(sed -n 2p "$f")"
[ "$(($(wc -l < "$f") - 2))" -eq "$n" ] || fail "xyz particle lines != $n"
check_vtk_points() {
  n=$(grep '^POINTS' "$1" | awk '{print $2}')
  [ "$(grep -c '^1 ' "$1")" -ge "$n" ] || fail "$1: VERTICES do not cover $n points"
}
check_vtk_points out/snapshots/snap_000001.vtk

# A scene without profile or snapshots gets neither.
expect_rc 0 "$GOUGE" dem run "$TINY" --out plain --threads 1 --set run.steps=500 --set output.profile=false \
  --set output.snapshots=false
[ ! -e plain/profile.csv ] || fail "profile.csv written though not asked for"
[ ! -e plain/snapshots ] || fail "snapshots written though not asked for"

# An existing run directory is not overwritten silently.
expect_rc 2 "$GOUGE" dem run "$TINY" --out plain --threads 1 --set run.steps=500
stderr_has "already holds a dem run"
expect_rc 0 "$GOUGE" dem run "$TINY" --out plain --threads 1 --set run.steps=500 --overwrite
echo OK
