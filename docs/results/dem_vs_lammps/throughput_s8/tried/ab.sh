#!/bin/bash
# interleaved A/B: R rounds x binaries (order rotated per round) x {H12 1T, H12 2T, L20 1T}; prints label scene threads loop_seconds
R=$1; shift
specs=("$@"); n=${#specs[@]}
for r in $(seq 1 $R); do for s in $(seq 0 $((n-1))); do spec=${specs[$(( (s + r) % n ))]}; L=${spec%%=*}; B=${spec#*=};
  for sc in H12:1:/tmp/inner-prep/prepared.chk:5000 H12:2:/tmp/inner-prep/prepared.chk:5000 L20:1:/tmp/dvl-work-s5d/L20_H12/prepared.chk:1250; do
    IFS=: read S T C N <<< "$sc"
    $B shear --checkpoint $C --steps $N --threads $T 2>/dev/null | python3 -c "import json,sys; d=json.load(sys.stdin); print('$r $L $S $T', d['loop_seconds'], d['state_hash'])"
  done; done; done
