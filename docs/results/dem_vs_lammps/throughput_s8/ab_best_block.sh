#!/bin/bash
# interleaved A/B, 1 thread, figure = the fastest block's grain-steps/s: R rounds x binaries x scenes
R=$1; shift
specs=("$@"); n=${#specs[@]}
for r in $(seq 1 $R); do for s in $(seq 0 $((n-1))); do spec=${specs[$(( (s + r) % n ))]}; L=${spec%%=*}; B=${spec#*=};
  for sc in L20:1:/tmp/dvl-work-s5d/L20_H12/prepared.chk:1500:100 H48:1:/tmp/dvl-work-s5d/L10_H48/prepared.chk:1500:100 H12:1:/tmp/inner-prep/prepared.chk:6000:400 H12:2:/tmp/inner-prep/prepared.chk:6000:400; do
    IFS=: read S T C N K <<< "$sc"
    $B shear --checkpoint $C --steps $N --threads $T --block $K 2>/dev/null | python3 -c "import json,sys; d=json.load(sys.stdin); print('$r $L $S $T', d['min_block_seconds']/d['block_steps']*1e4, d['state_hash'])"
  done; done; done
