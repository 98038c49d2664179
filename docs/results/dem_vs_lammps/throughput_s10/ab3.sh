#!/bin/bash
# interleaved A/B on the bench layer, T threads: fastest block (s per 10 000 steps) and loop time per 10 000 steps
R=$1; T=$2; shift 2
specs=("$@"); n=${#specs[@]}
C=${CHK:-/tmp/s8/W8/main/prepared.chk}
for r in $(seq 1 $R); do for s in $(seq 0 $((n-1))); do spec=${specs[$(( (s + r) % n ))]}; L=${spec%%=*}; B=${spec#*=};
    $B shear --checkpoint $C --steps 6000 --threads $T --block 400 2>/dev/null | python3 -c "import json,sys; d=json.load(sys.stdin); print('$r $L $T', round(d['min_block_seconds']/d['block_steps']*1e4,4), round(d['loop_seconds']/6000*1e4,4), d['state_hash'])"
  done; done
