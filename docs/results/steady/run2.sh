#!/bin/bash
# more mu_ss(I) points: H ≈ 12 at P = 1e-3, the lowest and highest I at H ≈ 6.
G=/tmp/b-full-c4075cf9d03d/apps/gouge/gouge
S=/tmp/src-full-c4075cf9d03d/examples/scenes/dem_default.toml
for spec in "12 1e-3 3e-2" "12 1e-3 1e-2" "12 1e-3 3e-3" "12 1e-3 1e-3" "6 1e-2 1e-1" "6 1e-2 3e-4"; do
  set -- $spec; H=$1 P=$2 V=$3
  d=/work/runs/steady/H${H}_P${P}_V${V}
  [ -e $d/summary.json ] && continue
  rm -rf $d
  nice -n 19 $G dem run $S --set geometry.H=$H --set loading.P=$P --set loading.V=$V --set run.slip=4 \
    --set run.sample_interval=$(python3 -c "print(0.01/$V)") --set run.transient_strain=$(python3 -c "print(1.0/$H)") --set output.profile=false --threads 1 --out $d > $d.log 2>&1
done
