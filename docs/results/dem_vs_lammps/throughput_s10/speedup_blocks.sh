#!/bin/bash
# fastest-block and loop speed-up 1 -> 2 threads of one binary, interleaved rounds
R=$1; B=$2; C=${CHK:-/tmp/s9/W5/main/prepared.chk}
for r in $(seq 1 $R); do for T in 1 2; do
  $B shear --checkpoint $C --steps 5000 --threads $T --block 250 2>/dev/null | python3 -c "import json,sys; d=json.load(sys.stdin); print($r, $T, round(d['min_block_seconds']/d['block_steps']*1e6,2), round(d['loop_seconds']/5000*1e6,2))"
done; done
