#!/bin/bash
C=/tmp/inner-prep/prepared.chk
R=${R:-8}
for r in $(seq $R); do
  echo "base - $(/tmp/b-innerbase/bench/dem_bench shear --checkpoint $C --steps 10000 --threads 1 | python3 -c "import json,sys; d=json.load(sys.stdin); print(d['loop_seconds'], d['cpu_seconds'], d['state_hash'])")"
  for s in $SIN; do
    echo "inner $s $(GOUGE_DEM_INNER_SKIN=$s ${INNER:-/tmp/b-inner}/bench/dem_bench shear --checkpoint $C --steps 10000 --threads 1 | python3 -c "import json,sys; d=json.load(sys.stdin); print(d['loop_seconds'], d['cpu_seconds'], d['state_hash'])")"
  done
done
