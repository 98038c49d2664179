#!/bin/bash
# interleaved: label=ENV:binary ... (ENV like OMP_PROC_BIND=true, or - for none); T threads, N steps, block 1000
R=$1; T=$2; N=$3; shift 3; specs=("$@"); n=${#specs[@]}; C=${CHK:-/tmp/s9/W5/main/prepared.chk}
for r in $(seq 1 $R); do for s in $(seq 0 $((n-1))); do spec=${specs[$(( (s + r) % n ))]}; L=${spec%%=*}; rest=${spec#*=}; E=${rest%%:*}; B=${rest#*:};
  [ "$E" = "-" ] && E=""
  env $E $B shear --checkpoint $C --steps $N --threads $T --block 1000 2>/dev/null | python3 -c "import json,sys; d=json.load(sys.stdin); print('$r $L $T', round(d['loop_seconds']/$N*1e6,2), round(d['min_block_seconds']/1000*1e6,2), round(d['cpu_seconds']/d['loop_seconds'],2))"
done; done
