#!/bin/bash
R=$1; shift
specs=("$@"); n=${#specs[@]}
for r in $(seq 1 $R); do for s in $(seq 0 $((n-1))); do spec=${specs[$(( (s + r) % n ))]}; L=${spec%%=*}; B=${spec#*=};
  for sc in H12:2:/tmp/inner-prep/prepared.chk:6000:400 H12:1:/tmp/inner-prep/prepared.chk:6000:400; do
    IFS=: read S T C N K <<< "$sc"
    $B shear --checkpoint $C --steps $N --threads $T --block $K 2>/dev/null | python3 -c "import json,sys; d=json.load(sys.stdin); print('$r $L $S $T', d['min_block_seconds']/d['block_steps']*1e4, d['state_hash'])"
  done; done; done
