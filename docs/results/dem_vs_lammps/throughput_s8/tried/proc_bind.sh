#!/bin/bash
R=$1; B=$2; C=/tmp/inner-prep/prepared.chk
for r in $(seq 1 $R); do
  for mode in free bind; do
    if [ $mode = bind ]; then export OMP_PROC_BIND=close OMP_PLACES=cores; else unset OMP_PROC_BIND OMP_PLACES; fi
    $B shear --checkpoint $C --steps 6000 --threads 2 --block 400 2>/dev/null | python3 -c "import json,sys; d=json.load(sys.stdin); print('$r $mode H12 2', d['min_block_seconds']/d['block_steps']*1e4, d['loop_seconds'])"
  done
  unset OMP_PROC_BIND OMP_PLACES
  $B shear --checkpoint $C --steps 6000 --threads 1 --block 400 2>/dev/null | python3 -c "import json,sys; d=json.load(sys.stdin); print('$r solo H12 1', d['min_block_seconds']/d['block_steps']*1e4, d['loop_seconds'])"
done
