#!/bin/bash
# Oversubscription, interleaved rounds: OLD and NEW dem_bench on the prepared bench layer, 3000 shear steps;
# prints "round label mode loop_us_per_step fastest_block_us_per_step state_hash".
# Modes: 1T and 2T pinned to vCPU 0 (taskset -c 0: both team threads on one CPU), 3T and 4T on both vCPUs.
# usage: coloc.sh ROUNDS CHECKPOINT old=BIN new=BIN
R=$1; C=$2; shift 2
for r in $(seq 1 "$R"); do
  for spec in "$@"; do L=${spec%%=*}; B=${spec#*=}
    for mode in 1T@0 2T@0 3T 4T; do
      T=${mode%%T*}; pin=(); [[ $mode == *@0 ]] && pin=(taskset -c 0)
      "${pin[@]}" "$B" shear --checkpoint "$C" --steps 3000 --threads "$T" --block 500 2>/dev/null |
        python3 -c "import json,sys; d=json.load(sys.stdin); print($r, '$L', '$mode', round(d['loop_seconds']/3000*1e6,1), round(d['min_block_seconds']/d['block_steps']*1e6,1), d['state_hash'])"
    done
  done
done
