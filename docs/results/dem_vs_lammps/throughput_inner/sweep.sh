#!/bin/bash
C=/tmp/inner-prep/prepared.chk
for r in 1 2 3; do
  echo "base $(/tmp/b-innerbase/bench/dem_bench shear --checkpoint $C --steps 10000 --threads 1 | python3 -c "import json,sys; d=json.load(sys.stdin); print(d['loop_seconds'], d['cpu_seconds'], d['state_hash'])")"
  for s in 0.005 0.01 0.02 0.03 0.05; do
    echo "s_in $s $(GOUGE_DEM_INNER_SKIN=$s /tmp/b-inner/bench/dem_bench shear --checkpoint $C --steps 10000 --threads 1 | python3 -c "import json,sys; d=json.load(sys.stdin); print(d['loop_seconds'], d['cpu_seconds'], d['state_hash'])")"
  done
done
