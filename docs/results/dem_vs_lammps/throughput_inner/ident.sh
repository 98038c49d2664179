#!/bin/bash
C=/tmp/inner-prep/prepared.chk
for N in 3000 20000; do
  for cfg in "b-innerbase 1" "b-innerbase 2" "b-inner-clean2 1" "b-inner-clean2 2"; do
    set -- $cfg
    h=$(/tmp/$1/bench/dem_bench shear --checkpoint $C --steps $N --threads $2 | python3 -c "import json,sys; d=json.load(sys.stdin); print(d['state_hash'], 'rebuilds', d['neighbour_rebuilds'], 'contacts_per_particle', d['contacts_per_particle'])")
    echo "steps $N build $1 threads $2 state_hash $h"
  done
done
