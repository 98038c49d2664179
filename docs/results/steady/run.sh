#!/bin/bash
# mu_ss(I) from steady shear: gouge dem run at fixed V, H ≈ 6, P = 1e-2 and 1e-3, 4 d of slip (first 1 d skipped).
G=/tmp/b-full-c4075cf9d03d/apps/gouge/gouge
S=/tmp/src-full-c4075cf9d03d/examples/scenes/dem_default.toml
for P in 1e-2 1e-3; do for V in 3e-2 1e-2 3e-3 1e-3; do
  d=/work/runs/steady/H6_P${P}_V${V}
  [ -e $d/summary.json ] && continue
  rm -rf $d
  nice -n 19 $G dem run $S --set geometry.H=6 --set loading.P=$P --set loading.V=$V --set run.slip=4 \
    --set run.sample_interval=$(python3 -c "print(0.01/$V)") --set run.transient_strain=0.1667 --set output.profile=false --threads 1 --out $d > $d.log 2>&1
done; done
