#!/bin/bash
# Is the second vCPU a full core? One 1-thread run alone, then two 1-thread runs at once (pinned to cpu 0 and 1).
CHK=/tmp/kwork/main/prepared.chk
B=/tmp/b-merge/bench/dem_bench
run() { taskset -c $1 $B shear --checkpoint $CHK --steps 20000 --threads 1 2>/dev/null | python3 -c "import json,sys; d=json.load(sys.stdin); print(f\"cpu{$1} {d['particle_steps_per_second']:.4g} p-steps/s cpu_s {d['cpu_seconds']:.3f}\")"; }
for r in 1 2 3; do
  echo "rep $r alone:"; run 0; run 1
  echo "rep $r together:"; run 0 & run 1 & wait
done
