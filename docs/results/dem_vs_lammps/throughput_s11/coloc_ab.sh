#!/bin/bash
R=${1:-8}
for r in $(seq 1 $R); do for cfg in ${CFGS:-free bound nudge}; do B=/tmp/s11/bp/bench/dem_bench; E=""
  [ $cfg = bound ] && E="OMP_PROC_BIND=true OMP_PLACES=cores"; [ $cfg = nudge ] && B=/tmp/s11/bm/bench/dem_bench
  env $E GOUGE_COLOC=1 $B shear --checkpoint /tmp/s9/W5/main/prepared.chk --steps 5000 --threads 2 --block 1000 2>/tmp/s11/c_$$.err | python3 -c "import json,sys; d=json.load(sys.stdin); print('$r $cfg loop', round(d['loop_seconds']/5000*1e6,1), 'block', round(d['min_block_seconds']/1000*1e6,1), d['state_hash'], end=' ')"; grep coloc /tmp/s11/c_$$.err
done; done
