#!/bin/bash
# bit-identity: state_hash after N shear steps from the bench's prepared state, per build and thread count
CHK=${CHK:-/tmp/kwork/main/prepared.chk}
for N in 3000 20000; do
  for cfg in "b-c351 1" "b-kchk-def 1" "b-kchk-def 2" "b-kchk-def 3" "b-kchk-avx2 1" "b-kchk-avx2 2" "b-kchk-plain 1" "b-kchk-plain 2"; do
    set -- $cfg
    h=$(/tmp/$1/bench/dem_bench shear --checkpoint $CHK --steps $N --threads $2 | python3 -c "import json,sys; d=json.load(sys.stdin); print(d['state_hash'], 'rebuilds', d['neighbour_rebuilds'])")
    echo "steps $N build $1 threads $2 state_hash $h"
  done
done
