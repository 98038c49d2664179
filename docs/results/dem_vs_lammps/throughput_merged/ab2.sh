#!/bin/bash
# interleaved A/B of dem_bench shear from one prepared state (20000 steps per run)
CHK=/tmp/kwork/main/prepared.chk
for r in 1 2 3 4 5; do
  for cfg in "b-main 1" "b-kernel 1" "b-merge 1" "b-merge 2"; do
    set -- $cfg
    out=$(/tmp/$1/bench/dem_bench shear --checkpoint $CHK --steps 20000 --threads $2 2>/dev/null | python3 -c "import json,sys; d=json.load(sys.stdin); print(f\"{d['particle_steps_per_second']:.4g} cpu_s {d['cpu_seconds']:.3f} loop_s {d['loop_seconds']:.3f}\")")
    echo "$r $1 T=$2 $out load $(cut -d' ' -f1 /proc/loadavg)"
  done
done
