#!/bin/bash
C=/tmp/inner-prep/prepared.chk
for r in $(seq ${R:-10}); do
  for b in b-innerbase b-inner-clean2; do
    echo "$b - $(/tmp/$b/bench/dem_bench shear --checkpoint $C --steps 10000 --threads 2 | python3 -c "import json,sys; d=json.load(sys.stdin); print(d['loop_seconds'], d['cpu_seconds'], d['state_hash'])")"
  done
done
