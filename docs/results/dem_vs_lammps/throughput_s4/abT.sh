#!/bin/bash
# interleaved A/B of dem_bench shear from one prepared state; args: steps reps builddir...
CHK=${CHK:-/tmp/kwork/main/prepared.chk}
steps=$1; reps=$2; shift 2
for r in $(seq $reps); do
  for b in "$@"; do
    out=$($b/bench/dem_bench shear --checkpoint $CHK --steps $steps --threads ${THREADS:-1} 2>/dev/null | python3 -c "import json,sys; d=json.load(sys.stdin); print(f\"{d['particle_steps_per_second']:.4g} cpu_s {d['cpu_seconds']:.3f} loop_s {d['loop_seconds']:.3f}\")")
    echo "$r $(basename $b) $out load $(cut -d' ' -f1 /proc/loadavg)"
  done
done
