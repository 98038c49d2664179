#!/bin/bash
# Are the two vCPUs independent cores? One-thread dem_bench alone on a vCPU, then two copies at once (one per vCPU).
B=${B:-/tmp/s11/b/bench/dem_bench}; C=${CHK:-/tmp/s9/W5/main/prepared.chk}; R=${1:-6}
run() { taskset -c $1 $B shear --checkpoint $C --steps 6000 --threads 1 --block 400 2>/dev/null | python3 -c "import json,sys; d=json.load(sys.stdin); print(round(d['min_block_seconds']/d['block_steps']*1e6,2), round(d['loop_seconds']/6000*1e6,2))"; }
for r in $(seq 1 $R); do
  echo "$r alone0 $(run 0)"
  echo "$r alone1 $(run 1)"
  run 0 > /tmp/s11/smt/p0 & run 1 > /tmp/s11/smt/p1; wait
  echo "$r both0 $(cat /tmp/s11/smt/p0)"; echo "$r both1 $(cat /tmp/s11/smt/p1)"
done
