#!/bin/bash
R=${1:-12}
for r in $(seq 1 $R); do for cfg in free pin600 pinall; do E=""
  [ $cfg = pin600 ] && E="GOUGE_PIN_STEPS=600"; [ $cfg = pinall ] && E="GOUGE_PIN_STEPS=100000000"
  env $E GOUGE_COLOC=1 /tmp/s11/bs/bench/dem_bench shear --checkpoint /tmp/s9/W5/main/prepared.chk --steps 5000 --threads 2 --block 1000 2>/tmp/s11/c_$$.err | python3 -c "import json,sys; d=json.load(sys.stdin); print('$r $cfg loop', round(d['loop_seconds']/5000*1e6,1), 'block', round(d['min_block_seconds']/1000*1e6,1), d['state_hash'], end=' ')"; grep coloc /tmp/s11/c_$$.err
done; done
